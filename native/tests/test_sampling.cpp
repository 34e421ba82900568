// sample_faces (semcollapse/surface.hpp, cloud/sampling.hpp): a labeled Poisson-disk cloud
// on a labeled mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cloud/sampling.hpp"
#include "mesh/geometry.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/io.hpp"
#include "semcollapse/surface.hpp"

using namespace semcollapse;

namespace {

constexpr double kX0 = 870123.37, kY0 = 6612345.81;

/// A 20 x 20 square at Lambert-93 coordinates in 2 x 2 quads (200 faces), tilted (z = 0.1 x):
/// label 2 left of x = 10, 6 right of it; instance: the quad's number.
Mesh squares() {
  Mesh mesh;
  for (int j = 0; j <= 10; ++j)
    for (int i = 0; i <= 10; ++i) mesh.vertices.emplace_back(kX0 + 2 * i, kY0 + 2 * j, 30 + 0.2 * i);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      const int a = j * 11 + i, b = a + 1, c = a + 12, d = a + 11;
      for (const Face& f : {Face{a, b, c}, Face{a, c, d}}) {
        mesh.faces.push_back(f);
        mesh.face_labels.push_back(i < 5 ? 2 : 6);
        mesh.face_instances.push_back(10 * j + i);
      }
    }
  return mesh;
}

/// The smallest distance between two points (sweep along x).
double min_distance(std::vector<Vec3> points) {
  std::sort(points.begin(), points.end(), [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); });
  double best = INFINITY;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size() && points[j].x() - points[i].x() < best; ++j)
      best = std::min(best, (points[j] - points[i]).norm());
  return best;
}

}  // namespace

TEST(SampleFaces, CountFollowsTheDensity) {
  const Mesh mesh = squares();
  const double area = 20 * 20 * std::sqrt(1.01);
  for (double density : {4.0, 25.0}) {
    const PointCloud cloud = sample_faces(mesh, {density, 1});
    EXPECT_NEAR(cloud.points.size(), density * area, 0.05 * density * area) << density;
  }
  // The default: 40 points per face on average.
  const PointCloud cloud = sample_faces(mesh);
  EXPECT_NEAR(cloud.points.size(), 40.0 * 200, 0.05 * 40 * 200);
  EXPECT_NEAR(resolve_density(0, face_areas(mesh, Vec3(kX0, kY0, 0))), 40 / (area / 200), 1e-9);
}

TEST(SampleFaces, NoTwoSamplesCloserThanThePoissonRadius) {
  const PointCloud cloud = sample_faces(squares(), {25, 7});
  EXPECT_GE(min_distance(cloud.points), poisson_radius(25) * (1 - 1e-9));
}

TEST(SampleFaces, PointsLieOnTheirFacesAndCarryTheirLabels) {
  const PointCloud cloud = sample_faces(squares(), {10, 3});
  EXPECT_EQ(cloud.label_property, "label");
  EXPECT_EQ(cloud.instance_property, "instance");
  ASSERT_EQ(cloud.instances.size(), cloud.points.size());
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    const Vec3 p = cloud.points[k] - Vec3(kX0, kY0, 30);
    ASSERT_TRUE(p.x() >= 0 && p.x() <= 20 && p.y() >= 0 && p.y() <= 20) << p.transpose();
    EXPECT_NEAR(p.z(), 0.1 * p.x(), 1e-6);  // on the surface, national-grid coordinates and all
    EXPECT_EQ(cloud.labels[k], p.x() < 10 ? 2 : 6);
    EXPECT_EQ(cloud.instances[k], 10 * std::min(9, int(p.y() / 2)) + std::min(9, int(p.x() / 2)));
  }
}

TEST(SampleFaces, SameSeedSamePoints) {
  const Mesh mesh = squares();
  const PointCloud a = sample_faces(mesh, {10, 5}), b = sample_faces(mesh, {10, 5}), c = sample_faces(mesh, {10, 6});
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_NE(a.points, c.points);
}

TEST(SampleFaces, WithoutInstancesNone) {
  Mesh mesh = squares();
  mesh.face_instances.clear();
  const PointCloud cloud = sample_faces(mesh, {2, 1});
  EXPECT_TRUE(cloud.instances.empty());
  EXPECT_TRUE(cloud.instance_property.empty());
}

TEST(SampleFaces, RefusesBadInput) {
  Mesh unlabeled = squares();
  unlabeled.face_labels.clear();
  EXPECT_THROW(sample_faces(unlabeled), InputError);
  for (double density : {-1.0, double(NAN), double(INFINITY), 1e9})
    EXPECT_THROW(sample_faces(squares(), {density, 1}), InputError) << density;
  Mesh flat = squares();
  for (Vec3& v : flat.vertices) v.y() = kY0;  // every face degenerate
  EXPECT_THROW(sample_faces(flat), InputError);
}

TEST(SampleFaces, CandidatesFollowTheAreas) {
  const std::vector<std::uint64_t> first = candidates_per_face({1, 0, 3, 0}, 400, 0.5);
  EXPECT_EQ(first, (std::vector<std::uint64_t>{0, 100, 100, 400, 400}));
}

// ------------------------------------------------------------------ real data

TEST(SampleFacesDatasets, SumCrop) {
  const auto file = std::filesystem::path(__FILE__).parent_path() / "../../../shared/datasets/real/sum_crop/tiny_test_c.ply";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "dataset not found: " << file;
  const Mesh mesh = read_mesh(file.string());
  ASSERT_EQ(mesh.face_labels.size(), 1973u);
  const PointCloud cloud = sample_faces(mesh);
  EXPECT_NEAR(cloud.points.size(), 40.0 * 1973, 0.1 * 40 * 1973);
  // Every label of the mesh is in the cloud, in about its share of the area.
  for (int label : {1, 2, 3}) EXPECT_GT(std::count(cloud.labels.begin(), cloud.labels.end(), label), 1000) << label;
}
