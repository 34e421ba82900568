// Point-cloud costs of the faces a collapse would create (StarCosts).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh/geometry.hpp"
#include "collapse/point_costs.hpp"

using namespace semcollapse;

namespace {

// Four new faces (v, L[k], L[k+1]) around v = 0 in the z = 0 plane, one per
// quadrant: face 0 is (+x, +y), 1 is (-x, +y), 2 is (-x, -y), 3 is (+x, -y).
/// The faces (v, link[k], link[k+1]) of a closed fan, the link vertices numbered in order.
std::vector<NewFace> closed_fan(const std::vector<Vec3>& link) {
  std::vector<NewFace> faces;
  for (std::size_t k = 0; k < link.size(); ++k) {
    NewFace f;
    f.b = link[k];
    f.c = link[(k + 1) % link.size()];
    f.b_id = static_cast<int>(k);
    f.c_id = static_cast<int>((k + 1) % link.size());
    faces.push_back(f);
  }
  link_spokes(faces);
  return faces;
}

struct Fan {
  Vec3 v = Vec3::Zero();
  std::vector<NewFace> faces = closed_fan({{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}});
  StarPoints points;

  explicit Fan(const int (&outside)[4]) {
    for (int k = 0; k < 4; ++k) faces[k].outside_label = outside[k];
  }
  void add(double x, double y, int label) {
    points.positions.push_back({x, y, 0.01});
    points.values.push_back(label);
  }
  StarState evaluate(StarCosts& costs) const {
    // One point per unit area: each face (area 0.5) expects half a point, so an
    // empty one is too small to be unknown and takes its neighbours' label.
    return costs.evaluate(v, faces, points, LabelRule{1.0, 0.1});
  }
};

}  // namespace

TEST(Costs, PointsGoToTheirNearestNewFace) {
  Fan fan({1, 1, 1, 1});
  fan.add(0.3, 0.3, 1);
  fan.add(-0.3, 0.3, 1);
  fan.add(-0.3, -0.3, 2);
  fan.add(0.3, -0.3, 1);
  StarCosts costs;
  const StarState s = fan.evaluate(costs);
  EXPECT_EQ(costs.assignment(), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_NEAR(s.sq_distance, 4 * 0.01 * 0.01, 1e-15);
  EXPECT_EQ(s.mislabeled, 0);
  EXPECT_EQ(costs.face_labels()[2], 2);
}

TEST(Costs, MixedFaceCountsItsMinority) {
  Fan fan({1, 1, 1, 1});
  fan.add(0.3, 0.3, 1);
  fan.add(0.2, 0.4, 1);
  fan.add(0.4, 0.2, 2);
  StarCosts costs;
  EXPECT_EQ(fan.evaluate(costs).mislabeled, 1);
  EXPECT_EQ(costs.face_labels()[0], 1);
}

TEST(Costs, EmptySmallFaceTakesItsNeighboursLabelAndMakesNoContour) {
  Fan fan({1, 1, 1, 1});
  fan.add(0.3, 0.3, 1);
  fan.add(-0.3, 0.3, 1);
  fan.add(0.3, -0.3, 1);  // face 2 stays empty
  StarCosts costs;
  const StarState s = fan.evaluate(costs);
  EXPECT_EQ(costs.face_labels()[2], 1);
  EXPECT_EQ(s.contour, 0);
}

TEST(Costs, EmptyFaceTakesTheLabelSharingMostEdgeLength) {
  // Face 2 borders label 1 along its spoke to face 1 (length 1) and label 2 along
  // its spoke to face 3 (length 1) and its outside edge (length sqrt 2).
  Fan fan({1, 1, 2, 2});
  fan.add(0.3, 0.3, 1);
  fan.add(-0.3, 0.3, 1);
  fan.add(0.3, -0.3, 2);
  StarCosts costs;
  const StarState s = fan.evaluate(costs);
  EXPECT_EQ(costs.face_labels()[2], 2);
  // The contour runs along the spokes between faces 0 | 3 and 1 | 2.
  EXPECT_NEAR(s.contour, 2.0, 1e-12);
}

TEST(Costs, ContourCountsOutsideEdgesOfAnotherLabel) {
  Fan fan({2, 1, 1, 1});
  fan.add(0.3, 0.3, 1);
  fan.add(-0.3, 0.3, 1);
  fan.add(-0.3, -0.3, 1);
  fan.add(0.3, -0.3, 1);
  StarCosts costs;
  EXPECT_NEAR(fan.evaluate(costs).contour, std::sqrt(2.0), 1e-12);
}

TEST(Costs, UnknownFaceMislabelsAllItsPoints) {
  Fan fan({1, 1, 1, 1});
  fan.add(0.3, 0.3, 1);
  StarCosts costs;
  // 1000 points per unit area expected: one point in a face of area 0.5 is far below a tenth.
  const StarState s = costs.evaluate(fan.v, fan.faces, fan.points, LabelRule{1000.0, 0.1});
  EXPECT_EQ(costs.face_labels()[0], kUnknown);
  EXPECT_EQ(s.mislabeled, 1);
}

TEST(Costs, BoundedSearchFindsTheNearestFaceOfEveryPoint) {
  // Folded, uneven fans and points near and far: the pruned search gives each point the
  // face a full search gives (the nearest, ties to the smallest index). The fans have 5 to
  // 10 faces, so that the bounds' rows are padded (to a multiple of four faces) or not, and
  // one evaluator costs them all, larger and smaller stars in turn, as the collapse does.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const Vec3 v(0.1, -0.2, 0.3);
  StarCosts costs;
  for (int count : {7, 4, 9, 5, 6, 8}) {
    std::vector<Vec3> link;
    for (int k = 0; k < count; ++k) {
      const double angle = 2 * M_PI * (k + 0.3 * u(random)) / count;
      link.push_back(v + Vec3(std::cos(angle), std::sin(angle), 0.4 * u(random)) * (1 + 0.5 * u(random)));
    }
    std::vector<NewFace> faces = closed_fan(link);
    faces.push_back(faces[2]);  // a duplicate face: every point nearer it ties, the smaller index wins
    StarPoints points;
    for (int i = 0; i < 2000; ++i) {
      const double scale = i % 10 == 0 ? 3 : 1.2;  // some far outside the fan
      points.positions.push_back(v + scale * Vec3(u(random), u(random), 0.2 * u(random)));
    }
    points.positions.push_back(v);        // on the shared corner: every face at distance 0
    points.positions.push_back(link[3]);  // on a link vertex
    points.positions.push_back(v + Vec3(3e18, -1e18, 5e17));  // beyond single precision's bounds: all measured
    points.values.resize(points.positions.size(), 1);
    costs.evaluate(v, faces, points, LabelRule{1.0, 0.1});
    for (std::size_t i = 0; i < points.positions.size(); ++i) {
      std::size_t best = 0;
      double best_d = INFINITY;
      for (std::size_t f = 0; f < faces.size(); ++f) {
        const double d = point_triangle_sq_distance(points.positions[i], v, faces[f].b, faces[f].c);
        if (d < best_d) best_d = d, best = f;
      }
      ASSERT_EQ(costs.assignment()[i], static_cast<int>(best)) << count << " faces, point " << i;
      ASSERT_EQ(costs.sq_distances()[i], best_d) << count << " faces, point " << i;
    }
    EXPECT_EQ(costs.nearest_point_sq(), 0.0);
  }
}
