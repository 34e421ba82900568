// Which reader a file goes to: by a magic number (or what stands for one), else by the extension,
// else by what the content looks like;
// and what the mesh readers share: numbers, text tokens, welding, class names.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse {

using detail::has_ply_magic;
using detail::load_file;

namespace detail {

namespace {

/// What the whole of `token` spells as a T; a leading '+' (which from_chars refuses) is allowed.
template <class T>
std::optional<T> parse_whole(std::string_view token) {
  if (!token.empty() && token[0] == '+') {
    token.remove_prefix(1);
    if (!token.empty() && (token[0] == '+' || token[0] == '-')) return std::nullopt;
  }
  T value;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

}  // namespace

std::optional<double> parse_number(std::string_view token) { return parse_whole<double>(token); }

std::optional<long long> parse_integer(std::string_view token) { return parse_whole<long long>(token); }

void TextTokens::skip_blanks(bool across_lines) {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      if (!across_lines) return;
      ++next_line_;
    } else if (comments_ && c == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      continue;
    } else if (c != ' ' && c != '\t' && c != '\r' && c != '\f' && c != '\v') {
      return;
    }
    ++pos_;
  }
}

std::string_view TextTokens::next() {
  skip_blanks(true);
  line_ = next_line_;
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
         !(comments_ && text_[pos_] == '#'))
    ++pos_;
  return text_.substr(start, pos_ - start);
}

bool TextTokens::more_on_line() {
  skip_blanks(false);
  return pos_ < text_.size() && text_[pos_] != '\n';
}

void TextTokens::skip_line() {
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  if (pos_ < text_.size()) {
    ++pos_;
    ++next_line_;
  }
}

std::size_t Welder::Hash::operator()(const Vec3& p) const {
  std::size_t h = 0;
  for (int axis = 0; axis < 3; ++axis)  // + 0.0: -0 hashes as +0, which it equals
    h = h * 1000003u ^ std::hash<double>()(p[axis] + 0.0);
  return h;
}

int Welder::add(const Vec3& position) {
  ++corners_;
  const auto [found, added] = index_.emplace(position, static_cast<int>(vertices_.size()));
  if (added) vertices_.push_back(position);
  return found->second;
}

int ClassNames::label(const std::string& raw) {
  const std::size_t first = raw.find_first_not_of(" \t\r\n"), last = raw.find_last_not_of(" \t\r\n");
  if (first == std::string::npos) return -1;
  const std::string name = raw.substr(first, last - first + 1);
  if (const std::optional<int> id = table_.find(name)) return *id;
  if (same_name(name, "unknown")) return -1;
  const int id = table_.add(name);
  added_[name] = id;
  return id;
}

void ClassNames::name(int id, const std::string& name) {
  if (id == -1 || name.empty() || table_.classes().count(id)) return;
  table_.insert(id, {name, table_.lookup(id).rgb});
  added_[name] = id;
}

bool needs_double(const std::vector<Vec3>& vertices) {
  return std::any_of(vertices.begin(), vertices.end(), [](const Vec3& v) {
    return v.cast<float>().cast<double>() != v;
  });
}

void drop_empty_semantics(Mesh& mesh) {
  const auto none = [](const std::vector<int>& values) {
    return std::all_of(values.begin(), values.end(), [](int value) { return value == -1; });
  };
  if (none(mesh.face_labels)) mesh.face_labels.clear();
  if (none(mesh.face_instances)) mesh.face_instances.clear();
}

}  // namespace detail

namespace {

enum class MeshFormat { Ply, Obj, Off, StlAscii, StlBinary, Gltf };

std::string extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// The first keyword of the text's first line that is neither blank nor a comment.
std::string_view first_keyword(const std::string& bytes) {
  detail::TextTokens tokens(std::string_view(bytes).substr(0, 4096), true);
  return tokens.next();
}

/// A format the content shows for certain: a magic number, an OFF header, a binary STL's exact size.
std::optional<MeshFormat> by_magic(const std::string& bytes) {
  if (has_ply_magic(bytes)) return MeshFormat::Ply;
  if (bytes.compare(0, 4, "glTF") == 0) return MeshFormat::Gltf;
  if (detail::has_off_magic(bytes)) return MeshFormat::Off;
  if (detail::has_binary_stl_size(bytes)) return MeshFormat::StlBinary;
  return std::nullopt;
}

/// A format the content suggests (a leading word, JSON, an OBJ keyword), for a file whose extension says none.
std::optional<MeshFormat> by_look(const std::string& bytes) {
  if (detail::is_ascii_stl(bytes)) return MeshFormat::StlAscii;
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && bytes[first] == '{') return MeshFormat::Gltf;  // JSON: a .gltf
  static const char* const obj_keywords[] = {"v", "vn", "vt", "f", "o", "g", "s", "usemtl", "mtllib"};
  const std::string_view keyword = first_keyword(bytes);
  for (const char* obj : obj_keywords)
    if (keyword == obj) return MeshFormat::Obj;
  return std::nullopt;
}

