#include "mesh/association.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "semcollapse/errors.hpp"
#include "mesh/geometry.hpp"
#include "base/threads.hpp"

namespace semcollapse {

namespace {

constexpr int kLeafSize = 4;

/// Lower bound of the squared distance from p to anything inside the box [lo, hi].
double sq_distance_to_box(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

}  // namespace

TriangleIndex::TriangleIndex(const std::vector<Vec3>& vertices, const std::vector<Face>& faces) {
  const int n = static_cast<int>(faces.size());
  for (const Face& f : faces)
    for (int v : f)
      if (v < 0 || v >= static_cast<int>(vertices.size()))
        throw InputError("face refers to vertex " + std::to_string(v) + " of " +
                         std::to_string(vertices.size()));
  if (n == 0) return;

  std::vector<Vec3> lo_of(n), hi_of(n), centroid(n);
  for (int f = 0; f < n; ++f) {
    const Vec3 &a = vertices[faces[f][0]], &b = vertices[faces[f][1]], &c = vertices[faces[f][2]];
    lo_of[f] = a.cwiseMin(b).cwiseMin(c);
    hi_of[f] = a.cwiseMax(b).cwiseMax(c);
    centroid[f] = (a + b + c) / 3;
  }
  face_of_.resize(n);
  std::iota(face_of_.begin(), face_of_.end(), 0);
  nodes_.reserve(n);  // leaves hold at least two triangles: fewer than n nodes

  // Median split of the centroids along the longest axis of their bounds.
  auto build = [&](auto&& self, int begin, int end) -> void {
    const int index = static_cast<int>(nodes_.size());
    const Vec3 inf = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 lo = inf, hi = -inf, centre_lo = inf, centre_hi = -inf;
    for (int i = begin; i < end; ++i) {
      const int f = face_of_[i];
      lo = lo.cwiseMin(lo_of[f]);
      hi = hi.cwiseMax(hi_of[f]);
      centre_lo = centre_lo.cwiseMin(centroid[f]);
      centre_hi = centre_hi.cwiseMax(centroid[f]);
    }
    nodes_.push_back({lo, hi, begin, end, -1});
    if (end - begin <= kLeafSize) return;
    int axis;
    (centre_hi - centre_lo).maxCoeff(&axis);
    const int mid = begin + (end - begin) / 2;
    std::nth_element(face_of_.begin() + begin, face_of_.begin() + mid, face_of_.begin() + end,
                     [&](int f, int g) { return centroid[f][axis] < centroid[g][axis]; });
    self(self, begin, mid);
    nodes_[index].second = static_cast<int>(nodes_.size());
    self(self, mid, end);
  };
  build(build, 0, n);

  a_.resize(n);
  b_.resize(n);
  c_.resize(n);
  for (int i = 0; i < n; ++i) {
    const Face& f = faces[face_of_[i]];
    a_[i] = vertices[f[0]];
    b_[i] = vertices[f[1]];
    c_[i] = vertices[f[2]];
  }
}

TriangleIndex::Hit TriangleIndex::nearest(const Vec3& p) const {
  Hit best;
  best.sq_distance = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;

  // Depth-first descent, nearer child first. A box is skipped only when strictly
  // farther than the best hit, so that equally close faces are all seen and the
  // smallest index wins whatever the tree layout.
  struct Entry {
    int node;
    double bound;
  };
  Entry stack[64];  // median splits keep the depth near log2(n / kLeafSize)
  int top = 0;
  stack[top++] = {0, sq_distance_to_box(p, nodes_[0].lo, nodes_[0].hi)};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.bound > best.sq_distance) continue;
    const Node& node = nodes_[entry.node];
    if (node.second < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const Vec3 q = closest_point_on_triangle(p, a_[i], b_[i], c_[i]);
        const double d = (q - p).squaredNorm();
        // The first triangle is taken even at an infinite (overflowed) distance: a face is always found.
        const bool first = best.face < 0 && !std::isnan(d);
        if (first || d < best.sq_distance || (d == best.sq_distance && face_of_[i] < best.face))
          best = {face_of_[i], d, q};
      }
      continue;
    }
    const Node &one = nodes_[entry.node + 1], &other = nodes_[node.second];
    Entry first{entry.node + 1, sq_distance_to_box(p, one.lo, one.hi)};
    Entry second{node.second, sq_distance_to_box(p, other.lo, other.hi)};
    if (second.bound < first.bound) std::swap(first, second);
    stack[top++] = second;
    stack[top++] = first;
  }
  return best;
}

std::vector<int> associate(const TriangleIndex& index, const std::vector<Vec3>& points, int threads,
                           std::vector<Vec3>* closest) {
  std::vector<int> face(points.size());
  if (closest) closest->resize(points.size());
  const auto n = static_cast<long>(points.size());
  // Waking threads costs more than a small input takes.
#pragma omp parallel for schedule(dynamic, 256) num_threads(thread_count(threads)) if (n > 1024)
  for (long i = 0; i < n; ++i) {
    const TriangleIndex::Hit hit = index.nearest(points[i]);
    face[i] = hit.face;
    if (closest) (*closest)[i] = hit.closest;
  }
  return face;
}

}  // namespace semcollapse
