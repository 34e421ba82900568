#include "planes/direct_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace semcollapse {
namespace {

using Vec2 = Eigen::Vector2d;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// The line through s and t, measured as the signed distance to it, positive on its left.
struct Line {
  Vec2 normal;
  double offset;
  Line(const Vec2& s, const Vec2& t) : normal(Vec2(s.y() - t.y(), t.x() - s.x()).normalized()), offset(normal.dot(s)) {}
  // normal.x() * x + normal.y() * y, as Vec2::dot sums it.
  double signed_distance(double x, double y) const { return (normal.x() * x + normal.y() * y) - offset; }
};

// Distance from p to the counter-clockwise triangle abc, 0 inside. Outside, the
// nearest point lies on a side p is beyond.
double triangle_distance(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2* corners[3] = {&a, &b, &c};
  double best = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (int i = 0; i < 3; ++i) {
    const Vec2& s = *corners[i];
    const Vec2& t = *corners[(i + 1) % 3];
    if (cross(t - s, p - s) < 0) {
      inside = false;
      best = std::min(best, segment_distance(p, s, t));
    }
  }
  return inside ? 0.0 : best;
}

// Search parameters, relative to the local scale (the mean link edge length).
// The membership M(p, f) is 1 inside f and falls linearly to 0 at kMembershipWidth
// outside it, so that the impurity varies continuously as faces sweep over points.
// A tenth of the scale rather than the whole: every point near v lies that close to
// all the faces around v, so a wide ramp counts it against faces of other labels
// wherever v is, which flattens the impurity and pulls p* off the label corners (on
// random three-label stars of 500 points, p* was on average 0.07 scale from the
// corner with a width of 0.1, 0.15 with 0.2, 0.3 with 0.3, 0.75 with 0.5).
constexpr double kMembershipWidth = 0.1;
constexpr double kMinHeight = 1e-3;       // a new face lower than this over its link edge is degenerate
constexpr double kGridSpacing = 1.0 / 3;  // coarse grid: 7 x 7 nodes covering +-1 scale
constexpr int kGridHalfSize = 3;
// The cross-pattern search stops below a tenth of the membership width (the paper stops
// at 1e-4). A step of the vertex changes each membership by at most step / width, and
// the impurity's slope changes only where a ramp's edge meets a point, points that lie
// a tenth of the scale apart or more: finer steps move p* by less than 1 % of an edge for
// changes of the impurity no point resolves (docs/measurements.md, "Direct search").
constexpr double kFinalStep = kMembershipWidth / 10;
constexpr int kEdgeLevels = 7;            // start points tried along the edge: t = odd / 2^(level+1)
constexpr int kMaxMoves = 1000;           // safety bound on the cross-pattern moves
// Larger point sets are thinned to this many: the search costs points x faces x
// candidates, and more points stop improving p* (docs/measurements.md, "Direct search").
constexpr std::size_t kMaxPoints = 1000;
// The points are binned so that a face visits only those near its bounding box.
constexpr std::size_t kPointsPerCell = 4;
constexpr int kMaxCellsPerAxis = 32;

/// The problem in the tangent plane: 2-D link, points and compact labels, with
/// the scratch the impurity needs, so that evaluating a candidate allocates nothing.
class Search {
 public:
  Search(const DirectSearchProblem& problem, const Vec3& origin, const Vec3& u, const Vec3& w, double scale)
      : origin_(origin), u_(u), w_(w), scale_(scale) {
    link_.reserve(problem.link.size());
    for (const auto& side : problem.link) link_.push_back({project(side[0]), project(side[1])});
    const std::size_t n = problem.points.size(), count = std::min(n, kMaxPoints);
    std::vector<Vec2> projected;
    std::vector<int> labels;
    projected.reserve(count);
    labels.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {  // evenly spaced, so that every face keeps its share
      const std::size_t i = k * n / count;
      projected.push_back(project(problem.points[i]));
      labels.push_back(label_index(problem.labels[i]));
    }
    bin_points(projected, labels);
    weights_.resize(link_.size() * distinct_.size());
    // A face's side on the link does not move with v: its distances are measured once.
    link_distances_.resize(link_.size() * xs_.size());
    for (std::size_t f = 0; f < link_.size(); ++f) {
      const Line side(link_[f][0], link_[f][1]);
      for (std::size_t i = 0; i < xs_.size(); ++i)
        link_distances_[f * xs_.size() + i] = side.signed_distance(xs_[i], ys_[i]);
    }
    depth_.resize(xs_.size());
  }

