#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "cloud/edge_points.hpp"

using namespace semcollapse;

TEST(EdgePoints, OnlyPointsNearTheInterfaceOfTwoHalfSpaces) {
  // A 20 x 20 x 4 grid of unit spacing, labeled by the side of the plane x = 9.5.
  std::vector<Vec3> points;
  std::vector<int> labels;
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 20; ++y)
      for (int z = 0; z < 4; ++z) {
        points.emplace_back(x, y, z);
        labels.push_back(x < 10 ? 3 : 7);
      }
  const std::vector<char> edge = find_edge_points(points, labels, 8);
  ASSERT_EQ(edge.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double distance = std::abs(points[i].x() - 9.5);
    if (distance < 1) EXPECT_TRUE(edge[i]) << i;       // a neighbour at 1 lies across
    if (distance > 1.5) EXPECT_FALSE(edge[i]) << i;  // the 8 nearest lie within sqrt(2)
  }
}

TEST(EdgePoints, RandomCloudFlagsABandAroundTheInterface) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Vec3> points(5000);
  std::vector<int> labels(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = Vec3(unit(random), unit(random), 0.1 * unit(random));
    labels[i] = points[i].x() + points[i].y() > 1 ? 1 : 0;
  }
  const std::vector<char> edge = find_edge_points(points, labels, 8);
  std::size_t flagged = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double distance = std::abs(points[i].x() + points[i].y() - 1) / std::sqrt(2.0);
    if (edge[i]) {
      ++flagged;
      EXPECT_LT(distance, 0.1) << i;
    }
  }
  EXPECT_GT(flagged, 50u);
  EXPECT_LT(flagged, points.size() / 4);
}

TEST(EdgePoints, PointIsNotItsOwnNeighbour) {
  // Each point's single nearest other point has the other label, even when they coincide.
  EXPECT_EQ(find_edge_points({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(5, 0, 0), Vec3(6, 0, 0)}, {1, 2, 1, 1}, 1),
            (std::vector<char>{1, 1, 0, 0}));
  EXPECT_EQ(find_edge_points({Vec3(0, 0, 0), Vec3(0, 0, 0)}, {1, 2}, 1), (std::vector<char>{1, 1}));
  EXPECT_EQ(find_edge_points({Vec3(0, 0, 0)}, {1}, 8), (std::vector<char>{0}));
  EXPECT_THROW(find_edge_points({Vec3(0, 0, 0)}, {}, 8), std::invalid_argument);
}
