// The whole method, input to structured mesh: association, face division,
// edge collapse, final labeling.
#pragma once

#include <string>
#include <vector>

#include "mesh.hpp"
#include "params.hpp"
#include "progress.hpp"

namespace semcollapse {

struct RunStats {
  std::size_t input_faces = 0;
  std::string repaired;  ///< what the repair did (params.repair), as one line; empty: nothing to repair
  std::size_t unsupported_labels = 0;  ///< points whose label their neighbours outvote (params.label_support)
  double surface_band = 0;             ///< the band of params.surface_band used (inf: every point)
  std::size_t points_off_surface = 0;  ///< points beyond it, left out of the run
  double cloud_offset = 0;             ///< median distance of the points to the input surface (0: not measured)
  bool surface_distances = false;      ///< C_g measured from the points' feet on the surface (params.surface_distances)
  std::size_t faces_after_division = 0;
  std::size_t faces_divided = 0;       ///< faces the division split (section 6)
  std::size_t mixed_faces_left = 0;    ///< faces still holding several labels after the division
  std::size_t collapses = 0;
  std::size_t svm_fits = 0;
  std::size_t direct_searches = 0;
  std::size_t largest_star_points = 0;  ///< the most points the star of a costed candidate held
  std::size_t thinned_stars = 0;        ///< candidates costed on a sample of their star's points (a dense cloud)
  double seconds_association = 0, seconds_division = 0, seconds_collapse = 0, seconds_labeling = 0;
  std::string stop_reason;  ///< "target edges", "target ratio", "max cost", "no legal collapse"
};

struct Result {
  Mesh mesh;  ///< with face_labels (and face_instances when the cloud has instances)
  RunStats stats;
};

/// Simplifies `mesh` guided by `cloud`. Inputs are validated (InputError) and
/// left untouched; coordinates are processed around a local origin and returned
/// in the input frame. With params.repair, a mesh that is not manifold (or has duplicate
/// or zero-area faces, or faces oriented against their neighbours) is repaired into
/// manifold sheets, simplified with the cuts' vertices locked, and welded back there. Throws Cancelled when `progress` is cancelled.
/// `locked` is empty or holds one flag per input vertex: a locked vertex (like
/// every border vertex with params.lock_border) keeps its exact coordinates and
/// is never removed; an edge between two locked vertices is neither collapsed
/// nor split, so neighbouring tiles still fit together.
Result simplify(const Mesh& mesh, const PointCloud& cloud, const Params& params,
                Progress* progress = nullptr, const std::vector<char>& locked = {});

struct LabelingOptions {
  Occupancy occupancy = Occupancy::Auto;  ///< how a face's expected point count is found
  double min_occupancy = 0.1;  ///< share of the expected point count below which a face is unknown
  int unknown = -1;
  /// Points of value `unknown` are unlabeled: samples of their face's surface, counted in its
  /// occupancy, that vote for no value. Off: `unknown` is a value like any other.
  bool unlabeled_points = false;
};

/// The label of each face of `mesh` from the cloud's labels as simplify() labels its result
/// (section 7): every point to its nearest face, then the majority and occupancy rule with
/// the neighbour fill; points of the unknown label are unlabeled (LabelingOptions::unlabeled_points).
/// Works around a local origin, so national-grid coordinates stay exact.
std::vector<int> label_faces(const Mesh& mesh, const PointCloud& cloud, const LabelingOptions& options);

/// Throws InputError unless at least half the points lie within the bounding box of the mesh's faces
/// grown by 5 % of its diagonal: a cloud in another coordinate system than the mesh would
/// silently label everything from a few border faces. simplify() applies it.
void check_overlap(const Mesh& mesh, const std::vector<Vec3>& points);

}  // namespace semcollapse