  Vec2 project(const Vec3& x) const { return {(x - origin_).dot(u_), (x - origin_).dot(w_)}; }
  Vec3 lift(const Vec2& v) const { return origin_ + v.x() * u_ + v.y() * w_; }
  double scale() const { return scale_; }
  int evaluations() const { return evaluations_; }

  /// No new face (v, a, b) inverted or degenerate: v stands clearly to the left of every a -> b.
  bool viable(const Vec2& v) const {
    for (const auto& [a, b] : link_)
      if (cross(a - v, b - v) <= kMinHeight * scale_ * (b - a).norm()) return false;
    return true;
  }

  /// Share of the membership that goes to faces whose (membership-weighted) majority
  /// label is not the point's own.
  double impurity(const Vec2& v) {
    ++evaluations_;
    const std::size_t n_labels = distinct_.size();
    std::fill(weights_.begin(), weights_.end(), 0.0);
    const double width = kMembershipWidth * scale_;
    // A point farther than the width from a face's bounding box is farther than that from
    // the face: no membership. The box grows by a hair more, so that rounding in the
    // distance cannot leave a membership the box test dropped.
    const double reach = width * (1 + 1e-9);
    for (std::size_t f = 0; f < link_.size(); ++f) {
      const Vec2& a = link_[f][0];
      const Vec2& b = link_[f][1];
      const Line to_a(v, a), from_b(b, v);
      const Vec2 lo = v.cwiseMin(a).cwiseMin(b).array() - reach;
      const Vec2 hi = v.cwiseMax(a).cwiseMax(b).array() + reach;
      double* face_weights = weights_.data() + f * n_labels;  // not &weights_[...]: empty without points
      const double* link_distance = link_distances_.data() + f * xs_.size();
      const int col0 = column(lo.x()), col1 = column(hi.x());
      for (int r = row(lo.y()), last_row = row(hi.y()); r <= last_row; ++r) {
        const std::size_t begin = cell_start_[r * columns_ + col0], end = cell_start_[r * columns_ + col1 + 1];
        // The depth inside the face, the least signed distance to its sides, of the whole
        // run first: a loop without branches, which the compiler vectorises.
        for (std::size_t i = begin; i < end; ++i) {
          const double d0 = to_a.signed_distance(xs_[i], ys_[i]), d1 = link_distance[i];
          const double d2 = from_b.signed_distance(xs_[i], ys_[i]);
          const double d01 = d1 < d0 ? d1 : d0;  // the minimum, in a form that maps to minpd
          depth_[i] = d2 < d01 ? d2 : d01;
        }
        for (std::size_t i = begin; i < end; ++i) {
          const double depth = depth_[i];
          if (depth <= -width) continue;  // beyond a side's line by the width: beyond the face
          const Vec2 p(xs_[i], ys_[i]);
          if (p.x() < lo.x() || p.x() > hi.x() || p.y() < lo.y() || p.y() > hi.y()) continue;
          const double membership = depth >= 0 ? 1 : 1 - triangle_distance(p, v, a, b) / width;
          if (membership > 0) face_weights[labels_[i]] += membership;
        }
      }
    }
    double total = 0, mixed = 0;
    for (std::size_t f = 0; f < link_.size(); ++f) {
      const double* face_weights = weights_.data() + f * n_labels;
      double face_total = 0, majority = 0;
      for (std::size_t l = 0; l < n_labels; ++l) {
        face_total += face_weights[l];
        majority = std::max(majority, face_weights[l]);
      }
      total += face_total;
      mixed += face_total - majority;
    }
    return total > 0 ? mixed / total : 0.0;
  }

