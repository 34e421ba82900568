#include "collapse/placement.hpp"

#include <algorithm>

#include "base/unlabeled.hpp"
#include "planes/svm.hpp"

namespace semcollapse {

namespace {

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

}  // namespace

Placement::Placement(const TriMesh& mesh, const LabeledFaces* labeled, const std::vector<char>& svm_points,
                     const Params& params)
    : mesh_(mesh),
      labeled_(labeled),
      svm_points_(svm_points),
      params_(params),
      segmentation_(labeled && params.segmentation_placement && (params.lambda6 > 0 || params.lambda7 > 0)) {}

Proposal Placement::propose(const Star& star, const Legality& legality, PlacementScratch& s) const {
  Proposal p(geometric_objectives(star));
  s.segmented = segmentation_ && add_segmentation_objectives(star, p.system, s);
  p.fixed = legality.locked(mesh_.to_vertex_handle(star.halfedge));
  p.position = p.fixed ? star.geometry.v1 : p.system.solve();
  // The label planes and the contour pull hold the vertex on a label boundary even where
  // the geometry's own placement would mislabel no more points; on a city the terrain
  // beside each boundary then goes to fans of long triangles. Eq. 13 decides between the two.
  p.geometric = s.segmented && !p.fixed && params_.geometric_candidate && labeled_->measures_feet();
  return p;
}

LeastSquares Placement::geometric_objectives(const Star& star) const {
  const EdgeStar& g = star.geometry;
  LeastSquares ls(0.5 * (g.v0 + g.v1));
  add_volume_preservation(ls, g, params_.lambda1);
  add_volume_optimisation(ls, g, params_.lambda2);
  add_boundary_preservation(ls, g, params_.lambda3);
  add_boundary_optimisation(ls, g, params_.lambda4);
  add_triangle_shape(ls, g, params_.lambda5);
  return ls;
}

bool Placement::add_segmentation_objectives(const Star& star, LeastSquares& ls, PlacementScratch& s) const {
  // Contour points: the link vertices joined to v0 or v1 by a contour edge;
  // pulling v towards them straightens the contour through it.
  const auto v0 = mesh_.from_vertex_handle(star.halfedge), v1 = mesh_.to_vertex_handle(star.halfedge);
  s.contour.clear();
  for (auto v : {v0, v1})
    for (auto he : mesh_.voh_range(v)) {
      const auto w = mesh_.to_vertex_handle(he);
      if (w != v0 && w != v1 && on_contour(mesh_, *labeled_, he)) s.contour.push_back(to_eigen(mesh_.point(w)));
    }
  add_contour_points(ls, star.geometry, s.contour, params_.lambda7);

  s.labels.clear();
  for (auto f : star.faces) {  // the labels of the faces that hold points
    const int l = labeled_->label(f);
    if (l != kUnknown && !labeled_->points(f).empty() && !contains(s.labels, l)) s.labels.push_back(l);
  }
  const bool contour_rows = !s.contour.empty() && params_.lambda7 > 0;
  if (s.labels.size() < 2 || params_.lambda6 == 0) return contour_rows;
  if (!fit_label_planes(star, s) && params_.direct_search) search_placement(star, s);
  add_label_planes(ls, s.planes, params_.lambda6);
  return contour_rows || !s.planes.empty();
}

bool Placement::fit_label_planes(const Star& star, PlacementScratch& s) const {
  // One plane between two labels, or one per label against the others; false
  // when a plane separates poorly (more than svm_max_error wrong).
  s.planes.clear();
  const auto& labels = labeled_->values();
  const std::size_t planes = s.labels.size() == 2 ? 1 : s.labels.size();
  const CostedPoints sample(star.points.size());  // the training sets bounded as the costs are
  bool good = true;
  for (std::size_t k = 0; k < planes; ++k) {
    const int label = s.labels[k];
    for (bool svm_points_only : {true, false}) {  // edge points first; all points when one side has none
      s.svm_key.clear();
      std::size_t positives = 0;
      for (std::size_t i = 0; i < sample.size(); ++i) {
        const int p = star.points[sample[i]];
        if (contains(s.labels, labels[p]) && (!svm_points_only || svm_points_[p])) {
          s.svm_key.push_back(static_cast<std::uint32_t>(p) << 1 | (labels[p] == label));
          positives += labels[p] == label;
        }
      }
      if (positives > 0 && positives < s.svm_key.size()) break;
    }
    PlaneFit fit;
    if (!fits_.find(s.svm_key, fit)) {
      s.svm_points.clear();
      s.svm_side.clear();
      for (std::uint32_t id : s.svm_key) {
        s.svm_points.push_back(labeled_->cloud()[id >> 1]);
        s.svm_side.push_back(static_cast<char>(id & 1));
      }
      fit = fit_separating_plane(s.svm_points, s.svm_side, params_.svm_c);
      svm_fits_.fetch_add(1, std::memory_order_relaxed);
      fits_.insert(s.svm_key, fit);
    }
    if (!fit.valid) {
      good = false;
      continue;
    }
    if (fit.error_fraction > params_.svm_max_error) good = false;
    s.planes.push_back(fit.plane);
  }
  return good;
}

void Placement::search_placement(const Star& star, PlacementScratch& s) const {
  // The planes become the two meeting at the direct search's best line, when it finds one.
  DirectSearchProblem& q = s.search;
  q.v0 = star.geometry.v0;
  q.v1 = star.geometry.v1;
  q.link.clear();
  for (const NewFace& f : star.new_faces) q.link.push_back({f.b, f.c});
  Vec3 normal = Vec3::Zero();
  for (const Vec3& n : star.old_normals) normal += n;
  if (normal.norm() == 0 || q.link.empty()) return;
  q.normal = normal.normalized();
  q.points.clear();
  q.labels.clear();
  const CostedPoints sample(star.points.size());
  for (std::size_t i = 0; i < sample.size(); ++i) {
    const int p = star.points[sample[i]];
    if (labeled_->values()[p] == kUnlabeled) continue;
    q.points.push_back(labeled_->cloud()[p]);
    q.labels.push_back(labeled_->values()[p]);
  }
  if (q.points.empty()) return;  // the faces' labels came from their neighbours
  direct_searches_.fetch_add(1, std::memory_order_relaxed);
  const DirectSearchResult r = direct_search(q);
  if (!r.found) return;
  s.planes.assign(r.planes.begin(), r.planes.end());
}

}  // namespace semcollapse
