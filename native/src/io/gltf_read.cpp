// Reading glTF 2.0 meshes (.glb, .gltf) through tinygltf: the triangles of every mesh the scene
// places, node transforms applied in double, y-up turned to z-up, moved by the georeference origin
// write_gltf records; classes and instances from EXT_mesh_features feature ids and their
// EXT_structural_metadata property table, else the class from the material's name.
#include <tiny_gltf.h>

#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include <Eigen/Geometry>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse {
namespace {

using tinygltf::Value;
using detail::printable;

const Value* member(const Value& value, const char* key) {
  return value.IsObject() && value.Has(key) ? &value.Get(key) : nullptr;
}

std::optional<long long> integer_member(const Value& value, const char* key) {
  const Value* found = member(value, key);
  if (!found || !found->IsNumber()) return std::nullopt;
  const double number = found->GetNumberAsDouble();
  if (number != std::floor(number) || std::abs(number) > 9e15) return std::nullopt;
  return static_cast<long long>(number);
}

std::string string_member(const Value& value, const char* key, const std::string& otherwise) {
  const Value* found = member(value, key);
  return found && found->IsString() ? found->Get<std::string>() : otherwise;
}

using Component = detail::BinaryScalar;

/// An accessor's componentType (5120 BYTE ... 5126 FLOAT), or a metadata componentType ("INT8" ... "FLOAT64").
std::optional<Component> component_of(int accessor_type, const std::string& metadata_type = "") {
  static const std::tuple<int, const char*, Component> types[] = {
      {5120, "INT8", {1, true}},    {5121, "UINT8", {1, false}}, {5122, "INT16", {2, true}},
      {5123, "UINT16", {2, false}}, {0, "INT32", {4, true}},     {5125, "UINT32", {4, false}},
      {0, "INT64", {8, true}},      {0, "UINT64", {8, false}},   {5126, "FLOAT32", {4, true, true}},
      {0, "FLOAT64", {8, true, true}}};
  for (const auto& [code, name, component] : types)
    if (metadata_type.empty() ? code == accessor_type : metadata_type == name) return component;
  return std::nullopt;
}

/// A feature's class and instance, from a property table row; kNoLabel: the table gives no class.
constexpr int kNoLabel = INT_MIN;
struct FaceSemantics {
  int label, instance;
};

/// A property table column: a number (or an enum's value) or a string a row.
struct Column {
  std::vector<double> numbers;
  std::vector<std::string> strings;  ///< STRING: the values; ENUM: each row's value's name
  std::optional<double> no_data;
};

/// An accessor's elements, checked to lie within their buffer.
struct Elements {
  const unsigned char* data = nullptr;
  std::size_t stride = 0, count = 0;
  int components = 0;
  Component component;
  bool normalized = false;
  double get(std::size_t k, int c) const {
    const double value = component.load_at(reinterpret_cast<const char*>(data) + k * stride + c * component.size);
    if (!normalized || component.is_float) return value;
    const double top = std::ldexp(1.0, 8 * component.size - component.is_signed) - 1;  // 255, 127, ...
    return std::max(value / top, -1.0);
  }
};

class GltfReader {
 public:
  GltfReader(const std::string& path, const tinygltf::Model& model, detail::ClassNames& names)
      : path_(path), model_(model), names_(names) {}

  Mesh read(std::size_t& welded);

 private:
  InputError error(const std::string& why) const { return InputError(path_ + ": glTF: " + why); }

  template <class T>
  const T& at(const std::vector<T>& items, long long index, const char* what) const {
    if (index < 0 || index >= static_cast<long long>(items.size()))
      throw error(std::string(what) + " " + std::to_string(index) + " does not exist");
    return items[static_cast<std::size_t>(index)];
  }

  /// The bytes of a buffer view, checked to lie within its buffer.
  std::string_view view_bytes(long long index) const {
    const tinygltf::BufferView& view = at(model_.bufferViews, index, "bufferView");
    const tinygltf::Buffer& buffer = at(model_.buffers, view.buffer, "buffer");
    if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
      throw error("bufferView " + std::to_string(index) + " lies beyond its buffer");
    return {reinterpret_cast<const char*>(buffer.data.data()) + view.byteOffset, view.byteLength};
  }

