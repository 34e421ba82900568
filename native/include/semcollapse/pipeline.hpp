// The whole method, input to structured mesh: association, face division,
// edge collapse, final labeling.
#pragma once

#include <string>

#include "mesh.hpp"
#include "params.hpp"
#include "progress.hpp"

namespace semcollapse {

struct RunStats {
  std::size_t input_faces = 0;
  std::size_t unsupported_labels = 0;  ///< points whose label their neighbours outvote (params.label_support)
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
/// in the input frame. Throws Cancelled when `progress` is cancelled.
/// `locked` is empty or holds one flag per input vertex: a locked vertex (like
/// every border vertex with params.lock_border) keeps its exact coordinates and
/// is never removed; an edge between two locked vertices is neither collapsed
/// nor split, so neighbouring tiles still fit together.
Result simplify(const Mesh& mesh, const PointCloud& cloud, const Params& params,
                Progress* progress = nullptr, const std::vector<char>& locked = {});

}  // namespace semcollapse
