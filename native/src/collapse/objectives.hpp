// Placement of the vertex replacing a collapsed edge (paper section 4):
// the weighted least-squares system A x = B assembled from the objectives.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "semcollapse/mesh.hpp"
#include "mesh/geometry.hpp"

namespace semcollapse {

/// A border edge around the collapsing edge, oriented along its boundary loop.
struct BorderEdge {
  Vec3 from, to;
  bool from_moves = false, to_moves = false;  ///< endpoint is v0 or v1 (replaced by v)
};

/// The geometry around a collapsing edge (v0, v1) that the objectives read.
struct EdgeStar {
  Vec3 v0, v1;
  /// Faces incident to v0 or v1 (those incident to both included), oriented,
  /// each rotated so that its first corner is v0 or v1.
  std::vector<std::array<Vec3, 3>> faces;
  std::vector<BorderEdge> border;
  std::vector<Vec3> link;  ///< vertices adjacent to v0 or v1, other than v0 and v1

  void clear() {
    faces.clear();
    border.clear();
    link.clear();
  }
};

/// Normal equations of the weighted rows sum_r (w (a_r . x - b_r))^2, expressed
/// around a centre (the edge midpoint) so that magnitudes stay small and a
/// rank-deficient system resolves to the point nearest the centre.
class LeastSquares {
 public:
  explicit LeastSquares(const Vec3& centre) : centre_(centre) {}

  void add_row(const Vec3& a, double b, double weight);
  /// Three rows at once: weight (M x - b).
  void add_rows(const Eigen::Matrix3d& m, const Vec3& b, double weight);
  /// The three rows weight (x - p): add_rows with the identity, without its zero products.
  void add_point(const Vec3& p, double weight);

  /// Minimiser of the system; minimal distance to the centre where it is
  /// under-determined (pseudo-inverse on the eigen-decomposition).
  Vec3 solve() const;
  /// ||A x - B||^2.
  double residual(const Vec3& x) const;

 private:
  Vec3 centre_;
  Eigen::Matrix3d ata_ = Eigen::Matrix3d::Zero();
  Vec3 atb_ = Vec3::Zero();
  double btb_ = 0;
};

// Each objective adds its rows to the system, weighted by its lambda (eq. 1-8).
void add_volume_preservation(LeastSquares& ls, const EdgeStar& star, double lambda1);   // eq. 1
void add_volume_optimisation(LeastSquares& ls, const EdgeStar& star, double lambda2);   // eq. 2
void add_boundary_preservation(LeastSquares& ls, const EdgeStar& star, double lambda3); // eq. 3
void add_boundary_optimisation(LeastSquares& ls, const EdgeStar& star, double lambda4); // eq. 4
/// Eq. 5, rows weighted by lambda5 times the star's squared size (see objectives.cpp).
void add_triangle_shape(LeastSquares& ls, const EdgeStar& star, double lambda5);
/// Label preservation (eq. 6 and 7): v on each plane.
void add_label_planes(LeastSquares& ls, const std::vector<Plane>& planes, double lambda6);
/// Segmentation contour (eq. 8): v towards each contour vertex of the edge, along
/// the star's tangent plane only (see objectives.cpp).
void add_contour_points(LeastSquares& ls, const EdgeStar& star, const std::vector<Vec3>& contour, double lambda7);
/// The normalised sum of the star's area normals; zero when they cancel.
Vec3 star_normal(const EdgeStar& star);

/// Cross-product matrix: skew(a) * x == a.cross(x).
Eigen::Matrix3d skew(const Vec3& a);

}  // namespace semcollapse
