#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "division/division.hpp"
#include "semcollapse/errors.hpp"
#include "mesh/geometry.hpp"

using namespace semcollapse;

namespace {

using Labeler = std::function<int(const Vec3&)>;

/// A flat mesh over the unit square with labeled points, each listed in its nearest face.
struct Scene {
  TriMesh mesh;
  std::vector<Vec3> points;
  std::vector<int> labels;
  LabeledFaces faces{points, labels};

  std::array<Vec3, 3> corners(OpenMesh::FaceHandle face) const {
    std::array<Vec3, 3> result;
    int i = 0;
    for (auto v : mesh.fv_range(face)) result[i++] = to_eigen(mesh.point(v));
    return result;
  }

  double distance(const Vec3& p, OpenMesh::FaceHandle face) const {
    const auto [a, b, c] = corners(face);
    return point_triangle_sq_distance(p, a, b, c);
  }

  void add_points(std::vector<Vec3> samples, const Labeler& label) {
    for (const Vec3& p : samples) {
      OpenMesh::FaceHandle nearest;
      for (auto face : mesh.faces())
        if (!nearest.is_valid() || distance(p, face) < distance(p, nearest)) nearest = face;
      faces.points(nearest).push_back(static_cast<int>(points.size()));
      points.push_back(p);
      labels.push_back(label(p));
    }
  }

  bool mixed(OpenMesh::FaceHandle face) const {
    const auto& ids = faces.points(face);
    for (int i : ids)
      if (labels[i] != labels[ids.front()]) return true;
    return false;
  }
};

/// n x n cells over the unit square, two counter-clockwise triangles each.
void add_grid(TriMesh& mesh, int n) {
  std::vector<TriMesh::VertexHandle> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back(mesh.add_vertex(TriMesh::Point(double(i) / n, double(j) / n, 0)));
  auto at = [&](int i, int j) { return v[j * (n + 1) + i]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
}

/// A jittered m x m grid of samples over the unit square (no sample on a grid line).
std::vector<Vec3> samples(int m, unsigned seed, double z_spread = 0) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(0.05, 0.95), z(-1, 1);
  std::vector<Vec3> result;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i)
      result.emplace_back((i + jitter(random)) / m, (j + jitter(random)) / m, z_spread * z(random));
  return result;
}

/// Every point listed once, in a nearest face; no fold, no hole, no T-junction
/// (the boundary is the square's, the area the square's, Euler characteristic of a disk).
void expect_consistent(const Scene& scene) {
  std::vector<int> seen(scene.points.size(), 0);
  for (auto face : scene.mesh.faces())
    for (int i : scene.faces.points(face)) {
      ++seen[i];
      double nearest = std::numeric_limits<double>::infinity();
      for (auto other : scene.mesh.faces()) nearest = std::min(nearest, scene.distance(scene.points[i], other));
      EXPECT_LE(scene.distance(scene.points[i], face), nearest + 1e-15) << "point " << i;
    }
  for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 1) << "point " << i;

  double area = 0;
  for (auto face : scene.mesh.faces()) {
    const auto [a, b, c] = scene.corners(face);
    const Vec3 n = area_normal(a, b, c);
    EXPECT_GT(n.z(), 0) << "face " << face.idx();
    area += 0.5 * n.norm();
  }
  EXPECT_NEAR(area, 1, 1e-12);
  for (auto edge : scene.mesh.edges()) {
    if (!scene.mesh.is_boundary(edge)) continue;
    const Vec3 a = to_eigen(scene.mesh.point(scene.mesh.from_vertex_handle(scene.mesh.halfedge_handle(edge, 0))));
    const Vec3 b = to_eigen(scene.mesh.point(scene.mesh.to_vertex_handle(scene.mesh.halfedge_handle(edge, 0))));
    const bool on_side = (a.x() == b.x() && (a.x() == 0 || a.x() == 1)) || (a.y() == b.y() && (a.y() == 0 || a.y() == 1));
    EXPECT_TRUE(on_side) << a.transpose() << " - " << b.transpose();
  }
  for (auto v : scene.mesh.vertices()) EXPECT_TRUE(scene.mesh.is_manifold(v));
  const long euler = long(scene.mesh.n_vertices()) - long(scene.mesh.n_edges()) + long(scene.mesh.n_faces());
  EXPECT_EQ(euler, 1);
}

