// The mesh readers beside PLY: OBJ, OFF, STL and glTF, and the choice of reader. Files are written
// by hand here (text or bytes); tests/python/test_readers.py reads files of an independent writer.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include "semcollapse/errors.hpp"
#include "semcollapse/gltf.hpp"
#include "semcollapse/io.hpp"

using namespace semcollapse;
namespace fs = std::filesystem;

namespace {

/// read_mesh_bytes on `content` as a file `name`: read_mesh once it has loaded the file.
Mesh read(const std::string& name, const std::string& content, const MeshReadOptions& options = {},
          MeshReadReport* report = nullptr) {
  return read_mesh_bytes(name, content, options, report);
}

/// The one-line message of the InputError `read` throws; "" when it throws none.
std::string refusal(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

/// Expects an InputError for `content` read as `name`, its message naming `name` first and saying `expected`.
void expect_refused(const std::string& name, const std::string& content, const std::string& expected,
                    bool from_file = false) {
  const std::string message = refusal([&] { from_file ? read_mesh(name) : read(name, content); });
  EXPECT_EQ(message.rfind(name + ": ", 0), 0u) << "expected an InputError naming " << name << ", got: " << message;
  EXPECT_NE(message.find(expected), std::string::npos) << message << " (expected: " << expected << ")";
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

/// A directory for what must be a file (a glb write_gltf writes, a buffer beside a .gltf), removed with it.
struct Scratch {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("semcollapse_readers_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                        "_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
  std::string put(const std::string& name, const std::string& content) const {
    std::ofstream(path(name), std::ios::binary) << content;
    return path(name);
  }
};

struct Case {
  const char* name;
  std::string content;
  const char* expected;
};

void put_float(std::string& out, float value) { out.append(reinterpret_cast<const char*>(&value), 4); }

/// A binary STL of the triangles (three corners each), `header` in its first 80 bytes.
std::string binary_stl(const std::vector<std::array<Vec3, 3>>& triangles, const std::string& header = "") {
  std::string out = header;
  out.resize(80, ' ');
  const std::uint32_t count = static_cast<std::uint32_t>(triangles.size());
  out.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& triangle : triangles) {
    for (int c = 0; c < 3; ++c) put_float(out, 0);
    for (const Vec3& p : triangle)
      for (int c = 0; c < 3; ++c) put_float(out, static_cast<float>(p[c]));
    out += std::string(2, '\0');
  }
  return out;
}

/// Faces as sorted triples of positions, each with its label and instance: the same mesh whatever
/// its vertex order and face order.
std::multiset<std::tuple<std::array<std::array<double, 3>, 3>, int, int>> canonical(const Mesh& mesh) {
  std::multiset<std::tuple<std::array<std::array<double, 3>, 3>, int, int>> out;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    std::array<std::array<double, 3>, 3> corners;
    for (int c = 0; c < 3; ++c) {
      const Vec3& v = mesh.vertices[mesh.faces[f][c]];
      corners[c] = {v.x(), v.y(), v.z()};
    }
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());  // keeps winding
    out.insert({corners, mesh.face_labels.empty() ? -1 : mesh.face_labels[f],
                mesh.face_instances.empty() ? -1 : mesh.face_instances[f]});
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------- OBJ

TEST(Readers, ObjCoordinatesAreExactDoubles) {
  // tinyobjloader's own parser reads 6656944.32 as 6656944.3199999994.
  const std::string obj = "# Lambert-93\nv 651234.25 6617114.73 35.5\nv 651235.5 6656944.32 35.5\n"
                          "v 651234.25 6617115.98 36.125 1.0\nf 1 2 3\n";
  MeshReadReport report;
  const Mesh mesh = read("lambert.obj", obj, {}, &report);
  EXPECT_EQ(report.format, "OBJ");
  ASSERT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.vertices[0].y(), std::strtod("6617114.73", nullptr));
  EXPECT_EQ(mesh.vertices[1].y(), std::strtod("6656944.32", nullptr));
  EXPECT_EQ(mesh.vertices[2].z(), 36.125);
  EXPECT_TRUE(mesh.double_precision);
  EXPECT_TRUE(mesh.face_labels.empty());
  EXPECT_TRUE(mesh.face_instances.empty());
}

TEST(Readers, ObjMaterialsAreClassesAndObjectsInstances) {
  const std::string obj =
      "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
      "o house_a\nusemtl building\nf 1 2 3\nusemtl Ground\nf 1/1 3/2 4/3\n"
      "o house_b\nusemtl RoofSurface\nf 2//1 5//1 3//1\n"
      "o house_a\nusemtl Roof_Surface\nf -3 -2 -4\nusemtl shed\nf 1 2 5 4\n";
  MeshReadReport report;
  const Mesh mesh = read("city.obj", obj, {}, &report);
  ASSERT_EQ(mesh.faces.size(), 6u);  // the quad is two triangles
  EXPECT_EQ(mesh.faces[3], (Face{2, 3, 1}));  // negative indices count back from the last vertex
  EXPECT_EQ(mesh.faces[4], (Face{0, 1, 4}));
  EXPECT_EQ(mesh.faces[5], (Face{0, 4, 3}));
  // ASPRS names building 6 and ground 2; the others get ids above 18, in order of appearance.
  EXPECT_EQ(mesh.face_labels, (std::vector<int>{6, 2, 19, 19, 20, 20}));
  EXPECT_EQ(mesh.face_instances, (std::vector<int>{0, 0, 1, 2, 2, 2})) << "each o statement an object";
  EXPECT_EQ(report.added_classes, (std::map<std::string, int>{{"RoofSurface", 19}, {"shed", 20}}));
  EXPECT_EQ(report.classes.lookup(19).name, "RoofSurface");
  EXPECT_EQ(report.classes.lookup(6).name, "building");

  // A table naming the material gives its class; no new id.
  ClassTable table({{1, {"roof", {200, 0, 0}, {"RoofSurface"}}}, {2, {"shed", {0, 0, 200}}}});
  const Mesh named = read("city.obj", obj, {table}, &report);
  EXPECT_EQ(named.face_labels, (std::vector<int>{3, 4, 1, 1, 2, 2}));
  EXPECT_EQ(report.added_classes, (std::map<std::string, int>{{"building", 3}, {"Ground", 4}}));
}

TEST(Readers, ObjGroupsAreInstancesWhenThereIsNoObject) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\ng wall\nf 1 2 3\ng roof\nf 1 2 3\ng wall\nf 1 2 3\n";
  const Mesh groups = read("groups.obj", obj);
  EXPECT_EQ(groups.face_instances, (std::vector<int>{-1, 0, 1, 0}));
  EXPECT_TRUE(groups.face_labels.empty());
  const Mesh objects = read("both.obj", "o a\n" + obj);
  EXPECT_EQ(objects.face_instances, (std::vector<int>{0, 0, 0, 0})) << "objects win over groups";
  const Mesh crlf = read("crlf.obj", "v 0 0 0\r\nv 1 0 0\r\nv 1 1 0.5\r\nusemtl water\r\nf 1 2 3\r\n");
  EXPECT_EQ(crlf.vertices[2].z(), 0.5);
  EXPECT_EQ(crlf.face_labels, (std::vector<int>{9}));
}

TEST(Readers, ObjMalformed) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const Case cases[] = {
      {"empty", "", "empty file"},
      {"comments", "# nothing\n", "no faces"},
      {"vertices_only", v, "no faces"},
      {"two_coordinates", "v 0 0\n", "OBJ line 1: vertex with 2 coordinates"},
      {"nan", v + "v 0 nan 1\nf 1 2 3\n", "OBJ line 4: non-finite coordinate 'nan'"},
      {"bad_number", "v 0 0 0\nv 1 0x1 0\n", "OBJ line 2: bad number '0x1'"},
      {"index_zero", v + "f 0 1 2\n", "OBJ line 4: vertex index 0 out of range"},
      {"index_too_big", v + "f 1 2 4\n", "vertex index 4 out of range (3 vertices so far)"},
      {"index_too_negative", v + "f -1 -2 -4\n", "vertex index -4 out of range"},
      {"bad_index", v + "f 1 2 x\n", "bad vertex index 'x'"},
      {"two_corners", v + "f 1 2\n", "face with 2 corners"},
      {"truncated", v + "f 1 2 3\nf 1 2", "OBJ line 5: face with 2 corners"},
  };
  for (const Case& c : cases) expect_refused(std::string(c.name) + ".obj", c.content, c.expected);
}

