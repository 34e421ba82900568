#include "mesh/weld.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <string>
#include <utility>

#include "semcollapse/errors.hpp"

namespace semcollapse {

namespace {

/// Per vertex, the first (lowest) vertex of the same id >= 0; itself for id < 0.
std::vector<int> first_of_id(const std::vector<std::int64_t>& id) {
  std::vector<std::pair<std::int64_t, int>> keyed;
  for (int v = 0; v < static_cast<int>(id.size()); ++v)
    if (id[v] >= 0) keyed.emplace_back(id[v], v);
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> first(id.size());
  std::iota(first.begin(), first.end(), 0);
  for (std::size_t i = 1; i < keyed.size(); ++i)
    if (keyed[i].first == keyed[i - 1].first) first[keyed[i].second] = first[keyed[i - 1].second];
  return first;
}

/// Each vertex's index in the welded mesh (see WeldOrder); `count` receives the vertex count.
std::vector<int> welded_index(const std::vector<std::int64_t>& id, const std::vector<int>& first, WeldOrder order,
                              int& count) {
  const int n = static_cast<int>(first.size());
  std::vector<int> index(n, -1);
  count = 0;
  if (order == WeldOrder::SharedFirst) {
    std::vector<std::pair<std::int64_t, int>> shared;  // (id, first vertex) of each group
    for (int v = 0; v < n; ++v)
      if (id[v] >= 0 && first[v] == v) shared.emplace_back(id[v], v);
    std::sort(shared.begin(), shared.end());
    for (const auto& group : shared) index[group.second] = count++;
  }
  for (int v = 0; v < n; ++v)
    if (first[v] == v && index[v] < 0) index[v] = count++;
  for (int v = 0; v < n; ++v) index[v] = index[first[v]];
  return index;
}

/// The three coordinates' bit patterns: bit-identical positions compare equal, 0 and -0 do not.
std::array<std::uint64_t, 3> bits(const Vec3& p) {
  std::array<std::uint64_t, 3> b;
  for (int k = 0; k < 3; ++k) std::memcpy(&b[k], &p[k], sizeof(double));
  return b;
}

std::vector<int> equal_positions(const std::vector<Vec3>& points) {
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int a, int b) {
    const Vec3 &p = points[a], &q = points[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> to(points.size());
  std::iota(to.begin(), to.end(), 0);
  for (std::size_t i = 1; i < order.size(); ++i)
    if (points[order[i]] == points[order[i - 1]]) to[order[i]] = to[order[i - 1]];
  return to;
}

using Cell = std::array<std::int64_t, 3>;

/// The grid cell (of side `size`) of p. Clamped far out: only a filter, the distance decides.
Cell cell_of(const Vec3& p, double size) {
  Cell c;
  for (int k = 0; k < 3; ++k) c[k] = static_cast<std::int64_t>(std::clamp(std::floor(p[k] / size), -4e18, 4e18));
  return c;
}

}  // namespace

Mesh weld_by_id(const Mesh& mesh, const std::vector<std::int64_t>& id, WeldOrder order, std::vector<int>* new_index) {
  if (id.size() != mesh.vertices.size())
    throw InputError("the weld has " + std::to_string(id.size()) + " vertex ids for " +
                     std::to_string(mesh.vertices.size()) + " vertices");
  const std::vector<int> first = first_of_id(id);
  int count = 0;
  const std::vector<int> index = welded_index(id, first, order, count);
  Mesh out = mesh;
  out.vertices.assign(count, Vec3::Zero());
  for (std::size_t v = 0; v < first.size(); ++v)
    if (first[v] == static_cast<int>(v)) out.vertices[index[v]] = mesh.vertices[v];
  for (Face& f : out.faces)
    for (int& corner : f) corner = index[corner];
  if (new_index) *new_index = index;
  return out;
}

Mesh weld_vertices(const Mesh& mesh, const std::vector<char>& candidates) {
  if (candidates.size() != mesh.vertices.size())
    throw InputError("the weld has " + std::to_string(candidates.size()) + " candidate flags for " +
                     std::to_string(mesh.vertices.size()) + " vertices");
  std::vector<std::pair<std::array<std::uint64_t, 3>, int>> keyed;
  for (int v = 0; v < static_cast<int>(candidates.size()); ++v)
    if (candidates[v]) keyed.emplace_back(bits(mesh.vertices[v]), v);
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::int64_t> id(mesh.vertices.size(), -1);
  for (std::size_t i = 0; i < keyed.size(); ++i)
    id[keyed[i].second] = i > 0 && keyed[i].first == keyed[i - 1].first ? id[keyed[i - 1].second] : keyed[i].second;
  return weld_by_id(mesh, id, WeldOrder::Stable);
}

std::vector<int> close_vertices(const std::vector<Vec3>& points, double distance) {
  if (!(distance >= 0) || !std::isfinite(distance))
    throw InputError("the weld distance must be finite and at least 0, not " + std::to_string(distance));
  std::vector<int> to = equal_positions(points);
  if (distance == 0) return to;
  // Kept vertices by cell, each cell's in increasing order; equal positions follow their first.
  std::map<Cell, std::vector<int>> kept;
  const double limit = distance * distance;
  for (int v = 0; v < static_cast<int>(points.size()); ++v) {
    if (to[v] != v) {
      to[v] = to[to[v]];
      continue;
    }
    const Cell c = cell_of(points[v], distance);
    int best = -1;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = kept.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == kept.end()) continue;
          for (const int u : it->second)
            if ((points[u] - points[v]).squaredNorm() <= limit) {
              if (best < 0 || u < best) best = u;
              break;  // the cell's lowest within reach
            }
        }
    if (best >= 0)
      to[v] = best;
    else
      kept[c].push_back(v);
  }
  return to;
}

}  // namespace semcollapse
