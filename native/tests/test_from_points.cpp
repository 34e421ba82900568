// mesh_from_points (semcollapse/surface.hpp, mesh/from_points.hpp): the first-surface TIN
// of a classified cloud.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include "mesh/adjacency.hpp"
#include "mesh/from_points.hpp"
#include "mesh/geometry.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/io.hpp"
#include "semcollapse/surface.hpp"

using namespace semcollapse;

namespace {

// Lambert-93: float32 cannot hold these; the TIN must keep them bit for bit.
constexpr double kX0 = 870123.37, kY0 = 6612345.81;

/// An L-shaped terrain 40 x 30 (without the quadrant x > 25, y > 18), 12 points per square
/// unit on a centimetre lattice, with a 10 x 8 box building (roof 12 above the ground) and
/// noise: label 7 far above and below, label 18 far above.
PointCloud terrain(unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  PointCloud cloud;
  const auto ground = [](double x, double y) { return 100 + 0.05 * x + 0.3 * std::sin(0.4 * y); };
  const auto centimetres = [](double v) { return std::round(v * 100) / 100; };
  for (int i = 0; i < 12 * 40 * 30; ++i) {
    const double x = centimetres(40 * u(rng)), y = centimetres(30 * u(rng));
    if (x > 25 && y > 18) continue;
    const bool roof = x > 8 && x < 18 && y > 6 && y < 14;
    cloud.points.emplace_back(kX0 + x, kY0 + y, ground(x, y) + (roof ? 12 : 0) + 0.02 * u(rng));
    cloud.labels.push_back(roof ? 6 : 2);
  }
  for (int i = 0; i < 60; ++i) {
    const double x = centimetres(25 * u(rng)), y = centimetres(18 * u(rng));
    const int label = i % 3 == 2 ? 18 : 7;
    cloud.points.emplace_back(kX0 + x, kY0 + y, 100 + (i % 3 == 1 ? -80 : 300 + i));
    cloud.labels.push_back(label);
  }
  return cloud;
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

using Key = std::tuple<double, double, double>;
Key key(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

/// The highest point of each cell, found the plain way.
std::set<Key> expected_vertices(const PointCloud& cloud, double cell) {
  std::map<std::pair<long, long>, Vec3> best;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (cloud.labels[i] == 7 || cloud.labels[i] == 18) continue;
    const Vec3& p = cloud.points[i];
    const std::pair<long, long> c{std::lround(std::floor(p.x() / cell)), std::lround(std::floor(p.y() / cell))};
    const auto it = best.find(c);
    if (it == best.end() || p.z() > it->second.z()) best[c] = p;
  }
  std::set<Key> keys;
  for (const auto& [c, p] : best) keys.insert(key(p));
  return keys;
}

double longest_horizontal_edge(const Mesh& mesh, const Face& f) {
  double longest = 0;
  for (int k = 0; k < 3; ++k)
    longest = std::max(longest, (mesh.vertices[f[(k + 1) % 3]] - mesh.vertices[f[k]]).head<2>().norm());
  return longest;
}

/// Every edge has one or two faces, turned opposite ways; the border is one closed loop
/// through vertices of two border edges each; V - E + F = 1 (a disk).
void expect_disk(const Mesh& mesh) {
  const std::vector<MeshEdge> edges = edge_faces(mesh.faces);
  std::map<int, int> border_degree;
  for (const MeshEdge& e : edges) {
    ASSERT_LE(e.faces.size(), 2u);
    if (e.faces.size() == 1) {
      ++border_degree[e.vertices[0]];
      ++border_degree[e.vertices[1]];
      continue;
    }
    const auto direction = [&](int f) {  // +1 when face f runs vertices[0] -> vertices[1]
      for (int k = 0; k < 3; ++k)
        if (mesh.faces[f][k] == e.vertices[0]) return mesh.faces[f][(k + 1) % 3] == e.vertices[1] ? 1 : -1;
      return 0;
    };
    EXPECT_EQ(direction(e.faces[0]) + direction(e.faces[1]), 0) << "edge " << e.vertices[0] << "-" << e.vertices[1];
  }
  for (const auto& [v, degree] : border_degree) EXPECT_EQ(degree, 2) << "border vertex " << v;
  EXPECT_EQ(static_cast<long>(mesh.vertices.size()) - static_cast<long>(edges.size()) +
                static_cast<long>(mesh.faces.size()),
            1);
}

void expect_upward(const Mesh& mesh) {
  for (const Face& f : mesh.faces)
    ASSERT_GT(area_normal(mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]).z(), 0);
}

}  // namespace

