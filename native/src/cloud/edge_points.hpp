// "Edge points" (paper 4.3.2): points with another label among their k nearest neighbours.
#pragma once

#include <vector>

#include "cloud/neighbours.hpp"

namespace semcollapse {

/// One flag per point of `neighbourhoods`: some neighbour's label differs from its own
/// (kUnlabeled points are never edge points, nor make one).
std::vector<char> find_edge_points(const Neighbourhoods& neighbourhoods, const std::vector<int>& labels);

/// The same, building the k-nearest-neighbour neighbourhoods on `threads` workers (0: every core).
std::vector<char> find_edge_points(const std::vector<Vec3>& points, const std::vector<int>& labels, int k,
                                   int threads = 0);

}  // namespace semcollapse
