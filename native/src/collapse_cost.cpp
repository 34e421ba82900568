#include "collapse_cost.hpp"

#include <algorithm>
#include <cmath>

#include "geometry.hpp"

namespace semcollapse {

void CollapseCost::start(const Star& star, CostScratch& s) const {
  if (labeled_) s.before = current(star);
}

double CollapseCost::vertex_off_surface(const Vec3& x, const Star& star) const {
  double to_faces = INFINITY;  // the star's faces: the surface the vertex replaces
  for (const auto& f : star.geometry.faces)
    to_faces = std::min(to_faces, point_triangle_sq_distance(x, f[0], f[1], f[2]));
  if (star.points.empty()) return to_faces;
  double to_points = INFINITY;
  for (int p : star.points) to_points = std::min(to_points, (labeled_->cloud()[p] - x).squaredNorm());
  // Points lie about 1 / sqrt(density) apart: only farther is off the data.
  const double beyond = std::max(0.0, std::sqrt(to_points) - 1 / std::sqrt(labeled_->rule().density().mean()));
  return to_faces + beyond * beyond;
}

double CollapseCost::cost(const Vec3& x, const LeastSquares& ls, const Star& star, CostScratch& s) const {
  double cost = params_.delta * ls.residual(x);
  if (!labeled_) return cost;
  const StarState& before = s.before;
  StarState after =
      s.after.evaluate(x, star.new_faces, star.points, labeled_->cloud(), labeled_->values(), labeled_->rule());
  if (!labeled_->feet().empty()) after.sq_distance = feet_sq_distance(x, star, s.after);
  s.mislabel_change = after.mislabeled - before.mislabeled;
  // C_g of the paper measures points to faces only: a vertex pushed off the
  // surface where no point lies (beyond a thin ear's rim) costs nothing and
  // stays in the result as a spike. The vertex's own distances add the other
  // direction (see vertex_off_surface).
  const double off = vertex_off_surface(x, star);
  return cost + (params_.alpha * (after.sq_distance - before.sq_distance + off) +
                 params_.beta * (after.mislabeled - before.mislabeled) + params_.gamma * (after.contour - before.contour));
}

double CollapseCost::feet_sq_distance(const Star& star) const {
  const std::vector<Vec3>& feet = labeled_->feet();
  double sum = 0;
  for (std::size_t k = 0; k < star.faces.size(); ++k) {
    const auto& [a, b, c] = star.geometry.faces[k];  // star.faces[k]'s corners
    for (int p : labeled_->points(star.faces[k])) sum += point_triangle_sq_distance(feet[p], a, b, c);
  }
  return sum;
}

double CollapseCost::feet_sq_distance(const Vec3& x, const Star& star, const StarCosts& after) const {
  const std::vector<Vec3>& feet = labeled_->feet();
  const std::vector<int>& face = after.assignment();
  double sum = 0;
  for (std::size_t i = 0; i < star.points.size(); ++i) {
    const NewFace& f = star.new_faces[face[i]];
    sum += point_triangle_sq_distance(feet[star.points[i]], x, f.b, f.c);
  }
  return sum;
}

StarState CollapseCost::current(const Star& star) const {
  StarState state;
  if (labeled_->feet().empty())
    for (int p : star.points) state.sq_distance += labeled_->sq_distance(p);
  else
    state.sq_distance = feet_sq_distance(star);
  for (OpenMesh::FaceHandle f : star.faces) {
    state.mislabeled += labeled_->mislabeled(f);
    for (auto he : mesh_.fh_range(f)) {
      const OpenMesh::FaceHandle g = mesh_.opposite_face_handle(he);
      const bool inside = g.is_valid() && std::find(star.faces.begin(), star.faces.end(), g) != star.faces.end();
      if (inside && g.idx() < f.idx()) continue;  // each edge once
      if (on_contour(mesh_, *labeled_, he)) state.contour += mesh_.calc_edge_length(he);
    }
  }
  return state;
}

}  // namespace semcollapse
