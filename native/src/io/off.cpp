// Reading OFF meshes (ascii): the header keyword ([ST][C][N]OFF), the counts (vertices, faces and
// edges, which is ignored), one vertex a line (x y z; the normal, colour or texture coordinates a
// COFF, NOFF or STOFF header adds after them are ignored), one face a line (its corner count, the
// corners from 0, then an optional colour, ignored). '#' starts a comment.
#include <algorithm>
#include <climits>
#include <cmath>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse {
namespace {

using detail::printable;
using detail::TextTokens;

/// The prefix flags of an OFF header keyword ("COFF": "C"), or nothing when `keyword` is none.
std::optional<std::string_view> off_prefix(std::string_view keyword) {
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF") return std::nullopt;
  std::string_view prefix = keyword.substr(0, keyword.size() - 3), rest = prefix;
  for (const std::string_view flag : {"ST", "C", "N", "4", "n"})
    if (rest.substr(0, flag.size()) == flag) rest.remove_prefix(flag.size());
  if (!rest.empty()) return std::nullopt;
  return prefix;
}

class OffReader {
 public:
  OffReader(const std::string& path, const std::string& bytes) : path_(path), tokens_(bytes, true) {}

  Mesh read() {
    const std::string_view prefix = *off_prefix(tokens_.next());
    if (prefix.find('4') != std::string_view::npos) throw error("4OFF (four-dimensional vertices) is not supported");
    if (prefix.find('n') != std::string_view::npos) throw error("nOFF (n-dimensional vertices) is not supported");
    std::string_view first = tokens_.next();
    if (first == "BINARY") throw error("binary OFF is not supported (only ascii OFF)");
    const int vertices = count(first, "vertex count");
    const int faces = count(tokens_.next(), "face count");
    tokens_.skip_line();  // the edge count, which no reader uses
    if (faces == 0) throw InputError(path_ + ": no faces (not a mesh)");
    Mesh mesh;
    mesh.vertices.reserve(std::min<std::size_t>(vertices, 1 << 20));
    for (int v = 0; v < vertices; ++v) mesh.vertices.push_back(vertex(v, vertices));
    for (int f = 0; f < faces; ++f) face(mesh, f, faces);
    if (const std::string_view extra = tokens_.next(); !extra.empty())
      throw error("'" + printable(extra) + "' after the " + std::to_string(faces) + " faces the header declares");
    mesh.double_precision = detail::needs_double(mesh.vertices);
    return mesh;
  }

 private:
  InputError error(const std::string& why) const {
    return InputError(path_ + ": OFF line " + std::to_string(tokens_.line()) + ": " + why);
  }

  /// The next token of the line, which must have one: `what` names it when it is missing.
  std::string_view on_line(const std::string& what) {
    if (!tokens_.more_on_line()) throw error("the line ends before " + what);
    return tokens_.next();
  }

  int count(std::string_view token, const char* what) {
    if (token.empty()) throw error(std::string("the file ends before the ") + what);
    const std::optional<long long> value = detail::parse_integer(token);
    if (!value || *value < 0 || *value > INT_MAX)
      throw error(std::string("bad ") + what + " '" + printable(token) + "'");
    return static_cast<int>(*value);
  }

  Vec3 vertex(int v, int vertices) {
    Vec3 p;
    for (int axis = 0; axis < 3; ++axis) {
      const std::string_view token = axis == 0 ? tokens_.next() : on_line(std::string(1, "xyz"[axis]));
      if (token.empty())
        throw error("the file ends at vertex " + std::to_string(v + 1) + " of " + std::to_string(vertices));
      const std::optional<double> value = detail::parse_number(token);
      if (!value) throw error("bad number '" + printable(token) + "'");
      if (!std::isfinite(*value)) throw error("non-finite coordinate '" + printable(token) + "'");
      p[axis] = *value;
    }
    tokens_.skip_line();
    return p;
  }

  void face(Mesh& mesh, int f, int faces) {
    const std::string_view first = tokens_.next();
    if (first.empty()) throw error("the file ends at face " + std::to_string(f + 1) + " of " + std::to_string(faces));
    const std::optional<long long> corners = detail::parse_integer(first);
    if (!corners) throw error("bad corner count '" + printable(first) + "'");
    if (*corners < 3) throw error("face with " + std::to_string(*corners) + " corners");
    const auto corner = [&](long long k) {
      const std::string_view token = on_line("corner " + std::to_string(k + 1) + " of " + std::to_string(*corners));
      const std::optional<long long> index = detail::parse_integer(token);
      if (!index) throw error("bad vertex index '" + printable(token) + "'");
      if (*index < 0 || *index >= static_cast<long long>(mesh.vertices.size()))
        throw error("vertex index " + std::to_string(*index) + " out of range (" +
                    std::to_string(mesh.vertices.size()) + " vertices)");
      return static_cast<int>(*index);
    };
    const int a = corner(0);
    int previous = corner(1);
    for (long long k = 2; k < *corners; ++k) {  // a fan around the first corner
      const int current = corner(k);
      mesh.faces.push_back({a, previous, current});
      previous = current;
    }
    tokens_.skip_line();  // a colour
  }

  const std::string& path_;
  TextTokens tokens_;
};

}  // namespace

namespace detail {

bool has_off_magic(const std::string& bytes) {
  TextTokens tokens(std::string_view(bytes).substr(0, 4096), true);
  return off_prefix(tokens.next()).has_value();
}

Mesh read_off_mesh(const std::string& path, const std::string& bytes) {
  if (!has_off_magic(bytes)) throw InputError(path + ": not an OFF file (no OFF header)");
  return OffReader(path, bytes).read();
}

}  // namespace detail
}  // namespace semcollapse