  Elements elements(int index, const char* what) const;
  void visit(int node, const Eigen::Matrix4d& parent, int depth);
  void add_primitive(const tinygltf::Primitive& primitive, const Eigen::Matrix4d& world);
  std::vector<Face> triangles(const tinygltf::Primitive& primitive, std::size_t vertex_count) const;
  std::vector<long long> feature_ids(const tinygltf::Primitive& primitive, std::size_t vertex_count, int& table,
                                     std::optional<long long>& null_id) const;
  /// A primitive's feature ids (per vertex), the rows of their property table (null: none), its null id.
  struct Features {
    std::vector<long long> ids;
    const std::vector<FaceSemantics>* rows = nullptr;
    std::optional<long long> null_id;
  };
  FaceSemantics face_semantics(const Features& features, const Face& corners, int material);
  const std::vector<FaceSemantics>& table_rows(int table);
  std::vector<FaceSemantics> read_table(const Value& metadata, const Value& table);
  std::optional<Column> column(const Value& metadata, const Value& definition, const Value& property,
                               std::size_t count) const;
  int material_label(int material);

  const std::string& path_;
  const tinygltf::Model& model_;
  detail::ClassNames& names_;
  Vec3 origin_ = Vec3::Zero();
  detail::Welder welder_;
  Mesh mesh_;
  std::size_t skipped_ = 0;  ///< primitives of points and lines
  std::map<int, std::vector<FaceSemantics>> tables_;
  std::map<int, int> material_labels_;
};

Elements GltfReader::elements(int index, const char* what) const {
  const tinygltf::Accessor& accessor = at(model_.accessors, index, what);
  const std::string name = std::string(what) + " (accessor " + std::to_string(index) + ")";
  if (accessor.sparse.isSparse) throw error(name + " is sparse, which this reader does not support");
  if (accessor.bufferView < 0) throw error(name + " has no bufferView");
  const std::optional<Component> component = component_of(accessor.componentType);
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
  if (!component || components <= 0) throw error(name + " has an unknown component type or type");
  const std::string_view bytes = view_bytes(accessor.bufferView);
  const tinygltf::BufferView& view = model_.bufferViews[accessor.bufferView];
  const std::size_t element = static_cast<std::size_t>(components) * component->size;
  const std::size_t stride = view.byteStride ? view.byteStride : element;
  if (stride < element) throw error(name + ": byteStride " + std::to_string(stride) + " is below its element size");
  const std::size_t room = bytes.size() - std::min(bytes.size(), accessor.byteOffset);  // from the first element on
  if (accessor.count > 0 && (room < element || accessor.count - 1 > (room - element) / stride))
    throw error(name + " reaches beyond its bufferView");
  return {reinterpret_cast<const unsigned char*>(bytes.data()) + accessor.byteOffset, stride, accessor.count,
          components, *component, accessor.normalized};
}

/// A node's own transform: its matrix (column-major), or translation * rotation * scale.
Eigen::Matrix4d node_matrix(const tinygltf::Node& node, const std::function<InputError(const char*)>& bad) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) throw bad("matrix");
    return Eigen::Map<const Eigen::Matrix4d>(node.matrix.data());
  }
  if (!node.scale.empty() && node.scale.size() != 3) throw bad("scale");
  if (!node.rotation.empty() && node.rotation.size() != 4) throw bad("rotation");
  if (!node.translation.empty() && node.translation.size() != 3) throw bad("translation");
  if (!node.scale.empty()) m.topLeftCorner<3, 3>() = Eigen::Vector3d(node.scale.data()).asDiagonal();
  if (!node.rotation.empty()) {
    const Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    if (q.norm() == 0 || !std::isfinite(q.norm())) throw bad("rotation");
    m.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix() * m.topLeftCorner<3, 3>();
  }
  if (!node.translation.empty()) m.topRightCorner<3, 1>() = Eigen::Vector3d(node.translation.data());
  return m;
}

void GltfReader::visit(int index, const Eigen::Matrix4d& parent, int depth) {
  const tinygltf::Node& node = at(model_.nodes, index, "node");
  if (depth > static_cast<int>(model_.nodes.size())) throw error("the node hierarchy has a cycle");
  const Eigen::Matrix4d world = parent * node_matrix(node, [&](const char* what) {
    return error("node " + std::to_string(index) + " has a bad " + what);
  });
  if (node.mesh >= 0)
    for (const tinygltf::Primitive& primitive : at(model_.meshes, node.mesh, "mesh").primitives)
      add_primitive(primitive, world);
  for (const int child : node.children) visit(child, world, depth + 1);
}

