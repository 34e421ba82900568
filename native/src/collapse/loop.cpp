#include "collapse/loop.hpp"

#include <algorithm>
#include <queue>

#include "collapse/cost.hpp"
#include "collapse/legality.hpp"
#include "collapse/choice.hpp"
#include "collapse/placement.hpp"
#include "collapse/star.hpp"
#include "collapse/stop_rule.hpp"
#include "base/threads.hpp"
#include "base/worker_pool.hpp"

namespace semcollapse {

namespace {

using OpenMesh::VertexHandle;

struct Candidate {
  bool legal = false;
  double cost = 0;
  Vec3 position = Vec3::Zero();
  OpenMesh::HalfedgeHandle halfedge;  ///< collapses its from-vertex into its to-vertex
};

/// Per-thread working memory of a candidate evaluation, reused across edges.
struct Scratch {
  Star star;
  PlacementScratch placement;
  CostScratch cost;
  /// `star` and `cost.chosen` hold the costing of this edge at this version (-1: of none).
  int edge = -1;
  std::uint32_t version = 0;
};

/// Points (the re-costs' edges times the points around the new vertex) from which the
/// re-costs after a collapse run on the threads. A burst on WorkerPool's sleeping worker
/// took 28-54 us, costing a point for one placement about 0.1 us: at 5,000 points the
/// wake-up is a tenth to a fifth of what the second thread takes over (docs/speed.md).
constexpr std::size_t kParallelRecostPoints = 5000;

struct QueueEntry {
  double cost;
  int edge;
  std::uint32_t version;
  bool operator>(const QueueEntry& o) const { return cost != o.cost ? cost > o.cost : edge > o.edge; }
};

class CollapseLoop {
 public:
  CollapseLoop(TriMesh& mesh, LabeledFaces& labeled, const std::vector<char>& svm_points, const Params& params,
               Progress* progress, const std::vector<char>& locked, const std::vector<int>& weld_group)
      : m_(mesh),
        labeled_(params.use_point_cloud && !labeled.empty() ? &labeled : nullptr),
        params_(params),
        progress_(progress),
        legality_(mesh, params, locked, weld_group),
        placement_(mesh, labeled_, svm_points, params),
        cost_(mesh, labeled_, params, &unsampled_),
        pool_(thread_count(params.threads)),
        scratch_(pool_.threads()) {
    if (!labeled_) return;
    labeled_->label_all(m_, params);
    if (params.unsampled_surface) unsampled_.build(m_, labeled_->rule().density());
  }

  CollapseStats run(std::size_t input_faces);

 private:
  void cost_all();
  /// Costs `edges` (on the threads when `parallel`) and queues the legal ones.
  void evaluate_and_push(const std::vector<int>& edges, bool parallel);
  /// The points in the faces around v.
  std::size_t points_around(VertexHandle v) const;
  Candidate evaluate(OpenMesh::EdgeHandle e, Scratch& s) const;
  VertexHandle apply(const Candidate& c);
  void cost_around(VertexHandle kept);