std::optional<MeshFormat> by_extension(const std::string& path) {
  const std::string ext = extension(path);
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".stl") return MeshFormat::StlBinary;  // no magic: its size check names what is wrong
  if (ext == ".glb" || ext == ".gltf") return MeshFormat::Gltf;
  return std::nullopt;
}

MeshFormat mesh_format(const std::string& path, const std::string& bytes) {
  if (bytes.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path + ": empty file");
  if (const auto format = by_magic(bytes)) return *format;
  const std::optional<MeshFormat> named = by_extension(path);
  if (named == MeshFormat::StlBinary && detail::is_ascii_stl(bytes)) return MeshFormat::StlAscii;
  if (named) return *named;
  if (const auto format = by_look(bytes)) return *format;
  throw InputError(path + ": not a mesh format this reader knows (PLY, OBJ, OFF, STL, glTF)");
}

constexpr const char* kFormatNames[] = {"PLY", "OBJ", "OFF", "STL", "STL", "glTF"};  // in MeshFormat's order

}  // namespace

const std::vector<std::string>& label_property_names() {
  static const std::vector<std::string> names = {
      "label", "p:label", "scalar_label", "classification", "scalar_classification", "class", "semantic"};
  return names;
}

const std::vector<std::string>& instance_property_names() {
  static const std::vector<std::string> names = {"instance", "instance_id", "scalar_instance", "object",
                                                 "object_id"};
  return names;
}

Mesh read_mesh_bytes(const std::string& path, const std::string& bytes, const MeshReadOptions& options,
                     MeshReadReport* report) {
  const MeshFormat format = mesh_format(path, bytes);
  detail::ClassNames names(options.classes);
  std::size_t welded = 0;
  Mesh mesh;
  switch (format) {
    case MeshFormat::Ply: mesh = detail::read_ply_mesh(path, bytes); break;
    case MeshFormat::Obj: mesh = detail::read_obj_mesh(path, bytes, names); break;
    case MeshFormat::Off: mesh = detail::read_off_mesh(path, bytes); break;
    case MeshFormat::StlAscii:
    case MeshFormat::StlBinary:
      mesh = detail::read_stl_mesh(path, bytes, format == MeshFormat::StlBinary, welded);
      break;
    case MeshFormat::Gltf: mesh = detail::read_gltf_mesh(path, bytes, names, welded); break;
  }
  if (report) *report = {kFormatNames[static_cast<int>(format)], welded, names.added(), names.table()};
  return mesh;
}

Mesh read_mesh(const std::string& path, const MeshReadOptions& options, MeshReadReport* report) {
  return read_mesh_bytes(path, load_file(path), options, report);
}

PointCloud read_points(const std::string& path, const PointReadOptions& options) {
  return read_points_bytes(path, load_file(path), options);
}

namespace {

PointCloud read_points_as_stored(const std::string& path, const std::string& bytes, const PointReadOptions& options) {
  if (bytes.compare(0, 4, "LASF") == 0)  // LAZ: a LAS file whose point format has a compression bit
    return detail::is_laz(bytes) ? detail::read_laz_points(path, bytes, options)
                                 : detail::read_las_points(path, bytes, options);
  if (has_ply_magic(bytes)) return detail::read_ply_points(path, bytes, options);
  throw InputError(path + ": neither a PLY nor a LAS file");
}

/// A LAS or LAZ file whose every point was left out: how many, and why.
InputError nothing_kept(const std::string& path, const PointCloud& cloud) {
  const std::string withheld = "flagged withheld (the LAS specification's deleted points)";
  if (cloud.noise.empty())
    return InputError(path + ": all " + std::to_string(cloud.withheld) + " points are " + withheld);
  std::size_t noise = 0;
  std::string classes;
  for (const auto& [label, count] : cloud.noise) {
    noise += count;
    classes += (classes.empty() ? "" : ", ") + std::to_string(label);
  }
  std::string text = path + ": all " + std::to_string(noise + cloud.withheld) + " points are left out: " +
                     std::to_string(noise) + " of noise classes (" + classes + ")";
  if (cloud.withheld > 0) text += ", " + std::to_string(cloud.withheld) + " " + withheld;
  return InputError(text);
}

}  // namespace

PointCloud read_points_bytes(const std::string& path, const std::string& bytes, const PointReadOptions& options) {
  PointCloud cloud = read_points_as_stored(path, bytes, options);
  if (cloud.points.empty() && (cloud.withheld > 0 || !cloud.noise.empty())) throw nothing_kept(path, cloud);
  map_classes(options.class_map, cloud.labels);
  return cloud;
}

}  // namespace semcollapse
