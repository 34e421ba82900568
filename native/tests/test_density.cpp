// The density model behind the minimum occupancy (density.hpp) and the rule's
// use of it (LabelRule): walls seen edge-on, holes, flight strips, uniform samples.
#include <gtest/gtest.h>

#include "labels/density.hpp"
#include "mesh/geometry.hpp"
#include "labels/face_state.hpp"
#include "labels/final_labels.hpp"
#include "synthetic.hpp"

using namespace semcollapse;
using test::airborne;
using test::block_scene;
using test::fit;
using test::QuadMesh;
using test::sample;

namespace {

/// label_faces on the scene, with one point of value (roof: 6, else 2) per counted point.
std::vector<int> labels(const QuadMesh& q, const std::vector<int>& count, Occupancy occupancy) {
  std::vector<int> point_face, value;
  for (std::size_t f = 0; f < count.size(); ++f)
    for (int i = 0; i < count[f]; ++i) {
      point_face.push_back(static_cast<int>(f));
      value.push_back(q.centre(f).z() > 0.5 ? 6 : 2);
    }
  LabelingOptions options;
  options.occupancy = occupancy;
  return label_faces(q.mesh, point_face, value, options);
}

bool is_wall(const QuadMesh& q, int f) { return std::abs(q.normal(f).z()) < 0.5; }

}  // namespace

TEST(Density, AirborneWallsAreNotUnknownWithAutoButAreWithThePaper) {
  const QuadMesh q = block_scene();
  const std::vector<int> count = sample(q, 1, airborne(8));
  int walls = 0, paper_unknown = 0;
  const std::vector<int> paper = labels(q, count, Occupancy::Paper), automatic = labels(q, count, Occupancy::Auto);
  EXPECT_TRUE(fit(q, count, Occupancy::Auto).fitted());
  for (int f = 0; f < static_cast<int>(count.size()); ++f) {
    if (!is_wall(q, f)) continue;
    ++walls;
    paper_unknown += paper[f] == -1;
    EXPECT_NE(automatic[f], -1) << "wall face " << f;  // takes a neighbour's label
  }
  EXPECT_GT(paper_unknown, walls / 2);  // the mesh's density expects 3 points of each
}

TEST(Density, AirborneWallsTakeTheLabelOfTheRoofAboveThem) {
  // Ten rows of wall faces between the ground (2) and the roof (6), none with a point: each
  // row takes the label of the row above it, up to the roof's, not the ground's at its foot.
  const QuadMesh q = block_scene();
  const std::vector<int> count = sample(q, 1, airborne(8));
  const int last = static_cast<int>(q.mesh.faces.size()) - 1;  // a wall face
  ASSERT_TRUE(fit(q, count, Occupancy::Auto).unseen(q.corner(last, 0), q.corner(last, 1), q.corner(last, 2)));
  const std::vector<int> automatic = labels(q, count, Occupancy::Auto);
  int walls = 0;
  for (int f = 0; f < static_cast<int>(count.size()); ++f)
    if (is_wall(q, f)) {
      ++walls;
      EXPECT_EQ(automatic[f], 6) << "wall face " << f << " at height " << q.centre(f).z();
    }
  EXPECT_EQ(walls, 800);
}

