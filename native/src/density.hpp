// How many points a face is expected to hold: the density behind the minimum
// occupancy of the labeling rule (paper section 7).
#pragma once

#include "semcollapse/mesh.hpp"

namespace semcollapse {

class DensityModel {
 public:
  DensityModel() = default;
  /// One density (points per unit area) everywhere: the paper's model.
  explicit DensityModel(double density) : mean_(density) {}

  /// Points the triangle a, b, c is expected to hold.
  double expected(const Vec3& a, const Vec3& b, const Vec3& c) const;
  /// Points per unit area of the whole mesh fitted on (the paper's density).
  double mean() const { return mean_; }

 private:
  double mean_ = 0;
};

}  // namespace semcollapse
