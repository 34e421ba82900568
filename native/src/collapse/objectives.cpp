#include "collapse/objectives.hpp"

#include <Eigen/Eigenvalues>

#include "mesh/geometry.hpp"

namespace semcollapse {

Eigen::Matrix3d skew(const Vec3& a) {
  Eigen::Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

void LeastSquares::add_row(const Vec3& a, double b, double weight) {
  if (weight == 0) return;
  const double w2 = weight * weight;
  const double bc = b - a.dot(centre_);  // the row in coordinates relative to the centre
  ata_ += w2 * a * a.transpose();
  atb_ += w2 * bc * a;
  btb_ += w2 * bc * bc;
}

void LeastSquares::add_rows(const Eigen::Matrix3d& m, const Vec3& b, double weight) {
  for (int r = 0; r < 3; ++r) add_row(m.row(r).transpose(), b[r], weight);
}

void LeastSquares::add_point(const Vec3& p, double weight) {
  if (weight == 0) return;
  const double w2 = weight * weight;
  for (int r = 0; r < 3; ++r) {  // the row e_r: add_row's sums, in its order, less the terms that are zero
    const double bc = p[r] - centre_[r];
    ata_(r, r) += w2;
    atb_[r] += w2 * bc;
    btb_ += w2 * bc * bc;
  }
}

Vec3 LeastSquares::solve() const {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(ata_);
  const Vec3& values = eig.eigenvalues();  // ascending
  const double cutoff = 1e-12 * values[2];
  Vec3 y = Vec3::Zero();
  if (values[2] > 0)
    for (int i = 0; i < 3; ++i)
      if (values[i] > cutoff) {
        const Vec3 u = eig.eigenvectors().col(i);
        y += u * (u.dot(atb_) / values[i]);
      }
  return centre_ + y;
}

double LeastSquares::residual(const Vec3& x) const {
  const Vec3 y = x - centre_;
  return std::max(0.0, y.dot(ata_ * y) - 2 * y.dot(atb_) + btb_);
}

// Volume: the tetrahedron (v, f1, f2, f3) swept by face f has signed volume
// n . (v - f1) / 6 with n = (f2 - f1) x (f3 - f1).
void add_volume_preservation(LeastSquares& ls, const EdgeStar& star, double lambda1) {
  Vec3 a = Vec3::Zero();
  double b = 0;
  for (const auto& f : star.faces) {
    const Vec3 n = area_normal(f[0], f[1], f[2]);
    a += n / 6;
    b += n.dot(f[0]) / 6;
  }
  ls.add_row(a, b, lambda1);
}

void add_volume_optimisation(LeastSquares& ls, const EdgeStar& star, double lambda2) {
  for (const auto& f : star.faces) {
    const Vec3 n = area_normal(f[0], f[1], f[2]);
    ls.add_row(n / 6, n.dot(f[0]) / 6, lambda2);
  }
}

// Boundary area: the change of the boundary loops' vector area
// (1/2) sum p x q over their edges p -> q when v0 and v1 become v. It is
// linear in v; an edge with both ends moving vanishes.
void add_boundary_preservation(LeastSquares& ls, const EdgeStar& star, double lambda3) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  Vec3 old_area = Vec3::Zero();
  for (const BorderEdge& e : star.border) {
    old_area += 0.5 * e.from.cross(e.to);
    if (e.from_moves && !e.to_moves) m -= 0.5 * skew(e.to);  // v x q = -q x v
    if (e.to_moves && !e.from_moves) m += 0.5 * skew(e.from);  // p x v
  }
  if (!star.border.empty()) ls.add_rows(m, old_area, lambda3);
}

// The triangle (v, p, q) swept by each border edge p -> q with a moving end
// has vector area (1/2)((q - p) x v + p x q): each one as small as possible.
void add_boundary_optimisation(LeastSquares& ls, const EdgeStar& star, double lambda4) {
  for (const BorderEdge& e : star.border) {
    if (!e.from_moves && !e.to_moves) continue;
    ls.add_rows(0.5 * skew(e.to - e.from), -0.5 * e.from.cross(e.to), lambda4);
  }
}

// The paper's rows v = v_k have units of length where the volume rows have
// units of volume: taken literally, the balance depends on the unit of the
// coordinates (at Bunny scale, in metres, they would dominate and reduce the
// placement to Laplacian smoothing). Scaling them by the star's squared size
// makes every placement row a volume, so the result does not depend on the unit.
void add_triangle_shape(LeastSquares& ls, const EdgeStar& star, double lambda5) {
  if (star.link.empty()) return;
  const Vec3 mid = 0.5 * (star.v0 + star.v1);
  double size2 = 0;
  for (const Vec3& k : star.link) size2 += (k - mid).squaredNorm() / star.link.size();
  for (const Vec3& k : star.link) ls.add_point(k, lambda5 * size2);
}

void add_label_planes(LeastSquares& ls, const std::vector<Plane>& planes, double lambda6) {
  for (const Plane& p : planes) ls.add_row(p.normal, p.offset, lambda6);
}

Vec3 star_normal(const EdgeStar& star) {
  Vec3 n = Vec3::Zero();
  for (const auto& f : star.faces) n += area_normal(f[0], f[1], f[2]);
  const double length = n.norm();
  return length > 0 ? Vec3(n / length) : Vec3::Zero();
}

// The paper's rows v = v_m pull v towards each contour vertex in all three
// directions, also off the surface: with a weight in units of length against
// the volume rows (units of volume), they alone set v's height and the
// surface pays for the contour. Only the pull along the surface straightens
// the contour, so the rows are the two tangent directions of the star's normal.
void add_contour_points(LeastSquares& ls, const EdgeStar& star, const std::vector<Vec3>& contour, double lambda7) {
  if (contour.empty()) return;
  const Vec3 n = star_normal(star);
  if (n.isZero()) {  // a star folded onto itself has no tangent plane: the paper's rows
    for (const Vec3& m : contour) ls.add_point(m, lambda7);
    return;
  }
  const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  for (const Vec3& m : contour) {
    ls.add_row(t1, t1.dot(m), lambda7);
    ls.add_row(t2, t2.dot(m), lambda7);
  }
}

}  // namespace semcollapse