 private:
  int label_index(int label) {
    const auto it = std::find(distinct_.begin(), distinct_.end(), label);
    if (it != distinct_.end()) return static_cast<int>(it - distinct_.begin());
    distinct_.push_back(label);
    return static_cast<int>(distinct_.size()) - 1;
  }

  // The points in a grid of cells over their bounding box, stored row by row and, within a
  // row, cell by cell, so that the cells under a face's box are one run per row.
  void bin_points(const std::vector<Vec2>& projected, const std::vector<int>& labels) {
    grid_lo_ = Vec2::Zero();
    Vec2 grid_hi = Vec2::Zero();
    if (!projected.empty()) {
      grid_lo_ = grid_hi = projected[0];
      for (const Vec2& p : projected) grid_lo_ = grid_lo_.cwiseMin(p), grid_hi = grid_hi.cwiseMax(p);
    }
    // About kPointsPerCell points a cell; an axis without extent gets one cell.
    const int side = std::clamp(static_cast<int>(std::sqrt(projected.size() / kPointsPerCell)), 1, kMaxCellsPerAxis);
    const Vec2 extent = grid_hi - grid_lo_;
    columns_ = extent.x() > 0 ? side : 1;
    rows_ = extent.y() > 0 ? side : 1;
    cell_scale_ = Vec2(extent.x() > 0 ? columns_ / extent.x() : 0, extent.y() > 0 ? rows_ / extent.y() : 0);
    std::vector<int> cell(projected.size());
    cell_start_.assign(static_cast<std::size_t>(rows_ * columns_) + 1, 0);
    for (std::size_t i = 0; i < projected.size(); ++i) {
      cell[i] = row(projected[i].y()) * columns_ + column(projected[i].x());
      ++cell_start_[cell[i] + 1];
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    std::vector<std::size_t> next(cell_start_.begin(), cell_start_.end() - 1);
    xs_.resize(projected.size());
    ys_.resize(projected.size());
    labels_.resize(projected.size());
    for (std::size_t i = 0; i < projected.size(); ++i) {  // counting sort: stable within a cell
      const std::size_t slot = next[cell[i]]++;
      xs_[slot] = projected[i].x();
      ys_[slot] = projected[i].y();
      labels_[slot] = labels[i];
    }
  }
  // Monotone in the coordinate and clamped to the grid, so that a box's cells hold every point in it.
  int column(double x) const { return cell(x - grid_lo_.x(), cell_scale_.x(), columns_); }
  int row(double y) const { return cell(y - grid_lo_.y(), cell_scale_.y(), rows_); }
  static int cell(double offset, double per_unit, int cells) {
    return static_cast<int>(std::clamp(offset * per_unit, 0.0, cells - 1.0));
  }

  Vec3 origin_, u_, w_;
  double scale_;
  std::vector<std::array<Vec2, 2>> link_;
  std::vector<double> xs_, ys_;  // the points' coordinates, cell by cell
  std::vector<int> labels_;      // index into distinct_
  std::vector<double> link_distances_;  // per new face, each point's signed distance to its link side
  std::vector<double> depth_;           // the impurity's scratch: per point, its depth in one face
  Vec2 grid_lo_, cell_scale_;  // cells per unit along u and w
  int columns_ = 1, rows_ = 1;
  std::vector<std::size_t> cell_start_;  // first point of each cell, and the end
  std::vector<int> distinct_;  // the labels present
  std::vector<double> weights_;  // membership per (new face, label)
  int evaluations_ = 0;
};

struct Candidate {
  Vec2 position;
  double impurity;
};

// The first viable point along the edge: the midpoint, then ever finer dyadic points.
bool find_start(const Search& search, const Vec2& e0, const Vec2& e1, Vec2& start) {
  for (int level = 0; level < kEdgeLevels; ++level) {
    const int count = 1 << level;
    for (int j = 0; j < count; ++j) {
      const double t = (2.0 * j + 1) / (2.0 * count);
      start = e0 + t * (e1 - e0);
      if (search.viable(start)) return true;
    }
  }
  return false;
}

// A move is taken only when it lowers the impurity, which is never negative: from a pure
// placement the search cannot move, and stops.
bool pure(const Candidate& c) { return c.impurity == 0; }

// Takes `position` as the best candidate when it is viable and less impure.
void try_move(Search& search, const Vec2& position, Candidate& best) {
  if (!search.viable(position)) return;
  const double impurity = search.impurity(position);
  if (impurity < best.impurity) best = {position, impurity};
}

Candidate grid_search(Search& search, const Vec2& start) {
  Candidate best{start, search.impurity(start)};
  const double spacing = kGridSpacing * search.scale();
  for (int i = -kGridHalfSize; i <= kGridHalfSize && !pure(best); ++i)
    for (int j = -kGridHalfSize; j <= kGridHalfSize && !pure(best); ++j)
      if (i != 0 || j != 0) try_move(search, start + spacing * Vec2(i, j), best);
  return best;
}

// Compass search: move to the best improving of the four cross neighbours, else halve the step.
Candidate cross_search(Search& search, Candidate best) {
  double step = 0.5 * kGridSpacing * search.scale();
  const double final_step = kFinalStep * search.scale();
  const Vec2 directions[4] = {Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1), Vec2(0, -1)};
  // After a move, the direction back to the previous centre (to rounding), known to be worse.
  int came_from = -1;
  for (int moves = 0; step >= final_step && moves < kMaxMoves && !pure(best); ++moves) {
    const Vec2 centre = best.position;
    int moved = -1;
    for (int d = 0; d < 4 && !pure(best); ++d) {
      if (d == came_from) continue;
      const double before = best.impurity;
      try_move(search, centre + step * directions[d], best);
      if (best.impurity < before) moved = d;
    }
    if (best.position == centre) step *= 0.5;
    came_from = best.position == centre ? -1 : moved ^ 1;  // 0 <-> 1, 2 <-> 3: the opposite direction
  }
  return best;
}

double mean_link_length(const DirectSearchProblem& problem) {
  double sum = 0;
  for (const auto& side : problem.link) sum += (side[1] - side[0]).norm();
  return sum / static_cast<double>(problem.link.size());
}

}  // namespace

