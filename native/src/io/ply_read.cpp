// Reading PLY meshes and point clouds: ascii and binary of either byte order,
// float or double coordinates, polygons fan-triangulated.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>
#include <vector>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse {
namespace {

using detail::has_ply_magic;
using detail::load;
using detail::printable;

// ---- Header ----

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Scalar> parse_scalar(const std::string& name) {
  static const std::pair<const char*, Scalar> names[] = {
      {"char", Scalar::Int8},      {"int8", Scalar::Int8},       {"uchar", Scalar::UInt8},
      {"uint8", Scalar::UInt8},    {"short", Scalar::Int16},     {"int16", Scalar::Int16},
      {"ushort", Scalar::UInt16},  {"uint16", Scalar::UInt16},   {"int", Scalar::Int32},
      {"int32", Scalar::Int32},    {"uint", Scalar::UInt32},     {"uint32", Scalar::UInt32},
      {"float", Scalar::Float32},  {"float32", Scalar::Float32}, {"double", Scalar::Float64},
      {"float64", Scalar::Float64}};
  for (const auto& [n, scalar] : names)
    if (name == n) return scalar;
  return std::nullopt;
}

std::size_t scalar_size(Scalar type) {
  constexpr std::size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};  // in enum order
  return sizes[static_cast<int>(type)];
}

double load_scalar(const char* p, Scalar type, bool big_endian) {
  switch (type) {
    case Scalar::Int8: return load<std::int8_t>(p, big_endian);
    case Scalar::UInt8: return load<std::uint8_t>(p, big_endian);
    case Scalar::Int16: return load<std::int16_t>(p, big_endian);
    case Scalar::UInt16: return load<std::uint16_t>(p, big_endian);
    case Scalar::Int32: return load<std::int32_t>(p, big_endian);
    case Scalar::UInt32: return load<std::uint32_t>(p, big_endian);
    case Scalar::Float32: return load<float>(p, big_endian);
    case Scalar::Float64: break;
  }
  return load<double>(p, big_endian);
}

struct Property {
  std::string name;
  Scalar type;                       // of the value, or of each list item
  std::optional<Scalar> count_type;  // set for a list property
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

enum class Format { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct Header {
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t data_start = 0;  // first byte after the end_header line
};

/// The format a "format" line names; nothing for an unknown one.
std::optional<Format> parse_format(const std::string& name) {
  if (name == "ascii") return Format::Ascii;
  if (name == "binary_little_endian") return Format::BinaryLittleEndian;
  if (name == "binary_big_endian") return Format::BinaryBigEndian;
  return std::nullopt;
}

Header parse_header(const std::string& path, const std::string& bytes) {
  if (!has_ply_magic(bytes)) throw InputError(path + ": not a PLY file");
  Header header;
  bool have_format = false;
  std::size_t pos = bytes.find('\n') + 1;
  for (int line_number = 2;; ++line_number) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) throw InputError(path + ": PLY header has no end_header line");
    std::istringstream line(bytes.substr(pos, eol - pos));
    pos = eol + 1;
    const auto bad = [&](const std::string& why) {
      return InputError(path + ": PLY header line " + std::to_string(line_number) + ": " + why);
    };
    std::string keyword;
    line >> keyword;
    if (keyword == "end_header") break;
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string name;
      line >> name;
      const std::optional<Format> format = parse_format(name);
      if (!format) throw bad("unknown format '" + printable(name) + "'");
      header.format = *format;
      have_format = true;
    } else if (keyword == "element") {
      Element element;
      std::string count;
      line >> element.name >> count;
      const auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), element.count);
      if (element.name.empty() || ec != std::errc() || end != count.data() + count.size())
        throw bad("bad element count '" + printable(count) + "'");
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) throw bad("property before any element");
      Property property;
      std::string type;
      line >> type;
      if (type == "list") {
        std::string count_type;
        line >> count_type >> type;
        property.count_type = parse_scalar(count_type);
        if (!property.count_type || *property.count_type >= Scalar::Float32)
          throw bad("bad list count type '" + printable(count_type) + "'");
      }
      line >> property.name;
      const std::optional<Scalar> scalar = parse_scalar(type);
      if (!scalar) throw bad("unknown type '" + printable(type) + "'");
      if (property.name.empty()) throw bad("property without a name");
      property.type = *scalar;
      header.elements.back().properties.push_back(std::move(property));
    } else {
      throw bad("unknown keyword '" + printable(keyword) + "'");
    }
  }
  if (!have_format) throw InputError(path + ": PLY header has no format line");
  header.data_start = pos;
  return header;
}

