// Label support (label_support.hpp) and the neighbourhoods it shares with the edge points.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "cloud/label_support.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/pipeline.hpp"
#include "synthetic.hpp"

using namespace semcollapse;

namespace {

/// A 30 x 30 grid of unit spacing in z = 0, labeled 2 left of x = 14.5 and 5 right of it.
struct Grid {
  std::vector<Vec3> points;
  std::vector<int> labels;
  Grid() {
    for (int x = 0; x < 30; ++x)
      for (int y = 0; y < 30; ++y) {
        points.emplace_back(x, y, 0);
        labels.push_back(x < 15 ? 2 : 5);
      }
  }
  static int at(int x, int y) { return x * 30 + y; }
};

}  // namespace

TEST(Neighbourhoods, NearestOtherPointsNeverThePointItself) {
  const std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0)};
  const Neighbourhoods n(points, 2);
  ASSERT_EQ(n.width(), 2u);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = 0; j < n.width(); ++j) EXPECT_NE(n.of(i)[j], static_cast<int>(i));
  EXPECT_EQ(n.of(0)[0], 1);  // the coincident point first
  EXPECT_EQ(n.of(1)[0], 0);
  EXPECT_EQ(n.of(3)[0], 2);  // then the nearer one
  EXPECT_TRUE(n.of(3)[1] == 0 || n.of(3)[1] == 1);  // one of the two coincident points
  EXPECT_EQ(Neighbourhoods(points, 8).width(), 3u);  // at most the other points
  EXPECT_EQ(Neighbourhoods({Vec3(0, 0, 0)}, 8).width(), 0u);
  EXPECT_THROW(Neighbourhoods(points, 0), std::invalid_argument);
}

TEST(LabelSupport, ScatteredWrongLabelsTakeTheirNeighbourhoodsLabel) {
  Grid g;
  std::vector<int> noisy = g.labels;
  // Two columns from the boundary at most: a flip on it, beside three neighbours
  // across, looks like the boundary itself and stays.
  const int lonely[] = {Grid::at(3, 4), Grid::at(20, 10), Grid::at(13, 25), Grid::at(16, 5)};
  for (int i : lonely) noisy[i] = noisy[i] == 2 ? 5 : 2;
  const Neighbourhoods n(g.points, 8);
  std::size_t changed = 0;
  const std::vector<int> supported = supported_values(n, noisy, 2, &changed);
  // Every flip is undone; nothing else changes, the boundary columns x = 14 and 15 included.
  EXPECT_EQ(supported, g.labels);
  EXPECT_EQ(changed, 4u);
}

TEST(LabelSupport, ZeroKeepsEveryLabel) {
  Grid g;
  std::vector<int> noisy = g.labels;
  noisy[Grid::at(3, 4)] = 9;
  std::size_t changed = 7;
  EXPECT_EQ(supported_values(Neighbourhoods(g.points, 8), noisy, 0, &changed), noisy);
  EXPECT_EQ(changed, 0u);
}

TEST(LabelSupport, ClustersAtLeastAsLargeAsTheSupportStay) {
  // Two neighbouring wrong labels support each other once: they stay with 1, go with 2.
  Grid g;
  std::vector<int> noisy = g.labels;
  noisy[Grid::at(5, 5)] = noisy[Grid::at(5, 6)] = 7;
  const Neighbourhoods n(g.points, 8);
  const std::vector<int> one = supported_values(n, noisy, 1);
  EXPECT_EQ(one, noisy);
  const std::vector<int> two = supported_values(n, noisy, 2);
  EXPECT_EQ(two, g.labels);  // decided from the given labels: both go, whatever the order
  // A label region of a 3 x 3 block keeps its core with 2 (the centre sees 8 of its own,
  // each corner 3 within its 8 nearest), as any region a few points across does.
  std::vector<int> block = g.labels;
  for (int x = 5; x < 8; ++x)
    for (int y = 5; y < 8; ++y) block[Grid::at(x, y)] = 7;
  EXPECT_EQ(supported_values(n, block, 2), block);
}

TEST(LabelSupport, APointKeepsItsLabelWhereItTiesForTheMost) {
  // Point 0 shares its label with 1 of its 3 neighbours, the others carry one label each:
  // below a support of 2, but no label outvotes its own.
  const std::vector<Vec3> points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1.1, 0), Vec3(-1.2, 0, 0)};
  const std::vector<int> labels = {4, 4, 1, 9};
  const std::vector<int> supported = supported_values(Neighbourhoods(points, 3), labels, 2);
  EXPECT_EQ(supported[0], 4);
  EXPECT_THROW(supported_values(Neighbourhoods(points, 3), {1, 2}, 2), std::invalid_argument);
  EXPECT_THROW(supported_values(Neighbourhoods(points, 3), labels, -1), std::invalid_argument);
}

TEST(LabelSupport, PipelineSpendsNoFacesOnScatteredWrongLabels) {
  // A bumpy field labeled by a line, then 1 % of the points flipped at random.
  auto label = [](double x, double y) { return x + 0.37 * y < 5.3 ? 11 : 2; };
  const Mesh mesh = test::height_field(16, 10, test::bumps);
  PointCloud cloud = test::sample_cloud(6000, 10, test::bumps, label);
  std::mt19937 random(5);
  std::uniform_int_distribution<std::size_t> pick(0, cloud.points.size() - 1);
  for (int k = 0; k < 60; ++k) {
    int& l = cloud.labels[pick(random)];
    l = l == 2 ? 11 : 2;
  }
  Params literal;
  literal.label_support = 0;
  literal.target_edges = 300;
  Params supported = literal;
  supported.label_support = Params{}.label_support;  // the default
  ASSERT_GT(supported.label_support, 0);
  const Result a = simplify(mesh, cloud, literal);
  const Result b = simplify(mesh, cloud, supported);
  EXPECT_EQ(a.stats.unsupported_labels, 0u);
  EXPECT_GE(b.stats.unsupported_labels, 50u);  // nearly every flip (a few land beside another)
  EXPECT_LE(b.stats.unsupported_labels, 100u);  // and a few points of the boundary
  // Taken literally, each flip is a mixed face to divide; supported, only the line's faces are.
  EXPECT_GT(a.stats.faces_divided, 2 * b.stats.faces_divided);
}

TEST(LabelSupport, ParameterStaysWithinTheNeighbourhood) {
  Params p;
  p.target_edges = 10;
  p.label_support = p.edge_point_neighbours;
  EXPECT_NO_THROW(p.validate());
  p.label_support = p.edge_point_neighbours + 1;
  EXPECT_THROW(p.validate(), InputError);
  p.label_support = -1;
  EXPECT_THROW(p.validate(), InputError);
}
