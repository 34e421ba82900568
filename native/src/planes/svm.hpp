// Separating planes between labels (paper section 4.3.1-4.3.2).
#pragma once

#include <cstdint>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "planes/linear_svc.hpp"
#include "mesh/geometry.hpp"

namespace semcollapse {

struct PlaneFit {
  bool valid = false;         ///< false when one side is empty or the solver failed
  Plane plane;                ///< positive side: signed_distance > 0
  double error_fraction = 1;  ///< share of the points on the wrong side
};

/// Soft-margin linear SVM (libsvm's C-SVC with a linear kernel, solved by `solve_linear_svc`,
/// which gives libsvm's planes bit for bit) on 3-D points; thread-safe.
/// The points are centred at their mean and scaled by their RMS radius, and `c`
/// applies in that unit frame, capped at 100 (see docs/measurements.md: above it the plane barely
/// changes while libsvm's time explodes on noisy labels). More than 300 points are
/// thinned deterministically for training; error_fraction counts all of them.
PlaneFit fit_separating_plane(const std::vector<Vec3>& points, const std::vector<char>& positive, double c);

/// Fits already made, by their training set, so that the same set is not fitted twice: an
/// edge costed again while its star's labeled points stayed, or another edge over the same
/// points in the same order. The key names each point in the order given to the fit (its
/// index in a fixed cloud, shifted left by one) with its side in the low bit. A fit is a
/// pure function of its key (the solver's path depends on the order, so the order is part
/// of it), so a hit gives the plane a fit would: the cache changes no result, whichever
/// thread filled it. Thread-safe; bounded: emptied when it would hold more than about kMaxBytes.
class PlaneFitCache {
 public:
  using Key = std::vector<std::uint32_t>;
  bool find(const Key& key, PlaneFit& fit) const;
  void insert(const Key& key, const PlaneFit& fit);

 private:
  struct KeyHash {
    std::size_t operator()(const Key& key) const;
  };
  // 16 MB hold the 70,000 distinct fits of the 120 m city's complete run (11 MB), most of
  // whose repeats come within a few thousand fits. An entry costs its ids and about 128
  // bytes of map node, key and fit.
  static constexpr std::size_t kMaxBytes = std::size_t(16) << 20;
  static constexpr std::size_t kEntryBytes = 128;
  mutable std::mutex mutex_;
  std::unordered_map<Key, PlaneFit, KeyHash> fits_;
  std::size_t bytes_ = 0;
};

}  // namespace semcollapse
