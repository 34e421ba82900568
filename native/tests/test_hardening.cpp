// Inputs an attacker or a careless user could give: each test reproduces a failure
// once seen (a crash, a silent corruption, an unclear or late error) on a small case.
#include <algorithm>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <omp.h>

#include "mesh/association.hpp"
#include "planes/direct_search.hpp"
#include "mesh/trimesh.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/io.hpp"
#include "semcollapse/metrics.hpp"
#include "semcollapse/pipeline.hpp"
#include "synthetic.hpp"

using namespace semcollapse;
namespace fs = std::filesystem;

namespace {

/// `run` throws an InputError whose message contains `expected`.
void expect_error(const std::function<void()>& run, const std::string& expected) {
  try {
    run();
    ADD_FAILURE() << "no InputError (expected: " << expected << ")";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
  }
}

int two_labels(double x, double y) { return x + 0.3 * y < 5 ? 1 : 2; }

struct Scene {
  Mesh mesh = test::height_field(8, 10, test::bumps);
  PointCloud cloud = test::sample_cloud(3000, 10, test::bumps, two_labels);
};

Params quick() {
  Params p;
  p.target_edges = 60;
  p.threads = 1;
  return p;
}

/// A fresh directory per test, removed afterwards.
class HardeningFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("semcollapse_hardening_" + std::string(test->name()) + "_" +
                                             std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(path(name), std::ios::binary) << content;
    return path(name);
  }
  std::size_t entries() const { return std::distance(fs::directory_iterator(dir_), fs::directory_iterator()); }
  fs::path dir_;
};

