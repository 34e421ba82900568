#include "mesh/adjacency.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace semcollapse {

std::vector<MeshEdge> edge_faces(const std::vector<Face>& faces) {
  // Sorting (edge key, face) pairs groups each edge's faces in a deterministic order.
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(3 * faces.size());
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      const int u = faces[f][k], v = faces[f][(k + 1) % 3];
      if (u == v) continue;
      const auto lo = static_cast<std::uint32_t>(std::min(u, v)), hi = static_cast<std::uint32_t>(std::max(u, v));
      keyed.emplace_back((std::uint64_t{lo} << 32) | hi, f);
    }
  std::sort(keyed.begin(), keyed.end());

  std::vector<MeshEdge> edges;
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    const std::uint64_t key = keyed[i].first;
    if (i == 0 || key != keyed[i - 1].first)
      edges.push_back({{static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu)}, {}});
    std::vector<int>& around = edges.back().faces;
    if (around.empty() || around.back() != keyed[i].second) around.push_back(keyed[i].second);
  }
  return edges;
}

std::vector<int> first_copies(const std::vector<Face>& faces) {
  std::vector<std::pair<Face, int>> keyed(faces.size());  // (sorted corners, face): copies side by side, lowest first
  for (std::size_t f = 0; f < faces.size(); ++f) {
    keyed[f] = {faces[f], static_cast<int>(f)};
    std::sort(keyed[f].first.begin(), keyed[f].first.end());
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> first(faces.size());
  for (std::size_t i = 0; i < keyed.size(); ++i)
    first[keyed[i].second] = i > 0 && keyed[i].first == keyed[i - 1].first ? first[keyed[i - 1].second] : keyed[i].second;
  return first;
}

}  // namespace semcollapse
