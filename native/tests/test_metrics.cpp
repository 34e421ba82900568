#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "mesh/association.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/io.hpp"
#include "labels/final_labels.hpp"
#include "semcollapse/metrics.hpp"

using namespace semcollapse;

namespace {

/// nx x ny unit quads at height z from the origin, two triangles each: quad (i, j)
/// holds faces 2(j nx + i) and 2(j nx + i) + 1, split along its (i, j)-(i+1, j+1) diagonal.
Mesh grid(int nx, int ny, double z, int label = 1) {
  Mesh mesh;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) mesh.vertices.emplace_back(i, j, z);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int v = j * (nx + 1) + i, w = v + nx + 1;
      mesh.faces.push_back({v, v + 1, w + 1});
      mesh.faces.push_back({v, w + 1, w});
    }
  mesh.face_labels.assign(mesh.faces.size(), label);
  return mesh;
}

PointCloud cloud_of(std::vector<Vec3> points, std::vector<int> labels) {
  PointCloud cloud;
  cloud.points = std::move(points);
  cloud.labels = std::move(labels);
  return cloud;
}

Vec3 centroid(const Mesh& mesh, int f) {
  const Face& t = mesh.faces[f];
  return (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3;
}

}  // namespace

TEST(Metrics, IdenticalMeshesHaveNoError) {
  Mesh mesh = grid(4, 3, 0);
  for (Vec3& v : mesh.vertices) v.z() = 0.1 * std::sin(3 * v.x()) * v.y();
  const PointCloud cloud = cloud_of({centroid(mesh, 0), centroid(mesh, 7)}, {1, 1});
  const Metrics m = evaluate(mesh, cloud, mesh);
  EXPECT_EQ(m.mean_original_to_result, 0);
  EXPECT_EQ(m.max_original_to_result, 0);
  EXPECT_NEAR(m.max_result_to_original, 0, 1e-12);
  EXPECT_NEAR(m.max_distance, 0, 1e-12);
  EXPECT_EQ(m.wrong_point_percent, 0);
  EXPECT_EQ(m.contour_length, 0);
  EXPECT_EQ(m.vertices, 20u);
  EXPECT_EQ(m.edges, 12u * 3 + 4 + 3);
  EXPECT_EQ(m.faces, 24u);
  EXPECT_EQ(m.unknown_faces + m.non_manifold_edges + m.degenerate_faces, 0u);
}

TEST(Metrics, OffsetSquareIsHalfAwayBothWays) {
  const Mesh original = grid(1, 1, 0), result = grid(1, 1, 0.5);
  const Metrics m = evaluate(original, cloud_of({{0.5, 0.5, 0}}, {1}), result);
  EXPECT_DOUBLE_EQ(m.mean_original_to_result, 0.5);
  EXPECT_DOUBLE_EQ(m.max_original_to_result, 0.5);
  EXPECT_NEAR(m.mean_result_to_original, 0.5, 1e-12);
  EXPECT_NEAR(m.max_result_to_original, 0.5, 1e-12);
  EXPECT_NEAR(m.mean_distance, 0.5, 1e-12);
  EXPECT_NEAR(m.max_distance, 0.5, 1e-12);
}

TEST(Metrics, SamplesAreAreaUniform) {
  // Above a large plane: a 3 x 3 square at height 1 and a unit square at height 3.
  const Mesh plane = grid(1, 1, 0);
  Mesh original = plane;
  for (Vec3& v : original.vertices) v = 20 * v - Vec3(5, 5, 0);
  Mesh result = grid(1, 1, 1);
  for (Vec3& v : result.vertices) v.head<2>() *= 3;
  const Mesh high = grid(1, 1, 3);
  for (const Face& f : high.faces) result.faces.push_back({f[0] + 4, f[1] + 4, f[2] + 4});
  for (const Vec3& v : high.vertices) result.vertices.push_back(v + Vec3(5, 0, 0));
  result.face_labels.assign(4, 1);
  MetricsOptions options;
  options.samples = 20000;
  const Metrics m = evaluate(original, cloud_of({{1, 1, 1}}, {1}), result, options);
  EXPECT_NEAR(m.mean_result_to_original, (9 * 1 + 1 * 3) / 10.0, 0.02);  // standard error 0.004
  EXPECT_NEAR(m.max_result_to_original, 3, 1e-12);

  // Within a triangle: the distance to the plane z = x is x / sqrt 2, whose mean is 1 / (3 sqrt 2).
  Mesh tilted = plane;
  for (Vec3& v : tilted.vertices) {
    v = 20 * v - Vec3(10, 10, 0);
    v.z() = v.x();
  }
  Mesh triangle;
  triangle.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  triangle.faces = {{0, 1, 2}};
  triangle.face_labels = {1};
  const Metrics t = evaluate(tilted, cloud_of({{0, 0, 0}}, {1}), triangle, options);
  EXPECT_NEAR(t.mean_result_to_original, 1 / (3 * std::sqrt(2.0)), 0.005);  // standard error 0.0012

  // The same seed draws the same samples.
  EXPECT_EQ(evaluate(tilted, cloud_of({{0, 0, 0}}, {1}), triangle, options).mean_result_to_original,
            t.mean_result_to_original);
  options.seed = 2;
  EXPECT_NE(evaluate(tilted, cloud_of({{0, 0, 0}}, {1}), triangle, options).mean_result_to_original,
            t.mean_result_to_original);
}