  TriMesh& m_;
  LabeledFaces* labeled_;  ///< null: geometry only
  const Params& params_;
  Progress* progress_;
  const Legality legality_;
  UnsampledSurface unsampled_;  ///< read by cost_, merged by apply
  const Placement placement_;
  const CollapseCost cost_;
  WorkerPool pool_;
  std::vector<Scratch> scratch_;  ///< one per thread of pool_
  std::vector<Candidate> candidates_;
  std::vector<std::uint32_t> version_;
  std::vector<char> dirty_;
  std::vector<int> single_ = std::vector<int>(1), affected_;
  std::vector<std::uint32_t> edge_stamp_;
  std::uint32_t stamp_ = 0;
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<QueueEntry>> queue_;
};

CollapseStats CollapseLoop::run(std::size_t input_faces) {
  std::size_t edges = 0, faces = 0;
  for (auto e : m_.edges()) edges += !m_.status(e).deleted();
  for (auto f : m_.faces()) faces += !m_.status(f).deleted();
  const StopRule stop(params_, input_faces, edges, faces);
  cost_all();
  CollapseStats stats;
  if (progress_) progress_->set(Phase::Collapse, 0);
  for (;;) {
    if (const char* reason = stop.reached(edges, faces)) {
      stats.stop_reason = reason;
      break;
    }
    if (queue_.empty()) {
      stats.stop_reason = "no legal collapse";
      break;
    }
    const QueueEntry top = queue_.top();
    queue_.pop();
    if (top.version != version_[top.edge] || m_.status(m_.edge_handle(top.edge)).deleted()) continue;
    if (dirty_[top.edge]) {  // its star changed since it was costed: cost it again
      dirty_[top.edge] = 0;
      single_[0] = top.edge;
      evaluate_and_push(single_, false);
      continue;
    }
    if (stop.too_costly(top.cost)) {
      stats.stop_reason = "max cost";
      break;
    }
    const Candidate& c = candidates_[top.edge];
    if (!collapse_ok(m_, c.halfedge)) continue;  // defensive: any change around it re-costed it
    const bool border = m_.is_boundary(m_.edge_handle(top.edge));
    edges -= border ? 2 : 3;
    faces -= border ? 1 : 2;
    cost_around(apply(c));
    ++stats.collapses;
    if (progress_) progress_->check();
    if (progress_ && (stats.collapses & 63) == 0) progress_->set_fraction(stop.fraction(edges, faces));
  }
  stats.svm_fits = placement_.svm_fits();
  stats.direct_searches = placement_.direct_searches();
  for (const Scratch& s : scratch_) {
    stats.largest_star_points = std::max(stats.largest_star_points, s.cost.largest_star);
    stats.thinned_stars += s.cost.thinned_stars;
  }
  return stats;
}

void CollapseLoop::cost_all() {
  if (progress_) progress_->set(Phase::Costs, 0);
  version_.assign(m_.n_edges(), 0);
  dirty_.assign(m_.n_edges(), 0);
  std::vector<int> all;
  for (auto e : m_.edges())
    if (!m_.status(e).deleted()) all.push_back(e.idx());
  evaluate_and_push(all, all.size() > 256);  // waking threads costs more than a few edges take
}

/// The edges at the new vertex are costed again at once, and so are the illegal
/// ones around (the change may have freed them); the queued edges one ring
/// further out lazily, when they reach the top of the queue.
void CollapseLoop::cost_around(VertexHandle kept) {
  affected_.clear();
  ++stamp_;
  edge_stamp_.resize(m_.n_edges(), 0);
  auto touch = [&](VertexHandle u) {
    for (auto e : m_.ve_range(u)) {
      if (edge_stamp_[e.idx()] == stamp_) continue;
      edge_stamp_[e.idx()] = stamp_;
      if (candidates_[e.idx()].legal && u != kept)
        dirty_[e.idx()] = 1;
      else
        affected_.push_back(e.idx());
    }
  };
  touch(kept);
  for (auto u : m_.vv_range(kept)) touch(u);
  // Each star around holds about the points of the faces around the new vertex; waking
  // the threads pays only for many (kParallelRecostPoints).
  const bool parallel = pool_.threads() > 1 && affected_.size() > 1 &&
                        affected_.size() * points_around(kept) >= kParallelRecostPoints;
  evaluate_and_push(affected_, parallel);
}

std::size_t CollapseLoop::points_around(VertexHandle v) const {
  std::size_t count = 0;
  if (labeled_)
    for (auto f : m_.vf_range(v)) count += labeled_->points(f).size();
  return count;
}

void CollapseLoop::evaluate_and_push(const std::vector<int>& edges, bool parallel) {
  candidates_.resize(m_.n_edges());
  const int n = static_cast<int>(edges.size());
  const int chunk = n > 256 ? 64 : 1;  // the handful of re-costs after a collapse: one edge at a time
  pool_.run(n, chunk, parallel, [&](int i, int thread) {
    if (progress_ && progress_->cancelled()) return;  // drain quickly; check() throws below
    candidates_[edges[i]] = evaluate(m_.edge_handle(edges[i]), scratch_[thread]);
    if (progress_ && i % 1024 == 1023 && thread == 0) progress_->set_fraction(double(i) / n);
  });
  if (progress_) progress_->check();
  for (int e : edges) {
    ++version_[e];
    if (candidates_[e].legal) queue_.push({candidates_[e].cost, e, version_[e]});
  }
}

/// Read-only on the mesh: runs in parallel.
Candidate CollapseLoop::evaluate(OpenMesh::EdgeHandle e, Scratch& s) const {
  Candidate c;
  if (m_.status(e).deleted()) return c;
  c.halfedge = m_.halfedge_handle(e, 0);
  if (!legality_.removable(c.halfedge)) {
    c.halfedge = m_.halfedge_handle(e, 1);
    if (!legality_.removable(c.halfedge)) return c;
  }
  s.edge = -1;
  gather_star(m_, labeled_, c.halfedge, s.star);
  const Placed placed = choose_placement(placement_.propose(s.star, legality_, s.placement), s.star, legality_, cost_,
                                         labeled_ != nullptr, s.cost);
  if (placed.legal) s.edge = e.idx(), s.version = version_[e.idx()] + 1;  // evaluate_and_push counts it
  c.legal = placed.legal;
  c.cost = placed.cost;
  c.position = placed.position;
  return c;
}

VertexHandle CollapseLoop::apply(const Candidate& c) {
  Scratch& s = scratch_[0];
  const int edge = m_.edge_handle(c.halfedge).idx();
  // Where the star's points go, computed on the star before it changes; often the
  // candidate was the last one costed (re-costed when it reached the top of the queue),
  // on every point of its star unless that held more than CostedPoints::kMax.
  const bool costed = s.edge == edge && s.version == version_[edge];
  if (labeled_ && !(costed && s.cost.points.ids.size() == s.star.points.size())) {
    if (!costed) gather_star(m_, labeled_, c.halfedge, s.star);
    gather_points(*labeled_, s.star, CostedPoints::every(s.star.points.size()), s.cost.points);
    s.cost.chosen.evaluate(c.position, s.star.new_faces, s.cost.points, labeled_->rule());
  }
  s.edge = -1;
  const VertexHandle kept = m_.to_vertex_handle(c.halfedge);
  unsampled_.merge(kept.idx(), m_.from_vertex_handle(c.halfedge).idx());
  m_.collapse(c.halfedge);
  m_.set_point(kept, to_openmesh(c.position));
  // The surviving faces keep their handles: new face k is s.star.survivors[k].
  if (labeled_)
    labeled_->take_star(s.star.faces, s.star.survivors, s.star.points, s.cost.chosen.assignment(),
                        s.cost.chosen.sq_distances(), s.cost.chosen.face_labels());
  return kept;
}

}  // namespace

CollapseStats collapse_edges(TriMesh& mesh, LabeledFaces& labeled, const std::vector<char>& svm_points,
                             const Params& params, std::size_t input_faces, Progress* progress,
                             const std::vector<char>& locked, const std::vector<int>& weld_group) {
  return CollapseLoop(mesh, labeled, svm_points, params, progress, locked, weld_group).run(input_faces);
}

}  // namespace semcollapse
