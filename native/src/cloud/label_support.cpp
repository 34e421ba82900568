#include "cloud/label_support.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "base/unlabeled.hpp"

namespace semcollapse {

std::vector<int> supported_values(const Neighbourhoods& neighbourhoods, const std::vector<int>& values,
                                  int min_support, std::size_t* changed) {
  if (neighbourhoods.size() != values.size())
    throw std::invalid_argument("supported_values: one value per point expected");
  if (min_support < 0) throw std::invalid_argument("supported_values: min_support must be >= 0");
  std::vector<int> supported = values;
  std::size_t count = 0;
  const std::size_t k = neighbourhoods.width();
  std::vector<std::pair<int, int>> votes;  // (value, neighbours carrying it): a handful of values
  for (std::size_t i = 0; i < values.size() && min_support > 0 && k > 0; ++i) {
    if (values[i] == kUnlabeled) continue;
    const int* neighbours = neighbourhoods.of(i);
    int agree = 0;
    for (std::size_t j = 0; j < k; ++j) agree += values[neighbours[j]] == values[i];
    if (agree >= min_support) continue;
    votes.clear();
    for (std::size_t j = 0; j < k; ++j) {
      const int v = values[neighbours[j]];
      if (v == kUnlabeled) continue;
      auto it = std::find_if(votes.begin(), votes.end(), [v](const auto& vote) { return vote.first == v; });
      if (it == votes.end())
        votes.emplace_back(v, 1);
      else
        ++it->second;
    }
    // Most votes, then the smallest value; the point keeps its own where it ties for the most.
    const auto best = std::min_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) {
      return a.second != b.second ? a.second > b.second : a.first < b.first;
    });
    if (best != votes.end() && best->second > agree) {
      supported[i] = best->first;
      ++count;
    }
  }
  if (changed) *changed = count;
  return supported;
}

}  // namespace semcollapse