std::vector<Face> GltfReader::triangles(const tinygltf::Primitive& primitive, std::size_t vertex_count) const {
  std::vector<long long> indices;
  if (primitive.indices >= 0) {
    const Elements e = elements(primitive.indices, "indices");
    if (e.components != 1 || e.component.is_float || e.component.is_signed)
      throw error("indices are not unsigned integers");
    indices.reserve(e.count);
    for (std::size_t k = 0; k < e.count; ++k) indices.push_back(static_cast<long long>(e.get(k, 0)));
  } else {
    for (std::size_t k = 0; k < vertex_count; ++k) indices.push_back(static_cast<long long>(k));
  }
  for (const long long index : indices)
    if (index >= static_cast<long long>(vertex_count))
      throw error("index " + std::to_string(index) + " out of range (" + std::to_string(vertex_count) +
                  " vertices)");
  const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
  if (mode == TINYGLTF_MODE_TRIANGLES && indices.size() % 3 != 0)
    throw error("a triangle list of " + std::to_string(indices.size()) + " indices (not a multiple of 3)");
  std::vector<Face> faces;
  const auto corner = [&](std::size_t k) { return static_cast<int>(indices[k]); };
  for (std::size_t k = 0; k + 2 < indices.size(); k += mode == TINYGLTF_MODE_TRIANGLES ? 3 : 1) {
    if (mode == TINYGLTF_MODE_TRIANGLES) faces.push_back({corner(k), corner(k + 1), corner(k + 2)});
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)  // every other triangle turned, to keep the winding
      faces.push_back({corner(k + k % 2), corner(k + 1 - k % 2), corner(k + 2)});
    if (mode == TINYGLTF_MODE_TRIANGLE_FAN) faces.push_back({corner(0), corner(k + 1), corner(k + 2)});
  }
  return faces;
}

/// The primitive's per-vertex feature ids of EXT_mesh_features (the first set given by an attribute
/// or implicitly by the vertex index; texture sets are not read), its property table (-1: none) and
/// null id; empty when it has none.
std::vector<long long> GltfReader::feature_ids(const tinygltf::Primitive& primitive, std::size_t vertex_count,
                                               int& table, std::optional<long long>& null_id) const {
  const auto extension = primitive.extensions.find("EXT_mesh_features");
  if (extension == primitive.extensions.end()) return {};
  const Value* sets = member(extension->second, "featureIds");
  for (std::size_t s = 0; sets && sets->IsArray() && s < sets->ArrayLen(); ++s) {
    const Value& set = sets->Get(static_cast<int>(s));
    if (!set.IsObject() || set.Has("texture")) continue;
    table = static_cast<int>(integer_member(set, "propertyTable").value_or(-1));
    null_id = integer_member(set, "nullFeatureId");
    std::vector<long long> ids(vertex_count);
    const std::optional<long long> attribute = integer_member(set, "attribute");
    if (!attribute) {
      for (std::size_t k = 0; k < vertex_count; ++k) ids[k] = static_cast<long long>(k);
      return ids;
    }
    const auto found = primitive.attributes.find("_FEATURE_ID_" + std::to_string(*attribute));
    if (found == primitive.attributes.end())
      throw error("attribute _FEATURE_ID_" + std::to_string(*attribute) + " is missing");
    const Elements e = elements(found->second, "_FEATURE_ID attribute");
    if (e.components != 1 || e.count != vertex_count) throw error("a _FEATURE_ID attribute is not one id a vertex");
    for (std::size_t k = 0; k < vertex_count; ++k) {
      const double id = e.get(k, 0);
      if (!(id >= 0 && id == std::floor(id) && id < 9e15)) throw error("a feature id is not a whole number >= 0");
      ids[k] = static_cast<long long>(id);
    }
    return ids;
  }
  return {};
}

int GltfReader::material_label(int material) {
  if (material < 0 || material >= static_cast<int>(model_.materials.size())) return -1;
  const auto [found, added] = material_labels_.emplace(material, -1);
  if (added) found->second = names_.label(model_.materials[material].name);
  return found->second;
}

