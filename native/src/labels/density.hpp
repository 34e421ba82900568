// How many points a face is expected to hold: the density behind the minimum
// occupancy of the labeling rule (paper section 7).
//
// The paper uses one density, the mesh's points over its area. That fits clouds
// sampled uniformly over the surface (the Bunny, the Fandisk), not airborne LiDAR,
// whose points are spread per unit of *horizontal* footprint: roofs and ground are
// dense, walls seen edge-on get few points or none, density changes from one
// flight strip to the next, and with one density every large wall face falls
// short of it and turns unknown. Occupancy::Auto fits the density to the input as
// the product of two factors:
//  - by orientation: the faces are binned by the angle between their plane and
//    the vertical, kBands equal steps of |normal z| (equal solid angles:
//    Archimedes), the quantity an airborne (or a street-level) sampler's density
//    follows; each band's density is its points over its area;
//  - by place: square columns (in x, y) holding about kCellPoints points each;
//    a column's factor is its points over what the bands expect of its faces,
//    never below kMinFactor: flight strips differ by a factor of a few, while a
//    column far emptier than its bands is a hole (or water returning almost
//    nothing), which must stay unknown and not be taken for sparse sampling.
// Both are drawn towards the paper's model by a prior worth kPriorPoints points,
// so that a band or a column with little area keeps the mesh's density. The wall
// band then expects about the few points walls get, a sparser strip what it
// holds, and a hole in a roof's points stays far below the density of roofs. On a
// uniform sample every band and column has about the mesh's density: where all
// of them (those expected to hold kGatePoints points or more) are within a factor
// kUniform of it, Auto keeps the paper's model and rule, and Poisson the paper's
// model with the chance test of a shortfall: a face expecting 2 points holds none
// once in 7, and the paper's rule calls it unknown (4 % of the faces of a uniform
// city at 4 points per m2). Auto keeps the paper's rule there because the
// Fandisk's row of Table 1 needs it (docs/results.md).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "semcollapse/mesh.hpp"
#include "semcollapse/params.hpp"

namespace semcollapse {

class DensityModel {
 public:
  static constexpr int kBands = 8;            ///< of |normal z|, equal steps
  static constexpr double kCellPoints = 4000;  ///< points a column holds at the mesh's density
  static constexpr double kMinFactor = 0.25;  ///< lowest density of a column, relative to its bands'
  static constexpr double kPriorPoints = 10;
  static constexpr double kUniform = 1.5;      ///< density ratio within which a cloud is uniform
  static constexpr double kGatePoints = 200;   ///< points a band or column must expect to count there
  static constexpr double kUnseen = 0.25;      ///< band density, relative to the mesh's, of an orientation the sampler misses

  DensityModel() = default;
  /// One density (points per unit area) everywhere: the paper's model.
  explicit DensityModel(double density) : mean_(density) {}

  /// Points the triangle a, b, c is expected to hold.
  double expected(const Vec3& a, const Vec3& b, const Vec3& c) const;
  /// Points per unit area of the whole mesh fitted on (the paper's density), whatever the model.
  double mean() const { return mean_; }
  /// False: the paper's model, one density everywhere.
  bool fitted() const { return fitted_; }
  /// A face short of its expected count is unknown only where chance (Poisson) explains
  /// the shortfall poorly: with a fitted model, or one density and Occupancy::Poisson.
  /// Else where it expects a point at all (the paper's rule).
  bool tests_chance() const { return fitted_ || tests_chance_; }
  /// The triangle a, b, c has an orientation that gets almost no points however large
  /// (walls in airborne data): a fitted band below kUnseen times the mesh's density.
  /// Without a fitted model (every uniform cloud) it is never, and costs nothing.
  bool unseen(const Vec3& a, const Vec3& b, const Vec3& c) const;
  /// The orientation band of a face of this (not necessarily unit) normal.
  static int band(const Vec3& normal);

 private:
  friend class DensityFit;
  /// The column of a point (clamped to the grid: a vertex may move beyond the fitted mesh).
  std::size_t cell(const Vec3& p) const;

  double mean_ = 0;
  bool fitted_ = false;  ///< false: mean_ everywhere
  bool tests_chance_ = false;
  std::array<double, kBands> band_density_{};
  double x0_ = 0, y0_ = 0, cell_size_ = 1;
  std::size_t columns_ = 1, rows_ = 1;
  std::vector<double> cell_factor_;  ///< per cell, row-major
};

/// Fits a DensityModel on a mesh's faces and the points associated with each.
class DensityFit {
 public:
  void add(const Vec3& a, const Vec3& b, const Vec3& c, std::size_t points);
  /// Paper: the mesh's points over its area; Auto: the product of a density per
  /// orientation band and a factor per column.
  DensityModel model(Occupancy occupancy) const;

 private:
  struct FittedFace {
    double x, y, area, points;
    int band;
  };
  std::vector<FittedFace> faces_;
  double area_ = 0, points_ = 0;
};

}  // namespace semcollapse
