// Points off the surface (Params::surface_band): a 2.5D mesh of airborne LiDAR has no surface for
// the ground and low vegetation under a canopy, or for facades; such points would divide faces,
// fit planes and pull vertices towards labels no face can show. They are left out of the run.
#pragma once

#include <vector>

#include "semcollapse/mesh.hpp"

namespace semcollapse {

/// How many points lie beyond which band, and which.
struct SurfaceBand {
  double band = 0;            ///< the largest distance to the input surface a point may have
  std::vector<char> inside;   ///< per point: within the band
  std::size_t outside = 0;    ///< points beyond it
  /// Per point, its nearest face and its foot on the surface, as associate() gives them: the
  /// run's association, measured once. Empty when the band is infinite (nothing was measured).
  std::vector<int> faces;
  std::vector<Vec3> feet;
};

/// The points of `points` within the band around `mesh`'s surface (both in one local frame).
/// `band` > 0 is the band itself (infinity: every point); 0 derives it from the cloud: the larger
/// of kBandSpacings times the cloud's spacing on the surface (sqrt(area / points)) and
/// kBandMedians times the points' median distance to it, so that the noise of points sampled on
/// the surface stays in. A spread statistic (median absolute deviation) would not do: a quarter
/// to a third of an airborne cloud lies off the surface and widens it (to 1.1 m on an IGN tile
/// whose surface points lie within 0.4 m).
SurfaceBand surface_band(const Mesh& mesh, const std::vector<Vec3>& points, double band, int threads);

constexpr double kBandSpacings = 3;
constexpr double kBandMedians = 3;

}  // namespace semcollapse
