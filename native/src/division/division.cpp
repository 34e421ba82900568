#include "division/division.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "base/unlabeled.hpp"
#include "mesh/geometry.hpp"
#include "planes/svm.hpp"

namespace semcollapse {
namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;

// A cut closer than this share of an edge to one of its ends goes through that
// vertex instead, not to leave slivers (docs/measurements.md, "Division"). The
// snapped cut then joins that vertex to the other cut point, which one split
// makes an edge; a cut left joining two vertices (or lying along an edge)
// divides nothing, and the face is split at its midpoints instead.
constexpr double kSnapFraction = 0.1;
// Faces below this share of the initial mean face area are no longer split: labels
// mixed at that scale are noise (and max_rounds alone would allow 4^rounds pieces).
constexpr double kMinAreaFraction = 1e-4;

double smallest_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto angle = [](const Vec3& at, const Vec3& p, const Vec3& q) {
    return std::atan2((p - at).cross(q - at).norm(), (p - at).dot(q - at));
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

/// One edge split of a division: the face's halfedge on that edge and the new vertex.
struct Split {
  HalfedgeHandle halfedge;
  Vec3 at;
};

/// Where a face is split: one split (a cut from a vertex to the opposite edge) or
/// three (two cut points and a midpoint, or three midpoints), in split order.
struct Plan {
  std::array<Split, 3> splits;
  int count = 0;
};

class Divider {
 public:
  Divider(TriMesh& mesh, LabeledFaces& faces, const DivisionOptions& options)
      : mesh_(mesh), faces_(faces), points_(faces.cloud()), labels_(faces.values()), options_(options) {
    min_area_ = kMinAreaFraction * mean_face_area();
  }

  /// Mixed labels on a face large enough to split, with a side that may be split.
  bool splittable(FaceHandle face) const {
    if (!mixed(face) || area(face) <= min_area_) return false;
    for (HalfedgeHandle h : mesh_.fh_range(face))
      if (!kept(h)) return true;
    return false;
  }

  bool mixed(FaceHandle face) const {
    // Two labels among the face's points; kUnlabeled ones carry none.
    int first = kUnlabeled;
    for (int i : faces_.points(face)) {
      if (labels_[i] == kUnlabeled) continue;
      if (first == kUnlabeled) first = labels_[i];
      if (labels_[i] != first) return true;
    }
    return false;
  }

  void divide(FaceHandle face) {
    const Plan plan = plan_division(face);
    const VertexHandle opposite = mesh_.to_vertex_handle(mesh_.next_halfedge_handle(plan.splits[0].halfedge));
    // Edges survive the splits of other edges, so take them all before the first.
    std::array<EdgeHandle, 3> edges;
    for (int i = 0; i < plan.count; ++i) edges[i] = mesh_.edge_handle(plan.splits[i].halfedge);
    const VertexHandle first = split_edge(edges[0], plan.splits[0].at);
    for (int i = 1; i < plan.count; ++i) split_edge(edges[i], plan.splits[i].at);
    // The first split joined its vertex to the opposite corner, the next two joined
    // theirs to it. Flipping that diagonal of the convex quad it lies in joins the
    // other two new vertices instead: the paper's layout (for three midpoints, the
    // regular 1-to-4 split), taken unless it makes the smallest angle smaller.
    if (plan.count == 3) {
      const EdgeHandle diagonal = mesh_.edge_handle(mesh_.find_halfedge(first, opposite));
      if (mesh_.is_flip_ok(diagonal) && !flip_worsens(diagonal)) flip_edge(diagonal);
    }
  }

 private:
  Vec3 position(VertexHandle v) const { return to_eigen(mesh_.point(v)); }

  bool locked(VertexHandle v) const {
    const std::vector<char>& flags = options_.locked;
    return static_cast<std::size_t>(v.idx()) < flags.size() && flags[v.idx()];
  }

  /// The edge of h joins two locked vertices: it stays as it is.
  bool kept(HalfedgeHandle h) const { return locked(mesh_.from_vertex_handle(h)) && locked(mesh_.to_vertex_handle(h)); }

  std::array<Vec3, 3> corners(FaceHandle face) const {
    std::array<Vec3, 3> result;
    int i = 0;
    for (VertexHandle v : mesh_.fv_range(face)) result[i++] = position(v);
    return result;
  }

  /// The flip of `edge` makes the smallest angle of its two faces smaller.
  bool flip_worsens(EdgeHandle edge) const {
    const HalfedgeHandle h = mesh_.halfedge_handle(edge, 0);
    const Vec3 a = position(mesh_.from_vertex_handle(h)), b = position(mesh_.to_vertex_handle(h));
    const Vec3 c = position(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(h)));
    const Vec3 d = position(mesh_.to_vertex_handle(mesh_.next_halfedge_handle(mesh_.opposite_halfedge_handle(h))));
    return std::min(smallest_angle(a, d, c), smallest_angle(b, c, d)) <
           std::min(smallest_angle(a, b, c), smallest_angle(b, a, d));
  }

  double area(FaceHandle face) const {
    const auto [a, b, c] = corners(face);
    return triangle_area(a, b, c);
  }

  double mean_face_area() const {
    double sum = 0;
    std::size_t count = 0;
    for (FaceHandle face : mesh_.faces()) {
      sum += area(face);
      ++count;
    }
    return count ? sum / static_cast<double>(count) : 0.0;
  }

  /// The plane separating the face's majority label from its other points.
  PlaneFit fit_plane(FaceHandle face) {
    const std::vector<int>& ids = faces_.points(face);
    values_.clear();
    for (int i : ids) values_.push_back(labels_[i]);
    const int majority = majority_label(values_.data(), values_.size());
    svm_points_.clear();
    svm_positive_.clear();
    for (int i : ids) {
      if (labels_[i] == kUnlabeled) continue;
      svm_points_.push_back(points_[i]);
      svm_positive_.push_back(labels_[i] == majority);
    }
    return fit_separating_plane(svm_points_, svm_positive_, options_.svm_c);
  }

  Plan plan_division(FaceHandle face) {
    std::array<HalfedgeHandle, 3> sides;  // sides[i] runs from corner i to corner i + 1
    std::array<Vec3, 3> corner;
    int i = 0;
    for (HalfedgeHandle h : mesh_.fh_range(face)) {
      sides[i] = h;
      corner[i++] = position(mesh_.from_vertex_handle(h));
    }
    const Vec3 face_normal = area_normal(corner[0], corner[1], corner[2]).normalized();
    const PlaneFit fit = fit_plane(face);
    const bool usable = fit.valid && std::abs(face_normal.dot(fit.plane.normal)) <= std::cos(options_.min_angle * M_PI / 180);
    Plan plan;
    if (usable && plan_cut(sides, corner, fit.plane, plan) &&
        std::none_of(plan.splits.begin(), plan.splits.begin() + plan.count, [&](const Split& s) { return kept(s.halfedge); }))
      return plan;
    plan.count = 0;  // the midpoints of the sides that may be split (all three unless some are locked)
    for (int k = 0; k < 3; ++k)
      if (!kept(sides[k])) plan.splits[plan.count++] = {sides[k], 0.5 * (corner[k] + corner[(k + 1) % 3])};
    return plan;
  }

  /// The splits along the plane; false when it does not cut the face into two
  /// proper parts (see kSnapFraction).
  static bool plan_cut(const std::array<HalfedgeHandle, 3>& sides, const std::array<Vec3, 3>& corner,
                       const Plane& plane, Plan& plan) {
    std::array<bool, 3> above;
    std::array<double, 3> distance;
    for (int k = 0; k < 3; ++k) {
      distance[k] = plane.signed_distance(corner[k]);
      above[k] = distance[k] > 0;
    }
    // The corner alone on its side, with the sides leaving (lone -> next) and reaching it (prev -> lone).
    int lone = -1;
    for (int k = 0; k < 3; ++k)
      if (above[k] != above[(k + 1) % 3] && above[k] != above[(k + 2) % 3]) lone = k;
    if (lone < 0) return false;
    const int next = (lone + 1) % 3, prev = (lone + 2) % 3;
    // Parameters of the cut points from the lone corner along each of its sides.
    const double t_next = distance[lone] / (distance[lone] - distance[next]);
    const double t_prev = distance[lone] / (distance[lone] - distance[prev]);
    if (t_next < kSnapFraction || t_prev < kSnapFraction) return false;  // a sliver at the lone corner
    const bool next_at_end = t_next > 1 - kSnapFraction, prev_at_end = t_prev > 1 - kSnapFraction;
    if (next_at_end && prev_at_end) return false;  // the cut is the opposite side
    const Vec3 on_next = corner[lone] + t_next * (corner[next] - corner[lone]);
    const Vec3 on_prev = corner[lone] + t_prev * (corner[prev] - corner[lone]);
    if (next_at_end || prev_at_end) {  // from a corner to the opposite side: one split
      plan.splits[0] = next_at_end ? Split{sides[prev], on_prev} : Split{sides[lone], on_next};
      plan.count = 1;
      return true;
    }
    plan.splits[0] = {sides[lone], on_next};
    plan.splits[1] = {sides[prev], on_prev};
    plan.splits[2] = {sides[next], 0.5 * (corner[next] + corner[prev])};
    plan.count = 3;
    return true;
  }

  /// Takes the points of the faces on `edge` aside, to hand them out again.
  void take_points(EdgeHandle edge) {
    pool_.clear();
    for (int side = 0; side < 2; ++side) {
      const FaceHandle face = mesh_.face_handle(mesh_.halfedge_handle(edge, side));
      if (!face.is_valid()) continue;
      std::vector<int>& ids = faces_.points(face);
      pool_.insert(pool_.end(), ids.begin(), ids.end());
      ids.clear();
    }
  }

  /// Gives each pooled point to the nearest of `targets_` (exact point-triangle distance).
  void hand_out_points() {
    target_corners_.clear();
    for (FaceHandle face : targets_) target_corners_.push_back(corners(face));
    for (int id : pool_) {
      std::size_t best = 0;
      double best_distance = std::numeric_limits<double>::infinity();
      for (std::size_t f = 0; f < targets_.size(); ++f) {
        const auto& [a, b, c] = target_corners_[f];
        const double d = point_triangle_sq_distance(points_[id], a, b, c);
        if (d < best_distance) {
          best_distance = d;
          best = f;
        }
      }
      faces_.points(targets_[best]).push_back(id);
    }
  }

  /// Splits `edge` (and so both its faces) at `at`; the faces' points go to the pieces,
  /// which are exactly the faces around the new vertex.
  VertexHandle split_edge(EdgeHandle edge, const Vec3& at) {
    take_points(edge);
    const VertexHandle vertex = mesh_.split(edge, to_openmesh(at));
    targets_.clear();
    for (FaceHandle face : mesh_.vf_range(vertex)) targets_.push_back(face);
    hand_out_points();
    return vertex;
  }

  void flip_edge(EdgeHandle edge) {
    take_points(edge);
    mesh_.flip(edge);
    targets_ = {mesh_.face_handle(mesh_.halfedge_handle(edge, 0)), mesh_.face_handle(mesh_.halfedge_handle(edge, 1))};
    hand_out_points();
  }

  TriMesh& mesh_;
  LabeledFaces& faces_;
  const std::vector<Vec3>& points_;
  const std::vector<int>& labels_;
  const DivisionOptions& options_;
  double min_area_ = 0;
  // Scratch reused across faces.
  std::vector<int> values_;
  std::vector<Vec3> svm_points_;
  std::vector<char> svm_positive_;
  std::vector<int> pool_;
  std::vector<FaceHandle> targets_;
  std::vector<std::array<Vec3, 3>> target_corners_;
};

}  // namespace

DivisionStats divide_mixed_faces(TriMesh& mesh, LabeledFaces& faces, const DivisionOptions& options,
                                 Progress* progress) {
  DivisionStats stats;
  Divider divider(mesh, faces, options);
  for (int round = 0; round < options.max_rounds; ++round) {
    std::vector<FaceHandle> candidates;
    for (FaceHandle face : mesh.faces())
      if (divider.splittable(face)) candidates.push_back(face);
    if (candidates.empty()) break;
    ++stats.rounds;
    // Splitting a face also splits its neighbours: a candidate may since have become
    // a smaller, possibly pure face; its new siblings wait for the next round.
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (progress) {
        progress->check();
        progress->set(Phase::Division, (round + static_cast<double>(i) / candidates.size()) / options.max_rounds);
      }
      if (!divider.splittable(candidates[i])) continue;
      divider.divide(candidates[i]);
      ++stats.faces_divided;
    }
  }
  for (FaceHandle face : mesh.faces())
    if (divider.mixed(face)) ++stats.mixed_faces_left;
  if (progress) progress->set(Phase::Division, 1);
  return stats;
}

}  // namespace semcollapse