TEST(Density, AWallWithNothingAboveItTakesTheLabelBeside) {
  // A lone wall on the ground, its top edge the mesh's border: the fill relaxes to its
  // other neighbours rather than leave it unknown.
  QuadMesh q;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 20; ++j) q.quad(Vec3(i, j, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  for (int k = 0; k < 10; ++k)
    for (int h = 0; h < 4; ++h) q.quad(Vec3(15 + k, 10, h), Vec3(0, 0, 1), Vec3(1, 0, 0));
  const std::vector<int> count = sample(q, 1, airborne(8));
  const int last = static_cast<int>(q.mesh.faces.size()) - 1;  // a wall face
  ASSERT_TRUE(fit(q, count, Occupancy::Auto).unseen(q.corner(last, 0), q.corner(last, 1), q.corner(last, 2)));
  const std::vector<int> automatic = labels(q, count, Occupancy::Auto);
  for (int f = 0; f < static_cast<int>(count.size()); ++f)
    if (is_wall(q, f)) EXPECT_EQ(automatic[f], 2) << "wall face " << f;
}

TEST(Density, AHoleInTheRoofsPointsIsUnknown) {
  const QuadMesh q = block_scene();
  // Nothing within 3 m of the roof's centre (20, 10), where 72 faces expect 8 points each.
  const auto holed = [](const Vec3& c, const Vec3& n) {
    const bool hole = c.z() > 9 && std::abs(c.x() - 20) < 3 && std::abs(c.y() - 10) < 3;
    return hole ? 0.0 : 16 * std::abs(n.z());
  };
  const std::vector<int> count = sample(q, 2, holed);
  const std::vector<int> automatic = labels(q, count, Occupancy::Auto);
  int hole = 0, others = 0, others_unknown = 0;
  for (int f = 0; f < static_cast<int>(count.size()); ++f) {
    const Vec3 c = q.centre(f);
    if (c.z() > 9 && std::abs(c.x() - 20) < 3 && std::abs(c.y() - 10) < 3) {
      ++hole;
      EXPECT_EQ(automatic[f], -1) << "face " << f << " at " << c.transpose();
    } else {
      ++others;
      others_unknown += automatic[f] == -1;
    }
  }
  EXPECT_EQ(hole, 72);
  // Elsewhere an empty face is unknown where its emptiness had less than LabelRule::kChance.
  EXPECT_LT(others_unknown, LabelRule::kChance * others);
}

TEST(Density, AHalfDensityStripIsNotUnknown) {
  // Eight points per unit area of footprint, four where x >= 20: faces there expect
  // two points and one in seven is empty, which the paper calls unknown.
  const QuadMesh q = block_scene();
  const auto strips = [](const Vec3& c, const Vec3& n) { return (c.x() < 20 ? 8.0 : 4.0) * std::abs(n.z()); };
  const std::vector<int> count = sample(q, 3, strips);
  const std::vector<int> paper = labels(q, count, Occupancy::Paper), automatic = labels(q, count, Occupancy::Auto);
  int paper_unknown = 0;
  for (int f = 0; f < static_cast<int>(count.size()); ++f) {
    EXPECT_NE(automatic[f], -1) << "face " << f << " at " << q.centre(f).transpose();
    paper_unknown += paper[f] == -1;
  }
  EXPECT_GT(paper_unknown, 20);
}

/// A 160 x 40 plane of unit quads.
static QuadMesh plane() {
  QuadMesh q;
  for (int i = 0; i < 160; ++i)
    for (int j = 0; j < 40; ++j) q.quad(Vec3(i, j, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  return q;
}

static double expected_at(const DensityModel& model, double x) {
  return model.expected(Vec3(x, 2, 0), Vec3(x + 1, 2, 0), Vec3(x, 3, 0));
}

TEST(Density, ColumnsFollowTheDensityOfFlightStrips) {
  const QuadMesh q = plane();
  const auto strips = [](const Vec3& c, const Vec3&) { return c.x() < 80 ? 8.0 : 4.0; };
  const DensityModel model = fit(q, sample(q, 6, strips), Occupancy::Auto);
  EXPECT_NEAR(expected_at(model, 150) / expected_at(model, 5), 0.5, 0.05);
  EXPECT_NEAR(expected_at(model, 5), 4, 0.3);  // 8 per unit area on a face of 1/2
}

TEST(Density, AnEmptyColumnKeepsAQuarterOfItsBandsDensity) {
  // Columns without points are a hole, not sparse sampling: their faces still expect points.
  const QuadMesh q = plane();
  const auto half_empty = [](const Vec3& c, const Vec3&) { return c.x() < 100 ? 8.0 : 0.0; };
  const DensityModel model = fit(q, sample(q, 5, half_empty), Occupancy::Auto);
  // One band: its density is the plane's, 5 points per unit area.
  EXPECT_NEAR(model.mean(), 5, 0.1);
  EXPECT_NEAR(expected_at(model, 150), DensityModel::kMinFactor * 0.5 * model.mean(), 0.01);
  EXPECT_NEAR(expected_at(model, 5), 4, 0.2);
}

TEST(Density, OnAUniformSampleAutoIsThePapersDensity) {
  const QuadMesh q = block_scene();
  // 16 points expected per face: none is empty by chance, where the rules would differ.
  const std::vector<int> count = sample(q, 4, [](const Vec3&, const Vec3&) { return 32.0; });
  const DensityModel paper = fit(q, count, Occupancy::Paper), automatic = fit(q, count, Occupancy::Auto);
  EXPECT_NEAR(paper.mean(), 32, 0.5);
  EXPECT_EQ(automatic.mean(), paper.mean());
  EXPECT_FALSE(automatic.fitted());  // every band and column within kUniform: the paper's model
  for (std::size_t f = 0; f < count.size(); ++f) {
    const double a = automatic.expected(q.corner(f, 0), q.corner(f, 1), q.corner(f, 2));
    const double p = paper.expected(q.corner(f, 0), q.corner(f, 1), q.corner(f, 2));
    ASSERT_NEAR(a / p, 1, 0.1) << "face " << f;
  }
  EXPECT_EQ(labels(q, count, Occupancy::Auto), labels(q, count, Occupancy::Paper));
}

TEST(Density, APaperModelIsItsDensityTimesTheArea) {
  const DensityModel model(3);
  EXPECT_DOUBLE_EQ(model.expected(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 0, 5)), 15);
  const LabelRule rule(3, 0.1);
  const int labels[] = {4};
  // One point where 15 are expected: unknown; none where a third of one is: neighbours decide.
  EXPECT_EQ(rule.label(labels, 1, Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 0, 5)), kUnknown);
  EXPECT_EQ(rule.label(labels, 0, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0.2)), kNoLabel);
}

TEST(Density, AMeshOfVerticalFacesOnlyHasColumnsToo) {
  // No footprint: a wall 1e6 units long (the local frame allows such extents) in unit quads.
  QuadMesh q;
  for (int i = 0; i < 50; ++i) q.quad(Vec3(0, i * 20000.0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  std::vector<int> count(q.mesh.faces.size(), 3);
  const DensityModel model = fit(q, count, Occupancy::Auto);
  EXPECT_NEAR(model.mean(), 6, 1e-9);
  for (std::size_t f = 0; f < count.size(); ++f)
    EXPECT_NEAR(model.expected(q.corner(f, 0), q.corner(f, 1), q.corner(f, 2)), 3, 0.5) << f;
}
