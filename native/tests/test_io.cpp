// PLY and LAS reading and writing: files are written by hand (text or bytes) so
// that every format variant is exercised independently of the writer under test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "semcollapse/errors.hpp"
#include "semcollapse/io.hpp"

using namespace semcollapse;
namespace fs = std::filesystem;

namespace {

constexpr bool host_big_endian = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;

/// Binary values in a chosen byte order.
struct Bytes {
  bool big_endian = false;
  std::string data;

  template <class T>
  Bytes& put(T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (big_endian != host_big_endian) std::reverse(raw, raw + sizeof(T));
    data.append(raw, sizeof(T));
    return *this;
  }
  /// `value` stored as the PLY scalar type `type`.
  Bytes& put_as(const std::string& type, double value) {
    if (type == "char" || type == "int8") return put(static_cast<std::int8_t>(value));
    if (type == "uchar" || type == "uint8") return put(static_cast<std::uint8_t>(value));
    if (type == "short" || type == "int16") return put(static_cast<std::int16_t>(value));
    if (type == "ushort" || type == "uint16") return put(static_cast<std::uint16_t>(value));
    if (type == "int" || type == "int32") return put(static_cast<std::int32_t>(value));
    if (type == "uint" || type == "uint32") return put(static_cast<std::uint32_t>(value));
    if (type == "float" || type == "float32") return put(static_cast<float>(value));
    return put(value);
  }
  /// A triangle as `list uchar int`.
  Bytes& triangle(int a, int b, int c) {
    return put<std::uint8_t>(3).put<std::int32_t>(a).put<std::int32_t>(b).put<std::int32_t>(c);
  }
};

std::string ply(const std::string& format, const std::string& header, const std::string& data) {
  return "ply\nformat " + format + " 1.0\n" + header + "end_header\n" + data;
}

/// A fresh directory per test, removed afterwards.
class TempFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    // The process id keeps concurrent runs of the suite (other build trees) apart.
    dir_ = fs::path(::testing::TempDir()) / ("semcollapse_" + std::string(test->test_suite_name()) + "_" +
                                             test->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& content) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

/// Runs `read`, expecting an InputError whose one-line message starts with the
/// file name and contains `expected`.
void expect_input_error(const std::function<void()>& read, const std::string& file,
                        const std::string& expected) {
  try {
    read();
    ADD_FAILURE() << "no InputError for " << file << " (expected: " << expected << ")";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(file + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

const std::string triangle_header =
    "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\n";

}  // namespace

// ---------------------------------------------------------------- PLY meshes

class PlyRead : public TempFiles {};

TEST_F(PlyRead, AsciiMeshWithCommentsAndSemantics) {
  const std::string file = write("a.ply",
                                 "ply\nformat ascii 1.0\ncomment made by hand\nobj_info test\n"
                                 "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                 "comment between properties\n"
                                 "element face 2\nproperty list uchar int vertex_indices\n"
                                 "property int label\nproperty int instance\nend_header\n"
                                 "0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n"
                                 "3 0 1 2 6 10\n3 1 3 2 2 -1\n");
  const Mesh mesh = read_mesh(file);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[3], Vec3(1, 1, 0.5));
  ASSERT_EQ(mesh.faces.size(), 2u);
  EXPECT_EQ(mesh.faces[1], (Face{1, 3, 2}));
  EXPECT_EQ(mesh.face_labels, (std::vector<int>{6, 2}));
  EXPECT_EQ(mesh.face_instances, (std::vector<int>{10, -1}));
  EXPECT_FALSE(mesh.double_precision);
}

TEST_F(PlyRead, BinaryBothByteOrdersReadLikeAscii) {
  const std::string header =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty uchar alpha\n"
      "element face 1\nproperty list uchar int vertex_indices\nproperty short label\n";
  const double coordinates[3][3] = {{0.5, -1.25, 2}, {3, 4.75, -5}, {1e-3, 1e6, 7}};
  const Mesh ascii = read_mesh(write("ascii.ply", ply("ascii", header,
                                                      "0.5 -1.25 2 255\n3 4.75 -5 0\n0.001 1e6 7 1\n"
                                                      "3 2 0 1 -4\n")));
  for (const bool big_endian : {false, true}) {
    Bytes b{big_endian};
    for (const auto& v : coordinates)
      b.put<float>(v[0]).put<float>(v[1]).put<float>(v[2]).put<std::uint8_t>(9);
    b.triangle(2, 0, 1).put<std::int16_t>(-4);
    const std::string format = big_endian ? "binary_big_endian" : "binary_little_endian";
    const Mesh binary = read_mesh(write(format + ".ply", ply(format, header, b.data)));
    EXPECT_EQ(binary.vertices, ascii.vertices) << format;
    EXPECT_EQ(binary.faces, ascii.faces) << format;
    EXPECT_EQ(binary.face_labels, (std::vector<int>{-4})) << format;
  }
  EXPECT_EQ(ascii.vertices[2].x(), static_cast<double>(1e-3f)) << "ascii floats are read as floats";
}

TEST_F(PlyRead, FloatAndDoubleCoordinatesAreExact) {
  const double x = 650000.123456789, y = 6860000.456789012;
  const std::string double_header =
      "element vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 1\nproperty list uchar int vertex_indices\n";
  Bytes b;
  b.put(x).put(y).put(0.1).put(1.0).put(0.0).put(0.0).put(0.0).put(1.0).put(0.0);
  b.triangle(0, 1, 2);
  const Mesh binary = read_mesh(write("double.ply", ply("binary_little_endian", double_header, b.data)));
  EXPECT_TRUE(binary.double_precision);
  EXPECT_EQ(binary.vertices[0], Vec3(x, y, 0.1));

  const Mesh ascii = read_mesh(write("double_ascii.ply", ply("ascii", double_header,
                                                             "650000.123456789 6860000.456789012 0.1\n"
                                                             "1 0 0\n0 1 0\n3 0 1 2\n")));
  EXPECT_TRUE(ascii.double_precision);
  EXPECT_EQ(ascii.vertices[0], Vec3(x, y, 0.1));

  Bytes f;
  f.put(0.1f).put(650000.125f).put(-3.3f).put(1.f).put(0.f).put(0.f).put(0.f).put(1.f).put(0.f);
  f.triangle(0, 1, 2);
  const Mesh single = read_mesh(write("float.ply", ply("binary_little_endian", triangle_header, f.data)));
  EXPECT_FALSE(single.double_precision);
  EXPECT_EQ(single.vertices[0], Vec3(double(0.1f), 650000.125, double(-3.3f)));
}

TEST_F(PlyRead, PolygonsAreFanTriangulated) {
  const Mesh mesh =
      read_mesh(write("poly.ply", ply("ascii",
                                      "element vertex 6\nproperty float x\nproperty float y\n"
                                      "property float z\nelement face 3\n"
                                      "property list uchar int vertex_indices\nproperty int label\n",
                                      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 2 0\n2 2 0\n"
                                      "4 0 1 2 3 7\n5 0 1 2 4 3 8\n3 1 5 2 9\n")));
  const std::vector<Face> expected = {{0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 4}, {0, 4, 3}, {1, 5, 2}};
  EXPECT_EQ(mesh.faces, expected);
  EXPECT_EQ(mesh.face_labels, (std::vector<int>{7, 7, 8, 8, 8, 9}));
}

TEST_F(PlyRead, AnyListCountAndIndexTypes) {
  const std::pair<const char*, const char*> list_types[] = {
      {"uchar", "int"},  {"uint8", "uint32"}, {"char", "short"}, {"ushort", "uint"},
      {"int", "ushort"}, {"uint", "int32"},   {"int16", "uchar"}};
  for (const bool big_endian : {false, true}) {
    for (const auto& [count_type, index_type] : list_types) {
      const std::string header = std::string("element vertex 4\nproperty float x\nproperty float y\n") +
                                 "property float z\nelement face 1\nproperty list " + count_type + " " +
                                 index_type + " vertex_index\n";
      Bytes b{big_endian};
      for (int i = 0; i < 12; ++i) b.put<float>(i);
      b.put_as(count_type, 4);
      for (const int index : {3, 2, 1, 0}) b.put_as(index_type, index);
      const std::string format = big_endian ? "binary_big_endian" : "binary_little_endian";
      const Mesh mesh = read_mesh(write("list.ply", ply(format, header, b.data)));
      EXPECT_EQ(mesh.faces, (std::vector<Face>{{3, 2, 1}, {3, 1, 0}})) << count_type << " " << index_type;
    }
  }
}

TEST_F(PlyRead, SkipsOtherElements) {
  // Elements before, between and after the ones read, with scalar and list properties.
  const std::string header =
      "element material 2\nproperty uchar id\nproperty list uchar float weights\nproperty double gloss\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element edge 2\nproperty list int int ends\nproperty short crease\n"
      "element face 1\nproperty list uchar int vertex_indices\nproperty list uchar float texcoord\n"
      "property int label\n"
      "element camera 1\nproperty float fov\n";
  const Mesh ascii = read_mesh(write("ascii.ply", ply("ascii", header,
                                                      "1 2 0.5 0.5 0.25\n2 0 1.0\n"
                                                      "0 0 0\n1 0 0\n0 1 0\n"
                                                      "2 0 1 5\n3 0 1 2 -2\n"
                                                      "3 0 1 2 6 0 0 1 0 0 1 4\n"
                                                      "60\n")));
  EXPECT_EQ(ascii.vertices.size(), 3u);
  EXPECT_EQ(ascii.faces, (std::vector<Face>{{0, 1, 2}}));
  EXPECT_EQ(ascii.face_labels, (std::vector<int>{4}));
  for (const bool big_endian : {false, true}) {
    Bytes b{big_endian};
    b.put<std::uint8_t>(1).put<std::uint8_t>(2).put<float>(0.5f).put<float>(0.5f).put(0.25);
    b.put<std::uint8_t>(2).put<std::uint8_t>(0).put(1.0);
    for (const float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) b.put(v);
    b.put<std::int32_t>(2).put<std::int32_t>(0).put<std::int32_t>(1).put<std::int16_t>(5);  // edges
    b.put<std::int32_t>(3).put<std::int32_t>(0).put<std::int32_t>(1).put<std::int32_t>(2);
    b.put<std::int16_t>(-2);
    b.triangle(0, 1, 2);
    b.put<std::uint8_t>(6);
    for (const float v : {0.f, 0.f, 1.f, 0.f, 0.f, 1.f}) b.put(v);
    b.put<std::int32_t>(4).put<float>(60);
    const std::string format = big_endian ? "binary_big_endian" : "binary_little_endian";
    const Mesh binary = read_mesh(write("binary.ply", ply(format, header, b.data)));
    EXPECT_EQ(binary.vertices, ascii.vertices) << format;
    EXPECT_EQ(binary.faces, ascii.faces) << format;
    EXPECT_EQ(binary.face_labels, ascii.face_labels) << format;
  }
}

TEST_F(PlyRead, WindowsLineEndings) {
  const Mesh mesh = read_mesh(write("crlf.ply",
                                    "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\n"
                                    "property float y\r\nproperty float z\r\nelement face 1\r\n"
                                    "property list uchar int vertex_indices\r\nend_header\r\n"
                                    "0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n"));
  EXPECT_EQ(mesh.faces, (std::vector<Face>{{0, 1, 2}}));
}

TEST_F(PlyRead, MalformedFilesAreRejected) {
  Bytes truncated;
  for (int i = 0; i < 9; ++i) truncated.put<float>(i == 4);
  truncated.put<std::uint8_t>(3).put<std::int32_t>(0).put<std::int32_t>(1);
  Bytes infinite;
  for (const float v : {0.f, 0.f, 0.f, 1.f, std::numeric_limits<float>::infinity(), 0.f, 0.f, 1.f, 0.f})
    infinite.put(v);
  infinite.triangle(0, 1, 2);
  Bytes huge_list;
  for (int i = 0; i < 9; ++i) huge_list.put<float>(i);
  huge_list.put<std::int32_t>(1000000000).put<std::int32_t>(0);
  const std::string big_list_header =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list int int vertex_indices\n";
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";

  const struct {
    const char* name;
    std::string content;
    const char* expected;
  } cases[] = {
      {"not_ply", "solid cube\nfacet normal 0 0 1\n", "not a PLY file"},
      {"no_end", "ply\nformat ascii 1.0\nelement vertex 3\n", "PLY header has no end_header line"},
      {"no_format", "ply\nelement vertex 0\nend_header\n", "PLY header has no format line"},
      {"bad_format", ply("binary_middle_endian", "", ""),
       "PLY header line 2: unknown format 'binary_middle_endian'"},
      {"bad_type", ply("ascii", "element vertex 1\nproperty float16 x\n", ""),
       "line 4: unknown type 'float16'"},
      {"orphan_property", ply("ascii", "property float x\n", ""), "property before any element"},
      {"bad_count", ply("ascii", "element vertex -3\n", ""), "bad element count '-3'"},
      {"float_list_count", ply("ascii", "element face 1\nproperty list float int vertex_indices\n", ""),
       "bad list count type 'float'"},
      {"bad_keyword", ply("ascii", "elements vertex 3\n", ""), "unknown keyword 'elements'"},
      {"truncated_binary", ply("binary_little_endian", triangle_header, truncated.data),
       "truncated binary data in element 'face' (row 1 of 1)"},
      {"truncated_ascii", ply("ascii", triangle_header, "0 0 0\n1 0 0\n0 1"),
       "truncated ascii data in element 'vertex' (row 3 of 3)"},
      {"huge_count",
       ply("ascii",
           "element vertex 1000000000000\nproperty float x\nproperty float y\n"
           "property float z\nelement face 1\nproperty list uchar int vertex_indices\n",
           vertices),
       "truncated ascii data in element 'vertex' (row 4 of 1000000000000)"},
      {"huge_list", ply("binary_little_endian", big_list_header, huge_list.data),
       "truncated binary data in element 'face' (row 1 of 1)"},
      {"index_too_big", ply("ascii", triangle_header, vertices + "3 0 1 3\n"),
       "vertex index 3 out of range (3 vertices) in element 'face' (row 1 of 1)"},
      {"negative_index", ply("ascii", triangle_header, vertices + "3 0 -1 2\n"),
       "vertex index -1 out of range"},
      {"fractional_index", ply("ascii", triangle_header, vertices + "3 0 1.5 2\n"),
       "vertex index 1.5 is not an integer"},
      {"nan", ply("ascii", triangle_header, "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
       "non-finite coordinate in element 'vertex' (row 2 of 3)"},
      {"inf_binary", ply("binary_little_endian", triangle_header, infinite.data),
       "non-finite coordinate in element 'vertex' (row 2 of 3)"},
      {"bad_number", ply("ascii", triangle_header, "0 0 0\n1 0x1 0\n0 1 0\n3 0 1 2\n"), "bad number '0x1'"},
      {"two_corners", ply("ascii", triangle_header, vertices + "2 0 1\n"), "face with 2 vertices"},
      {"no_faces",
       ply("ascii",
           "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 0\nproperty list uchar int vertex_indices\n",
           vertices),
       "no faces"},
      {"vertex_only",
       ply("ascii", "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n", vertices),
       "no faces"},
      {"no_z",
       ply("ascii",
           "element vertex 3\nproperty float x\nproperty float y\n"
           "element face 1\nproperty list uchar int vertex_indices\n",
           "0 0\n1 0\n0 1\n3 0 1 2\n"),
       "element 'vertex' has no property 'z'"},
      {"no_indices",
       ply("ascii",
           "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 1\nproperty int vertex_indices\n",
           vertices + "0\n"),
       "element 'face' has no list property 'vertex_indices'"},
  };
  for (const auto& c : cases) {
    const std::string file = write(std::string(c.name) + ".ply", c.content);
    expect_input_error([&] { read_mesh(file); }, file, c.expected);
  }
}

TEST_F(PlyRead, MissingFileAndDirectory) {
  const std::string missing = path("missing.ply");
  expect_input_error([&] { read_mesh(missing); }, missing, "no such file");
  expect_input_error([&] { read_points(missing); }, missing, "no such file");
  expect_input_error([&] { read_mesh(dir_.string()); }, dir_.string(), "is a directory");
}

// ------------------------------------------------------------ point clouds

class IoReadPoints : public TempFiles {
 protected:
  /// An ascii cloud of two points with the given extra properties ("type name" each) and values.
  std::string cloud(const std::vector<std::string>& properties, const std::string& rows) const {
    std::string header = "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n";
    for (const std::string& p : properties) header += "property " + p + "\n";
    return write("cloud.ply", ply("ascii", header, rows));
  }
};

TEST_F(IoReadPoints, EveryScalarTypeHoldsLabels) {
  const char* types[] = {"char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
                         "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  for (const std::string type : types) {
    const bool is_signed = type[0] != 'u';
    const std::vector<int> labels = {0, 1, 100, is_signed ? -5 : 255};
    const std::string header =
        "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "property " +
        type + " label\n";
    std::string rows;
    for (int i = 0; i < 4; ++i) rows += std::to_string(i) + " 0 0 " + std::to_string(labels[i]) + "\n";
    EXPECT_EQ(read_points(write("ascii.ply", ply("ascii", header, rows))).labels, labels) << type;
    for (const bool big_endian : {false, true}) {
      Bytes b{big_endian};
      for (int i = 0; i < 4; ++i) b.put<float>(i).put<float>(0).put<float>(0).put_as(type, labels[i]);
      const std::string format = big_endian ? "binary_big_endian" : "binary_little_endian";
      const PointCloud points = read_points(write("binary.ply", ply(format, header, b.data)));
      EXPECT_EQ(points.labels, labels) << type << " " << format;
      EXPECT_EQ(points.points[3], Vec3(3, 0, 0));
    }
  }
}

TEST_F(IoReadPoints, AutoDetectsLabelPropertyCaseInsensitively) {
  for (const std::string name :
       {"label", "p:label", "Scalar_Label", "Classification", "scalar_Classification", "CLASS", "semantic"}) {
    const PointCloud points =
        read_points(cloud({"float intensity", "uchar " + name}, "0 0 0 0.5 3\n1 0 0 0.7 4\n"));
    EXPECT_EQ(points.label_property, name);
    EXPECT_EQ(points.labels, (std::vector<int>{3, 4})) << name;
  }
}

TEST_F(IoReadPoints, LabelPropertyPriority) {
  EXPECT_EQ(
      read_points(cloud({"int class", "int scalar_label", "int label"}, "0 0 0 1 2 3\n1 0 0 1 2 3\n")).labels,
      (std::vector<int>{3, 3}));
  EXPECT_EQ(read_points(cloud({"int class", "int classification"}, "0 0 0 1 2\n1 0 0 1 2\n")).label_property,
            "classification");
}

TEST_F(IoReadPoints, ExplicitProperties) {
  PointReadOptions options;
  options.label_property = "CLASS";
  options.instance_property = "segment";
  const std::string file = cloud({"int label", "int class", "int segment"}, "0 0 0 1 2 30\n1 0 0 1 5 31\n");
  const PointCloud points = read_points(file, options);
  EXPECT_EQ(points.label_property, "class");
  EXPECT_EQ(points.labels, (std::vector<int>{2, 5}));
  EXPECT_EQ(points.instance_property, "segment");
  EXPECT_EQ(points.instances, (std::vector<int>{30, 31}));

  options.label_property = "semantics";
  expect_input_error([&] { read_points(file, options); }, file,
                     "no label property 'semantics' (vertex properties: x, y, z, label, class, segment)");
  options.label_property.clear();
  options.instance_property = "object";
  expect_input_error([&] { read_points(file, options); }, file, "no instance property 'object'");
}

TEST_F(IoReadPoints, InstancesAreOptional) {
  const PointCloud with = read_points(cloud({"uchar p:label", "uint Instance_ID"}, "0 0 0 1 7\n1 0 0 2 8\n"));
  EXPECT_EQ(with.instance_property, "Instance_ID");
  EXPECT_EQ(with.instances, (std::vector<int>{7, 8}));
  const PointCloud without = read_points(cloud({"uchar p:label"}, "0 0 0 1\n1 0 0 2\n"));
  EXPECT_TRUE(without.instances.empty());
  EXPECT_TRUE(without.instance_property.empty());
}

TEST_F(IoReadPoints, MissingOrUnusableLabels) {
  std::string file = cloud({"float intensity"}, "0 0 0 1\n1 0 0 2\n");
  expect_input_error([&] { read_points(file); }, file,
                     "no label property found (vertex properties: x, y, z, intensity)");
  file = cloud({"float scalar_label"}, "0 0 0 2\n1 0 0 2.5\n");
  expect_input_error([&] { read_points(file); }, file,
                     "label 2.5 is not an integer in element 'vertex' (row 2 of 2)");
  file = cloud({"double label"}, "0 0 0 1e10\n1 0 0 2\n");
  expect_input_error([&] { read_points(file); }, file, "label 1e+10 is out of range");
  file = cloud({"list uchar int label"}, "0 0 0 1 4\n1 0 0 1 4\n");
  expect_input_error([&] { read_points(file); }, file, "property 'label' of element 'vertex' is a list");
  file = cloud({"int label"}, "0 0 0 1\n1 inf 0 2\n");
  expect_input_error([&] { read_points(file); }, file, "non-finite coordinate");
  file = write("empty.ply", ply("ascii", "element vertex 0\nproperty float x\nproperty int label\n", ""));
  expect_input_error([&] { read_points(file); }, file, "no points");
}

TEST_F(IoReadPoints, FloatLabelsAreRounded) {
  const PointCloud points =
      read_points(cloud({"float scalar_classification"}, "0 0 0 2.0000001\n1 0 0 -0.0\n"));
  EXPECT_EQ(points.labels, (std::vector<int>{2, 0}));
}

TEST_F(IoReadPoints, VertexElementOfAMesh) {
  Bytes b;
  for (int i = 0; i < 3; ++i) b.put<double>(i).put<double>(0).put<double>(0).put<std::int16_t>(-i);
  b.triangle(0, 1, 2);
  const std::string file =
      write("mesh.ply", ply("binary_little_endian",
                            "element vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                            "property short label\nelement face 1\nproperty list uchar int vertex_indices\n",
                            b.data));
  const PointCloud points = read_points(file);
  EXPECT_EQ(points.points.size(), 3u);
  EXPECT_EQ(points.labels, (std::vector<int>{0, -1, -2}));
}

TEST_F(IoReadPoints, FormatIsDetectedByContent) {
  const std::string ply_named_las =
      write("cloud.las", ply("ascii",
                             "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                             "property int label\n",
                             "1 2 3 4\n"));
  EXPECT_EQ(read_points(ply_named_las).labels, (std::vector<int>{4}));
  const std::string neither = write("cloud.xyz", "1 2 3 4\n");
  expect_input_error([&] { read_points(neither); }, neither, "neither a PLY nor a LAS file");
}

// --------------------------------------------------------------------- LAS

namespace {

struct LasPoint {
  std::int32_t x, y, z;
  std::uint8_t classification;
  bool withheld = false;
};

struct LasSpec {
  int minor = 4;
  int format = 6;
  std::size_t extra_bytes = 0;  // beyond the format's record
  std::size_t vlr_bytes = 0;    // between the header and the points
  double scale[3] = {0.01, 0.01, 0.01};
  double offset[3] = {0, 0, 0};
  bool legacy_count = true;  // 1.4: also fill the 32-bit count
  std::uint8_t format_flags = 0;
};

constexpr std::size_t las_record_lengths[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};

template <class T>
void poke(std::string& bytes, std::size_t at, T value) {
  Bytes b;
  b.put(value);
  bytes.replace(at, sizeof(T), b.data);
}

/// A LAS file laid out as in the LAS 1.2-1.4 specifications; flag bits and
/// unread fields hold junk so that the reader must mask and skip them.
std::string las_bytes(const LasSpec& spec, const std::vector<LasPoint>& points) {
  const std::size_t header_size = spec.minor >= 4 ? 375 : spec.minor == 3 ? 235 : 227;
  const std::size_t record_length = las_record_lengths[spec.format] + spec.extra_bytes;
  std::string bytes(header_size + spec.vlr_bytes, '\0');
  bytes.replace(0, 4, "LASF");
  poke<std::uint8_t>(bytes, 24, 1);
  poke<std::uint8_t>(bytes, 25, spec.minor);
  poke<std::uint16_t>(bytes, 94, header_size);
  poke<std::uint32_t>(bytes, 96, header_size + spec.vlr_bytes);
  poke<std::uint32_t>(bytes, 100, spec.vlr_bytes > 0);
  poke<std::uint8_t>(bytes, 104, spec.format | spec.format_flags);
  poke<std::uint16_t>(bytes, 105, record_length);
  if (spec.legacy_count) poke<std::uint32_t>(bytes, 107, points.size());
  for (int axis = 0; axis < 3; ++axis) {
    poke(bytes, 131 + 8 * axis, spec.scale[axis]);
    poke(bytes, 155 + 8 * axis, spec.offset[axis]);
  }
  if (spec.minor >= 4) poke<std::uint64_t>(bytes, 247, points.size());
  for (const LasPoint& p : points) {
    std::string record(record_length, '\xAB');
    poke(record, 0, p.x);
    poke(record, 4, p.y);
    poke(record, 8, p.z);
    // Every flag but withheld (a withheld point is not read): synthetic, key-point (and overlap,
    // scanner channel, scan direction, edge of flight line from format 6 on).
    if (spec.format <= 5) {
      poke<std::uint8_t>(record, 15, p.classification | (p.withheld ? 0xE0 : 0x60));
    } else {
      poke<std::uint8_t>(record, 15, p.withheld ? 0xFF : 0xFB);
      poke<std::uint8_t>(record, 16, p.classification);
    }
    bytes += record;
  }
  return bytes;
}

const std::vector<LasPoint> las_points = {{100, 200, 300, 2}, {-100, 0, 5, 6}, {123456, -7, 0, 31}};

}  // namespace

class LasRead : public TempFiles {};

TEST_F(LasRead, EveryPointFormatAndVersion) {
  for (int minor = 2; minor <= 4; ++minor) {
    for (int format = 0; format <= 10; ++format) {
      if (format > 5 && minor < 4) continue;  // formats 6-10 came with LAS 1.4
      LasSpec spec;
      spec.minor = minor;
      spec.format = format;
      std::vector<LasPoint> points = las_points;
      if (format > 5) points[2].classification = 200;  // a full byte from format 6 on
      const PointCloud cloud = read_points(write("points.las", las_bytes(spec, points)));
      ASSERT_EQ(cloud.points.size(), 3u) << "1." << minor << " format " << format;
      EXPECT_TRUE(cloud.points[1].isApprox(Vec3(-1, 0, 0.05), 1e-15));
      EXPECT_EQ(cloud.labels, (std::vector<int>{2, 6, format > 5 ? 200 : 31}))
          << "1." << minor << " format " << format;
      EXPECT_EQ(cloud.label_property, "classification");
      EXPECT_TRUE(cloud.instances.empty());
    }
  }
}

TEST_F(LasRead, WithheldPointsAreLeftOutAndCounted) {
  for (int format : {1, 6}) {
    LasSpec spec;
    spec.minor = 4;
    spec.format = format;
    std::vector<LasPoint> points = las_points;
    points[1].withheld = true;
    const PointCloud cloud = read_points(write("withheld.las", las_bytes(spec, points)));
    EXPECT_EQ(cloud.labels, (std::vector<int>{2, 31})) << format;
    EXPECT_EQ(cloud.withheld, 1u) << format;
    for (LasPoint& p : points) p.withheld = true;
    const std::string all = write("all_withheld.las", las_bytes(spec, points));
    expect_input_error([&] { read_points(all); }, all, "all 3 points are flagged withheld");
  }
}

TEST_F(LasRead, NoisePointsAreLeftOutAndCountedBeforeTheClassMap) {
  for (int format : {1, 6}) {
    LasSpec spec;
    spec.format = format;
    const std::vector<LasPoint> points = {{0, 0, 0, 7}, {1, 0, 0, 2}, {2, 0, 0, 18}, {3, 0, 0, 18},
                                          {4, 0, 0, 1}, {5, 0, 0, 3, true}};
    const std::string path = write("noise.las", las_bytes(spec, points));
    PointReadOptions options;
    options.class_map = parse_class_map("2,7=1");
    const PointCloud cloud = read_points(path, options);
    EXPECT_EQ(cloud.labels, (std::vector<int>{1, 1})) << "7 left out, then 2 merged; 1 is a label";
    EXPECT_EQ(cloud.points[0].x(), 0.01);
    EXPECT_EQ(cloud.noise, (std::map<int, std::size_t>{{7, 1}, {18, 2}})) << format;
    EXPECT_EQ(cloud.withheld, 1u) << "a withheld noise point counts as withheld";
    options.class_map.clear();
    options.noise_labels = {2};
    EXPECT_EQ(read_points(path, options).labels, (std::vector<int>{7, 18, 18, 1}));
    options.noise_labels = {1, 2, 7, 18};
    expect_input_error([&] { read_points(path, options); }, path,
                       "all 6 points are left out: 5 of noise classes (1, 2, 7, 18), 1 flagged withheld");
  }
  LasSpec spec;
  spec.format = 6;  // a class byte of its own: IGN's 65
  const std::string ign = write("ign.las", las_bytes(spec, {{0, 0, 0, 65}, {1, 0, 0, 6}, {2, 0, 0, 65}}));
  PointReadOptions options;
  options.noise_labels = {7, 18, 65};
  const PointCloud cloud = read_points(ign, options);
  EXPECT_EQ(cloud.labels, (std::vector<int>{6}));
  EXPECT_EQ(cloud.noise, (std::map<int, std::size_t>{{65, 2}}));
  EXPECT_EQ(read_points(ign).labels, (std::vector<int>{65, 6, 65})) << "65 is no ASPRS noise";
  const std::string all = write("all_noise.las", las_bytes(spec, {{0, 0, 0, 7}, {1, 0, 0, 18}}));
  expect_input_error([&] { read_points(all); }, all, "all 2 points are left out: 2 of noise classes (7, 18)");
}

TEST_F(LasRead, PlyCloudsKeepEveryLabel) {
  const std::string path = write("noise.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                              "property float y\nproperty float z\nproperty int label\nend_header\n"
                                              "0 0 0 7\n1 0 0 18\n2 0 0 2\n");
  const PointCloud cloud = read_points(path);
  EXPECT_EQ(cloud.labels, (std::vector<int>{7, 18, 2}));
  EXPECT_TRUE(cloud.noise.empty());
}

TEST_F(LasRead, HonoursRecordLengthAndPointDataOffset) {
  LasSpec spec;
  spec.minor = 2;
  spec.format = 3;
  spec.extra_bytes = 13;
  spec.vlr_bytes = 54 + 40;
  const PointCloud cloud = read_points(write("extra.las", las_bytes(spec, las_points)));
  EXPECT_TRUE(cloud.points[2].isApprox(Vec3(1234.56, -0.07, 0), 1e-15));
  EXPECT_EQ(cloud.labels, (std::vector<int>{2, 6, 31}));
}

TEST_F(LasRead, LargeOffsetsKeepTheScalePrecision) {
  LasSpec spec;
  for (double& s : spec.scale) s = 0.001;
  spec.offset[0] = 650000;
  spec.offset[1] = 6860000;
  spec.offset[2] = -100;
  const PointCloud cloud =
      read_points(write("grid.las", las_bytes(spec, {{123, 456, 789, 1}, {-1, 1, 0, 1}})));
  EXPECT_NEAR(cloud.points[0].x(), 650000.123, 1e-9);
  EXPECT_NEAR(cloud.points[0].y(), 6860000.456, 1e-9);
  EXPECT_NEAR(cloud.points[0].z(), -99.211, 1e-12);
  EXPECT_NEAR(cloud.points[1].x(), 649999.999, 1e-9);

  // Without offsets the integers themselves are large.
  LasSpec plain;
  for (double& s : plain.scale) s = 0.001;
  const PointCloud raw = read_points(write("raw.las", las_bytes(plain, {{650000123, 2000000000, -5, 1}})));
  EXPECT_NEAR(raw.points[0].x(), 650000.123, 1e-9);
  EXPECT_NEAR(raw.points[0].y(), 2000000.0, 1e-9);
}

TEST_F(LasRead, Las14ExtendedPointCount) {
  LasSpec spec;
  spec.legacy_count = false;
  EXPECT_EQ(read_points(write("extended.las", las_bytes(spec, las_points))).points.size(), 3u);
}

TEST_F(LasRead, MalformedFilesAreRejected) {
  const std::string good = las_bytes(LasSpec{}, las_points);
  const std::string header_cut = write("header.las", good.substr(0, 200));
  expect_input_error([&] { read_points(header_cut); }, header_cut, "truncated LAS header");
  const std::string header14_cut = write("header14.las", good.substr(0, 300));
  expect_input_error([&] { read_points(header14_cut); }, header14_cut, "truncated LAS header");
  const std::string points_cut = write("points.las", good.substr(0, good.size() - 1));
  expect_input_error([&] { read_points(points_cut); }, points_cut,
                     "truncated LAS point data (2 of 3 points present)");

  std::string bad = good;
  poke<std::uint8_t>(bad, 104, 11);
  const std::string format11 = write("format11.las", bad);
  expect_input_error([&] { read_points(format11); }, format11, "unsupported LAS point data format 11");
  bad = good;
  poke<std::uint16_t>(bad, 105, 29);
  const std::string short_record = write("short.las", bad);
  expect_input_error([&] { read_points(short_record); }, short_record,
                     "LAS point record length 29 is shorter than format 6's 30 bytes");
  bad = good;
  poke<std::uint8_t>(bad, 24, 2);
  const std::string version2 = write("version.las", bad);
  expect_input_error([&] { read_points(version2); }, version2, "unsupported LAS version 2.4");
  bad = good;
  poke(bad, 131, 0.0);
  const std::string zero_scale = write("scale.las", bad);
  expect_input_error([&] { read_points(zero_scale); }, zero_scale, "invalid LAS scale or offset");
  const std::string empty = write("empty.las", las_bytes(LasSpec{}, {}));
  expect_input_error([&] { read_points(empty); }, empty, "no points");
}

TEST_F(LasRead, PropertyOptions) {
  const std::string file = write("options.las", las_bytes(LasSpec{}, las_points));
  PointReadOptions options;
  options.label_property = "Classification";
  EXPECT_EQ(read_points(file, options).labels.size(), 3u);
  options.label_property = "intensity";
  expect_input_error([&] { read_points(file, options); }, file, "LAS holds labels only in 'classification'");
  options.label_property.clear();
  options.instance_property = "instance";
  expect_input_error([&] { read_points(file, options); }, file, "LAS has no instance property 'instance'");
}

TEST_F(LasRead, DetectedByContentNotExtension) {
  const std::string file = write("points.ply", las_bytes(LasSpec{}, las_points));
  EXPECT_EQ(read_points(file).labels, (std::vector<int>{2, 6, 31}));
}

// ------------------------------------------------------------------ writing

namespace {

Mesh sample_mesh() {
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {double(0.1f), double(-2.7f), double(1e-3f)}};
  mesh.faces = {{0, 1, 2}, {1, 3, 2}};
  mesh.face_labels = {6, 2};
  return mesh;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().rfind(".semcollapse-", 0) == 0)  // the writer's temporaries
      names.push_back(entry.path().string());
  return names;
}

}  // namespace

class IoWrite : public TempFiles {};

TEST_F(IoWrite, MeshRoundTrips) {
  Mesh mesh = sample_mesh();
  for (const bool binary : {true, false}) {
    const std::string file = path(binary ? "binary.ply" : "ascii.ply");
    write_mesh(file, mesh, ClassTable::asprs(), binary);
    const Mesh back = read_mesh(file);
    EXPECT_EQ(back.vertices, mesh.vertices) << binary;
    EXPECT_EQ(back.faces, mesh.faces);
    EXPECT_EQ(back.face_labels, mesh.face_labels);
    EXPECT_TRUE(back.face_instances.empty());
    EXPECT_FALSE(back.double_precision);
  }
  mesh.double_precision = true;
  mesh.vertices[3] = Vec3(650000.123456789, 6860000.456789012, 0.1);
  mesh.face_instances = {4, -1};
  for (const bool binary : {true, false}) {
    const std::string file = path("double.ply");
    write_mesh(file, mesh, ClassTable::sum(), binary);
    const Mesh back = read_mesh(file);
    EXPECT_TRUE(back.double_precision);
    EXPECT_EQ(back.vertices, mesh.vertices) << binary;
    EXPECT_EQ(back.face_instances, mesh.face_instances);
  }
}

TEST_F(IoWrite, LabelSupportAndPointCountsRoundTrip) {
  Mesh mesh = sample_mesh();
  mesh.face_label_share = {0.75f, std::numeric_limits<float>::quiet_NaN()};
  mesh.face_point_counts = {4, 0};
  for (const bool binary : {true, false}) {
    const std::string file = path(binary ? "support.ply" : "support_ascii.ply");
    write_mesh(file, mesh, ClassTable::asprs(), binary);
    EXPECT_NE(read_bytes(file).find("property float label_share\nproperty int point_count\n"), std::string::npos);
    const Mesh back = read_mesh(file);
    EXPECT_EQ(back.face_labels, mesh.face_labels) << binary;
    ASSERT_EQ(back.face_label_share.size(), 2u);
    EXPECT_EQ(back.face_label_share[0], 0.75f);
    EXPECT_TRUE(std::isnan(back.face_label_share[1]));  // a face without points
    EXPECT_EQ(back.face_point_counts, mesh.face_point_counts);
  }
  // Files without them read as before: no values.
  const std::string plain = path("plain.ply");
  write_mesh(plain, sample_mesh(), ClassTable::asprs());
  EXPECT_TRUE(read_mesh(plain).face_label_share.empty());
  EXPECT_TRUE(read_mesh(plain).face_point_counts.empty());
  mesh.face_point_counts = {1};
  expect_input_error([&] { write_mesh(plain, mesh, ClassTable()); }, plain, "face_point_counts has 1 entries for 2 faces");
}

TEST_F(IoWrite, BinaryLayoutAndColours) {
  const std::string file = path("colours.ply");
  write_mesh(file, sample_mesh(), ClassTable::asprs());
  const std::string bytes = read_bytes(file);
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment written by semcollapse\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\nelement face 2\n"
      "property list uchar int vertex_indices\nproperty int label\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  ASSERT_EQ(bytes.substr(0, header.size()), header);
  const std::size_t face_size = 1 + 12 + 4 + 3;
  ASSERT_EQ(bytes.size(), header.size() + 4 * 12 + 2 * face_size);
  const std::size_t first_face = header.size() + 4 * 12;
  EXPECT_EQ(bytes[first_face], 3);
  const auto rgb = [&](int face) {
    const std::string at = bytes.substr(first_face + face * face_size + 17, 3);
    return std::array<std::uint8_t, 3>{std::uint8_t(at[0]), std::uint8_t(at[1]), std::uint8_t(at[2])};
  };
  EXPECT_EQ(rgb(0), ClassTable::asprs().lookup(6).rgb);
  EXPECT_EQ(rgb(1), ClassTable::asprs().lookup(2).rgb);
}

TEST_F(IoWrite, UnlabeledMeshIsUnknown) {
  Mesh mesh = sample_mesh();
  mesh.face_labels.clear();
  const std::string file = path("unlabeled.ply");
  write_mesh(file, mesh, ClassTable());
  EXPECT_EQ(read_mesh(file).face_labels, (std::vector<int>{-1, -1}));
  mesh.face_labels = {1};
  expect_input_error([&] { write_mesh(file, mesh, ClassTable()); }, file,
                     "face_labels has 1 entries for 2 faces");
}

TEST_F(IoWrite, FailedWriteLeavesNothing) {
  const std::string no_dir = path("missing/out.ply");
  expect_input_error([&] { write_mesh(no_dir, sample_mesh(), ClassTable()); }, no_dir, "does not exist");
  EXPECT_FALSE(fs::exists(no_dir));
  EXPECT_TRUE(fs::is_empty(dir_));

  const std::string is_dir = path("taken");
  fs::create_directory(is_dir);
  fs::create_directory(is_dir + "/inside");  // a non-empty directory cannot be replaced by a file
  expect_input_error([&] { write_mesh(is_dir, sample_mesh(), ClassTable()); }, is_dir, "is a directory");
  EXPECT_TRUE(fs::is_directory(is_dir));
  EXPECT_TRUE(leftovers(dir_).empty());
}

TEST_F(IoWrite, ReplacesAnExistingFile) {
  const std::string file = write("existing.ply", "old content");
  write_mesh(file, sample_mesh(), ClassTable());
  EXPECT_EQ(read_mesh(file).faces.size(), 2u);
  EXPECT_TRUE(leftovers(dir_).empty());
}

TEST_F(IoWrite, PointsRoundTrip) {
  PointCloud cloud;
  cloud.points = {{650000.123, 6860000.456, 12.5}, {-1e-9, 0, 1e300}};
  cloud.labels = {3, -1};
  for (const bool with_instances : {false, true}) {
    cloud.instances = with_instances ? std::vector<int>{7, 8} : std::vector<int>{};
    for (const bool binary : {true, false}) {
      const std::string file = path("points.ply");
      write_points(file, cloud, binary);
      const PointCloud back = read_points(file);
      EXPECT_EQ(back.points, cloud.points);
      EXPECT_EQ(back.labels, cloud.labels);
      EXPECT_EQ(back.label_property, "label");
      EXPECT_EQ(back.instances, cloud.instances);
      EXPECT_EQ(back.instance_property, with_instances ? "instance" : "");
    }
  }
  cloud.labels.pop_back();
  const std::string file = path("bad.ply");
  expect_input_error([&] { write_points(file, cloud); }, file, "labels has 1 entries for 2 points");
  EXPECT_FALSE(fs::exists(file));
}

// ------------------------------------------------------------ real datasets

namespace {

/// The shared datasets beside the repository (../shared/datasets), when present.
fs::path dataset(const std::string& name) {
  return fs::path(__FILE__).parent_path() / "../../../shared/datasets" / name;
}

#define REQUIRE_DATASET(file) \
  if (!fs::exists(file)) GTEST_SKIP() << "dataset not found: " << (file)

std::pair<int, int> label_range(const std::vector<int>& labels) {
  const auto [low, high] = std::minmax_element(labels.begin(), labels.end());
  return {*low, *high};
}

}  // namespace

TEST(IoDatasets, Bunny) {
  const fs::path mesh_file = dataset("bunny_mesh.ply"), cloud_file = dataset("bunny_pc_labeled.ply");
  REQUIRE_DATASET(mesh_file);
  const Mesh mesh = read_mesh(mesh_file.string());
  EXPECT_EQ(mesh.vertices.size(), 35947u);
  EXPECT_EQ(mesh.faces.size(), 69451u);
  EXPECT_TRUE(mesh.face_labels.empty());
  const PointCloud cloud = read_points(cloud_file.string());
  EXPECT_EQ(cloud.points.size(), 43712u);
  EXPECT_EQ(cloud.label_property, "p:label");
  EXPECT_EQ(label_range(cloud.labels), std::make_pair(1, 5));
  EXPECT_EQ(cloud.points[0], Vec3(double(-0.0645462f), double(0.0670724f), double(-0.0080832f)));
}

TEST(IoDatasets, Fandisk) {
  const fs::path mesh_file = dataset("fandisk_mesh.ply"), cloud_file = dataset("fandisk_pc_labeled.ply");
  REQUIRE_DATASET(mesh_file);
  const Mesh mesh = read_mesh(mesh_file.string());
  EXPECT_EQ(mesh.vertices.size(), 6475u);
  EXPECT_EQ(mesh.faces.size(), 12946u);
  const PointCloud cloud = read_points(cloud_file.string());
  EXPECT_EQ(cloud.points.size(), 147099u);
  EXPECT_EQ(label_range(cloud.labels), std::make_pair(1, 3));
}