const Element* find_element(const Header& header, const std::string& name) {
  for (const Element& element : header.elements)
    if (element.name == name) return &element;
  return nullptr;
}

/// Index of the first of `names` (in priority order) among the element's properties; -1 when none.
int find_property(const Element& element, const std::vector<std::string>& names) {
  for (const std::string& name : names)
    for (std::size_t i = 0; i < element.properties.size(); ++i)
      if (detail::same_name(element.properties[i].name, name)) return static_cast<int>(i);
  return -1;
}

void require_scalar(const std::string& path, const Element& element, int index) {
  const Property& property = element.properties[index];
  if (property.count_type)
    throw InputError(path + ": property '" + printable(property.name) + "' of element '" + printable(element.name) +
                     "' is a list, not a number");
}

std::array<int, 3> coordinate_properties(const std::string& path, const Element& vertex) {
  std::array<int, 3> xyz;
  for (int axis = 0; axis < 3; ++axis) {
    const std::string name(1, "xyz"[axis]);
    xyz[axis] = find_property(vertex, {name});
    if (xyz[axis] < 0) throw InputError(path + ": element 'vertex' has no property '" + name + "'");
    require_scalar(path, vertex, xyz[axis]);
  }
  return xyz;
}

// ---- Data ----

/// A fault in the data section; read_rows adds the file, element and row to it.
struct DataError {
  std::string message;
};

std::string number_text(double value) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, value).ptr);
}

/// The integer a value holds: indices, counts and labels (also when stored as floats) must be whole.
int to_int(double value, const char* what) {
  const double rounded = std::round(value);
  if (!(std::abs(value - rounded) <= 1e-6))
    throw DataError{std::string(what) + " " + number_text(value) + " is not an integer"};
  if (rounded < INT_MIN || rounded > INT_MAX)
    throw DataError{std::string(what) + " " + number_text(value) + " is out of range"};
  return static_cast<int>(rounded);
}

/// The values of the data section in file order, from ascii tokens or binary scalars.
class DataCursor {
 public:
  DataCursor(const std::string& bytes, const Header& header)
      : pos_(bytes.data() + header.data_start), end_(bytes.data() + bytes.size()), format_(header.format) {}

  double next(Scalar type) {
    if (format_ == Format::Ascii) return next_token(type);
    if (left() < scalar_size(type)) throw truncated();
    const double value = load_scalar(pos_, type, format_ == Format::BinaryBigEndian);
    pos_ += scalar_size(type);
    return value;
  }

  /// Throws InputError unless the data ends here (whitespace aside, in ascii): a binary
  /// body read as ascii, or the reverse, rarely has exactly the size the header implies.
  void expect_end(const std::string& path) {
    if (format_ == Format::Ascii)
      while (pos_ != end_ && is_space(*pos_)) ++pos_;
    if (pos_ != end_)
      throw InputError(path + ": " + std::to_string(left()) + " bytes of " +
                       (format_ == Format::Ascii ? "ascii" : "binary") +
                       " data follow the elements the header declares (is the format line right?)");
  }

