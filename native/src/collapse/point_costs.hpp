// Point-cloud costs of a candidate collapse (paper section 5.2-5.3),
// evaluated on the faces the collapse would create.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "labels/face_state.hpp"
#include "semcollapse/mesh.hpp"

namespace semcollapse {

/// A face (v, b, c) the collapse would create, v the new vertex.
struct NewFace {
  Vec3 b, c;
  int b_id = -1, c_id = -1;    ///< vertex ids of b and c
  /// The new faces across the spokes (v, b) and (v, c), -1 on the star's border: the costs
  /// and the legality ask for them several times a placement (link_spokes sets them).
  int before = -1, after = -1;
  int outside_label = kNoLabel;  ///< label of the face across (b, c), kNoLabel on the border
};

/// Sets each face's `before` and `after`: the face whose c is its b, and the one whose b is its c.
void link_spokes(std::vector<NewFace>& faces);

/// The points of a star its placements are costed on. Costing a placement associates
/// each point to the new faces, so on a tiny mesh under a dense cloud (a star of
/// hundreds of thousands of points) each candidate would cost in proportion. Up to
/// kMax points all are costed; beyond, kMax of them evenly spread, a stride over the
/// star's points in their gathered order (face after face, so that each face keeps its
/// share), each standing for weight() points: C_g and C_s are the sample's sums times
/// the weight, and the rule sees a face's sample count times the weight. The label
/// planes train on the same sample. The collapse applied still associates every point.
class CostedPoints {
 public:
  /// Above the largest star of the complete runs on the Bunny (2,500 edges: 1,079
  /// points), the Fandisk (1,000 edges: 12,139; 15,471 in the Table 1 ablations) and the
  /// generated cities (60 m at 1,500 edges: 1,273; 120 m at 15,000: 348), so that they are
  /// costed on every point as before; a star of the dense cloud (200 faces, 400,000
  /// points) holds up to 216,000.
  /// A placement costs its points in about 0.1 us each (docs/speed.md): at most 2 ms.
  static constexpr std::size_t kMax = 20000;

  /// Of a star of `star_points` points; `max` other than kMax for the collapse applied (every point) and tests.
  explicit CostedPoints(std::size_t star_points, std::size_t max = kMax)
      : n_(star_points), count_(std::min(star_points, max)) {}
  static CostedPoints every(std::size_t star_points) { return CostedPoints(star_points, star_points); }
  std::size_t size() const { return count_; }
  /// The index, among the star's points, of costed point k.
  std::size_t operator[](std::size_t k) const { return k * n_ / count_; }
  /// How many of the star's points each costed point stands for: 1 when all are costed.
  double weight() const { return count_ < n_ ? static_cast<double>(n_) / static_cast<double>(count_) : 1.0; }

 private:
  std::size_t n_, count_;
};

/// The costed points of a star (CostedPoints), gathered contiguously: every placement
/// tried reads them in order.
struct StarPoints {
  std::vector<Vec3> positions;
  std::vector<int> values;  ///< what the labels follow (LabeledFaces::values)
  std::vector<int> ids;     ///< point ids
  std::vector<int> faces;   ///< the index in Star::faces of the face each is in now
  double sq_distance = 0;   ///< the sum of their squared distances to the faces they are in now
  double weight = 1;        ///< the star's points each stands for (CostedPoints::weight)
};

struct StarState {
  double sq_distance = 0;  ///< C_g: sum of squared point-to-face distances (eq. 10)
  double mislabeled = 0;   ///< C_s: points not of their face's majority label (eq. 11)
  double contour = 0;      ///< C_c: length of edges between faces of different labels (eq. 12)
};

/// Reusable evaluator: no allocation once warmed up.
class StarCosts {
 public:
  static constexpr int kBoundRows = 13;
  static constexpr std::size_t kLanes = 4;  ///< floats in a vector register (SSE)

  /// Associates each point to its nearest new face and returns the state after
  /// the collapse, its sums scaled by points.weight. `assignment()` and `face_labels()` then hold the result; an
  /// empty new face too small to expect a point takes the label sharing most edge
  /// length with it among its outside face and the new faces beside it.
  StarState evaluate(const Vec3& v, const std::vector<NewFace>& faces, const StarPoints& points,
                     const LabelRule& rule);
  const std::vector<int>& assignment() const { return assignment_; }    ///< new face of each point
  const std::vector<double>& sq_distances() const { return sq_; }       ///< to that face
  const std::vector<int>& face_labels() const { return face_labels_; }  ///< majority of each new face
  /// Squared distance from v to the nearest point (infinite without points).
  double nearest_point_sq() const { return nearest_point_sq_; }

 private:
  /// The planes that bound each new face's distance from below (see lower_bounds), relative to v.
  void bound_faces(const Vec3& v, const std::vector<NewFace>& faces);
  /// Each point to its nearest new face (assignment_, sq_), nearest_point_sq_; returns C_g.
  double assign_points(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<Vec3>& points);
  /// Each new face's label by the rule (face_labels_); returns C_s.
  int label_faces(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<int>& values,
                  double weight, const LabelRule& rule);
  void fill_empty_faces(const Vec3& v, const std::vector<NewFace>& faces, const LabelRule& rule);
  /// C_c of the new faces.
  double contour(const Vec3& v, const std::vector<NewFace>& faces) const;

  std::vector<int> assignment_, face_labels_, scratch_labels_;
  std::vector<std::size_t> offsets_, cursor_;
  EmptyFaceFill fill_;
  std::vector<double> sq_;
  std::vector<float> lower_;  ///< of each new face, then the padding of the last block
  std::vector<float> least_;  ///< the least of lower_ in each block
  /// Per block of kLanes new faces, kBoundRows rows of kLanes entries (one per face) that
  /// bound their distances from below, relative to v: the normal, the outward in-plane normals
  /// of the sides v->b, b->c, c->v, the offset of b->c. A block is read into vector registers
  /// (single precision: four faces at a time) from one address, with no scalar tail.
  std::vector<float> planes_;
  std::size_t blocks_ = 0;  ///< the new faces rounded up to whole blocks
  double reach_ = 0;  ///< farthest corner from v
  double nearest_point_sq_ = 0;
};

}  // namespace semcollapse
