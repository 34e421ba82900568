#include "cloud/surface_band.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/association.hpp"
#include "mesh/geometry.hpp"

namespace semcollapse {

namespace {

double median(std::vector<double> values) {  // a copy: nth_element reorders
  const auto middle = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

double surface_area(const Mesh& mesh) {
  double area = 0;
  for (const Face& f : mesh.faces) area += triangle_area(mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]);
  return area;
}

/// The band a cloud of these distances to a surface of `area` suggests (surface_band's rule).
double derived_band(const std::vector<double>& distances, double area) {
  const double spacing = std::sqrt(area / static_cast<double>(distances.size()));
  return std::max(kBandSpacings * spacing, kBandMedians * median(distances));
}

}  // namespace

SurfaceBand surface_band(const Mesh& mesh, const std::vector<Vec3>& points, double band, int threads) {
  SurfaceBand out;
  out.inside.assign(points.size(), 1);
  out.band = band;
  if (std::isinf(band) || points.empty()) return out;
  out.faces = associate(TriangleIndex(mesh.vertices, mesh.faces), points, threads, &out.feet);
  std::vector<double> distances(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) distances[i] = (out.feet[i] - points[i]).norm();
  if (!(band > 0)) out.band = derived_band(distances, surface_area(mesh));
  for (std::size_t i = 0; i < points.size(); ++i)
    if (distances[i] > out.band) {
      out.inside[i] = 0;
      ++out.outside;
    }
  return out;
}

}  // namespace semcollapse
