// The whole method on generated scenes: semantics help, frames and inputs are respected.
#include <gtest/gtest.h>

#include "semcollapse/errors.hpp"
#include "semcollapse/metrics.hpp"
#include "semcollapse/pipeline.hpp"
#include "synthetic.hpp"

using namespace semcollapse;

namespace {

// Labels split by a circle and a line that cut through the grid's faces.
int scene_label(double x, double y) {
  if ((x - 6) * (x - 6) + (y - 6) * (y - 6) < 4.3) return 6;
  return x + 0.37 * y < 3.3 ? 11 : 2;
}

struct Scene {
  Mesh mesh = test::height_field(24, 10, test::bumps);
  PointCloud cloud = test::sample_cloud(12000, 10, test::bumps, scene_label);
};

Params with_edges(Params p, std::size_t edges) {
  p.target_edges = edges;
  return p;
}

}  // namespace

TEST(Pipeline, SemanticsReduceWrongPointsAgainstGeometricOnly) {
  const Scene s;
  const Result complete = simplify(s.mesh, s.cloud, with_edges(Params{}, 400));
  const Result geometric = simplify(s.mesh, s.cloud, with_edges(preset("without_point_cloud"), 400));
  const Metrics mc = evaluate(s.mesh, s.cloud, complete.mesh);
  const Metrics mg = evaluate(s.mesh, s.cloud, geometric.mesh);
  EXPECT_LT(mc.wrong_point_percent, mg.wrong_point_percent);
  EXPECT_EQ(mc.non_manifold_edges, 0u);
  EXPECT_EQ(mc.degenerate_faces, 0u);
  EXPECT_LE(mc.edges, 400u);
  EXPECT_EQ(complete.mesh.face_labels.size(), complete.mesh.faces.size());
}

TEST(Pipeline, NoisyCloudsMeasureTheGeometricCostFromTheSurface) {
  // Points up to 20 cm off the surface (the grid's spacing is 42 cm) hide the
  // simplification's millimetres from the paper's C_g; their feet on the input
  // surface do not. C_g alone decides here: no label terms.
  const Scene s;
  PointCloud noisy = s.cloud;
  for (std::size_t i = 0; i < noisy.points.size(); ++i) noisy.points[i].z() += 0.2 * std::sin(12.9898 * i);
  Params feet = with_edges(Params{}, 150);
  feet.beta = feet.gamma = 0;
  feet.segmentation_placement = feet.initial_division = false;
  Params literal = feet;
  literal.surface_distances = false;
  const Result measured = simplify(s.mesh, noisy, feet);
  EXPECT_TRUE(measured.stats.surface_distances);
  const Metrics from_feet = evaluate(s.mesh, noisy, measured.mesh);
  const Metrics from_points = evaluate(s.mesh, noisy, simplify(s.mesh, noisy, literal).mesh);
  EXPECT_LT(from_feet.mean_distance, 0.6 * from_points.mean_distance);
}

TEST(Pipeline, CloudsOnTheSurfaceKeepThePapersGeometricCost) {
  // Points on the input's faces (the paper's objects, within float rounding) are
  // their own feet: the default must give the paper's result exactly.
  const Scene s;
  PointCloud on_faces;
  for (const Face& f : s.mesh.faces) {
    const Vec3 c = (s.mesh.vertices[f[0]] + s.mesh.vertices[f[1]] + s.mesh.vertices[f[2]]) / 3;
    on_faces.points.push_back(c);
    on_faces.labels.push_back(scene_label(c.x(), c.y()));
  }
  Params literal = with_edges(Params{}, 300);
  literal.surface_distances = false;
  const Result feet = simplify(s.mesh, on_faces, with_edges(Params{}, 300));
  EXPECT_FALSE(feet.stats.surface_distances);
  EXPECT_LT(feet.stats.cloud_offset, 1e-12);
  EXPECT_EQ(feet.mesh.vertices, simplify(s.mesh, on_faces, literal).mesh.vertices);
  EXPECT_EQ(feet.mesh.faces.size(), simplify(s.mesh, on_faces, literal).mesh.faces.size());
}