  /// Reads a list's items into `items`, or skips them when `items` is null.
  void next_list(Scalar type, std::size_t count, std::vector<double>* items) {
    // Every item takes at least one byte: a corrupt count fails here instead of exhausting memory.
    if (left() / (format_ == Format::Ascii ? 1 : scalar_size(type)) < count) throw truncated();
    if (items) {
      items->resize(count);
      for (double& item : *items) item = next(type);
    } else if (format_ == Format::Ascii) {
      for (std::size_t i = 0; i < count; ++i) next_token(type);
    } else {
      pos_ += count * scalar_size(type);
    }
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  std::size_t left() const { return static_cast<std::size_t>(end_ - pos_); }
  DataError truncated() const {
    return DataError{format_ == Format::Ascii ? "truncated ascii data" : "truncated binary data"};
  }

  // A float property is parsed as float, so ascii and binary files of the same data read alike.
  double next_token(Scalar type) {
    while (pos_ != end_ && is_space(*pos_)) ++pos_;
    if (pos_ == end_) throw truncated();
    const char* token = pos_;
    while (pos_ != end_ && !is_space(*pos_)) ++pos_;
    const char* first = *token == '+' ? token + 1 : token;  // from_chars refuses a leading '+'
    double value;
    std::from_chars_result result;
    if (type == Scalar::Float32) {
      float single;
      result = std::from_chars(first, pos_, single);
      value = single;
    } else {
      result = std::from_chars(first, pos_, value);
    }
    if (result.ec != std::errc() || result.ptr != pos_)
      throw DataError{"bad number '" + printable(std::string_view(token, pos_ - token), 24) + "'"};
    return value;
  }

  const char* pos_;
  const char* end_;
  Format format_;
};

struct Row {
  std::vector<double> values;  // one per property (unused for lists)
  std::vector<double> list;    // the items of the list property asked for
};

/// Reads every row of `element`, keeping the items of list property `list_index`
/// (-1: none), and hands each row to on_row, which may throw DataError too.
template <class OnRow>
void read_rows(const std::string& path, DataCursor& cursor, const Element& element, int list_index,
               OnRow&& on_row) {
  if (element.properties.empty()) return;  // rows without properties hold no data
  Row row;
  row.values.resize(element.properties.size());
  std::size_t r = 0;
  try {
    for (; r < element.count; ++r) {
      for (std::size_t i = 0; i < element.properties.size(); ++i) {
        const Property& property = element.properties[i];
        if (!property.count_type) {
          row.values[i] = cursor.next(property.type);
          continue;
        }
        const int count = to_int(cursor.next(*property.count_type), "list count");
        if (count < 0) throw DataError{"negative list count " + std::to_string(count)};
        cursor.next_list(property.type, count, static_cast<int>(i) == list_index ? &row.list : nullptr);
      }
      on_row(row);
    }
  } catch (const DataError& error) {
    throw InputError(path + ": " + error.message + " in element '" + printable(element.name) + "' (row " +
                     std::to_string(r + 1) + " of " + std::to_string(element.count) + ")");
  }
}

void skip_rows(const std::string& path, DataCursor& cursor, const Element& element) {
  read_rows(path, cursor, element, -1, [](const Row&) {});
}

Vec3 point_of(const Row& row, const std::array<int, 3>& xyz) {
  const Vec3 p(row.values[xyz[0]], row.values[xyz[1]], row.values[xyz[2]]);
  if (!p.allFinite()) throw DataError{"non-finite coordinate"};
  return p;
}

/// The vertex property holding labels (or instances): `wanted` when given, else the
/// first common name present; -1 when there is none and none is required.
int semantic_property(const std::string& path, const Element& vertex, const std::string& wanted,
                      const std::vector<std::string>& common_names, const std::string& what, bool required) {
  const int index = find_property(vertex, wanted.empty() ? common_names : std::vector<std::string>{wanted});
  if (index >= 0) {
    require_scalar(path, vertex, index);
    return index;
  }
  if (wanted.empty() && !required) return -1;
  std::string present;
  for (const Property& property : vertex.properties)
    present += (present.empty() ? "" : ", ") + printable(property.name);
  throw InputError(path + ": no " + what + " property " + (wanted.empty() ? "found" : "'" + wanted + "'") +
                   " (vertex properties: " + present + ")");
}

}  // namespace

