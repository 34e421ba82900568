// The collapse cost (eq. 13) of placements around one edge of a flat grid.
#include <gtest/gtest.h>

#include "collapse_cost.hpp"
#include "semcollapse/params.hpp"
#include "star.hpp"
#include "synthetic.hpp"

using namespace semcollapse;

namespace {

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
  Star star() const {
    Star s;
    for (auto he : mesh.halfedges())
      if ((to_eigen(mesh.point(mesh.from_vertex_handle(he))) - Vec3(1, 2, 0)).norm() < 1e-12 &&
          (to_eigen(mesh.point(mesh.to_vertex_handle(he))) - Vec3(2, 2, 0)).norm() < 1e-12)
        gather_star(mesh, &labeled, he, s);
    return s;
  }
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
