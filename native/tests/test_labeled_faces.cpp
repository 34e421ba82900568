// The per-face semantic state the collapse loop keeps up to date, against the
// state computed from scratch on the mesh it leads to.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "mesh/association.hpp"
#include "collapse/loop.hpp"
#include "mesh/geometry.hpp"
#include "labels/face_state.hpp"
#include "collapse/point_costs.hpp"
#include "semcollapse/io.hpp"
#include "semcollapse/metrics.hpp"
#include "synthetic.hpp"

using namespace semcollapse;

namespace {

std::array<Vec3, 3> corners(const TriMesh& m, OpenMesh::FaceHandle f) {
  std::array<Vec3, 3> c;
  int k = 0;
  for (auto v : m.fv_range(f)) c[k++] = to_eigen(m.point(v));
  return c;
}

/// What holds after any number of collapses: every point in one live face, at
/// the distance kept for it (to rounding), its face's label and mislabeled count
/// exactly those of the rule on the face's points.
void expect_exact_state(const TriMesh& m, const LabeledFaces& labeled) {
  std::vector<int> seen(labeled.cloud().size(), 0);
  for (auto f : m.faces()) {
    if (m.status(f).deleted()) continue;
    const auto [a, b, c] = corners(m, f);
    std::vector<int> values;
    for (int p : labeled.points(f)) {
      ++seen[p];
      const double d = point_triangle_sq_distance(labeled.cloud()[p], a, b, c);
      EXPECT_NEAR(labeled.sq_distance(p), d, 1e-9 * d + 1e-18) << "point " << p;  // corners in another order
      values.push_back(labeled.values()[p]);
    }
    if (!values.empty())
      EXPECT_EQ(labeled.label(f), labeled.rule().label(values.data(), values.size(), a, b, c));
  }
  for (std::size_t p = 0; p < seen.size(); ++p) ASSERT_EQ(seen[p], 1) << "point " << p;
}

struct CollapseRun {
  TriMesh tri;
  std::vector<Vec3> points;
  std::vector<int> labels;
  LabeledFaces labeled{points, labels};
  CollapseStats stats;

  CollapseRun(const Mesh& mesh, const PointCloud& cloud, std::size_t collapses) : tri(to_trimesh(mesh)) {
    points = cloud.points;
    labels = cloud.labels;
    labeled.assign(associate(TriangleIndex(mesh.vertices, mesh.faces), points));
    Params params;
    params.target_edges = count_edges(mesh) - 3 * collapses;  // an interior collapse removes 3 edges
    stats = collapse_edges(tri, labeled, std::vector<char>(points.size(), 1), params, mesh.faces.size(), nullptr);
  }
};

}  // namespace

TEST(LabeledFaces, CollapsesWithPointsKeepTheStateExact) {
  const Mesh mesh = test::height_field(24, 10, test::bumps);
  const PointCloud cloud =
      test::sample_cloud(12000, 10, test::bumps, [](double x, double y) { return x + 0.37 * y < 4.3 ? 11 : 2; });
  const CollapseRun run(mesh, cloud, 400);
  EXPECT_GE(run.stats.collapses, 400u);  // a border collapse removes 2 edges only
  EXPECT_GT(run.stats.svm_fits, 0u);  // the label planes took part
  expect_exact_state(run.tri, run.labeled);
}

TEST(LabeledFaces, CollapsesOfStarsCostedOnASampleStillMoveEveryPoint) {
  // 60,000 points on 32 faces: the stars hold more than CostedPoints::kMax points, their
  // candidates are costed on a sample, and the collapse applied still takes every point.
  const Mesh mesh = test::height_field(4, 4, test::bumps);
  const PointCloud cloud =
      test::sample_cloud(60000, 4, test::bumps, [](double x, double y) { return x + 0.37 * y < 2.3 ? 11 : 2; });
  const CollapseRun run(mesh, cloud, 10);
  EXPECT_GE(run.stats.collapses, 10u);
  EXPECT_GT(run.stats.largest_star_points, CostedPoints::kMax);
  EXPECT_GT(run.stats.thinned_stars, 0u);
  expect_exact_state(run.tri, run.labeled);
}

TEST(LabeledFaces, KeptStateMatchesAFreshAssociationOnARealScene) {
  const std::filesystem::path data = std::filesystem::path(__FILE__).parent_path() / "../../examples/data";
  if (!std::filesystem::exists(data / "city_mesh.ply")) GTEST_SKIP() << "no bundled example at " << data;
  Mesh mesh = read_mesh((data / "city_mesh.ply").string());
  PointCloud cloud = read_points((data / "city_points.ply").string());
  const Vec3 origin = bounding_box(mesh.vertices).centre();  // the pipeline's local frame
  translate(mesh.vertices, -origin);
  translate(cloud.points, -origin);
  const CollapseRun run(mesh, cloud, 1500);
  ASSERT_GE(run.stats.collapses, 1500u);
  expect_exact_state(run.tri, run.labeled);

  // From scratch: every point to its nearest face of the result, every face labeled.
  std::vector<int> face_map;
  const Mesh now = to_mesh(run.tri, &face_map);
  const std::vector<int> fresh = associate(TriangleIndex(now.vertices, now.faces), run.points);
  std::vector<int> kept_face(run.points.size(), -1);
  for (std::size_t f = 0; f < face_map.size(); ++f)
    for (int p : run.labeled.points(OpenMesh::FaceHandle(face_map[f]))) kept_face[p] = static_cast<int>(f);
  std::size_t same_face = 0, same_distance = 0;
  for (std::size_t p = 0; p < fresh.size(); ++p) {
    same_face += fresh[p] == kept_face[p];
    const Face& t = now.faces[fresh[p]];
    const double d = point_triangle_sq_distance(run.points[p], now.vertices[t[0]], now.vertices[t[1]], now.vertices[t[2]]);
    same_distance += std::abs(d - run.labeled.sq_distance(p)) <= 1e-9 * d + 1e-18;
  }
  TriMesh scratch_tri = to_trimesh(now);
  LabeledFaces scratch(run.points, run.labels);
  scratch.assign(fresh);
  scratch.label_all(scratch_tri, Params{});
  std::size_t same_label = 0;
  for (std::size_t f = 0; f < face_map.size(); ++f)
    same_label += scratch.label(OpenMesh::FaceHandle(static_cast<int>(f))) ==
                  run.labeled.label(OpenMesh::FaceHandle(face_map[f]));
  const double points_kept = double(same_face) / fresh.size(), labels_kept = double(same_label) / face_map.size();
  std::cout << "kept == fresh: " << 100 * points_kept << "% of points in the same face, "
            << 100.0 * same_distance / fresh.size() << "% at the same distance, " << 100 * labels_kept
            << "% of faces with the same label\n";
  // A collapse moves only its star's points; a point beside the star may since
  // be nearer to one of its new faces: the kept state lags, it does not drift.
  EXPECT_GE(same_distance, fresh.size() - fresh.size() / 100);
  EXPECT_GE(labels_kept, 0.99);
}
