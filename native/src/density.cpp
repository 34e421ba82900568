#include "density.hpp"

#include "geometry.hpp"

namespace semcollapse {

double DensityModel::expected(const Vec3& a, const Vec3& b, const Vec3& c) const {
  return mean_ * triangle_area(a, b, c);
}

}  // namespace semcollapse
