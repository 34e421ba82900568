// Small generated scenes for the collapse and pipeline tests.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "labels/density.hpp"
#include "mesh/geometry.hpp"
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

/// A mesh of unit quads (two faces each) with shared vertices, and the points of
/// each face drawn by a sampler.
struct QuadMesh {
  Mesh mesh;
  std::map<std::array<long, 3>, int> index;

  int vertex(const Vec3& p) {
    const std::array<long, 3> key{std::lround(p.x() * 1000), std::lround(p.y() * 1000), std::lround(p.z() * 1000)};
    const auto [it, added] = index.emplace(key, static_cast<int>(mesh.vertices.size()));
    if (added) mesh.vertices.push_back(p);
    return it->second;
  }
  /// The quad from `corner` spanned by u and v.
  void quad(const Vec3& corner, const Vec3& u, const Vec3& v) {
    const int a = vertex(corner), b = vertex(corner + u), c = vertex(corner + u + v), d = vertex(corner + v);
    mesh.faces.push_back({a, b, c});
    mesh.faces.push_back({a, c, d});
  }
  Vec3 corner(int f, int k) const { return mesh.vertices[mesh.faces[f][k]]; }
  Vec3 normal(int f) const { return area_normal(corner(f, 0), corner(f, 1), corner(f, 2)).normalized(); }
  Vec3 centre(int f) const { return (corner(f, 0) + corner(f, 1) + corner(f, 2)) / 3; }
};

/// A 40 m x 20 m ground at z = 0 around a 10 m x 10 m, 10 m high block (walls and
/// a flat roof), in 1 m quads.
inline QuadMesh block_scene() {
  QuadMesh q;
  const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 20; ++j) {
      const bool under = i >= 15 && i < 25 && j >= 5 && j < 15;
      q.quad(Vec3(i, j, under ? 10 : 0), x, y);
    }
  for (int k = 0; k < 10; ++k)
    for (int h = 0; h < 10; ++h) {
      q.quad(Vec3(15 + k, 5, h), z, x);   // the four walls, facing out
      q.quad(Vec3(25, 5 + k, h), z, y);
      q.quad(Vec3(15 + k, 15, h), x, z);
      q.quad(Vec3(15, 5 + k, h), y, z);
    }
  return q;
}

/// Points per face: `per_area(centre, normal)` points per unit area, drawn as Poisson counts.
inline std::vector<int> sample(const QuadMesh& q, unsigned seed, const std::function<double(const Vec3&, const Vec3&)>& per_area) {
  std::mt19937 random(seed);
  std::vector<int> count(q.mesh.faces.size());
  for (std::size_t f = 0; f < count.size(); ++f) {
    const double mean = 0.5 * per_area(q.centre(f), q.normal(f));
    if (!(mean > 0)) continue;  // a wall seen edge-on, a hole: none (the distribution needs a mean above 0)
    std::poisson_distribution<int> draw(mean);
    count[f] = draw(random);
  }
  return count;
}

/// Airborne: `density` points per unit of horizontal footprint, so walls get none.
inline auto airborne(double density) {
  return [density](const Vec3&, const Vec3& n) { return density * std::abs(n.z()); };
}

inline DensityModel fit(const QuadMesh& q, const std::vector<int>& count, Occupancy occupancy) {
  DensityFit fit;
  for (std::size_t f = 0; f < count.size(); ++f) fit.add(q.corner(f, 0), q.corner(f, 1), q.corner(f, 2), count[f]);
  return fit.model(occupancy);
}


/// Defects of real inputs, for the repair (mesh/repair.hpp).

/// Three sheets on one line, a T-junction: an n x n ground of unit quads at z = 0 (n even) and an
/// n x h wall standing on its middle line y = n / 2, whose n edges are shared by three faces.
inline Mesh t_junction(int n, int h) {
  QuadMesh q;
  const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) q.quad(Vec3(i, j, 0), x, y);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < h; ++k) q.quad(Vec3(i, n / 2, k), x, z);
  return q.mesh;
}

/// A bow-tie: two n x n grids of unit quads at z = 0 touching at one corner, (n, n, 0).
inline Mesh bow_tie(int n) {
  QuadMesh q;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      q.quad(Vec3(i, j, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
      q.quad(Vec3(n + i, n + j, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
    }
  return q.mesh;
}

/// The faces as a soup: three vertices of its own per face, each moved by up to `jitter` per
/// coordinate (0: exact copies).
inline Mesh triangle_soup(const Mesh& mesh, double jitter, unsigned seed = 5) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  Mesh soup = mesh;
  soup.vertices.clear();
  for (Face& f : soup.faces)
    for (int& v : f) {
      const Vec3 p = mesh.vertices[v];
      v = static_cast<int>(soup.vertices.size());
      soup.vertices.push_back(jitter > 0 ? Vec3(p + Vec3(u(random), u(random), u(random))) : p);
    }
  return soup;
}

/// Appends a face (with label `label` when the mesh has labels).
inline void add_face(Mesh& mesh, const Face& f, int label = 0) {
  mesh.faces.push_back(f);
  if (!mesh.face_labels.empty()) mesh.face_labels.push_back(label);
  if (!mesh.face_instances.empty()) mesh.face_instances.push_back(label);
}

/// Turns faces [from, to) over.
inline void flip_faces(Mesh& mesh, int from, int to) {
  for (int f = from; f < to; ++f) std::swap(mesh.faces[f][1], mesh.faces[f][2]);
}

}  // namespace semcollapse::test