TEST(Metrics, ContourOfTwoLabelStrip) {
  // Three quads; the label changes inside the middle one: across its diagonal (sqrt 2) and
  // the two vertical edges on either side of it (1 each). Boundary edges never count.
  Mesh result = grid(3, 1, 0);
  result.face_labels = {1, 1, 1, 2, 2, 2};
  const Metrics m = evaluate(result, cloud_of({centroid(result, 0)}, {1}), result);
  EXPECT_NEAR(m.contour_length, 2 + std::sqrt(2.0), 1e-12);
}

TEST(Metrics, WrongPointsCounted) {
  Mesh result = grid(2, 1, 0);
  result.face_labels = {1, 1, 2, -1};
  std::vector<Vec3> points;
  for (int f = 0; f < 4; ++f) points.push_back(centroid(result, f) + Vec3(0, 0, 0.1));
  // Right, wrong, right, and on an unknown face: wrong whatever its label.
  const Metrics m = evaluate(result, cloud_of(points, {1, 2, 2, 2}), result);
  EXPECT_DOUBLE_EQ(m.wrong_point_percent, 50);
  EXPECT_EQ(m.unknown_faces, 1u);
}

TEST(Metrics, NonManifoldEdgesAndDegenerateFacesCounted) {
  Mesh result;
  result.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1},
                     {2, 2, 2}, {3, 2, 2}, {4, 4, 4}, {5, 5, 5}, {6, 6, 6}};
  // Three faces on edge 0-1, one repeating a vertex, one with collinear corners.
  result.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {5, 5, 6}, {7, 8, 9}};
  result.face_labels.assign(5, 1);
  const Metrics m = evaluate(result, cloud_of({{0, 0, 0}}, {1}), result);
  EXPECT_EQ(m.non_manifold_edges, 1u);
  EXPECT_EQ(m.degenerate_faces, 2u);
  EXPECT_EQ(m.vertices, 10u);
  EXPECT_EQ(m.edges, 11u);
  EXPECT_EQ(count_edges(result), 11u);
  EXPECT_EQ(m.faces, 5u);
}

TEST(Metrics, RejectsUnlabeledResult) {
  Mesh result = grid(1, 1, 0);
  result.face_labels.clear();
  EXPECT_THROW(evaluate(result, cloud_of({{0, 0, 0}}, {1}), result), InputError);
}

// ------------------------------------------------------------ real datasets

namespace {

/// The shared datasets beside the repository (../shared/datasets), when present.
std::filesystem::path dataset(const std::string& name) {
  return std::filesystem::path(__FILE__).parent_path() / "../../../shared/datasets" / name;
}

/// Labels the unsimplified mesh from the cloud and measures it against itself: the
/// dataset README gives the wrong-point share of this majority-vote labeling.
/// (How long association and evaluation take is the benchmarks' business, not a test's.)
void expect_majority_labeled(const std::string& model, double wrong_percent) {
  const Mesh original = read_mesh(dataset(model + "_mesh.ply").string());
  const PointCloud cloud = read_points(dataset(model + "_pc_labeled.ply").string());
  const TriangleIndex index(original.vertices, original.faces);
  const std::vector<int> point_face = associate(index, cloud.points);
  Mesh labeled = original;
  labeled.face_labels = label_faces(original, point_face, cloud.labels, {});
  const Metrics m = evaluate(original, cloud, labeled);
  EXPECT_NEAR(m.mean_distance, 0, 1e-9);
  EXPECT_NEAR(m.wrong_point_percent, wrong_percent, 0.005 * std::max(1.0, wrong_percent));
}

}  // namespace

TEST(MetricsDatasets, UnsimplifiedBunnyLabeledByMajority) {
  if (!std::filesystem::exists(dataset("bunny_mesh.ply"))) GTEST_SKIP() << "datasets not found";
  expect_majority_labeled("bunny", 0.050);
}

TEST(MetricsDatasets, UnsimplifiedFandiskLabeledByMajority) {
  if (!std::filesystem::exists(dataset("fandisk_mesh.ply"))) GTEST_SKIP() << "datasets not found";
  expect_majority_labeled("fandisk", 0.90);
}
