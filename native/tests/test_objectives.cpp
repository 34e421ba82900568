// Each placement objective's rows on configurations checked by hand.
#include <gtest/gtest.h>

#include "mesh/geometry.hpp"
#include "collapse/objectives.hpp"

using namespace semcollapse;

namespace {

// A flat hexagonal star around the edge (v0, v1) in the plane z = 0, oriented +z.
EdgeStar flat_star() {
  EdgeStar s;
  s.v0 = {-0.5, 0, 0};
  s.v1 = {0.5, 0, 0};
  const Vec3 a{-1, 1, 0}, b{0, 1, 0}, c{1, 1, 0}, d{1, -1, 0}, e{0, -1, 0}, f{-1, -1, 0}, g{-1.5, 0, 0},
      h{1.5, 0, 0};
  s.faces = {{s.v0, s.v1, b}, {s.v1, s.v0, e}, {s.v0, b, a}, {s.v0, a, g}, {s.v0, g, f}, {s.v0, f, e},
             {s.v1, c, b}, {s.v1, h, c}, {s.v1, d, h}, {s.v1, e, d}};
  s.link = {a, b, c, d, e, f, g, h};
  return s;
}

}  // namespace

TEST(Objectives, VolumePreservationRowIsTheSumOfFaceNormals) {
  const EdgeStar s = flat_star();
  LeastSquares ls(Vec3::Zero());
  add_volume_preservation(ls, s, 1);
  // All normals are +z with total magnitude 2 * area; the row is (0, 0, 2 area / 6), B = 0:
  // the residual of a point at height z is (area z / 3)^2.
  double area = 0;
  for (const auto& f : s.faces) area += triangle_area(f[0], f[1], f[2]);
  EXPECT_NEAR(ls.residual({0.3, -0.2, 0}), 0, 1e-15);
  EXPECT_NEAR(ls.residual({0, 0, 0.5}), std::pow(area * 0.5 / 3, 2), 1e-12);
  EXPECT_NEAR(ls.residual({0, 0, -0.5}), std::pow(area * 0.5 / 3, 2), 1e-12);
}

TEST(Objectives, VolumeOptimisationHasOneRowPerFace) {
  const EdgeStar s = flat_star();
  LeastSquares ls(Vec3::Zero());
  add_volume_optimisation(ls, s, 2);
  double expected = 0;  // sum over faces of (2 * (2 area_f) z / 6)^2
  for (const auto& f : s.faces) expected += std::pow(2 * 2 * triangle_area(f[0], f[1], f[2]) * 0.25 / 6, 2);
  EXPECT_NEAR(ls.residual({0.1, 0.1, 0.25}), expected, 1e-12);
}

TEST(Objectives, VolumePreservationIsSignedOnAWedge) {
  // A roof ridge: faces tilted both ways; moving along the ridge keeps the volume.
  EdgeStar s;
  s.v0 = {0, 0, 1};
  s.v1 = {1, 0, 1};
  s.faces = {{s.v0, s.v1, Vec3(1, 1, 0)}, {s.v0, Vec3(1, 1, 0), Vec3(0, 1, 0)},
             {s.v1, s.v0, Vec3(0, -1, 0)}, {s.v1, Vec3(0, -1, 0), Vec3(1, -1, 0)}};
  LeastSquares ls(0.5 * (s.v0 + s.v1));
  add_volume_preservation(ls, s, 1);
  EXPECT_NEAR(ls.residual({0.3, 0, 1}), 0, 1e-14);
  EXPECT_GT(ls.residual({0.5, 0, 1.2}), 1e-3);
}

TEST(Objectives, BoundaryPreservationKeepsAStraightBorder) {
  // Border chain a -> v0 -> v1 -> b along the x axis.
  EdgeStar s;
  s.v0 = {0, 0, 0};
  s.v1 = {1, 0, 0};
  const Vec3 a{-1, 0, 0}, b{2, 0, 0};
  s.border = {{a, s.v0, false, true}, {s.v0, s.v1, true, true}, {s.v1, b, true, false}};
  LeastSquares ls(0.5 * (s.v0 + s.v1));
  add_boundary_preservation(ls, s, 1);
  EXPECT_NEAR(ls.residual({0.7, 0, 0}), 0, 1e-15);
  // Moving v off the line by d changes the loop's area by the triangle (a, v, b): |b - a| d / 2.
  EXPECT_NEAR(ls.residual({0.5, 0.2, 0}), std::pow(3 * 0.2 / 2, 2), 1e-12);
}

