// The collapse cost (eq. 13) of placements around one edge of a flat grid.
#include <gtest/gtest.h>

#include "mesh/association.hpp"
#include "collapse/cost.hpp"
#include "collapse/legality.hpp"
#include "collapse/placement.hpp"
#include "semcollapse/params.hpp"
#include "collapse/star.hpp"
#include "synthetic.hpp"

using namespace semcollapse;

namespace {

/// The star of the edge from the vertex at `from` to the vertex at `to`.
Star star_of(const TriMesh& mesh, const LabeledFaces& labeled, const Vec3& from, const Vec3& to) {
  Star s;
  for (auto he : mesh.halfedges())
    if ((to_eigen(mesh.point(mesh.from_vertex_handle(he))) - from).norm() < 1e-12 &&
        (to_eigen(mesh.point(mesh.to_vertex_handle(he))) - to).norm() < 1e-12)
      gather_star(mesh, &labeled, he, s);
  return s;
}

// A flat 4 x 4 grid over [0, 4]^2 with one point, all of one label, on each
// vertex but the ends of the edge the tests collapse, (1, 2) and (2, 2).
struct FlatGrid {
  TriMesh mesh = to_trimesh(test::height_field(4, 4, [](double, double) { return 0.0; }));
  std::vector<Vec3> points;
  std::vector<int> labels;
  LabeledFaces labeled{points, labels};

  FlatGrid() {
    std::vector<int> point_face;
    for (auto v : mesh.vertices()) {
      const Vec3 p = to_eigen(mesh.point(v));
      if (p.y() == 2 && (p.x() == 1 || p.x() == 2)) continue;
      points.push_back(to_eigen(mesh.point(v)));
      labels.push_back(1);
      point_face.push_back(mesh.vf_begin(v)->idx());
    }
    labeled.assign(point_face);
    labeled.label_all(mesh, Params{});
  }
  /// The star of the edge from vertex (1, 2) to vertex (2, 2), an interior edge.
  Star star() const { return star_of(mesh, labeled, {1, 2, 0}, {2, 2, 0}); }
};

// The same grid under a dense cloud 0.01 above it, labeled 1 left of x = 1.6 and 2
// right of it: the star of the edge (1, 2) -> (2, 2) holds about 37,000 points.
struct DenseGrid {
  Mesh grid = test::height_field(4, 4, [](double, double) { return 0.0; });
  TriMesh mesh = to_trimesh(grid);
  PointCloud cloud = test::sample_cloud(120000, 4, [](double, double) { return 0.01; },
                                        [](double x, double) { return x < 1.6 ? 1 : 2; });
  LabeledFaces labeled{cloud.points, cloud.labels};

  DenseGrid() {
    labeled.assign(associate(TriangleIndex(grid.vertices, grid.faces), cloud.points));
    labeled.label_all(mesh, Params{});
  }
  Star star() const { return star_of(mesh, labeled, {1, 2, 0}, {2, 2, 0}); }
};

}  // namespace

TEST(CollapseCost, AVertexLiftedWherePointsStayOnTheFacesStillCosts) {
  // Every point of the star is a vertex of the new faces, lifted or not: the
  // paper's C_g (points to faces) cannot see the lift. The vertex's own distance
  // to the faces it replaces, and to the points beyond their spacing, does.
  FlatGrid grid;
  const Star star = grid.star();
  ASSERT_FALSE(star.points.empty());
  Params params;
  params.delta = 0;  // C_p aside: the volume rows would see the lift too
  params.gamma = 0;  // and C_c: most faces here are empty, and their fill makes contour
  const CollapseCost cost(grid.mesh, &grid.labeled, params);
  CostScratch scratch;
  cost.start(star, scratch);
  const double spacing = 1 / std::sqrt(grid.labeled.rule().density().mean());
  const auto expected = [&](const Vec3& x) {
    double nearest = INFINITY;
    for (int p : star.points) nearest = std::min(nearest, (grid.points[p] - x).norm());
    const double beyond = std::max(0.0, nearest - spacing);
    return params.alpha * (x.z() * x.z() + beyond * beyond);
  };
  const LeastSquares none(Vec3(1.5, 2, 0));
  for (double h : {0.0, 0.3, 0.8}) {
    const Vec3 x(1.5, 2, h);
    EXPECT_NEAR(cost.cost(x, none, star, scratch), expected(x), 1e-12) << h;
    EXPECT_EQ(scratch.mislabel_change, 0);
  }
  EXPECT_GT(expected({1.5, 2, 0.8}), expected({1.5, 2, 0.3}));
}

