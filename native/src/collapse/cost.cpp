#include "collapse/cost.hpp"

#include <algorithm>
#include <cmath>

#include "base/unlabeled.hpp"
#include "mesh/geometry.hpp"

namespace semcollapse {

void CollapseCost::start(const Star& star, CostScratch& s) const {
  if (!labeled_) return;
  // Only now, for a legal placement: read once, the points are scanned in order by each placement tried.
  const CostedPoints sample(star.points.size());
  gather_points(*labeled_, star, sample, s.points);
  s.before = current(star, s.points);
  s.largest_star = std::max(s.largest_star, star.points.size());
  s.thinned_stars += sample.size() < star.points.size();
}

double CollapseCost::vertex_off_surface(const Vec3& x, const Star& star, const StarPoints& points,
                                        double nearest_point_sq) const {
  double to_faces = INFINITY;  // the star's faces: the surface the vertex replaces
  for (const auto& f : star.geometry.faces)
    to_faces = std::min(to_faces, point_triangle_sq_distance(x, f[0], f[1], f[2]));
  if (star.points.empty()) return to_faces;
  // Points lie about 1 / sqrt(density) apart, a sample of one in `weight` sqrt(weight)
  // times that: only farther is off the data.
  const double spacing = std::sqrt(points.weight) / std::sqrt(labeled_->rule().density().mean());
  const double beyond = std::max(0.0, std::sqrt(nearest_point_sq) - spacing);
  return to_faces + beyond * beyond;
}

double CollapseCost::cost(const Vec3& x, const LeastSquares& ls, const Star& star, CostScratch& s) const {
  double cost = params_.delta * ls.residual(x);
  if (!labeled_) return cost;
  const StarState& before = s.before;
  StarState after = s.after.evaluate(x, star.new_faces, s.points, labeled_->rule());
  if (labeled_->measures_feet()) after.sq_distance = s.points.weight * feet_sq_distance(x, star, s.points, s.after);
  s.mislabel_change = after.mislabeled - before.mislabeled;
  // C_g of the paper measures points to faces only: a vertex pushed off the
  // surface where no point lies (beyond a thin ear's rim) costs nothing and
  // stays in the result as a spike. The vertex's own distances add the other
  // direction (see vertex_off_surface).
  const double off = vertex_off_surface(x, star, s.points, s.after.nearest_point_sq());
  // And the points the cloud lacks where it hardly samples the surface (walls in airborne data).
  const double unsampled =
      unsampled_ ? unsampled_->change(mesh_.from_vertex_handle(star.halfedge).idx(), star.geometry.v0,
                                      mesh_.to_vertex_handle(star.halfedge).idx(), star.geometry.v1, x)
                 : 0.0;
  return cost + (params_.alpha * (after.sq_distance - before.sq_distance + off + unsampled) +
                 params_.beta * (after.mislabeled - before.mislabeled) + params_.gamma * (after.contour - before.contour));
}

double CollapseCost::feet_sq_distance(const Star& star, const StarPoints& points) const {
  const std::vector<Vec3>& feet = labeled_->feet();
  double sum = 0;
  for (std::size_t k = 0; k < points.ids.size(); ++k) {
    const auto& [a, b, c] = star.geometry.faces[points.faces[k]];  // the corners of the face it is in
    sum += point_triangle_sq_distance(feet[points.ids[k]], a, b, c);
  }
  return sum;
}

double CollapseCost::feet_sq_distance(const Vec3& x, const Star& star, const StarPoints& points,
                                      const StarCosts& after) const {
  const std::vector<Vec3>& feet = labeled_->feet();
  const std::vector<int>& face = after.assignment();
  double sum = 0;
  for (std::size_t k = 0; k < points.ids.size(); ++k) {
    const NewFace& f = star.new_faces[face[k]];
    sum += point_triangle_sq_distance(feet[points.ids[k]], x, f.b, f.c);
  }
  return sum;
}

StarState CollapseCost::current(const Star& star, const StarPoints& points) const {
  StarState state;
  state.sq_distance = points.weight * (labeled_->measures_feet() ? feet_sq_distance(star, points) : points.sq_distance);
  int wrong = 0;  // as LabelRule::mislabeled counts them, on the costed points
  for (std::size_t k = 0; k < points.ids.size(); ++k)
    wrong += points.values[k] != kUnlabeled && points.values[k] != labeled_->label(star.faces[points.faces[k]]);
  state.mislabeled = points.weight * wrong;
  for (OpenMesh::FaceHandle f : star.faces) {
    const int label = labeled_->label(f);
    if (label == kNoLabel) continue;  // no edge of f is on a contour (on_contour)
    for (auto he : mesh_.fh_range(f)) {
      const OpenMesh::FaceHandle g = mesh_.opposite_face_handle(he);
      if (!g.is_valid()) continue;
      const int other = labeled_->label(g);
      if (other == kNoLabel || other == label) continue;  // first: most edges are not on a contour
      const bool inside = std::find(star.faces.begin(), star.faces.end(), g) != star.faces.end();
      if (inside && g.idx() < f.idx()) continue;  // each edge once
      state.contour += mesh_.calc_edge_length(he);
    }
  }
  return state;
}

}  // namespace semcollapse