// ---------------------------------------------------------------- OFF

TEST(Readers, OffAsciiVariants) {
  const std::string off = "OFF\n# a comment\n4 2 0\n0 0 0\n1 0 0\n1 1 0.25\n0 1 0\n3 0 1 2\n4 0 1 2 3 255 0 0\n";
  MeshReadReport report;
  const Mesh mesh = read("quad.off", off, {}, &report);
  EXPECT_EQ(report.format, "OFF");
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[2], Vec3(1, 1, 0.25));
  EXPECT_EQ(mesh.faces, (std::vector<Face>{{0, 1, 2}, {0, 1, 2}, {0, 2, 3}}));
  EXPECT_TRUE(mesh.face_labels.empty());
  // COFF: a colour after each vertex; counts on the header line; no edge count.
  const Mesh coloured =
      read("c.off", "COFF 3 1\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 6617114.73 0 0 255 255\n3 2 1 0\n");
  EXPECT_EQ(coloured.vertices[2].z(), std::strtod("6617114.73", nullptr));
  EXPECT_EQ(coloured.faces, (std::vector<Face>{{2, 1, 0}}));
  EXPECT_TRUE(coloured.double_precision);
  // The content decides, whatever the name.
  EXPECT_EQ(read("named.obj", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n").faces.size(), 1u);
}

TEST(Readers, OffMalformed) {
  const std::string v = "0 0 0\n1 0 0\n0 1 0\n";
  const Case cases[] = {
      {"no_counts", "OFF\n", "the file ends before the vertex count"},
      {"bad_count", "OFF\n3 x 0\n", "bad face count 'x'"},
      {"no_faces", "OFF\n3 0 0\n" + v, "no faces"},
      {"truncated_vertices", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "the file ends at vertex 3 of 3"},
      {"short_vertex", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "OFF line 4: the line ends before z"},
      {"truncated_faces", "OFF\n3 2 0\n" + v + "3 0 1 2\n", "the file ends at face 2 of 2"},
      {"short_face", "OFF\n3 1 0\n" + v + "3 0 1\n", "the line ends before corner 3 of 3"},
      {"bad_index", "OFF\n3 1 0\n" + v + "3 0 1 3\n", "OFF line 6: vertex index 3 out of range (3 vertices)"},
      {"negative_index", "OFF\n3 1 0\n" + v + "3 0 -1 2\n", "vertex index -1 out of range"},
      {"two_corners", "OFF\n3 1 0\n" + v + "2 0 1\n", "face with 2 corners"},
      {"nan", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "OFF line 4: non-finite coordinate 'nan'"},
      {"bad_number", "OFF\n3 1 0\n0 0 0\n1 0 z\n0 1 0\n3 0 1 2\n", "bad number 'z'"},
      {"binary", "OFF BINARY\n", "binary OFF is not supported"},
      {"four_d", "4OFF\n3 1 0\n", "4OFF"},
      {"extra", "OFF\n3 1 0\n" + v + "3 0 1 2\n3 0 1 2\n", "after the 1 faces the header declares"},
  };
  for (const Case& c : cases) expect_refused(std::string(c.name) + ".off", c.content, c.expected);
}

// ---------------------------------------------------------------- STL

TEST(Readers, StlCornersAreWelded) {
  const std::vector<std::array<Vec3, 3>> triangles = {
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0.5)}, {Vec3(0, 0, 0), Vec3(1, 1, 0.5), Vec3(-0.0, 1, 0)}};
  std::string ascii = "solid two\n";
  for (const auto& t : triangles) {
    ascii += "  facet normal 0 0 1\n    outer loop\n";
    for (const Vec3& p : t) ascii += "      vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
                                     std::to_string(p.z()) + "\n";
    ascii += "    endloop\n  endfacet\n";
  }
  ascii += "endsolid two\n";
  // The binary header may start with "solid": its exact size tells it apart.
  for (const auto& [name, content] : {std::pair<std::string, std::string>{"ascii.stl", ascii},
                                      {"binary.stl", binary_stl(triangles)},
                                      {"solid_header.stl", binary_stl(triangles, "solid but binary")},
                                      {"binary.dat", binary_stl(triangles)}}) {
    MeshReadReport report;
    const Mesh mesh = read(name, content, {}, &report);
    EXPECT_EQ(report.format, "STL") << name;
    EXPECT_EQ(report.welded_corners, 2u) << name;
    ASSERT_EQ(mesh.vertices.size(), 4u) << name;
    EXPECT_EQ(mesh.faces, (std::vector<Face>{{0, 1, 2}, {0, 2, 3}})) << name;
    EXPECT_EQ(mesh.vertices[2], Vec3(1, 1, 0.5)) << name;
    EXPECT_TRUE(mesh.face_labels.empty());
  }
}