std::size_t count_mixed(const Scene& scene) {
  std::size_t count = 0;
  for (auto face : scene.mesh.faces()) count += scene.mixed(face);
  return count;
}

bool has_vertex_near(const TriMesh& mesh, const Vec3& p, double tolerance) {
  for (auto v : mesh.vertices())
    if ((to_eigen(mesh.point(v)) - p).norm() < tolerance) return true;
  return false;
}

}  // namespace

TEST(Division, StraightBoundaryLeavesNoMixedFace) {
  Scene scene;
  add_grid(scene.mesh, 6);
  scene.add_points(samples(100, 1), [](const Vec3& p) { return p.y() > 0.37 * p.x() + 0.21 ? 2 : 5; });
  const std::size_t faces_before = scene.mesh.n_faces();
  const std::size_t mixed_before = count_mixed(scene);
  ASSERT_GT(mixed_before, 5u);

  const DivisionStats stats = divide_mixed_faces(scene.mesh, scene.faces, {});
  EXPECT_EQ(stats.mixed_faces_left, 0u);
  EXPECT_EQ(count_mixed(scene), 0u);
  EXPECT_GE(stats.faces_divided, mixed_before);
  EXPECT_GE(stats.rounds, 1);
  // A face divided by a cut and a midpoint becomes 4 and each neighbour 2: at most 6 more per face.
  EXPECT_GT(scene.mesh.n_faces(), faces_before + 2 * mixed_before);
  EXPECT_LE(scene.mesh.n_faces(), faces_before + 6 * stats.faces_divided);
  expect_consistent(scene);
}

TEST(Division, CircularBoundaryLeavesNoMixedFace) {
  Scene scene;
  add_grid(scene.mesh, 6);
  scene.add_points(samples(100, 2), [](const Vec3& p) { return (p - Vec3(0.45, 0.55, 0)).norm() < 0.3 ? 1 : 0; });
  const DivisionStats stats = divide_mixed_faces(scene.mesh, scene.faces, {});
  EXPECT_EQ(stats.mixed_faces_left, 0u);
  EXPECT_EQ(count_mixed(scene), 0u);
  EXPECT_GT(stats.rounds, 1);
  expect_consistent(scene);
}

TEST(Division, CutFollowsThePlaneAndCarriesToTheNeighbours) {
  // Two triangles (0,0)-(1,0)-(1,1) and (0,0)-(1,1)-(0,1), labels split by x = 0.3:
  // the first is cut at (0.3, 0) and (0.3, 0.3), the second at (0.3, 0.3) and (0.3, 1).
  Scene scene;
  add_grid(scene.mesh, 1);
  scene.add_points(samples(60, 3), [](const Vec3& p) { return p.x() > 0.3 ? 1 : 0; });
  const DivisionStats stats = divide_mixed_faces(scene.mesh, scene.faces, {});
  EXPECT_EQ(stats.mixed_faces_left, 0u);
  for (const Vec3& cut : {Vec3(0.3, 0, 0), Vec3(0.3, 0.3, 0), Vec3(0.3, 1, 0)})
    EXPECT_TRUE(has_vertex_near(scene.mesh, cut, 0.02)) << cut.transpose();
  expect_consistent(scene);
}