TEST(MeshFromPoints, VerticesAreTheHighestPointPerCellBitForBit) {
  const PointCloud cloud = terrain();
  const Mesh mesh = mesh_from_points(cloud);
  EXPECT_TRUE(mesh.double_precision);
  EXPECT_TRUE(mesh.face_labels.empty());
  const std::set<Key> expected = expected_vertices(cloud, 0.5);
  std::set<Key> got;
  for (const Vec3& v : mesh.vertices) {
    EXPECT_TRUE(expected.count(key(v))) << v.transpose();
    got.insert(key(v));
  }
  EXPECT_EQ(got, expected);  // no cell lost: only slivers went
  // Exactly the input's doubles, not values that merely compare equal.
  const std::set<Key> input = [&] {
    std::set<Key> keys;
    for (const Vec3& p : cloud.points) keys.insert(key(p));
    return keys;
  }();
  for (const Vec3& v : mesh.vertices) {
    const auto it = input.find(key(v));
    ASSERT_NE(it, input.end());
    EXPECT_TRUE(same_bits(v, Vec3(std::get<0>(*it), std::get<1>(*it), std::get<2>(*it))));
  }
}

TEST(MeshFromPoints, NoiseNeverBuildsTheSurface) {
  const PointCloud cloud = terrain();
  const Mesh mesh = mesh_from_points(cloud);
  for (const Vec3& v : mesh.vertices) {
    EXPECT_LT(v.z(), 100 + 0.05 * 40 + 0.3 + 12.1);
    EXPECT_GT(v.z(), 99);
  }
  TinOptions keep_noise;
  keep_noise.excluded_labels = {};
  const Mesh noisy = mesh_from_points(cloud, keep_noise);  // the test means something: noise would enter
  double top = 0;
  for (const Vec3& v : noisy.vertices) top = std::max(top, v.z());
  EXPECT_GT(top, 390);
}

TEST(MeshFromPoints, NoSliverBeyondTheRule) {
  const PointCloud cloud = terrain();
  TinOptions all;
  all.max_edge_cells = INFINITY;
  const Mesh hull = mesh_from_points(cloud, all);
  double longest = 0;
  for (const Face& f : hull.faces) longest = std::max(longest, longest_horizontal_edge(hull, f));
  EXPECT_GT(longest, 5.0);  // the L's notch is bridged by the plain triangulation
  for (double cells : {4.0, 2.5}) {
    TinOptions options;
    options.max_edge_cells = cells;
    const Mesh mesh = mesh_from_points(cloud, options);
    for (const Face& f : mesh.faces) ASSERT_LE(longest_horizontal_edge(mesh, f), cells * options.cell);
  }
}

TEST(MeshFromPoints, ManifoldFacingUpWithTheHullAsTheOnlyBorder) {
  const Mesh mesh = mesh_from_points(terrain());
  expect_upward(mesh);
  expect_disk(mesh);
  for (const Face& f : mesh.faces)  // the L's notch is no face: its corner stays uncovered
    EXPECT_FALSE((mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]).x() / 3 > kX0 + 27 &&
                 (mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]).y() / 3 > kY0 + 20);
}

