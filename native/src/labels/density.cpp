#include "labels/density.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/geometry.hpp"

namespace semcollapse {

namespace {

/// A density estimate of `points` on `area`, drawn towards `prior` (points per
/// unit area) by kPriorPoints points.
double shrunk(double points, double area, double prior) {
  return (points + DensityModel::kPriorPoints) / (area + DensityModel::kPriorPoints / prior);
}

}  // namespace

int DensityModel::band(const Vec3& normal) {
  const double length = normal.norm();
  if (!(length > 0)) return 0;  // a degenerate face expects nothing anyway: its area is 0
  return std::min(static_cast<int>(std::abs(normal.z()) / length * kBands), kBands - 1);
}

std::size_t DensityModel::cell(const Vec3& p) const {
  const auto index = [&](double at, double origin, std::size_t count) {
    const double i = std::floor((at - origin) / cell_size_);
    return static_cast<std::size_t>(std::clamp(i, 0.0, static_cast<double>(count - 1)));  // NaN -> 0
  };
  return index(p.y(), y0_, rows_) * columns_ + index(p.x(), x0_, columns_);
}

double DensityModel::expected(const Vec3& a, const Vec3& b, const Vec3& c) const {
  if (!fitted_) return mean_ * triangle_area(a, b, c);
  const Vec3 normal = area_normal(a, b, c);
  return band_density_[band(normal)] * cell_factor_[cell((a + b + c) / 3)] * 0.5 * normal.norm();
}

bool DensityModel::unseen(const Vec3& a, const Vec3& b, const Vec3& c) const {
  return fitted_ && band_density_[band(area_normal(a, b, c))] < kUnseen * mean_;
}

void DensityFit::add(const Vec3& a, const Vec3& b, const Vec3& c, std::size_t points) {
  const Vec3 normal = area_normal(a, b, c);
  const Vec3 centre = (a + b + c) / 3;
  const FittedFace face{centre.x(), centre.y(), 0.5 * normal.norm(), static_cast<double>(points),
                        DensityModel::band(normal)};
  area_ += face.area;
  points_ += face.points;
  faces_.push_back(face);
}

DensityModel DensityFit::model(Occupancy occupancy) const {
  DensityModel model(area_ > 0 ? points_ / area_ : 0);
  model.tests_chance_ = occupancy == Occupancy::Poisson;
  if (occupancy == Occupancy::Paper || !(model.mean_ > 0)) return model;
  const DensityModel one_density = model;
  model.fitted_ = true;

  std::array<double, DensityModel::kBands> band_area{}, band_points{};
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const FittedFace& f : faces_) {
    band_area[f.band] += f.area;
    band_points[f.band] += f.points;
    x_lo = std::min(x_lo, f.x), x_hi = std::max(x_hi, f.x);
    y_lo = std::min(y_lo, f.y), y_hi = std::max(y_hi, f.y);
  }
  for (int b = 0; b < DensityModel::kBands; ++b)
    model.band_density_[b] = shrunk(band_points[b], band_area[b], model.mean_);

  // Columns of kCellPoints points at the mesh's density per unit of footprint
  // (points over the footprint's area), at most kMaxSide along x and y (a mesh
  // of vertical faces only has no footprint: its extent sets the size).
  constexpr double kMaxSide = 1024;
  const double footprint = (x_hi - x_lo) * (y_hi - y_lo);
  double size = std::max(std::sqrt(DensityModel::kCellPoints * footprint / points_),
                         std::max(x_hi - x_lo, y_hi - y_lo) / kMaxSide);
  if (!(size > 0)) size = 1;  // all face centres on one vertical line: one column
  model.x0_ = x_lo, model.y0_ = y_lo, model.cell_size_ = size;
  model.columns_ = static_cast<std::size_t>(std::floor((x_hi - x_lo) / size)) + 1;
  model.rows_ = static_cast<std::size_t>(std::floor((y_hi - y_lo) / size)) + 1;
  std::vector<double> expected(model.columns_ * model.rows_, 0), held(expected.size(), 0);
  model.cell_factor_.assign(expected.size(), 1);  // cell() needs it sized
  for (const FittedFace& f : faces_) {
    const std::size_t c = model.cell(Vec3(f.x, f.y, 0));
    expected[c] += f.area * model.band_density_[f.band];
    held[c] += f.points;
  }
  // A factor is a density relative to the bands': shrunk towards 1 on "area" measured in expected points.
  for (std::size_t c = 0; c < expected.size(); ++c)
    model.cell_factor_[c] = std::max(DensityModel::kMinFactor, shrunk(held[c], expected[c], 1.0));

  const auto uniform = [](double ratio) { return ratio <= DensityModel::kUniform && ratio * DensityModel::kUniform >= 1; };
  bool all_uniform = true;
  for (int b = 0; b < DensityModel::kBands; ++b)
    if (band_area[b] * model.mean_ >= DensityModel::kGatePoints)
      all_uniform = all_uniform && uniform(model.band_density_[b] / model.mean_);
  for (std::size_t c = 0; c < expected.size(); ++c)
    if (expected[c] >= DensityModel::kGatePoints) all_uniform = all_uniform && uniform(model.cell_factor_[c]);
  return all_uniform ? one_density : model;
}

}  // namespace semcollapse