TEST(Readers, StlMalformed) {
  const std::vector<std::array<Vec3, 3>> one = {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}};
  std::string nan = binary_stl(one);
  const float not_a_number = std::nanf("");
  std::memcpy(&nan[84 + 12 + 4], &not_a_number, 4);
  const std::string facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  const Case cases[] = {
      {"empty", "", "empty file"},
      {"short", std::string(40, 'x'), "binary STL shorter than its 84-byte header"},
      {"truncated_binary", binary_stl(one).substr(0, 120), "binary STL of 1 triangles takes 134 bytes, the file has 120 (truncated)"},
      {"no_triangles", binary_stl({}), "no faces"},
      {"nan_binary", nan, "triangle 1: non-finite coordinate"},
      {"truncated_ascii", "solid x\n" + facet.substr(0, 50), "the file ends inside a facet"},
      {"no_endsolid", "solid x\n" + facet, "the file ends before 'endsolid'"},
      {"bad_number", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 zero 0\n", "STL line 4: bad number 'zero'"},
      {"nan_ascii", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 nan 0\n", "non-finite value 'nan'"},
      {"two_vertices", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n", "facet with 2 vertices"},
      {"no_facets", "solid x\nendsolid x\n", "no faces"},
      {"bad_keyword", "solid x\nfacets normal 0 0 1\n", "expected 'facet' or 'endsolid', got 'facets'"},
  };
  for (const Case& c : cases) expect_refused(std::string(c.name) + ".stl", c.content, c.expected);
}

// ---------------------------------------------------------------- glTF

namespace {

/// A labeled mesh at Lambert-93 coordinates: two instances of a building over ground.
Mesh lambert_mesh() {
  Mesh mesh;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) mesh.vertices.emplace_back(651234.25 + 1.5 * i, 6617114.73 + 1.25 * j, 35.5 + 0.125 * i * j);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) {
      const int a = 3 * i + j;
      mesh.faces.push_back({a, a + 3, a + 4});
      mesh.faces.push_back({a, a + 4, a + 1});
      for (int k = 0; k < 2; ++k) {
        mesh.face_labels.push_back(i == 0 ? 2 : 6);
        mesh.face_instances.push_back(i == 0 ? -1 : i);
      }
    }
  return mesh;
}

}  // namespace