TEST(MeshFromPoints, RegularGridAndDuplicateXY) {
  // A lattice is cocircular everywhere; each x/y holds three points: the highest is kept.
  PointCloud cloud;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 20; ++j)
      for (double dz : {0.0, 2.0, 1.0}) {
        cloud.points.emplace_back(kX0 + 0.5 * i + 0.25, kY0 + 0.5 * j + 0.25, 50 + dz);
        cloud.labels.push_back(2);
      }
  const Mesh mesh = mesh_from_points(cloud);
  EXPECT_EQ(mesh.vertices.size(), 600u);
  EXPECT_EQ(mesh.faces.size(), 2u * 29 * 19);
  for (const Vec3& v : mesh.vertices) EXPECT_EQ(v.z(), 52);
  expect_upward(mesh);
  expect_disk(mesh);
}

TEST(MeshFromPoints, RefusesWhatMakesNoSurface) {
  PointCloud line;
  for (int i = 0; i < 10; ++i) {
    line.points.emplace_back(kX0 + i, kY0 + 2 * i, 5);
    line.labels.push_back(2);
  }
  EXPECT_THROW(mesh_from_points(line), InputError);  // collinear in x/y
  PointCloud two = line;
  two.points.resize(2);
  two.labels.resize(2);
  EXPECT_THROW(mesh_from_points(two), InputError);
  PointCloud noise = line;
  noise.labels.assign(noise.labels.size(), 7);
  EXPECT_THROW(mesh_from_points(noise), InputError);
  EXPECT_THROW(mesh_from_points(PointCloud{}), InputError);
  for (double cell : {0.0, -1.0, double(NAN), double(INFINITY)}) {
    TinOptions options;
    options.cell = cell;
    EXPECT_THROW(mesh_from_points(terrain(), options), InputError) << cell;
  }
  TinOptions options;
  options.max_edge_cells = 0;
  EXPECT_THROW(mesh_from_points(terrain(), options), InputError);
  options.max_edge_cells = 0.01;  // every triangle is a sliver
  EXPECT_THROW(mesh_from_points(terrain(), options), InputError);
}

TEST(MeshFromPoints, BowTieVerticesAreSplit) {
  // Two triangles meeting only at point 0: one copy of it per fan.
  const std::vector<Vec3> points = {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-1, 0, 0), Vec3(-1, -1, 0)};
  const Mesh mesh = manifold_mesh(points, {{0, 1, 2}, {0, 3, 4}});
  ASSERT_EQ(mesh.vertices.size(), 6u);
  EXPECT_EQ(mesh.vertices[0], points[0]);
  EXPECT_EQ(mesh.vertices[1], points[0]);  // the copy, right after it
  EXPECT_NE(mesh.faces[0][0], mesh.faces[1][0]);
  // A fan of two faces sharing an edge keeps one vertex; unused points go.
  const Mesh fan = manifold_mesh(points, {{0, 1, 2}, {0, 2, 3}});
  EXPECT_EQ(fan.vertices.size(), 4u);
}

// ------------------------------------------------------------------ real data

TEST(MeshFromPointsDatasets, IgnTile) {
  const auto file = std::filesystem::path(__FILE__).parent_path() / "../../../shared/datasets/real/ign_myria3d_100x62m.las";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "dataset not found: " << file;
  const PointCloud cloud = read_points(file.string());
  const auto start = std::chrono::steady_clock::now();
  const Mesh mesh = mesh_from_points(cloud);
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  std::cout << "[ IGN tile ] " << cloud.points.size() << " points -> " << mesh.vertices.size() << " vertices, "
            << mesh.faces.size() << " faces in " << seconds.count() << " s\n";
  std::set<Key> input;
  for (const Vec3& p : cloud.points) input.insert(key(p));
  for (const Vec3& v : mesh.vertices) ASSERT_TRUE(input.count(key(v)));
  EXPECT_GT(mesh.faces.size(), 30000u);  // 100 x 62 m at 0.5 m: about 24,800 cells, two faces each
  expect_upward(mesh);
  for (const MeshEdge& e : edge_faces(mesh.faces)) ASSERT_LE(e.faces.size(), 2u);
  for (const Face& f : mesh.faces) ASSERT_LE(longest_horizontal_edge(mesh, f), 4 * 0.5);
}
