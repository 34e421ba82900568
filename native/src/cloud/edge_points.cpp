#include "cloud/edge_points.hpp"

#include <stdexcept>

#include "base/unlabeled.hpp"

namespace semcollapse {

std::vector<char> find_edge_points(const Neighbourhoods& neighbourhoods, const std::vector<int>& labels) {
  if (neighbourhoods.size() != labels.size())
    throw std::invalid_argument("find_edge_points: one label per point expected");
  std::vector<char> edge(labels.size(), 0);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == kUnlabeled) continue;
    const int* neighbours = neighbourhoods.of(i);
    for (std::size_t j = 0; j < neighbourhoods.width(); ++j)
      if (labels[neighbours[j]] != labels[i] && labels[neighbours[j]] != kUnlabeled) {
        edge[i] = 1;
        break;
      }
  }
  return edge;
}

std::vector<char> find_edge_points(const std::vector<Vec3>& points, const std::vector<int>& labels, int k,
                                   int threads) {
  if (points.size() != labels.size()) throw std::invalid_argument("find_edge_points: one label per point expected");
  return find_edge_points(Neighbourhoods(points, k, threads), labels);
}

}  // namespace semcollapse