/// A face's class and instance from its feature: the one two of its corners share, else the first's.
/// Without a property table the feature is the instance; the class is the material's where the
/// table gives none.
FaceSemantics GltfReader::face_semantics(const Features& features, const Face& corners, int material) {
  const long long a = features.ids[corners[0]], b = features.ids[corners[1]], c = features.ids[corners[2]];
  const long long feature = a == b || a == c ? a : b == c ? b : a;
  if (features.null_id && feature == *features.null_id) return {-1, -1};
  if (!features.rows) return {material_label(material), static_cast<int>(std::min<long long>(feature, INT_MAX))};
  if (feature >= static_cast<long long>(features.rows->size()))
    throw error("feature id " + std::to_string(feature) + " beyond the property table's " +
                std::to_string(features.rows->size()) + " rows");
  const FaceSemantics& row = (*features.rows)[feature];
  return {row.label == kNoLabel ? material_label(material) : row.label, row.instance};
}

void GltfReader::add_primitive(const tinygltf::Primitive& primitive, const Eigen::Matrix4d& world) {
  const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
  if (mode < TINYGLTF_MODE_TRIANGLES || mode > TINYGLTF_MODE_TRIANGLE_FAN) {
    ++skipped_;
    return;
  }
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) throw error("a triangle primitive has no POSITION");
  const Elements p = elements(position->second, "POSITION");
  if (p.components != 3) throw error("POSITION is not VEC3");
  Features features;
  int table = -1;
  features.ids = feature_ids(primitive, p.count, table, features.null_id);
  if (!features.ids.empty() && table >= 0) features.rows = &table_rows(table);
  std::vector<int> vertex(p.count, -1);  // welded lazily: only the corners faces use become vertices
  for (const Face& corners : triangles(primitive, p.count)) {
    Face face;
    for (int c = 0; c < 3; ++c) {
      int& v = vertex[corners[c]];
      if (v < 0) {
        const Eigen::Vector4d q = world * Eigen::Vector4d(p.get(corners[c], 0), p.get(corners[c], 1),
                                                          p.get(corners[c], 2), 1);
        const Vec3 point = origin_ + Vec3(q.x(), -q.z(), q.y());  // y-up to z-up
        if (!point.allFinite()) throw error("a non-finite position");
        v = welder_.add(point);
      }
      face[c] = v;
    }
    const FaceSemantics semantics = features.ids.empty() ? FaceSemantics{material_label(primitive.material), -1}
                                                         : face_semantics(features, corners, primitive.material);
    mesh_.faces.push_back(face);
    mesh_.face_labels.push_back(semantics.label);
    mesh_.face_instances.push_back(semantics.instance);
  }
}

const std::vector<FaceSemantics>& GltfReader::table_rows(int table) {
  const auto found = tables_.find(table);
  if (found != tables_.end()) return found->second;
  const auto metadata = model_.extensions.find("EXT_structural_metadata");
  const Value* tables = metadata == model_.extensions.end() ? nullptr : member(metadata->second, "propertyTables");
  if (!tables || !tables->IsArray() || table >= static_cast<int>(tables->ArrayLen()))
    throw error("property table " + std::to_string(table) + " does not exist");
  return tables_[table] = read_table(metadata->second, tables->Get(table));
}

