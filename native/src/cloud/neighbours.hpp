// The k nearest neighbours of every point of a cloud (nanoflann k-d tree), shared
// by the tests that read a point's neighbourhood: edge points, label support.
#pragma once

#include <cstddef>
#include <vector>

#include "semcollapse/mesh.hpp"

namespace semcollapse {

/// For each point, its min(k, n - 1) nearest other points, nearest first; a point
/// is never its own neighbour, even where several coincide (ties by index).
class Neighbourhoods {
 public:
  /// On `threads` workers (0: every core). k must be >= 1.
  Neighbourhoods(const std::vector<Vec3>& points, int k, int threads = 0);

  std::size_t size() const { return count_; }
  /// Neighbours per point: the same for every point.
  std::size_t width() const { return width_; }
  /// The width() neighbours of point i.
  const int* of(std::size_t i) const { return table_.data() + i * width_; }

 private:
  std::size_t count_ = 0, width_ = 0;
  std::vector<int> table_;  // point-major: point i's neighbours at [i * width_, (i + 1) * width_)
};

}  // namespace semcollapse