TEST(Objectives, BoundaryOptimisationMeasuresEachSweptTriangle) {
  EdgeStar s;
  s.v0 = {0, 0, 0};
  s.v1 = {1, 0, 0};
  s.border = {{Vec3(-1, 0, 0), s.v0, false, true}};
  LeastSquares ls(Vec3::Zero());
  add_boundary_optimisation(ls, s, 1);
  // Triangle (v, p, q) with p = (-1,0,0), q = v0 = origin, v = (0.5, 0.4, 0): area 0.5 * 1 * 0.4.
  EXPECT_NEAR(ls.residual({0.5, 0.4, 0}), std::pow(0.2, 2), 1e-12);
  EXPECT_NEAR(ls.residual({3, 0, 0}), 0, 1e-15);
}

TEST(Objectives, TriangleShapeAloneGivesTheLinkCentroid) {
  const EdgeStar s = flat_star();
  LeastSquares ls(Vec3(5, 5, 5));
  add_triangle_shape(ls, s, 1);
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& k : s.link) centroid += k / s.link.size();
  EXPECT_LT((ls.solve() - centroid).norm(), 1e-12);
}

TEST(Objectives, RankDeficientSystemResolvesNearestTheCentre) {
  // One plane z = 1: under-determined in x and y, so the centre's projection.
  LeastSquares ls(Vec3(0.3, -0.4, 7));
  add_label_planes(ls, {Plane{Vec3::UnitZ(), 1}}, 1);
  EXPECT_LT((ls.solve() - Vec3(0.3, -0.4, 1)).norm(), 1e-12);
  // Two planes x = 2 and y = 3: the closest point of their line.
  LeastSquares line(Vec3(0, 0, 4));
  add_label_planes(line, {Plane{Vec3::UnitX(), 2}, Plane{Vec3::UnitY(), 3}}, 1);
  EXPECT_LT((line.solve() - Vec3(2, 3, 4)).norm(), 1e-12);
  EXPECT_NEAR(line.residual({2, 3, -10}), 0, 1e-15);
}

TEST(Objectives, ContourPointsPullAlongTheSurfaceOnly) {
  // The flat star's normal is +z: the pull towards (1, 2, 3) moves v in x and y
  // and leaves its height to the other objectives (here: the centre's, 0).
  const EdgeStar s = flat_star();
  EXPECT_LT((star_normal(s) - Vec3::UnitZ()).norm(), 1e-15);
  LeastSquares ls(Vec3::Zero());
  add_contour_points(ls, s, {Vec3(1, 2, 3)}, 0.5);
  EXPECT_LT((ls.solve() - Vec3(1, 2, 0)).norm(), 1e-12);
  EXPECT_NEAR(ls.residual(Vec3(1, 2, 4)), 0, 1e-12);
  EXPECT_NEAR(ls.residual(Vec3(1, 3, 0)), 0.25, 1e-12);
  // With the volume rows, the height stays on the plane whatever the contour vertex's height.
  add_volume_preservation(ls, s, 1e-6);
  EXPECT_NEAR(ls.solve().z(), 0, 1e-12);
}

TEST(Objectives, ContourPointsOfAStarWithoutNormalPullInEveryDirection) {
  EdgeStar s = flat_star();
  s.faces = {s.faces[0], {s.faces[0][0], s.faces[0][2], s.faces[0][1]}};  // a face and its reverse
  EXPECT_TRUE(star_normal(s).isZero());
  LeastSquares ls(Vec3::Zero());
  add_contour_points(ls, s, {Vec3(1, 2, 3)}, 0.5);
  EXPECT_LT((ls.solve() - Vec3(1, 2, 3)).norm(), 1e-12);
}

TEST(Objectives, FlatStarPlacementStaysInThePlane) {
  const EdgeStar s = flat_star();
  LeastSquares ls(0.5 * (s.v0 + s.v1));
  add_volume_preservation(ls, s, 10);
  add_volume_optimisation(ls, s, 1);
  add_triangle_shape(ls, s, 1e-5);
  const Vec3 v = ls.solve();
  EXPECT_NEAR(v.z(), 0, 1e-12);
  EXPECT_LT(v.head<2>().norm(), 1e-9);  // symmetric star: the centre
}
