// Small generated scenes for the collapse and pipeline tests.
#pragma once

#include <cmath>
#include <functional>
#include <random>

#include "semcollapse/mesh.hpp"

namespace semcollapse::test {

/// n x n grid of quads (two triangles each) over [0, size]^2 at height z(x, y), oriented +z.
inline Mesh height_field(int n, double size, const std::function<double(double, double)>& z) {
  Mesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = size * i / n, y = size * j / n;
      mesh.vertices.push_back({x, y, z(x, y)});
    }
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

inline double bumps(double x, double y) { return 0.3 * std::sin(x) * std::cos(0.7 * y) + 0.05 * x; }

/// Points on the height field with labels from `label(x, y)`.
inline PointCloud sample_cloud(int count, double size, const std::function<double(double, double)>& z,
                               const std::function<int(double, double)>& label, unsigned seed = 3) {
  PointCloud cloud;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0, size);
  for (int k = 0; k < count; ++k) {
    const double x = u(random), y = u(random);
    cloud.points.push_back({x, y, z(x, y)});
    cloud.labels.push_back(label(x, y));
  }
  cloud.label_property = "label";
  return cloud;
}

}  // namespace semcollapse::test