TEST(Pipeline, LargeOffsetsChangeNothing) {
  const Scene s;
  Scene far = s;
  const Vec3 offset(650000.25, 6860000.5, 120);
  translate(far.mesh.vertices, offset);
  translate(far.cloud.points, offset);

  // Geometry only: the same collapses, the same vertices to well below a micrometre.
  const Params geometric = with_edges(preset("without_point_cloud"), 300);
  const Result a = simplify(s.mesh, s.cloud, geometric);
  const Result b = simplify(far.mesh, far.cloud, geometric);
  ASSERT_EQ(a.mesh.faces, b.mesh.faces);
  for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i)
    EXPECT_LT((b.mesh.vertices[i] - offset - a.mesh.vertices[i]).norm(), 1e-7);

  // The complete method's SVM stops at a solver tolerance and its greedy order
  // follows the last bits of near-equal costs: the runs may differ, not in quality.
  const Params complete = with_edges(Params{}, 300);
  const Metrics mc = evaluate(s.mesh, s.cloud, simplify(s.mesh, s.cloud, complete).mesh);
  const Metrics mf = evaluate(far.mesh, far.cloud, simplify(far.mesh, far.cloud, complete).mesh);
  EXPECT_NEAR(double(mf.edges), double(mc.edges), 2);
  EXPECT_NEAR(mf.mean_distance, mc.mean_distance, 0.3 * mc.mean_distance);
  EXPECT_NEAR(mf.wrong_point_percent, mc.wrong_point_percent, 0.5);
}

TEST(Pipeline, InstancesBecomeFaceInstances) {
  Scene s;
  for (std::size_t i = 0; i < s.cloud.points.size(); ++i)
    s.cloud.instances.push_back(s.cloud.labels[i] == 6 ? 17 : 0);
  const Result r = simplify(s.mesh, s.cloud, with_edges(Params{}, 400));
  ASSERT_EQ(r.mesh.face_instances.size(), r.mesh.faces.size());
  int with_instance = 0;
  for (std::size_t f = 0; f < r.mesh.faces.size(); ++f)
    if (r.mesh.face_instances[f] == 17) {
      ++with_instance;
      EXPECT_EQ(r.mesh.face_labels[f], 6);
    }
  EXPECT_GT(with_instance, 0);
}

/// simplify() refuses the input with an InputError whose message contains `fragment`.
void expect_refused(const Mesh& mesh, const PointCloud& cloud, const Params& params, const std::string& fragment) {
  try {
    simplify(mesh, cloud, params);
    ADD_FAILURE() << "accepted; expected an error naming '" << fragment << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Pipeline, RejectsBadInputNamingTheProblem) {
  const Scene s;
  const Params p = with_edges(Params{}, 100);
  expect_refused(Mesh{}, s.cloud, p, "empty");

  Scene nan = s;
  nan.mesh.vertices[3].x() = std::nan("");
  expect_refused(nan.mesh, nan.cloud, p, "vertex 3");

  Scene away = s;
  translate(away.cloud.points, Vec3(1000, 0, 0));
  expect_refused(away.mesh, away.cloud, p, "overlap");

  Scene fin = s;  // a fin: a third face on an interior edge
  fin.mesh.vertices.push_back({0.2, 0.2, 5});
  fin.mesh.faces.push_back({fin.mesh.faces[0][0], fin.mesh.faces[0][1], int(fin.mesh.vertices.size()) - 1});
  Params strict = p;  // repair (on by default) splits the fin off: tests/python/test_repair.py
  strict.repair = false;
  expect_refused(fin.mesh, fin.cloud, strict, "manifold");
  const Result repaired = simplify(fin.mesh, fin.cloud, with_edges(p, 400));
  EXPECT_EQ(repaired.stats.repaired, "flipped 1 face");  // on a border edge: two faces against each other

  Scene short_labels = s;
  short_labels.cloud.labels.pop_back();
  expect_refused(short_labels.mesh, short_labels.cloud, p, "labels");

  expect_refused(s.mesh, s.cloud, Params{}, "stopping criterion");
}

TEST(Pipeline, CancelledRunLeavesNoStateBehind) {
  // A run after a cancelled one, with other threads in between, is the run it would have been.
  const Scene s;
  Params few_threads = with_edges(preset("without_point_cloud"), 300);
  few_threads.threads = 1;
  const Result before = simplify(s.mesh, s.cloud, with_edges(preset("without_point_cloud"), 300));
  Progress progress;
  progress.cancel();
  EXPECT_THROW(simplify(s.mesh, s.cloud, few_threads, &progress), Cancelled);
  const Result after = simplify(s.mesh, s.cloud, with_edges(preset("without_point_cloud"), 300));
  EXPECT_EQ(after.mesh.faces, before.mesh.faces);
  EXPECT_EQ(after.mesh.vertices, before.mesh.vertices);
}

TEST(Pipeline, ProgressEndsDone) {
  const Scene s;
  Progress progress;
  simplify(s.mesh, s.cloud, with_edges(Params{}, 600), &progress);
  EXPECT_EQ(progress.phase(), Phase::Done);
  EXPECT_EQ(progress.fraction(), 1.0);
}
