#include "semcollapse/labeling.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include <Eigen/Geometry>  // cross(), used by geometry.hpp

#include "semcollapse/adjacency.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/geometry.hpp"

namespace semcollapse {

namespace {

/// The value with the largest weight; ties go to the smallest value (map order).
template <typename Weight>
int heaviest(const std::map<int, Weight>& weights) {
  auto best = weights.begin();
  for (auto it = weights.begin(); it != weights.end(); ++it)
    if (it->second > best->second) best = it;
  return best->first;
}

}  // namespace

std::vector<int> label_faces(const Mesh& mesh, const std::vector<int>& point_face,
                             const std::vector<int>& point_values, const LabelingOptions& options) {
  const int n = static_cast<int>(mesh.faces.size());
  if (point_face.size() != point_values.size())
    throw InputError("label_faces: " + std::to_string(point_face.size()) + " point faces for " +
                     std::to_string(point_values.size()) + " values");

  std::vector<std::map<int, int>> votes(n);
  std::size_t associated = 0;
  for (std::size_t i = 0; i < point_face.size(); ++i) {
    if (point_face[i] < 0) continue;
    if (point_face[i] >= n) throw InputError("label_faces: point associated with a face out of range");
    ++votes[point_face[i]][point_values[i]];
    ++associated;
  }

  std::vector<double> area(n);
  double total_area = 0;
  for (int f = 0; f < n; ++f) {
    const Face& t = mesh.faces[f];
    area[f] = triangle_area(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    total_area += area[f];
  }
  const double density = total_area > 0 ? associated / total_area : 0;

  std::vector<int> value(n, options.unknown);
  std::vector<char> pending(n, 0);
  for (int f = 0; f < n; ++f) {
    const double expected = density * area[f];
    int count = 0;
    for (const auto& [v, c] : votes[f]) count += c;
    if (count > 0 && count >= options.min_occupancy * expected)
      value[f] = heaviest(votes[f]);
    else if (expected < 1)
      pending[f] = 1;  // too small to be expected to hold a point: its neighbours decide
  }

  // Shared edge length of each pending face with its neighbours.
  std::vector<std::vector<std::pair<int, double>>> neighbours(n);
  for (const MeshEdge& edge : edge_faces(mesh.faces)) {
    const double length = (mesh.vertices[edge.vertices[0]] - mesh.vertices[edge.vertices[1]]).norm();
    for (int f : edge.faces)
      if (pending[f])
        for (int g : edge.faces)
          if (g != f) neighbours[f].emplace_back(g, length);
  }

  // Fill in rounds, each from the values known at its start, so the result does not
  // depend on the face order; stops when no pending face has a valued neighbour.
  std::vector<int> waiting;
  for (int f = 0; f < n; ++f)
    if (pending[f]) waiting.push_back(f);
  while (true) {
    std::vector<int> filled, still;
    for (int f : waiting) {
      std::map<int, double> shared;
      for (const auto& [g, length] : neighbours[f])
        if (!pending[g] && value[g] != options.unknown) shared[value[g]] += length;
      if (shared.empty()) {
        still.push_back(f);
      } else {
        value[f] = heaviest(shared);
        filled.push_back(f);
      }
    }
    if (filled.empty()) break;
    for (int f : filled) pending[f] = 0;
    waiting.swap(still);
  }
  return value;
}

}  // namespace semcollapse