TEST(Division, CutNearAVertexGoesThroughIt) {
  // Labels split by the diagonal x + y = 1, through the corners (1,0) and (0,1), with no
  // point near it (the fitted plane may pass a little off the corners): one split of the
  // shared edge at its middle divides both triangles, and none is made next to a corner.
  Scene scene;
  add_grid(scene.mesh, 1);
  std::vector<Vec3> away;
  for (const Vec3& p : samples(40, 4))
    if (std::abs(p.x() + p.y() - 1) > 0.03) away.push_back(p);
  scene.add_points(away, [](const Vec3& p) { return p.x() + p.y() > 1 ? 1 : 0; });
  const DivisionStats stats = divide_mixed_faces(scene.mesh, scene.faces, {});
  EXPECT_EQ(stats.mixed_faces_left, 0u);
  EXPECT_EQ(stats.faces_divided, 1u);
  EXPECT_EQ(scene.mesh.n_faces(), 4u);
  EXPECT_EQ(scene.mesh.n_vertices(), 5u);
  EXPECT_TRUE(has_vertex_near(scene.mesh, Vec3(0.5, 0.5, 0), 0.03));
  expect_consistent(scene);
}

TEST(Division, PlaneNearlyParallelToTheFaceSplitsAtMidpoints) {
  // The first triangle's points are labeled by the side of z = 0, the face's own plane:
  // it is split 1-to-4 at its edge midpoints, the pure second triangle in two.
  Scene scene;
  add_grid(scene.mesh, 1);
  scene.add_points(samples(30, 5, 0.05), [](const Vec3& p) { return p.x() > p.y() && p.z() > 0 ? 1 : 0; });
  DivisionOptions options;
  options.max_rounds = 1;
  const DivisionStats stats = divide_mixed_faces(scene.mesh, scene.faces, options);
  EXPECT_EQ(stats.faces_divided, 1u);
  EXPECT_EQ(scene.mesh.n_faces(), 6u);
  EXPECT_EQ(scene.mesh.n_vertices(), 7u);
  const Vec3 midpoints[] = {Vec3(0.5, 0, 0), Vec3(1, 0.5, 0), Vec3(0.5, 0.5, 0)};
  bool has_middle_face = false;
  for (auto face : scene.mesh.faces()) {
    int matched = 0;
    for (const Vec3& corner : scene.corners(face))
      for (const Vec3& m : midpoints) matched += (corner - m).norm() < 1e-15;
    has_middle_face |= matched == 3;
  }
  EXPECT_TRUE(has_middle_face);
  expect_consistent(scene);
}

TEST(Division, TinyFacesAreNotSplitFurther) {
  // Two labels at one spot never separate: splitting stops at the area guard, not max_rounds.
  Scene scene;
  add_grid(scene.mesh, 1);
  scene.add_points({Vec3(0.71, 0.23, 0), Vec3(0.71, 0.23, 0)}, [](const Vec3& p) { return p.z() == 0 ? 1 : 0; });
  scene.labels[1] = 2;
  DivisionOptions options;
  options.max_rounds = 50;
  const DivisionStats stats = divide_mixed_faces(scene.mesh, scene.faces, options);
  EXPECT_EQ(stats.mixed_faces_left, 1u);
  EXPECT_LE(stats.rounds, 9);
  EXPECT_EQ(stats.faces_divided, static_cast<std::size_t>(stats.rounds));
  expect_consistent(scene);
}

TEST(Division, ReportsProgressAndHonoursCancellation) {
  Scene scene;
  add_grid(scene.mesh, 2);
  scene.add_points(samples(20, 6), [](const Vec3& p) { return p.x() > 0.4 ? 1 : 0; });
  Progress progress;
  progress.cancel();
  EXPECT_THROW(divide_mixed_faces(scene.mesh, scene.faces, {}, &progress), Cancelled);

  Progress fresh;
  divide_mixed_faces(scene.mesh, scene.faces, {}, &fresh);
  EXPECT_EQ(fresh.phase(), Phase::Division);
  EXPECT_EQ(fresh.fraction(), 1);
}
