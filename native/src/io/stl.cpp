// Reading STL meshes, ascii and binary. STL keeps every triangle's corners apart: corners at
// identical positions are welded into one vertex while reading, so that the mesh has its edges.
// No labels; the facet normals are ignored (the corners' order gives the orientation).
#include <cmath>
#include <cstdint>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse {
namespace {

using detail::printable;
using detail::same_name;

constexpr std::size_t kHeaderSize = 84, kTriangleSize = 50;  // binary: 80 bytes, a uint32 count; 50 a triangle

std::uint64_t binary_size(const std::string& bytes) {
  return kHeaderSize + kTriangleSize * std::uint64_t{detail::load<std::uint32_t>(bytes.data() + 80, false)};
}

Mesh binary_stl(const std::string& path, const std::string& bytes, std::size_t& welded) {
  if (bytes.size() < kHeaderSize) throw InputError(path + ": binary STL shorter than its 84-byte header");
  const std::uint32_t triangles = detail::load<std::uint32_t>(bytes.data() + 80, false);
  if (binary_size(bytes) != bytes.size())
    throw InputError(path + ": binary STL of " + std::to_string(triangles) + " triangles takes " +
                     std::to_string(binary_size(bytes)) + " bytes, the file has " + std::to_string(bytes.size()) +
                     (bytes.size() < binary_size(bytes) ? " (truncated)" : ""));
  if (triangles == 0) throw InputError(path + ": no faces (not a mesh)");
  detail::Welder welder;
  Mesh mesh;
  mesh.faces.reserve(triangles);
  for (std::uint32_t t = 0; t < triangles; ++t) {
    const char* corner = bytes.data() + kHeaderSize + kTriangleSize * t + 12;  // after the normal
    Face face;
    for (int c = 0; c < 3; ++c, corner += 12) {
      const Vec3 p(detail::load<float>(corner, false), detail::load<float>(corner + 4, false),
                   detail::load<float>(corner + 8, false));
      if (!p.allFinite()) throw InputError(path + ": triangle " + std::to_string(t + 1) + ": non-finite coordinate");
      face[c] = welder.add(p);
    }
    mesh.faces.push_back(face);
  }
  welded = welder.welded();
  mesh.vertices = std::move(welder.vertices());
  return mesh;
}

class AsciiStl {
 public:
  AsciiStl(const std::string& path, const std::string& bytes) : path_(path), tokens_(bytes, false) {}

  Mesh read(std::size_t& welded) {
    expect("solid");
    tokens_.skip_line();  // the solid's name
    for (std::string_view keyword = tokens_.next();; keyword = tokens_.next()) {
      if (keyword.empty()) throw error("the file ends before 'endsolid' (truncated?)");
      if (same_name(keyword, "endsolid")) {
        tokens_.skip_line();
        const std::string_view next = tokens_.next();
        if (next.empty()) break;
        if (!same_name(next, "solid")) throw error("expected 'solid' or the end after 'endsolid', got '" +
                                                   printable(next) + "'");
        tokens_.skip_line();
        continue;
      }
      if (!same_name(keyword, "facet")) throw error("expected 'facet' or 'endsolid', got '" + printable(keyword) + "'");
      facet();
    }
    if (mesh_.faces.empty()) throw InputError(path_ + ": no faces (not a mesh)");
    welded = welder_.welded();
    mesh_.vertices = std::move(welder_.vertices());
    return std::move(mesh_);
  }

 private:
  InputError error(const std::string& why) const {
    return InputError(path_ + ": STL line " + std::to_string(tokens_.line()) + ": " + why);
  }

  void expect(const char* keyword) {
    const std::string_view token = tokens_.next();
    if (!same_name(token, keyword))
      throw error(std::string("expected '") + keyword + "', got " +
                  (token.empty() ? "the end of the file" : "'" + printable(token) + "'"));
  }

  Vec3 point() {
    Vec3 p;
    for (int axis = 0; axis < 3; ++axis) {
      const std::string_view token = tokens_.next();
      if (token.empty()) throw error("the file ends inside a facet (truncated?)");
      const std::optional<double> value = detail::parse_number(token);
      if (!value) throw error("bad number '" + printable(token) + "'");
      if (!std::isfinite(*value)) throw error("non-finite value '" + printable(token) + "'");
      p[axis] = *value;
    }
    return p;
  }

  /// A facet after its keyword: a normal (ignored), a loop of three or more vertices (fanned).
  void facet() {
    expect("normal");
    point();
    expect("outer");
    expect("loop");
    std::vector<int> corners;
    std::string_view keyword = tokens_.next();
    for (; same_name(keyword, "vertex"); keyword = tokens_.next()) corners.push_back(welder_.add(point()));
    if (!same_name(keyword, "endloop"))
      throw error("expected 'vertex' or 'endloop', got " +
                  (keyword.empty() ? std::string("the end of the file") : "'" + printable(keyword) + "'"));
    if (corners.size() < 3) throw error("facet with " + std::to_string(corners.size()) + " vertices");
    for (std::size_t k = 2; k < corners.size(); ++k) mesh_.faces.push_back({corners[0], corners[k - 1], corners[k]});
    expect("endfacet");
  }

  const std::string& path_;
  detail::TextTokens tokens_;
  detail::Welder welder_;
  Mesh mesh_;
};

}  // namespace

namespace detail {

bool is_ascii_stl(const std::string& bytes) {
  TextTokens tokens(std::string_view(bytes).substr(0, 256), false);
  return same_name(tokens.next(), "solid");
}

bool has_binary_stl_size(const std::string& bytes) {
  return bytes.size() >= kHeaderSize && binary_size(bytes) == bytes.size();
}

Mesh read_stl_mesh(const std::string& path, const std::string& bytes, bool binary, std::size_t& welded) {
  if (binary) return binary_stl(path, bytes, welded);
  return AsciiStl(path, bytes).read(welded);
}

}  // namespace detail
}  // namespace semcollapse