Mesh square() {
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  mesh.faces = {{0, 1, 2}, {0, 2, 3}};
  mesh.face_labels = {1, 2};
  return mesh;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace

// ---- 1, 2: magnitudes ----

TEST(Hardening, NearestFaceIsFoundWhateverTheDistance) {
  const Mesh mesh = square();
  const TriangleIndex index(mesh.vertices, mesh.faces);
  for (const double far : {1e154, 1e200, 1.7e308, -1.7e308}) {
    const TriangleIndex::Hit hit = index.nearest(Vec3(far, 0.5, 0));
    EXPECT_EQ(hit.face, 0) << far;  // every distance overflows: the smallest index
  }
}

TEST(Hardening, FarPointsAreRefusedNamingThePoint) {
  Scene s;
  s.cloud.points[17].x() = 1e154;
  expect_error([&] { simplify(s.mesh, s.cloud, quick()); }, "point 17 has a coordinate beyond 1e+15");
  Mesh labeled = s.mesh;
  labeled.face_labels.assign(labeled.faces.size(), 1);
  expect_error([&] { evaluate(s.mesh, s.cloud, labeled); }, "point 17 has a coordinate beyond");
}

TEST(Hardening, HugeMeshVerticesAreRefusedUpFront) {
  Scene s;
  s.mesh.vertices[3].z() = 1e308;
  expect_error([&] { simplify(s.mesh, s.cloud, quick()); }, "mesh vertex 3 has a coordinate beyond");
}

TEST_F(HardeningFiles, NonFiniteCoordinatesAreNeverWritten) {
  Mesh mesh = square();
  mesh.vertices[2].y() = NAN;
  expect_error([&] { write_mesh(path("nan.ply"), mesh, ClassTable()); }, "vertex 2 has a coordinate that is NaN");
  mesh.vertices[2].y() = 1e300;  // finite, but infinite once stored as a float
  expect_error([&] { write_mesh(path("float.ply"), mesh, ClassTable()); }, "infinite as a float");
  mesh.double_precision = true;
  write_mesh(path("double.ply"), mesh, ClassTable());
  EXPECT_EQ(read_mesh(path("double.ply")).vertices[2].y(), 1e300);
  EXPECT_EQ(entries(), 1u);
}

// ---- 3, 11: what the writer creates ----

TEST_F(HardeningFiles, SymbolicLinksAreFollowed) {
  const std::string target = write("target.ply", "old");
  fs::create_symlink("target.ply", path("link.ply"));
  write_mesh(path("link.ply"), square(), ClassTable());
  EXPECT_TRUE(fs::is_symlink(path("link.ply")));
  EXPECT_EQ(read_mesh(target).faces.size(), 2u);
  EXPECT_EQ(entries(), 2u);

  fs::create_symlink("missing.ply", path("dangling.ply"));
  expect_error([&] { write_mesh(path("dangling.ply"), square(), ClassTable()); }, "symbolic link to nothing");
  EXPECT_TRUE(fs::is_symlink(path("dangling.ply")));
}

TEST_F(HardeningFiles, FifosAreWrittenThroughNotReplaced) {
  const std::string fifo = path("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const int reader = open(fifo.c_str(), O_RDONLY | O_NONBLOCK);  // a reader, so that the writer's open returns
  ASSERT_GE(reader, 0);
  write_mesh(fifo, square(), ClassTable());
  EXPECT_TRUE(fs::is_fifo(fifo));
  char bytes[4] = {};
  EXPECT_EQ(read(reader, bytes, 4), 4);
  EXPECT_EQ(std::string(bytes, 4), "ply\n");
  close(reader);
  EXPECT_EQ(entries(), 1u);
}

TEST_F(HardeningFiles, OtherSpecialFilesAreNotReplaced) {
  const std::string socket_path = path("socket");
  const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(socket_path.size(), sizeof address.sun_path);
  std::snprintf(address.sun_path, sizeof address.sun_path, "%s", socket_path.c_str());
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  expect_error([&] { write_mesh(socket_path, square(), ClassTable()); }, "not a regular file");
  EXPECT_TRUE(fs::is_socket(socket_path));
  close(fd);
}

TEST_F(HardeningFiles, AnyValidNameCanBeWritten) {
  const std::string longest(255, 'm');  // the temporary's name must not be derived from it
  write_mesh(path(longest), square(), ClassTable());
  EXPECT_EQ(read_mesh(path(longest)).faces.size(), 2u);
  EXPECT_EQ(entries(), 1u);
  expect_error([&] { check_output(path(longest + "m")); }, "file name is longer than the 255 bytes");
  check_output(path(longest));
}

TEST_F(HardeningFiles, CancelledWriteLeavesThePreviousFile) {
  const std::string file = write("out.ply", "previous");
  Progress progress;
  progress.cancel();
  EXPECT_THROW(write_mesh(file, square(), ClassTable(), true, &progress), Cancelled);
  EXPECT_EQ(slurp(file), "previous");
  EXPECT_EQ(entries(), 1u);
}

// ---- 4: labels a file can hold ----

TEST(Hardening, AnyIntegerIsALabel) {
  // INT_MIN once was the collapse's marker of a face without a label: the same scene
  // with -5 in its place must give the same mesh.
  const Scene s;
  PointCloud marker = s.cloud, plain = s.cloud;
  for (int& l : marker.labels) l = l == 1 ? INT_MIN : INT_MAX;
  for (int& l : plain.labels) l = l == 1 ? -5 : 7;
  const Result a = simplify(s.mesh, marker, quick());
  const Result b = simplify(s.mesh, plain, quick());
  ASSERT_EQ(a.mesh.faces, b.mesh.faces);
  for (std::size_t f = 0; f < a.mesh.faces.size(); ++f)
    EXPECT_EQ(a.mesh.face_labels[f] == INT_MIN ? -5 : a.mesh.face_labels[f] == INT_MAX ? 7 : a.mesh.face_labels[f],
              b.mesh.face_labels[f]);
  EXPECT_EQ(evaluate(s.mesh, marker, a.mesh).wrong_point_percent,
            evaluate(s.mesh, plain, b.mesh).wrong_point_percent);
}

TEST(Hardening, UnlabeledPointsShapeTheMeshButAreNotScored) {
  // A second cloud over the same surface whose points carry the unknown label, -1: as CGAL's
  // b9 training file, where no one classified them.
  Scene s;
  PointCloud mixed = s.cloud;
  const PointCloud unlabeled = test::sample_cloud(3000, 10, test::bumps, [](double, double) { return -1; }, 11);
  mixed.points.insert(mixed.points.end(), unlabeled.points.begin(), unlabeled.points.end());
  mixed.labels.insert(mixed.labels.end(), unlabeled.labels.begin(), unlabeled.labels.end());
  Params lidar = preset("lidar");  // no label planes: quick, and C_s alone steers the labels
  lidar.target_edges = 60;
  lidar.threads = 1;
  const Result with = simplify(s.mesh, mixed, lidar);
  const Result without = simplify(s.mesh, s.cloud, lidar);
  EXPECT_NE(with.mesh.vertices, without.mesh.vertices);  // they weigh in C_g
  // ... and in no C_s: counted as mislabeled before a collapse and not after, they made every
  // collapse look as if it mended labels (b9: 3.7 times geometry-only's mean distance).
  EXPECT_LT(evaluate(s.mesh, s.cloud, with.mesh).mean_distance,
            1.3 * evaluate(s.mesh, s.cloud, without.mesh).mean_distance);
  for (int label : with.mesh.face_labels) EXPECT_TRUE(label == 1 || label == 2) << label;  // no vote
  const Metrics scored = evaluate(s.mesh, mixed, with.mesh), labeled_only = evaluate(s.mesh, s.cloud, with.mesh);
  EXPECT_EQ(scored.wrong_point_percent, labeled_only.wrong_point_percent);
  EXPECT_EQ(scored.on_surface_wrong_point_percent, labeled_only.on_surface_wrong_point_percent);
  EXPECT_EQ(scored.off_surface_points, labeled_only.off_surface_points);
  // Another unknown label makes -1 a label like any other, which faces may then carry.
  Params other = lidar;
  other.unknown_label = -9;
  const Result voted = simplify(s.mesh, mixed, other);
  EXPECT_NE(std::count(voted.mesh.face_labels.begin(), voted.mesh.face_labels.end(), -1), 0);
  EXPECT_GT(evaluate(s.mesh, mixed, voted.mesh, {0, 1, -9}).wrong_point_percent, 0);
  expect_error([&] { simplify(s.mesh, unlabeled, quick()); }, "every point has label -1, the unknown label");
  Mesh labeled = s.mesh;
  labeled.face_labels.assign(labeled.faces.size(), 1);
  expect_error([&] { evaluate(s.mesh, unlabeled, labeled); }, "no point is labeled");
}

// ---- 5: the overlap check ----

TEST(Hardening, UnusedVerticesDoNotWidenTheOverlap) {
  Scene s;
  s.mesh.vertices.push_back({1010, 1010, 0});  // a stray vertex no face uses
  translate(s.cloud.points, Vec3(1000, 1000, 0));
  expect_error([&] { simplify(s.mesh, s.cloud, quick()); }, "does not overlap the mesh");
}

// ---- 6, 9: PLY bodies and messages ----

TEST_F(HardeningFiles, BodyMustHaveTheSizeTheHeaderImplies) {
  const std::string header =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty int label\n";
  const std::string rows = "0.5 0.25 0.125 1\n1.5 0.25 0.125 2\n0.5 1.25 0.125 1\n";  // 3 rows, 51 bytes
  const std::string ascii_body = rows + "1.5 1.25 0.125 2\n";  // a row more than the header declares
  const std::string binary = write("binary.ply", "ply\nformat binary_little_endian 1.0\n" + header +
                                                     "end_header\n" + ascii_body);
  expect_error([&] { read_points(binary); }, "bytes of binary data follow the elements the header declares");
  const std::string ascii = write("ascii.ply", "ply\nformat ascii 1.0\n" + header + "end_header\n" + ascii_body);
  expect_error([&] { read_points(ascii); }, "bytes of ascii data follow");
  const std::string exact = write("exact.ply", "ply\nformat ascii 1.0\n" + header + "end_header\n" +
                                                   rows + "\n\n");
  EXPECT_EQ(read_points(exact).points.size(), 3u);  // trailing blank lines are no data
}

TEST_F(HardeningFiles, FileBytesInMessagesAreEscaped) {
  const std::string file = write("escape.ply",
                                 "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                 "property float z\nproperty int label\nend_header\n0 0 \x1b[31m\x01 1\n");
  expect_error([&] { read_points(file); }, "bad number '\\x1b[31m\\x01'");
  try {
    read_points(file);
  } catch (const InputError& error) {
    for (const char c : std::string(error.what())) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << int(c);
  }
}

// ---- 8: OpenMesh's own output ----

TEST(Hardening, OpenMeshPrintsNothing) {
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  mesh.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};  // three faces on edge 0-1
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  EXPECT_THROW(to_trimesh(mesh), InputError);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

// ---- 10, 12: bounds of run options ----

TEST(Hardening, ThreadsAreBoundedByTheCores) {
  Params p = quick();
  p.threads = omp_get_num_procs();
  EXPECT_NO_THROW(p.validate());
  p.threads = omp_get_num_procs() + 1;
  expect_error([&] { p.validate(); }, "threads must be between 0 and " + std::to_string(omp_get_num_procs()));
}

TEST(Hardening, SamplesAreBounded) {
  const Mesh mesh = square();
  PointCloud cloud;
  cloud.points = {{0.2, 0.1, 0}};
  cloud.labels = {1};
  MetricsOptions options;
  options.samples = MetricsOptions::max_samples + 1;
  expect_error([&] { evaluate(mesh, cloud, mesh, options); }, "samples must be at most 10000000");
}

// ---- 13: direct search without points ----

TEST(Hardening, DirectSearchWithoutPoints) {
  DirectSearchProblem problem;
  problem.v0 = Vec3(-0.5, 0, 0);
  problem.v1 = Vec3(0.5, 0, 0);
  problem.normal = Vec3::UnitZ();
  const Vec3 ring[] = {{2, -2, 0}, {2, 2, 0}, {-2, 2, 0}, {-2, -2, 0}};
  for (int i = 0; i < 4; ++i) problem.link.push_back({ring[i], ring[(i + 1) % 4]});
  const DirectSearchResult result = direct_search(problem);
  EXPECT_TRUE(result.found);
  EXPECT_EQ(result.impurity, 0);
}