/// A column's values: SCALAR (numbers), ENUM (values, and their names) or STRING; nothing for other
/// types and arrays.
std::optional<Column> GltfReader::column(const Value& metadata, const Value& definition, const Value& property,
                                         std::size_t count) const {
  const std::string type = string_member(definition, "type", "");
  const Value* enums = member(metadata, "schema") ? member(*member(metadata, "schema"), "enums") : nullptr;
  const Value* enumeration = enums ? member(*enums, string_member(definition, "enumType", "").c_str()) : nullptr;
  const Value* is_array = member(definition, "array");
  if ((is_array && is_array->IsBool() && is_array->Get<bool>()) || (type == "ENUM" && !enumeration))
    return std::nullopt;
  const std::optional<long long> values = integer_member(property, "values");
  if (!values) throw error("a property table column has no values");
  const std::string_view bytes = view_bytes(*values);
  // `items` numbers of type `name` at the start of `in` (offsets: of an unsigned integer type).
  const auto numbers = [&](std::string_view in, const std::string& name, std::size_t items, bool offsets) {
    const std::optional<Component> c = component_of(0, name);
    if (!c || (offsets && (c->is_signed || c->is_float))) throw error("bad component type " + printable(name));
    if (items > in.size() / c->size) throw error("a property table column is shorter than its rows");
    std::vector<double> out;
    for (std::size_t k = 0; k < items; ++k) out.push_back(c->load_at(in.data() + k * c->size));
    return out;
  };
  Column out;
  if (type == "SCALAR" || type == "ENUM") {
    out.numbers = numbers(bytes, type == "SCALAR" ? string_member(definition, "componentType", "")
                                                  : string_member(*enumeration, "valueType", "UINT16"), count, false);
    if (const Value* no_data = member(definition, "noData"); no_data && no_data->IsNumber())
      out.no_data = no_data->GetNumberAsDouble();
    const Value* names = type == "ENUM" ? member(*enumeration, "values") : nullptr;
    std::map<double, std::string> named;  // an enum's value -> its name
    for (std::size_t i = 0; names && names->IsArray() && i < names->ArrayLen(); ++i)
      if (const Value& v = names->Get(static_cast<int>(i)); member(v, "value") && member(v, "value")->IsNumber())
        named[member(v, "value")->GetNumberAsDouble()] = string_member(v, "name", "");
    for (std::size_t k = 0; names && k < count; ++k) out.strings.push_back(named[out.numbers[k]]);
    return out;
  }
  if (type != "STRING") return std::nullopt;
  const std::optional<long long> offsets_view = integer_member(property, "stringOffsets");
  if (!offsets_view) throw error("a string column has no stringOffsets");
  const std::string_view offsets_bytes = view_bytes(*offsets_view);
  const std::vector<double> offsets =
      numbers(offsets_bytes, string_member(property, "stringOffsetType", "UINT32"), count + 1, true);
  for (std::size_t k = 0; k < count; ++k) {
    if (!(offsets[k] <= offsets[k + 1] && offsets[k + 1] <= bytes.size()))
      throw error("a string offset lies beyond its values");
    out.strings.emplace_back(bytes.substr(static_cast<std::size_t>(offsets[k]),
                                          static_cast<std::size_t>(offsets[k + 1] - offsets[k])));
  }
  return out;
}

/// Each row's class and instance: the class from class_code (or a common label property, or an ENUM
/// of one), named by class_name (or the enum's names); else from the name alone; the instance from
/// instance (or a common instance property). A noData value gives -1.
std::vector<FaceSemantics> GltfReader::read_table(const Value& metadata, const Value& table) {
  const long long count = integer_member(table, "count").value_or(-1);
  if (count < 0 || count > INT_MAX) throw error("a property table without a row count");
  const Value* schema = member(metadata, "schema");
  const Value* classes = schema ? member(*schema, "classes") : nullptr;
  const Value* cls = classes ? member(*classes, string_member(table, "class", "").c_str()) : nullptr;
  const Value* definitions = cls ? member(*cls, "properties") : nullptr;
  const Value* properties = member(table, "properties");
  if (!definitions || !properties) throw error("a property table whose class the schema does not define");
  // The first column of `names` (case-insensitively) whose values read as `numeric` asks.
  const auto find = [&](std::vector<std::string> names, bool numeric) -> std::optional<Column> {
    for (const std::string& name : names)
      for (const std::string& key : properties->Keys())
        if (detail::same_name(key, name) && member(*definitions, key.c_str()))
          if (auto c = column(metadata, *member(*definitions, key.c_str()), *member(*properties, key.c_str()), count);
              c && !c->numbers.empty() == numeric)
            return c;
    return std::nullopt;
  };
  std::vector<std::string> label_names = label_property_names(), instance_names = instance_property_names();
  label_names.insert(label_names.begin(), "class_code");
  instance_names.insert(instance_names.begin(), "instance");
  const std::optional<Column> codes = find(label_names, true), instances = find(instance_names, true);
  std::optional<Column> texts = find({"class_name", "class", "classification", "label"}, false);
  if (!texts && codes && !codes->strings.empty()) texts = codes;  // an enum's names
  const auto whole = [&](const Column& c, std::size_t k) {
    const double value = c.numbers[k];
    if (c.no_data && value == *c.no_data) return -1;
    if (value != std::floor(value) || value < INT_MIN || value > INT_MAX)
      throw error("a class or instance is not a 32-bit integer");
    return static_cast<int>(value);
  };
  std::vector<FaceSemantics> rows(count, {kNoLabel, -1});
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (codes) rows[k].label = whole(*codes, k);
    if (codes && texts) names_.name(rows[k].label, texts->strings[k]);
    if (!codes && texts) rows[k].label = names_.label(texts->strings[k]);
    if (instances) rows[k].instance = whole(*instances, k);
  }
  return rows;
}

