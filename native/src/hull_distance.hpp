// Nearest points of two convex hulls: the hard-margin SVM in closed form (svm.cpp).
#pragma once

#include <array>
#include <vector>

#include "semcollapse/mesh.hpp"

namespace semcollapse {

struct NearestHullPoints {
  struct Pair {
    int a = 0, b = 0;   ///< a point of each set
    double weight = 0;  ///< its share of the nearest points
  };
  bool apart = false;  ///< false when the hulls meet, or when the search did not settle
  /// The nearest points, a = sum of weight * first[pair.a], b = sum of weight * second[pair.b].
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  std::array<Pair, 4> pairs;  ///< the support pairs, weights summing to 1
  int count = 0;
};

/// Gilbert-Johnson-Keerthi on the Minkowski difference `first` - `second` (both non-empty):
/// in 3-D it settles in a few steps of O(n) each. Thread-safe; allocates nothing.
NearestHullPoints nearest_hull_points(const std::vector<Vec3>& first, const std::vector<Vec3>& second);

}  // namespace semcollapse
