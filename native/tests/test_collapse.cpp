// Legality and counts of the edge-collapse loop, on generated height fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <utility>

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

namespace {

/// (vertex, group) where the vertex neighbours two vertices of the weld group: the weld would make
/// its two edges to them one.
std::set<std::pair<int, int>> crowded_by_weld(const TriMesh& mesh, const std::vector<int>& group) {
  std::set<std::pair<int, int>> crowded;
  for (auto w : mesh.vertices()) {
    if (mesh.status(w).deleted()) continue;
    std::set<int> seen;
    for (auto a : mesh.vv_range(w))
      if (group[a.idx()] >= 0 && !seen.insert(group[a.idx()]).second) crowded.insert({w.idx(), group[a.idx()]});
  }
  return crowded;
}

std::set<std::pair<int, int>> locked_pairs(const TriMesh& mesh, const std::vector<char>& locked) {
  std::set<std::pair<int, int>> pairs;
  for (auto e : mesh.edges()) {
    if (mesh.status(e).deleted()) continue;
    const auto h = mesh.halfedge_handle(e, 0);
    const int a = mesh.from_vertex_handle(h).idx(), b = mesh.to_vertex_handle(h).idx();
    if (locked[a] && locked[b]) pairs.insert(std::minmax(a, b));
  }
  return pairs;
}

}  // namespace

TEST(Collapse, KeepsTheWeldApart) {
  // Two columns of locked vertices (i = 10 and i = 20): no new edge may join two of them. They are
  // also welded in pairs after the run, as a repair's copies (one weld group per row, apart and
  // without a common neighbour): no vertex may come to neighbour both of a pair, which the weld
  // would make one edge.
  const int n = 30;
  const Mesh input = test::height_field(n, 10, test::bumps);
  TriMesh tri = to_trimesh(input);
  std::vector<char> locked(input.vertices.size(), 0);
  std::vector<int> group(input.vertices.size(), -1);
  for (int v = 0; v < static_cast<int>(input.vertices.size()); ++v) {
    const int i = v % (n + 1), j = v / (n + 1);
    locked[v] = i == 10 || i == 20;
    if (locked[v]) group[v] = j;
  }
  const auto pairs_before = locked_pairs(tri, locked);
  ASSERT_TRUE(crowded_by_weld(tri, group).empty());
  LabeledFaces none(kNoPoints, kNoLabels);
  Params params = preset("without_point_cloud");
  params.target_ratio = 0.1;
  const CollapseStats stats = collapse_edges(tri, none, {}, params, input.faces.size(), nullptr, locked, group);
  EXPECT_GT(stats.collapses, 500u);
  const auto pairs_after = locked_pairs(tri, locked);
  EXPECT_TRUE(std::includes(pairs_before.begin(), pairs_before.end(), pairs_after.begin(), pairs_after.end()));
  EXPECT_TRUE(crowded_by_weld(tri, group).empty());
}
