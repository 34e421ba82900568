#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "planes/direct_search.hpp"

using namespace semcollapse;

namespace {

const Eigen::Vector2d kCorner(0.3, 0.2);

/// A flat star around the edge (-0.4, 0) - (0.4, 0) of the plane z = 0: its link is a
/// counter-clockwise octagon around kCorner, three of whose vertices lie on the rays
/// (30, 150 and 270 degrees from kCorner) between three label sectors meeting there.
/// Points on a grid of `spacing` inside the link, labeled by sector. With v = kCorner
/// every new face is pure.
DirectSearchProblem corner_problem(double spacing) {
  DirectSearchProblem problem;
  problem.v0 = Vec3(-0.4, 0, 0);
  problem.v1 = Vec3(0.4, 0, 0);
  problem.normal = Vec3::UnitZ();
  std::vector<Vec3> ring;
  for (const double degrees : {0, 30, 80, 150, 200, 240, 270, 320}) {
    const double a = degrees * M_PI / 180;
    ring.emplace_back(kCorner.x() + 1.4 * std::cos(a), kCorner.y() + 1.4 * std::sin(a), 0);
  }
  for (std::size_t i = 0; i < ring.size(); ++i) problem.link.push_back({ring[i], ring[(i + 1) % ring.size()]});

  auto inside = [&](const Vec3& p) {
    for (const auto& [a, b] : problem.link)
      if ((b - a).cross(p - a).z() <= 0) return false;
    return true;
  };
  for (double x = -1.513; x <= 1.8; x += spacing)  // off the rays: no point on a sector boundary
    for (double y = -1.507; y <= 1.8; y += spacing) {
      const Vec3 p(x, y, 0);
      if (!inside(p)) continue;
      double degrees = std::atan2(y - kCorner.y(), x - kCorner.x()) * 180 / M_PI;
      if (degrees < 30) degrees += 360;
      problem.points.push_back(p);
      problem.labels.push_back(degrees < 150 ? 4 : degrees < 270 ? 9 : 2);
    }
  return problem;
}

/// The problem moved by a rigid motion.
DirectSearchProblem moved(DirectSearchProblem problem, const Eigen::Isometry3d& motion) {
  problem.v0 = motion * problem.v0;
  problem.v1 = motion * problem.v1;
  problem.normal = motion.linear() * problem.normal;
  for (auto& side : problem.link)
    for (Vec3& p : side) p = motion * p;
  for (Vec3& p : problem.points) p = motion * p;
  return problem;
}

void expect_planes_meet_at_best(const DirectSearchResult& result, const Vec3& normal) {
  for (const Plane& plane : result.planes) {
    EXPECT_NEAR(plane.normal.norm(), 1, 1e-12);
    EXPECT_NEAR(plane.normal.dot(normal), 0, 1e-12);
    EXPECT_NEAR(plane.signed_distance(result.best), 0, 1e-9);
  }
  EXPECT_NEAR(result.planes[0].normal.dot(result.planes[1].normal), 0, 1e-12);
}

}  // namespace

TEST(DirectSearch, FindsTheCornerOfThreeLabels) {
  const DirectSearchProblem problem = corner_problem(0.04);
  const DirectSearchResult result = direct_search(problem);
  ASSERT_TRUE(result.found);
  EXPECT_NEAR(result.best.x(), kCorner.x(), 0.04);
  EXPECT_NEAR(result.best.y(), kCorner.y(), 0.04);
  EXPECT_NEAR(result.best.z(), 0, 1e-12);
  EXPECT_GT(result.impurity, 0);  // the membership's ramp reaches across the sides of pure faces
  EXPECT_LT(result.impurity, 0.1);
  expect_planes_meet_at_best(result, problem.normal);
}

TEST(DirectSearch, StopsAtATenthOfTheMembershipWidth) {
  // The grid and five step sizes of the cross (a sixth of the scale down to 1/96) take 68
  // evaluations here; going on to the paper's 1e-4 took 107 for p* = (0.3103, 0.1870), a
  // change no finer than the points resolve.
  const DirectSearchResult result = direct_search(corner_problem(0.04));
  ASSERT_TRUE(result.found);
  EXPECT_LT(result.evaluations, 80);
  EXPECT_NEAR(result.best.x(), 0.3103, 0.005);
  EXPECT_NEAR(result.best.y(), 0.1870, 0.005);
}

TEST(DirectSearch, FollowsARigidMotionOfTheStar) {
  const DirectSearchProblem flat = corner_problem(0.04);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translate(Vec3(650000, 6.9e6, 40));
  motion.rotate(Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()));
  const DirectSearchProblem problem = moved(flat, motion);
  const DirectSearchResult result = direct_search(problem);
  ASSERT_TRUE(result.found);
  const Vec3 corner = motion * Vec3(kCorner.x(), kCorner.y(), 0);
  EXPECT_LT((result.best - corner).norm(), 0.06);
  EXPECT_NEAR(problem.normal.dot(result.best - 0.5 * (problem.v0 + problem.v1)), 0, 1e-6);
  expect_planes_meet_at_best(result, problem.normal);
}

TEST(DirectSearch, PureStarStaysAtTheMidpoint) {
  DirectSearchProblem problem = corner_problem(0.1);
  std::fill(problem.labels.begin(), problem.labels.end(), 1);
  const DirectSearchResult result = direct_search(problem);
  ASSERT_TRUE(result.found);
  EXPECT_EQ(result.impurity, 0);
  EXPECT_LT(result.best.norm(), 1e-12);
  EXPECT_EQ(result.evaluations, 1);  // a pure start cannot be improved on: no grid, no cross
}

TEST(DirectSearch, NoViablePlacementIsNotFound) {
  DirectSearchProblem problem = corner_problem(0.1);
  for (auto& side : problem.link) std::swap(side[0], side[1]);  // clockwise: every face inverted
  EXPECT_FALSE(direct_search(problem).found);
  problem.link.clear();
  EXPECT_FALSE(direct_search(problem).found);
  problem.labels.pop_back();
  EXPECT_THROW(direct_search(problem), std::invalid_argument);
}

TEST(DirectSearch, StartsAlongTheEdgeWhenTheMidpointIsNotViable) {
  // A link around v1 only: the midpoint lies outside it, points near v1 are viable.
  DirectSearchProblem problem;
  problem.v0 = Vec3(-1, 0, 0);
  problem.v1 = Vec3(1, 0, 0);
  problem.normal = Vec3::UnitZ();
  const Vec3 ring[] = {Vec3(1.5, -0.5, 0), Vec3(1.5, 0.5, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, -0.5, 0)};
  for (int i = 0; i < 4; ++i) problem.link.push_back({ring[i], ring[(i + 1) % 4]});
  const DirectSearchResult result = direct_search(problem);
  ASSERT_TRUE(result.found);
  EXPECT_GT(result.best.x(), 0.5);
  EXPECT_LT(result.best.x(), 1.5);
}

TEST(DirectSearch, PointsWithoutExtentAreAllCounted) {
  // Every point at one spot, half of each label: whichever faces hold them are half mixed,
  // wherever v goes, so the impurity is one half (none when a point is lost).
  DirectSearchProblem problem = corner_problem(0.1);
  const std::size_t n = problem.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    problem.points[i] = Vec3(-0.5, 0.4, 0);
    problem.labels[i] = i < n / 2 ? 1 : 2;
  }
  problem.points.resize(2 * (n / 2));
  problem.labels.resize(2 * (n / 2));
  const DirectSearchResult result = direct_search(problem);
  ASSERT_TRUE(result.found);
  EXPECT_DOUBLE_EQ(result.impurity, 0.5);
}