TEST(Readers, GltfRoundTripsWriteGltf) {
  const Mesh mesh = lambert_mesh();
  const Scratch scratch;
  const std::string file = scratch.path("city.glb");
  write_gltf(file, mesh, ClassTable::asprs());
  MeshReadReport report;
  const Mesh back = read_mesh(file, {}, &report);
  EXPECT_EQ(report.format, "glTF");
  EXPECT_EQ(back.vertices.size(), mesh.vertices.size());
  EXPECT_EQ(report.welded_corners, 3 * mesh.faces.size() - mesh.vertices.size());
  EXPECT_TRUE(report.added_classes.empty());
  EXPECT_TRUE(back.double_precision);
  // The writer stores float32 around a whole-unit origin: positions come back as exactly as that allows.
  Mesh rounded = mesh;
  const Vec3 origin(651237, 6617116, 36);  // the rounded centre of the box
  for (Vec3& v : rounded.vertices) v = origin + (v - origin).cast<float>().cast<double>();
  EXPECT_EQ(canonical(back), canonical(rounded));
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    EXPECT_LT((rounded.vertices[v] - mesh.vertices[v]).norm(), 1e-6);
}

TEST(Readers, GltfClassNamesTheTableLacksAreAdded) {
  Mesh mesh = lambert_mesh();
  mesh.face_instances.clear();
  for (int& label : mesh.face_labels) label = label == 6 ? 42 : label;
  const Scratch scratch;
  const std::string file = scratch.path("custom.glb");
  write_gltf(file, mesh, ClassTable({{42, {"roof", {1, 2, 3}}}}));
  MeshReadReport report;
  const Mesh back = read_mesh(file, {}, &report);
  EXPECT_EQ(std::set<int>(back.face_labels.begin(), back.face_labels.end()), (std::set<int>{2, 42}));
  EXPECT_TRUE(back.face_instances.empty()) << "no instance in the file";
  EXPECT_EQ(report.added_classes, (std::map<std::string, int>{{"roof", 42}}));
  EXPECT_EQ(report.classes.lookup(42).name, "roof");
  Mesh unlabeled = lambert_mesh();
  unlabeled.face_labels.clear();
  unlabeled.face_instances.clear();
  write_gltf(file, unlabeled, ClassTable::asprs());
  EXPECT_TRUE(read_mesh(file).face_labels.empty());
}

