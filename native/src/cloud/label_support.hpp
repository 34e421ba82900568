// Label support: a point's label shapes the mesh only where its neighbourhood
// agrees. Real classifiers leave scattered wrong labels (0.5-2 % of the points);
// taken literally (paper sections 4-6), each one is worth a face division, a
// mislabeled point in the collapse cost and a side in an SVM fit, so the mesh
// spends faces on single noisy points.
#pragma once

#include <vector>

#include "cloud/neighbours.hpp"

namespace semcollapse {

/// The values the mesh follows: each point whose value fewer than `min_support` of
/// its neighbours share takes the value most of its neighbours carry (ties: the
/// smallest; it keeps its own where that ties for the most), decided from the values
/// as given (the point order does not matter).
/// kUnlabeled points keep it and never vote. min_support 0 keeps every value (the paper).
/// Returns the values and, through `changed`, how many differ from the given ones.
std::vector<int> supported_values(const Neighbourhoods& neighbourhoods, const std::vector<int>& values,
                                  int min_support, std::size_t* changed = nullptr);

}  // namespace semcollapse