DirectSearchResult direct_search(const DirectSearchProblem& problem) {
  DirectSearchResult result;
  const double normal_norm = problem.normal.norm();
  if (problem.points.size() != problem.labels.size())
    throw std::invalid_argument("direct_search: one label per point expected");
  if (problem.link.empty() || !(normal_norm > 0)) return result;
  const double scale = mean_link_length(problem);
  if (!(scale > 0)) return result;

  // Tangent frame (u, w, n), right-handed, so counter-clockwise seen from n is counter-clockwise in 2-D.
  const Vec3 n = problem.normal / normal_norm;
  const Vec3 edge = problem.v1 - problem.v0;
  const Vec3 along = edge - edge.dot(n) * n;
  const Vec3 u = along.norm() > 1e-12 * scale ? Vec3(along.normalized()) : Vec3(n.unitOrthogonal());
  const Vec3 w = n.cross(u);
  Search search(problem, 0.5 * (problem.v0 + problem.v1), u, w, scale);

  Vec2 start;
  if (!find_start(search, search.project(problem.v0), search.project(problem.v1), start)) return result;
  const Candidate best = cross_search(search, grid_search(search, start));

  result.found = true;
  result.best = search.lift(best.position);
  result.impurity = best.impurity;
  result.evaluations = search.evaluations();
  result.planes[0] = {u, u.dot(result.best)};
  result.planes[1] = {w, w.dot(result.best)};
  return result;
}

}  // namespace semcollapse
