// Legality and counts of the edge-collapse loop, on generated height fields.
#include <gtest/gtest.h>

#include <map>

#include "collapse/loop.hpp"
#include "mesh/geometry.hpp"
#include "semcollapse/metrics.hpp"
#include "synthetic.hpp"

using namespace semcollapse;

namespace {

const std::vector<Vec3> kNoPoints;
const std::vector<int> kNoLabels;

Mesh collapse_geometric(const Mesh& input, std::size_t target_edges, CollapseStats* stats = nullptr) {
  TriMesh tri = to_trimesh(input);
  LabeledFaces none(kNoPoints, kNoLabels);
  Params params = preset("without_point_cloud");
  params.target_edges = target_edges;
  const CollapseStats s = collapse_edges(tri, none, {}, params, input.faces.size(), nullptr);
  if (stats) *stats = s;
  tri.garbage_collection();
  return to_mesh(tri);
}

int euler_characteristic(const Mesh& m) {
  return static_cast<int>(m.vertices.size()) - static_cast<int>(count_edges(m)) + static_cast<int>(m.faces.size());
}

}  // namespace

TEST(Collapse, ReachesTheTargetEdgeCountExactly) {
  const Mesh input = test::height_field(30, 10, test::bumps);
  CollapseStats stats;
  const Mesh out = collapse_geometric(input, 500, &stats);
  const std::size_t edges = count_edges(out);
  EXPECT_EQ(stats.stop_reason, "target edges");
  EXPECT_LE(edges, 500u);
  EXPECT_GE(edges, 498u);  // an interior collapse removes 3 edges, a border one 2
  EXPECT_EQ(euler_characteristic(out), euler_characteristic(input));
  EXPECT_EQ(input.vertices.size() - out.vertices.size(), stats.collapses);  // one vertex per collapse
}

TEST(Collapse, NeverFlipsAFaceOfAHeightField) {
  const Mesh input = test::height_field(30, 10, test::bumps);
  const Mesh out = collapse_geometric(input, 300);
  for (const Face& f : out.faces) {
    const Vec3 n = area_normal(out.vertices[f[0]], out.vertices[f[1]], out.vertices[f[2]]);
    EXPECT_GT(n.z(), 0) << "a face turned over";
  }
}

TEST(Collapse, KeepsTheMeshManifoldAndNonDegenerate) {
  const Mesh input = test::height_field(30, 10, test::bumps);
  Mesh out = collapse_geometric(input, 200);
  EXPECT_NO_THROW(to_trimesh(out));  // rejects non-manifold edges and repeated vertices
  out.face_labels.assign(out.faces.size(), 0);
  PointCloud cloud;
  cloud.points = input.vertices;
  cloud.labels.assign(cloud.points.size(), 0);
  const Metrics m = evaluate(input, cloud, out);
  EXPECT_EQ(m.non_manifold_edges, 0u);
  EXPECT_EQ(m.degenerate_faces, 0u);
}

TEST(Collapse, BoundaryPreservationKeepsTheOutline) {
  // A flat square: every border vertex must stay on the square's outline.
  const Mesh input = test::height_field(20, 10, [](double, double) { return 0.0; });
  const Mesh out = collapse_geometric(input, 100);
  std::map<std::pair<int, int>, int> edge_faces;
  for (const Face& f : out.faces)
    for (int k = 0; k < 3; ++k) ++edge_faces[std::minmax(f[k], f[(k + 1) % 3])];
  int border_vertices = 0;
  for (const auto& [edge, faces] : edge_faces) {
    if (faces != 1) continue;
    for (int v : {edge.first, edge.second}) {
      const Vec3& p = out.vertices[v];
      const double to_outline = std::min({p.x(), 10 - p.x(), p.y(), 10 - p.y()});
      EXPECT_NEAR(to_outline, 0, 1e-6);  // the tiny shape term may pull it by ~1e-9
      ++border_vertices;
    }
  }
  EXPECT_GT(border_vertices, 0);
  for (const Vec3& p : out.vertices) EXPECT_NEAR(p.z(), 0, 1e-12);  // volume objectives keep it flat
}

TEST(Collapse, StopsAtMaxCost) {
  // Flat for x < 5, bumpy beyond: the flat half collapses almost for free, the bumps do not.
  const Mesh input = test::height_field(20, 10, [](double x, double y) { return x < 5 ? 0 : test::bumps(x, y); });
  TriMesh tri = to_trimesh(input);
  LabeledFaces none(kNoPoints, kNoLabels);
  Params params = preset("without_point_cloud");
  params.max_cost = 1e-9;
  const CollapseStats s = collapse_edges(tri, none, {}, params, input.faces.size(), nullptr);
  EXPECT_EQ(s.stop_reason, "max cost");
  EXPECT_GT(s.collapses, 50u);
  EXPECT_LT(s.collapses, input.faces.size() / 2);
}

TEST(Collapse, CancelThrows) {
  const Mesh input = test::height_field(40, 10, test::bumps);
  TriMesh tri = to_trimesh(input);
  LabeledFaces none(kNoPoints, kNoLabels);
  Params params = preset("without_point_cloud");
  params.target_edges = 10;
  Progress progress;
  progress.cancel();
  EXPECT_THROW(collapse_edges(tri, none, {}, params, input.faces.size(), &progress), Cancelled);
}
