// The surface the cloud does not sample (unsampled_surface.hpp): an airborne
// cloud leaves the walls without points, and their quadrics price a wall's foot
// sliding along the ground, which the points cannot see.
#include <gtest/gtest.h>

#include "synthetic.hpp"
#include "mesh/trimesh.hpp"
#include "collapse/unsampled_surface.hpp"

using namespace semcollapse;

namespace {

int vertex_at(const TriMesh& mesh, const Vec3& p) {
  for (auto v : mesh.vertices())
    if ((to_eigen(mesh.point(v)) - p).norm() < 1e-12) return v.idx();
  ADD_FAILURE() << "no vertex at " << p.transpose();
  return 0;
}

/// A 20 m x 5 m ground at z = 0 and a 10 m wall along its side y = 5, in 1 m quads, one surface.
test::QuadMesh ground_and_wall() {
  test::QuadMesh q;
  const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 5; ++j) q.quad(Vec3(i, j, 0), x, y);
    for (int h = 0; h < 10; ++h) q.quad(Vec3(i, 5, h), x, z);  // facing the ground
  }
  return q;
}

struct Scene {
  test::QuadMesh q = ground_and_wall();
  TriMesh mesh = to_trimesh(q.mesh);
  // The foot of the wall from x = 10 to 11 (an edge of the wall and of the ground),
  // and a vertex of the ground alone.
  const Vec3 p0{10, 5, 0}, p1{11, 5, 0}, ground{2, 2, 0};
  const int v0 = vertex_at(mesh, p0), v1 = vertex_at(mesh, p1), g = vertex_at(mesh, ground);

  UnsampledSurface surface(const std::function<double(const Vec3&, const Vec3&)>& per_area, DensityModel* model) {
    *model = test::fit(q, test::sample(q, 7, per_area), Occupancy::Auto);
    UnsampledSurface s;
    s.build(mesh, *model);
    return s;
  }
};

}  // namespace

TEST(UnsampledSurface, AWallWithoutPointsPricesItsFootSlidingAlongTheGround) {
  Scene scene;
  DensityModel model;
  const UnsampledSurface s = scene.surface(test::airborne(8), &model);
  ASSERT_TRUE(model.fitted());
  ASSERT_FALSE(s.empty());
  const auto change = [&](const Vec3& x) { return s.change(scene.v0, scene.p0, scene.v1, scene.p1, x); };
  // Along the foot: on both planes, no change.
  EXPECT_NEAR(change({10.5, 5, 0}), 0, 1e-9);
  // Off the wall by e along the ground: each end touches three wall faces lacking
  // about mean x 1/2 points each, a third of them at that corner: mean x e^2 in all.
  for (double e : {0.1, 0.3}) {
    const double expected = model.mean() * e * e;
    EXPECT_NEAR(change({10.5, 5 - e, 0}), expected, 0.05 * expected) << e;
    EXPECT_NEAR(change({10.5, 5 + e, 0}), expected, 0.05 * expected) << e;  // behind the wall
  }
  // In the ground's plane away from the walls: nothing lacks there.
  EXPECT_EQ(s.change(scene.g, scene.ground, scene.g, scene.ground, {2.3, 2.4, 0}), 0);
}

TEST(UnsampledSurface, AMergedVertexKeepsBothQuadrics) {
  Scene scene;
  DensityModel model;
  UnsampledSurface s = scene.surface(test::airborne(8), &model);
  const Vec3 kept_at(10.5, 5, 0), later(10.5, 4.6, 0);
  const double both = s.change(scene.v0, scene.p0, scene.v1, scene.p1, later);
  s.merge(scene.v1, scene.v0);
  // v1 now at kept_at (on the foot: no error yet), then moved with a ground vertex
  // whose quadric, if any, is of the ground's plane only.
  EXPECT_NEAR(s.change(scene.v1, kept_at, scene.g, scene.ground, later), both, 1e-9 * both);
  EXPECT_GT(both, 0);
}

TEST(UnsampledSurface, AUniformCloudLacksNothing) {
  Scene scene;
  DensityModel model;
  const UnsampledSurface s = scene.surface([](const Vec3&, const Vec3&) { return 32.0; }, &model);
  EXPECT_FALSE(model.fitted());
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(s.change(scene.v0, scene.p0, scene.v1, scene.p1, {10.5, 4.7, 0}), 0);
}