namespace {

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t value = 0;
    for (std::size_t k = 0; k < 3; ++k) value = value << 8 | (k < n ? static_cast<std::uint8_t>(bytes[i + k]) : 0);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[(value >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

/// A .gltf of one primitive (float positions, ushort indices, material "WallSurface"), its buffer a
/// data URI; `nodes` the nodes' JSON, `extra` more top-level members, `count` the index accessor's count.
std::string quad_buffer(const std::vector<float>& positions, const std::vector<std::uint16_t>& indices) {
  std::string buffer;
  for (const float v : positions) put_float(buffer, v);
  for (const std::uint16_t i : indices) buffer.append(reinterpret_cast<const char*>(&i), 2);
  return buffer;
}

/// `uri`: the buffer's, when it is not to be a data URI.
std::string quad_gltf(const std::string& nodes, const std::vector<float>& positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0},
                      const std::vector<std::uint16_t>& indices = {0, 1, 2, 0, 2, 3}, const std::string& extra = "",
                      std::size_t count = 0, const std::string& uri = "") {
  const std::string buffer = quad_buffer(positions, indices);
  const std::string p = std::to_string(4 * positions.size()), n = std::to_string(2 * indices.size());
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [)" + nodes +
         R"(], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
  "materials": [{"name": "WallSurface"}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": )" + std::to_string(positions.size() / 3) +
         R"(, "type": "VEC3"}, {"bufferView": 1, "componentType": 5123, "count": )" +
         std::to_string(count ? count : indices.size()) + R"(, "type": "SCALAR"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": )" + p + R"(}, {"buffer": 0, "byteOffset": )" + p +
         R"(, "byteLength": )" + n + R"(}],
  "buffers": [{"byteLength": )" + std::to_string(buffer.size()) +
         R"(, "uri": ")" + (uri.empty() ? "data:application/octet-stream;base64," + base64(buffer) : uri) +
         R"("}])" + extra + "}";
}

}  // namespace