namespace detail {

bool has_ply_magic(const std::string& bytes) {
  return bytes.compare(0, 4, "ply\n") == 0 || bytes.compare(0, 5, "ply\r\n") == 0;
}

Mesh read_ply_mesh(const std::string& path, const std::string& bytes) {
  const Header header = parse_header(path, bytes);
  const Element* vertex = find_element(header, "vertex");
  const Element* face = find_element(header, "face");
  if (!vertex) throw InputError(path + ": no 'vertex' element");
  if (!face || face->count == 0) throw InputError(path + ": no faces (not a mesh)");
  const std::array<int, 3> xyz = coordinate_properties(path, *vertex);
  const int indices = find_property(*face, {"vertex_indices", "vertex_index"});
  if (indices < 0 || !face->properties[indices].count_type)
    throw InputError(path + ": element 'face' has no list property 'vertex_indices'");
  const int label = find_property(*face, {"label"});
  const int instance = find_property(*face, {"instance"});
  const int support = find_property(*face, {"label_share"});
  const int count = find_property(*face, {"point_count"});
  for (const int index : {label, instance, support, count})
    if (index >= 0) require_scalar(path, *face, index);

  Mesh mesh;
  mesh.double_precision = vertex->properties[xyz[0]].type == Scalar::Float64;
  mesh.vertices.reserve(std::min(vertex->count, bytes.size()));
  mesh.faces.reserve(std::min(face->count, bytes.size()));
  const auto vertex_index = [&](double value) {
    const int index = to_int(value, "vertex index");
    if (index < 0 || static_cast<std::size_t>(index) >= vertex->count)
      throw DataError{"vertex index " + std::to_string(index) + " out of range (" +
                      std::to_string(vertex->count) + " vertices)"};
    return index;
  };
  DataCursor cursor(bytes, header);
  for (const Element& element : header.elements) {
    if (&element == vertex) {
      read_rows(path, cursor, element, -1,
                [&](const Row& row) { mesh.vertices.push_back(point_of(row, xyz)); });
    } else if (&element == face) {
      read_rows(path, cursor, element, indices, [&](const Row& row) {
        if (row.list.size() < 3)
          throw DataError{"face with " + std::to_string(row.list.size()) + " vertices"};
        // Polygons become a fan of triangles around their first corner, each keeping the face's semantics.
        const int first = vertex_index(row.list[0]);
        int previous = vertex_index(row.list[1]);
        for (std::size_t k = 2; k < row.list.size(); ++k) {
          const int current = vertex_index(row.list[k]);
          mesh.faces.push_back({first, previous, current});
          previous = current;
          if (label >= 0) mesh.face_labels.push_back(to_int(row.values[label], "label"));
          if (instance >= 0) mesh.face_instances.push_back(to_int(row.values[instance], "instance"));
          if (support >= 0) mesh.face_label_share.push_back(static_cast<float>(row.values[support]));
          if (count >= 0) mesh.face_point_counts.push_back(to_int(row.values[count], "point_count"));
        }
      });
    } else {
      skip_rows(path, cursor, element);
    }
  }
  cursor.expect_end(path);
  return mesh;
}

PointCloud read_ply_points(const std::string& path, const std::string& bytes,
                           const PointReadOptions& options) {
  const Header header = parse_header(path, bytes);
  const Element* vertex = find_element(header, "vertex");
  if (!vertex || vertex->count == 0) throw InputError(path + ": no points");
  const std::array<int, 3> xyz = coordinate_properties(path, *vertex);
  const int label = semantic_property(path, *vertex, options.label_property, label_property_names(), "label", true);
  const int instance =
      semantic_property(path, *vertex, options.instance_property, instance_property_names(), "instance", false);

  PointCloud cloud;
  cloud.label_property = vertex->properties[label].name;
  if (instance >= 0) cloud.instance_property = vertex->properties[instance].name;
  const std::size_t expected = std::min(vertex->count, bytes.size());  // the count may lie
  cloud.points.reserve(expected);
  cloud.labels.reserve(expected);
  DataCursor cursor(bytes, header);
  for (const Element* element = header.elements.data(); element != vertex; ++element)
    skip_rows(path, cursor, *element);
  read_rows(path, cursor, *vertex, -1, [&](const Row& row) {
    cloud.points.push_back(point_of(row, xyz));
    cloud.labels.push_back(to_int(row.values[label], "label"));
    if (instance >= 0) cloud.instances.push_back(to_int(row.values[instance], "instance"));
  });
  // Later elements (the faces of a mesh) are not needed, but read: the body must fit the header.
  for (const Element* element = vertex + 1; element != header.elements.data() + header.elements.size(); ++element)
    skip_rows(path, cursor, *element);
  cursor.expect_end(path);
  return cloud;
}

}  // namespace detail
}  // namespace semcollapse