TEST(CostedPoints, AStarUpToTheCapIsCostedOnEveryPointInOrder) {
  const CostedPoints all(CostedPoints::kMax);
  ASSERT_EQ(all.size(), CostedPoints::kMax);
  for (std::size_t k = 0; k < all.size(); ++k) ASSERT_EQ(all[k], k);
  EXPECT_EQ(all.weight(), 1.0);
  EXPECT_EQ(CostedPoints(0).size(), 0u);
}

TEST(CostedPoints, ALargerStarIsCostedOnAnEvenStrideStandingForAllItsPoints) {
  const std::size_t n = 7 * CostedPoints::kMax / 2 + 13;
  const CostedPoints sample(n);
  ASSERT_EQ(sample.size(), CostedPoints::kMax);
  EXPECT_DOUBLE_EQ(sample.weight() * static_cast<double>(sample.size()), static_cast<double>(n));
  EXPECT_EQ(sample[0], 0u);
  for (std::size_t k = 1; k < sample.size(); ++k) {  // steps of 3 or 4 of the 3.5 points each stands for
    ASSERT_GE(sample[k] - sample[k - 1], 3u) << k;
    ASSERT_LE(sample[k] - sample[k - 1], 4u) << k;
  }
  EXPECT_GE(sample[sample.size() - 1], n - 4);
  EXPECT_EQ(CostedPoints::every(n).size(), n);
}

TEST(CollapseCost, ADenseStarIsCostedOnABoundedSampleThatStandsForAllItsPoints) {
  DenseGrid dense;
  const Star star = dense.star();
  const std::size_t n = star.points.size();
  ASSERT_GT(n, CostedPoints::kMax + CostedPoints::kMax / 2);
  const Params params;
  const CollapseCost cost(dense.mesh, &dense.labeled, params);
  CostScratch scratch;
  cost.start(star, scratch);
  EXPECT_EQ(scratch.points.positions.size(), CostedPoints::kMax);
  EXPECT_EQ(scratch.thinned_stars, 1u);
  EXPECT_EQ(scratch.largest_star, n);
  // The star as it is: every point 0.01 over its face, the mislabeled ones those of the faces across x = 1.6.
  EXPECT_NEAR(scratch.before.sq_distance, static_cast<double>(n) * 1e-4, 1e-9 * static_cast<double>(n));
  int mislabeled = 0;
  for (auto f : star.faces)
    for (int p : dense.labeled.points(f)) mislabeled += dense.labeled.values()[p] != dense.labeled.label(f);
  ASSERT_GT(mislabeled, 1000);
  EXPECT_NEAR(scratch.before.mislabeled, mislabeled, 0.01 * static_cast<double>(n));

  // Each placement costs the sample only, and it stands for the state on every point.
  StarPoints every;
  gather_points(dense.labeled, star, CostedPoints::every(n), every);
  StarCosts exact, sampled;
  const LeastSquares none(Vec3(1.5, 2, 0));
  for (const Vec3& x : {Vec3(1.5, 2, 0), Vec3(1.6, 2, 0), Vec3(1.2, 2.1, 0.02)}) {
    cost.cost(x, none, star, scratch);
    EXPECT_EQ(scratch.after.assignment().size(), CostedPoints::kMax);
    const StarState all = exact.evaluate(x, star.new_faces, every, dense.labeled.rule());
    const StarState part = sampled.evaluate(x, star.new_faces, scratch.points, dense.labeled.rule());
    EXPECT_NEAR(part.sq_distance, all.sq_distance, 0.01 * all.sq_distance) << x.transpose();
    EXPECT_NEAR(part.mislabeled, all.mislabeled, 0.01 * static_cast<double>(n)) << x.transpose();
    EXPECT_EQ(sampled.face_labels(), exact.face_labels()) << x.transpose();
  }
}

TEST(Placement, TheLabelPlanesOfADenseStarTrainOnTheCostedSample) {
  DenseGrid dense;
  const Star star = dense.star();
  ASSERT_GT(star.points.size(), CostedPoints::kMax);
  Params params;
  params.svm_max_error = 0;  // every fit counts as poor: the direct search runs too
  const std::vector<char> svm_points(dense.cloud.points.size(), 1);
  const Placement placement(dense.mesh, &dense.labeled, svm_points, params);
  const std::vector<char> unlocked;  // Legality keeps references to the locks
  const std::vector<int> no_groups;
  const Legality legality(dense.mesh, params, unlocked, no_groups);
  PlacementScratch scratch;
  placement.propose(star, legality, scratch);
  EXPECT_EQ(placement.svm_fits(), 1u);
  EXPECT_EQ(placement.direct_searches(), 1u);
  EXPECT_GT(scratch.svm_key.size(), CostedPoints::kMax / 2);
  EXPECT_LE(scratch.svm_key.size(), CostedPoints::kMax);
  EXPECT_LE(scratch.search.points.size(), CostedPoints::kMax);
}