TEST(Readers, GltfNodeTransformsAndMaterialClasses) {
  // Translated and scaled (in glTF's y-up frame), its parent moving it on.
  const std::string nodes = R"({"children": [1], "translation": [10, 0, 0]}, {"mesh": 0, "scale": [2, 2, 2], "translation": [0, 5, 0]})";
  ClassTable table({{7, {"wall", {9, 9, 9}, {"WallSurface"}}}});
  MeshReadReport report;
  const Mesh mesh = read("quad.gltf", quad_gltf(nodes), {table}, &report);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  // glTF (x, y, z) -> (x, -z, y): the translation's y (up) becomes z.
  EXPECT_EQ(mesh.vertices[2], Vec3(12, 0, 7));
  EXPECT_EQ(mesh.faces, (std::vector<Face>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(mesh.face_labels, (std::vector<int>{7, 7}));
  EXPECT_TRUE(report.added_classes.empty());
  // A buffer in a file beside the .gltf; none from a device.
  const std::vector<float> quad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const Scratch scratch;
  scratch.put("quad.bin", quad_buffer(quad, {0, 1, 2, 0, 2, 3}));
  const Mesh separate =
      read_mesh(scratch.put("separate.gltf", quad_gltf(R"({"mesh": 0})", quad, {0, 1, 2, 0, 2, 3}, "", 0, "quad.bin")));
  EXPECT_EQ(separate.faces.size(), 2u);
  EXPECT_EQ(separate.face_labels, (std::vector<int>{19, 19})) << "WallSurface: not an ASPRS class";
  expect_refused("device.gltf", quad_gltf(R"({"mesh": 0})", quad, {0, 1, 2, 0, 2, 3}, "", 0, "/dev/zero"),
                 "not a valid glTF file");
}

namespace {

/// A glTF quad whose faces are features 0 and 1 of a property table holding only class names and
/// instances, as another writer may give them; `null_id` the feature set's nullFeatureId member.
std::string featured_gltf(const std::string& null_id) {
  std::string buffer;
  for (const float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) put_float(buffer, v);
  for (const std::uint16_t i : {0, 1, 2, 0, 2, 3}) buffer.append(reinterpret_cast<const char*>(&i), 2);
  buffer.resize(64, '\0');
  for (const float id : {0.f, 0.f, 1.f, 1.f}) put_float(buffer, id);  // faces: 0 0 1 -> 0, 0 1 1 -> 1
  buffer += "roofWallSurface";
  buffer.resize(96, '\0');
  for (const std::uint32_t offset : {0u, 4u, 15u}) buffer.append(reinterpret_cast<const char*>(&offset), 4);
  buffer.resize(112, '\0');
  for (const std::int32_t instance : {5, 7}) buffer.append(reinterpret_cast<const char*>(&instance), 4);
  return R"({"asset": {"version": "2.0"}, "extensionsUsed": ["EXT_mesh_features", "EXT_structural_metadata"],
  "extensions": {"EXT_structural_metadata": {
    "schema": {"id": "s", "classes": {"building": {"properties": {
      "class_name": {"type": "STRING"}, "Instance": {"type": "SCALAR", "componentType": "INT32"}}}}},
    "propertyTables": [{"class": "building", "count": 2, "properties": {
      "class_name": {"values": 3, "stringOffsets": 4}, "Instance": {"values": 5}}}]}},
  "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "_FEATURE_ID_0": 2}, "indices": 1,
    "extensions": {"EXT_mesh_features": {"featureIds": [{"featureCount": 2, "attribute": 0, "propertyTable": 0)" +
         null_id + R"(}]}}}]}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
                {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
                {"bufferView": 2, "componentType": 5126, "count": 4, "type": "SCALAR"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12},
                  {"buffer": 0, "byteOffset": 64, "byteLength": 16}, {"buffer": 0, "byteOffset": 80, "byteLength": 15},
                  {"buffer": 0, "byteOffset": 96, "byteLength": 12}, {"buffer": 0, "byteOffset": 112, "byteLength": 8}],
  "buffers": [{"byteLength": 120, "uri": "data:application/octet-stream;base64,)" + base64(buffer) + R"("}]})";
}

}  // namespace

TEST(Readers, GltfFeatureIdsOfAnotherWriter) {
  MeshReadReport report;
  const Mesh mesh = read("features.gltf", featured_gltf(""), {}, &report);
  EXPECT_EQ(mesh.face_labels, (std::vector<int>{19, 20})) << "names the table lacks get new ids";
  EXPECT_EQ(mesh.face_instances, (std::vector<int>{5, 7}));
  EXPECT_EQ(report.added_classes, (std::map<std::string, int>{{"roof", 19}, {"WallSurface", 20}}));
  const Mesh nulled = read("null.gltf", featured_gltf(R"(, "nullFeatureId": 1)"));
  EXPECT_EQ(nulled.face_labels, (std::vector<int>{19, -1}));
  EXPECT_EQ(nulled.face_instances, (std::vector<int>{5, -1}));
}

TEST(Readers, GltfMalformed) {
  const Mesh mesh = lambert_mesh();
  const Scratch scratch;
  const std::string glb = scratch.path("good.glb");
  write_gltf(glb, mesh, ClassTable::asprs());
  std::string bytes;
  {
    std::ifstream in(glb, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string node = R"({"mesh": 0})";
  const std::vector<float> quad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  std::vector<float> nan = quad;
  nan[4] = std::nanf("");
  const Case cases[] = {
      {"truncated", bytes.substr(0, bytes.size() / 2), "not a valid glTF file"},
      {"header_only", bytes.substr(0, 12), "not a valid glTF file"},
      {"not_json", "{\"asset\": ", "not a valid glTF file"},
      {"beyond_view", quad_gltf(node, quad, {0, 1, 2, 0, 2, 3}, "", 7), "indices (accessor 1) reaches beyond its bufferView"},
      {"bad_index", quad_gltf(node, quad, {0, 1, 2, 0, 2, 4}), "index 4 out of range (4 vertices)"},
      {"not_triangles", quad_gltf(node, quad, {0, 1, 2, 0}), "a triangle list of 4 indices"},
      {"nan", quad_gltf(node, nan), "a non-finite position"},
      {"cycle", quad_gltf(R"({"mesh": 0, "children": [0]})"), "the node hierarchy has a cycle"},
      {"bad_node", quad_gltf(R"({"mesh": 3})"), "mesh 3 does not exist"},
      {"draco", quad_gltf(node, quad, {0, 1, 2}, R"(, "extensionsRequired": ["KHR_draco_mesh_compression"])"),
       "requires extension KHR_draco_mesh_compression"},
      {"no_triangles", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}]})", "no triangles"},
  };
  for (const Case& c : cases) expect_refused(std::string(c.name) + ".gltf", c.content, c.expected);
}

// ---------------------------------------------------------------- choosing a reader

TEST(Readers, FormatByMagicThenExtensionThenLook) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  MeshReadReport report;
  const Scratch scratch;
  read_mesh(scratch.put("mesh.txt", obj), {}, &report);
  EXPECT_EQ(report.format, "OBJ") << "OBJ keywords";
  read_mesh(scratch.put("mesh.ply.bak", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                  "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
            {}, &report);
  EXPECT_EQ(report.format, "PLY");
  expect_refused("ascii_as.ply", "solid x\nfacet normal 0 0 1\n", "not a PLY file");
  expect_refused("unknown.xyz", "1 2 3\n", "not a mesh format this reader knows");
  expect_refused("blank.obj", " \n\n", "empty file");
  const std::string missing = scratch.path("missing.obj");
  expect_refused(missing, "", "no such file", true);
  // read_mesh_bytes: the name gives the extension.
  EXPECT_EQ(read_mesh_bytes("memory.obj", obj).faces.size(), 1u);
}

// ---------------------------------------------------------------- real files

namespace {

fs::path dataset(const std::string& name) {
  return fs::path(__FILE__).parent_path() / "../../../shared/datasets/real" / name;
}

}  // namespace

TEST(ReadersReal, ThreeDBagObjKeepsEveryFace) {
  const fs::path file = dataset("3dbag_gelderseplein.obj");
  if (!fs::exists(file)) GTEST_SKIP() << "dataset not found: " << file;
  MeshReadReport report;
  const Mesh mesh = read_mesh(file.string(), {}, &report);
  EXPECT_EQ(mesh.vertices.size(), 10903u);
  EXPECT_EQ(mesh.faces.size(), 24348u);  // duplicates and non-manifold fans included
  ASSERT_EQ(mesh.face_instances.size(), mesh.faces.size());
  EXPECT_EQ(*std::max_element(mesh.face_instances.begin(), mesh.face_instances.end()), 104);
  EXPECT_EQ(std::set<int>(mesh.face_instances.begin(), mesh.face_instances.end()).size(), 105u);
  EXPECT_TRUE(mesh.face_labels.empty()) << "no materials";
  EXPECT_EQ(mesh.vertices[0], Vec3(93231.371, 437198.218, 0.001));
}

TEST(ReadersReal, CgalB9Off) {
  const fs::path file = dataset("cgal_b9/b9_mesh.off");
  if (!fs::exists(file)) GTEST_SKIP() << "dataset not found: " << file;
  const Mesh mesh = read_mesh(file.string());
  EXPECT_EQ(mesh.vertices.size(), 5951u);
  EXPECT_EQ(mesh.faces.size(), 10174u);
  EXPECT_EQ(mesh.vertices[0].x(), std::strtod("-27.28214092287622", nullptr));
}
