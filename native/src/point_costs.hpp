// Point-cloud costs of a candidate collapse (paper section 5.2-5.3),
// evaluated on the faces the collapse would create.
#pragma once

#include <vector>

#include "labeled_faces.hpp"
#include "semcollapse/mesh.hpp"

namespace semcollapse {

/// A face (v, b, c) the collapse would create, v the new vertex.
struct NewFace {
  Vec3 b, c;
  int b_id = -1, c_id = -1;    ///< vertex ids of b and c, to find faces sharing a spoke (v, b)
  int outside_label = kNoLabel;  ///< label of the face across (b, c), kNoLabel on the border
};

/// The points of a star, gathered contiguously: every placement tried reads them in order.
struct StarPoints {
  std::vector<Vec3> positions;
  std::vector<int> values;  ///< what the labels follow (LabeledFaces::values)
  double sq_distance = 0;   ///< the sum of their squared distances to the faces they are in now
};

struct StarState {
  double sq_distance = 0;  ///< C_g: sum of squared point-to-face distances (eq. 10)
  int mislabeled = 0;      ///< C_s: points not of their face's majority label (eq. 11)
  double contour = 0;      ///< C_c: length of edges between faces of different labels (eq. 12)
};

/// Reusable evaluator: no allocation once warmed up.
class StarCosts {
 public:
  /// Associates each point to its nearest new face and returns the state after
  /// the collapse. `assignment()` and `face_labels()` then hold the result; an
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
  /// lower_[f]: a lower bound of the squared distance from v + pv to new face f.
  void lower_bounds(const Vec3& pv);
  /// Each point to its nearest new face (assignment_, sq_), nearest_point_sq_; returns C_g.
  double assign_points(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<Vec3>& points);
  /// Each new face's label by the rule (face_labels_); returns C_s.
  int label_faces(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<int>& values,
                  const LabelRule& rule);
  void fill_empty_faces(const Vec3& v, const std::vector<NewFace>& faces);
  /// C_c of the new faces.
  double contour(const Vec3& v, const std::vector<NewFace>& faces) const;

  std::vector<int> assignment_, face_labels_, scratch_labels_;
  std::vector<std::size_t> offsets_, cursor_;
  EmptyFaceFill fill_;
  std::vector<double> sq_;
  std::vector<float> lower_;
  static constexpr int kBoundRows = 13;
  std::vector<float> planes_;  ///< kBoundRows rows of one entry per face
  double reach_ = 0;  ///< farthest corner from v
  double nearest_point_sq_ = 0;
};

}  // namespace semcollapse
