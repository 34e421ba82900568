// Point-cloud costs of a candidate collapse (paper section 5.2-5.3),
// evaluated on the faces the collapse would create.
#pragma once

#include <climits>
#include <utility>
#include <vector>

#include "mesh.hpp"

namespace semcollapse {

/// Label of an empty face too small to expect a point, until its neighbours
/// give it theirs (as the final labeling does); it never mislabels.
constexpr int kNoLabel = INT_MIN;
/// Label of a face with too few points for its area: all its points count as mislabeled.
constexpr int kUnknown = INT_MIN + 1;

/// Section 7's labeling rule, applied during the collapse as well so that the
/// costs see the labels the result will get.
struct LabelRule {
  double density = 0;        ///< points per unit area
  double min_occupancy = 0;  ///< share of the expected count below which a face is unknown

  /// kNoLabel for an empty face expected to hold fewer than one point,
  /// kUnknown for a face with fewer than min_occupancy x expected points,
  /// else the majority (ties: smallest label).
  int label(const int* labels, std::size_t count, double area) const;
  /// Points of a face of label `label` that do not carry it.
  static int mislabeled(const int* labels, std::size_t count, int label);
};

/// Votes, weighted by shared edge length, for the label of an empty face too small
/// to expect a point; only real labels vote (not kNoLabel or kUnknown).
class LengthVote {
 public:
  void clear() { votes_.clear(); }
  void add(int label, double length);
  bool empty() const { return votes_.empty(); }
  /// The label with the most length; ties go to the smallest label.
  int winner() const;

 private:
  std::vector<std::pair<int, double>> votes_;  // a handful of labels: a vector beats a map
};

/// A face (v, b, c) the collapse would create, v the new vertex.
struct NewFace {
  Vec3 b, c;
  int b_id = -1, c_id = -1;    ///< vertex ids of b and c, to find faces sharing a spoke (v, b)
  int outside_label = kNoLabel;  ///< label of the face across (b, c), kNoLabel on the border
};

struct StarState {
  double sq_distance = 0;  ///< C_g: sum of squared point-to-face distances (eq. 10)
  int mislabeled = 0;      ///< C_s: points not of their face's majority label (eq. 11)
  double contour = 0;      ///< C_c: length of edges between faces of different labels (eq. 12)
};

/// Majority vote; ties go to the smallest label. kNoLabel when `count` is 0.
int majority_label(const int* labels, std::size_t count);

/// Reusable evaluator: no allocation once warmed up.
class StarCosts {
 public:
  /// Associates each point to its nearest new face and returns the state after
  /// the collapse. `assignment()` and `face_labels()` then hold the result; an
  /// empty new face too small to expect a point takes the label sharing most edge
  /// length with it among its outside face and the new faces beside it.
  StarState evaluate(const Vec3& v, const std::vector<NewFace>& faces, const std::vector<int>& point_ids,
                     const std::vector<Vec3>& points, const std::vector<int>& labels, const LabelRule& rule);
  const std::vector<int>& assignment() const { return assignment_; }    ///< new face of each point
  const std::vector<double>& sq_distances() const { return sq_; }       ///< to that face
  const std::vector<int>& face_labels() const { return face_labels_; }  ///< majority of each new face

 private:
  struct Sphere {
    Vec3 centre;
    double radius;
  };
  void fill_empty_faces(const Vec3& v, const std::vector<NewFace>& faces);

  std::vector<int> assignment_, face_labels_, filled_, scratch_labels_;
  std::vector<std::size_t> offsets_, cursor_;
  LengthVote vote_;
  std::vector<double> sq_, gaps_;
  std::vector<Sphere> bounds_;
};

}  // namespace semcollapse