Mesh GltfReader::read(std::size_t& welded) {
  for (const std::string& required : model_.extensionsRequired) {
    static const char* const known[] = {"KHR_mesh_quantization", "KHR_materials_", "KHR_texture_",
                                        "EXT_mesh_features", "EXT_structural_metadata", "KHR_lights_punctual"};
    if (std::none_of(std::begin(known), std::end(known), [&](const char* k) { return required.rfind(k, 0) == 0; }))
      throw error("the file requires extension " + printable(required) + ", which this reader does not support");
  }
  if (model_.scenes.empty()) {  // no scene places the meshes: each once, as it is
    for (const tinygltf::Mesh& mesh : model_.meshes)
      for (const tinygltf::Primitive& primitive : mesh.primitives)
        add_primitive(primitive, Eigen::Matrix4d::Identity());
  } else {
    const tinygltf::Scene& scene = at(model_.scenes, std::max(model_.defaultScene, 0), "scene");
    const Value* georeference = member(scene.extras, "georeference");
    const Value* origin = georeference ? member(*georeference, "origin") : nullptr;
    if (origin && origin->IsArray() && origin->ArrayLen() == 3)
      for (int axis = 0; axis < 3; ++axis) origin_[axis] = origin->Get(axis).GetNumberAsDouble();
    if (!origin_.allFinite()) throw error("the georeference origin is not finite");
    for (const int node : scene.nodes) visit(node, Eigen::Matrix4d::Identity(), 0);
  }
  if (mesh_.faces.empty())
    throw InputError(path_ + ": no triangles (not a mesh" + (skipped_ ? ": only points or lines)" : ")"));
  welded = welder_.welded();
  mesh_.vertices = std::move(welder_.vertices());
  detail::drop_empty_semantics(mesh_);
  mesh_.double_precision = detail::needs_double(mesh_.vertices);
  return std::move(mesh_);
}

bool no_images(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;  // textures play no part in the mesh
}

/// The files a .gltf may name (its buffers): regular files only, so that a URI naming a device
/// or a FIFO cannot hang the reader.
tinygltf::FsCallbacks regular_files() {
  tinygltf::FsCallbacks files{};
  files.FileExists = [](const std::string& name, void*) {
    std::error_code ec;
    return std::filesystem::is_regular_file(name, ec);
  };
  files.ExpandFilePath = [](const std::string& name, void*) { return name; };
  files.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* error, const std::string& name, void*) {
    std::error_code ec;
    std::ifstream in(name, std::ios::binary);
    const bool ok = std::filesystem::is_regular_file(name, ec) && in;
    if (ok) out->assign(std::istreambuf_iterator<char>(in), {});
    if (!ok && error) *error += "cannot read " + name;
    return ok;
  };
  files.WriteWholeFile = [](std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
    return false;
  };
  return files;
}

}  // namespace

namespace detail {

Mesh read_gltf_mesh(const std::string& path, const std::string& bytes, ClassNames& names, std::size_t& welded) {
  if (bytes.size() > UINT_MAX) throw InputError(path + ": glTF file larger than 4 GiB");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(no_images, nullptr);
  loader.SetFsCallbacks(regular_files());
  tinygltf::Model model;
  std::string error, warning;
  const std::string base = std::filesystem::path(path).parent_path().string();
  const auto size = static_cast<unsigned>(bytes.size());
  const bool ok = bytes.compare(0, 4, "glTF") == 0
                      ? loader.LoadBinaryFromMemory(&model, &error, &warning,
                                                    reinterpret_cast<const unsigned char*>(bytes.data()), size, base)
                      : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(), size, base);
  if (!ok) {
    std::replace(error.begin(), error.end(), '\n', ' ');
    throw InputError(path + ": not a valid glTF file (" + printable(error, 200) + ")");
  }
  return GltfReader(path, model, names).read(welded);
}

}  // namespace detail
}  // namespace semcollapse
