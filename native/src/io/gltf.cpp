// Semantic glTF and its 3D Tiles tileset (see gltf.hpp for the layout).
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/gltf.hpp"

namespace semcollapse {
namespace {

using json = nlohmann::ordered_json;  // keys in the order written: files read like the spec's examples

constexpr int kFloat = 5126;        // accessor componentType FLOAT
constexpr int kArrayBuffer = 34962;  // bufferView target for vertex attributes
constexpr char kSchemaClass[] = "semantic_feature";
constexpr char kConfidenceClass[] = "face_confidence";
constexpr float kNoShare = -1;  // label_share's noData: glTF allows no NaN, which the mesh holds for "no points"

/// The GLB binary chunk and its buffer views. Every view starts on 8 bytes, the
/// alignment EXT_structural_metadata asks of property table columns.
class BinaryChunk {
 public:
  int add(const std::string& bytes, bool vertex_attribute) {
    bytes_.resize((bytes_.size() + 7) / 8 * 8, '\0');
    json view = {{"buffer", 0}, {"byteOffset", bytes_.size()}, {"byteLength", bytes.size()}};
    if (vertex_attribute) view["target"] = kArrayBuffer;
    views_.push_back(std::move(view));
    bytes_ += bytes;
    return static_cast<int>(views_.size()) - 1;
  }
  int view_count() const { return static_cast<int>(views_.size()); }
  const json& views() const { return views_; }
  /// The chunk padded to 8 bytes; the buffer's byteLength is its size, so that the
  /// validator sees no padding beyond the buffer.
  std::string padded() const {
    std::string bytes = bytes_;
    bytes.resize((bytes.size() + 7) / 8 * 8, '\0');
    return bytes;
  }

 private:
  std::string bytes_;
  json views_ = json::array();
};

template <class T>
std::string as_bytes(const std::vector<T>& values) {
  static_assert(!detail::host_big_endian, "glTF buffers are little-endian");
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

/// An sRGB 0-255 channel as the linear factor glTF materials hold.
double linear(std::uint8_t channel) {
  const double c = channel / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

/// The GLB container: header, JSON chunk, binary chunk (already padded to 8 bytes).
std::string glb(std::string json_text, const std::string& bin) {
  json_text.resize((json_text.size() + 7) / 8 * 8, ' ');  // padded to 8, as EXT_structural_metadata asks
  std::string out;
  const auto u32 = [&out](std::size_t value) { detail::store(out, static_cast<std::uint32_t>(value), false); };
  out += "glTF";
  u32(2);
  u32(12 + 8 + json_text.size() + 8 + bin.size());
  u32(json_text.size());
  out += "JSON";
  out += json_text;
  u32(bin.size());
  out += std::string("BIN\0", 4);
  out += bin;
  return out;
}

/// The rounded centre of the faces' vertices (unreferenced ones are not written).
Vec3 default_origin(const Mesh& mesh) {
  std::vector<Vec3> corners;
  for (const Face& face : mesh.faces)
    for (const int v : face) corners.push_back(mesh.vertices[v]);
  const Vec3 centre = bounding_box(corners).centre();
  return {std::round(centre.x()), std::round(centre.y()), std::round(centre.z())};
}

/// A relative URI for a relative path: everything but RFC 3986's unreserved characters and the
/// path's slashes percent-encoded.
std::string uri_of(const std::string& name) {
  std::string uri;
  for (const unsigned char c : name) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      uri += static_cast<char>(c);
    } else {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", c);
      uri += escaped;
    }
  }
  return uri;
}

/// A tile's box: its centre and half axes, in its frame (3D Tiles turns glTF's y-up into z-up,
/// giving back x east, y north, z up).
json box_of(const BoundingBox& box) {
  const Vec3 centre = box.centre();
  const Vec3 half = ((box.hi - box.lo) / 2).cwiseMax(1e-3);  // a flat mesh still gets a box
  return {{"box", {centre.x(), centre.y(), centre.z(), half.x(), 0, 0, 0, half.y(), 0, 0, 0, half.z()}}};
}

/// The tileset of write_tileset, the root transform given; `contents` is not empty.
std::string tileset_json(const std::vector<TileContent>& contents, const std::array<double, 16>& transform) {
  const Vec3 origin = contents.front().origin;
  json root = {{"transform", transform}};
  BoundingBox all;
  json children = json::array();
  for (const TileContent& content : contents) {
    const Vec3 offset = content.origin - origin;  // exact in the source frame, which the root makes linear
    all.lo = all.lo.cwiseMin(content.local_box.lo + offset);
    all.hi = all.hi.cwiseMax(content.local_box.hi + offset);
    json tile = {{"boundingVolume", box_of(content.local_box)},
                 {"geometricError", 0},
                 {"content", {{"uri", uri_of(content.file)}}}};
    if (offset != Vec3::Zero())
      tile["transform"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, offset.x(), offset.y(), offset.z(), 1};
    children.push_back(std::move(tile));
  }
  root["boundingVolume"] = box_of(all);
  if (contents.size() == 1) {  // the root shows it, at any distance
    root["geometricError"] = 0;
    root["content"] = children[0]["content"];
  } else {  // shown down to where the whole covers a few pixels
    root["geometricError"] = all.diagonal();
    root["children"] = std::move(children);
  }
  root["refine"] = "ADD";
  const json tileset = {{"asset", {{"version", "1.1"}, {"generator", "semcollapse"}}},
                        {"geometricError", all.diagonal()},
                        {"root", root}};
  return tileset.dump(2) + "\n";
}

/// Each face's feature (its row in the property table) and the faces of each class.
struct FaceFeatures {
  std::vector<Feature> features;  ///< ascending: row i of the table
  std::vector<int> ids;           ///< per face
  std::map<int, std::vector<std::size_t>> faces_of_class;
};

FaceFeatures face_features(const std::string& path, const Mesh& mesh) {
  const auto feature_of = [&](std::size_t f) {
    return Feature{mesh.face_labels.empty() ? -1 : mesh.face_labels[f],
                   mesh.face_instances.empty() ? -1 : mesh.face_instances[f]};
  };
  FaceFeatures out;
  std::map<Feature, int> rows;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    rows.emplace(feature_of(f), 0);
    out.faces_of_class[feature_of(f).label].push_back(f);
  }
  if (rows.size() > (1u << 24))  // float feature ids are exact up to 2^24
    throw InputError(path + ": more than 2^24 distinct (class, instance) pairs");
  for (auto& [feature, row] : rows) {
    row = static_cast<int>(out.features.size());
    out.features.push_back(feature);
  }
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) out.ids.push_back(rows.at(feature_of(f)));
  return out;
}

/// A face confidence property the mesh has, written per corner as an EXT_structural_metadata
/// property attribute: a float vertex attribute, as accessors of vertex attributes allow no
/// 32-bit integers (and 16 bits would not hold every count).
struct ConfidenceName {
  const char* name;       ///< in the schema class face_confidence
  const char* attribute;  ///< the primitives' vertex attribute
};
constexpr ConfidenceName kShareName{"label_share", "_LABEL_SHARE"}, kCountName{"point_count", "_POINT_COUNT"};

struct ConfidenceProperty {
  ConfidenceName names;
  std::function<float(std::size_t)> value;  ///< of a face
};

/// Those of label_share and point_count the mesh has (meshes read from files may lack either).
std::vector<ConfidenceProperty> confidence_properties(const std::string& path, const Mesh& mesh) {
  std::vector<ConfidenceProperty> out;
  if (!mesh.face_label_share.empty())
    out.push_back({kShareName, [&mesh](std::size_t f) {
                     const float share = mesh.face_label_share[f];
                     return std::isnan(share) ? kNoShare : share;
                   }});
  if (!mesh.face_point_counts.empty()) {
    for (const int count : mesh.face_point_counts)
      if (count < 0 || count > (1 << 24))  // float counts are exact up to 2^24
        throw InputError(path + ": a face's point count " + std::to_string(count) + " is outside 0 .. 2^24");
    out.push_back({kCountName,
                   [&mesh](std::size_t f) { return static_cast<float>(mesh.face_point_counts[f]); }});
  }
  return out;
}

/// The schema class of the confidence properties, and the property attribute giving those present.
json confidence_class() {
  return {{"name", "Face confidence"},
          {"description", "How far the points nearest to a face in the result support its label"},
          {"properties",
           {{"label_share",
             {{"type", "SCALAR"},
              {"componentType", "FLOAT32"},
              {"noData", kNoShare},
              {"description", "Share of the face's points that carry its label (0 for an unknown face); "
                              "-1: the face has no points"}}},
            {"point_count",
             {{"type", "SCALAR"},
              {"componentType", "FLOAT32"},
              {"description", "Number of points nearest to the face (a whole number)"}}}}}};
}

json confidence_attribute(const std::vector<ConfidenceName>& properties) {
  json attributes = json::object();
  for (const ConfidenceName& property : properties) attributes[property.name] = {{"attribute", property.attribute}};
  return {{"name", "face confidence"}, {"class", kConfidenceClass}, {"properties", attributes}};
}

/// The document's arrays as the classes are added.
struct Body {
  BinaryChunk bin;
  json accessors = json::array(), materials = json::array(), primitives = json::array();
  BoundingBox local_box;  ///< in the tileset's frame: x east, y north, z up
};

/// One class's material and primitive: its faces' corners, unshared, with their feature ids and the
/// confidence properties given.
void add_class_primitive(Body& body, const std::string& path, const Mesh& mesh, const Vec3& origin,
                         const std::vector<std::size_t>& faces, const std::vector<int>& ids, const ClassInfo& info,
                         const std::vector<ConfidenceProperty>& confidence) {
  std::vector<float> positions, feature_column;
  std::set<int> present;
  for (const std::size_t f : faces) {
    present.insert(ids[f]);
    for (const int v : mesh.faces[f]) {
      const Vec3 local = mesh.vertices[v] - origin;
      if (!local.cast<float>().allFinite())
        throw InputError(path + ": vertex " + std::to_string(v) + " is beyond float range from the origin");
      positions.insert(positions.end(), {static_cast<float>(local.x()), static_cast<float>(local.z()),
                                         static_cast<float>(-local.y())});
      feature_column.push_back(static_cast<float>(ids[f]));  // exact: ids stay below 2^24
    }
  }
  // min / max of the stored floats, as the validator recomputes them.
  std::array<float, 3> lo = {positions[0], positions[1], positions[2]}, hi = lo;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], positions[i]);
    hi[i % 3] = std::max(hi[i % 3], positions[i]);
  }
  body.local_box.lo = body.local_box.lo.cwiseMin(Vec3(lo[0], -hi[2], lo[1]));
  body.local_box.hi = body.local_box.hi.cwiseMax(Vec3(hi[0], -lo[2], hi[1]));
  const int position_accessor = static_cast<int>(body.accessors.size());
  body.accessors.push_back({{"bufferView", body.bin.add(as_bytes(positions), true)},
                            {"componentType", kFloat},
                            {"count", feature_column.size()},
                            {"type", "VEC3"},
                            {"min", lo},
                            {"max", hi}});
  body.accessors.push_back({{"bufferView", body.bin.add(as_bytes(feature_column), true)},
                            {"componentType", kFloat},
                            {"count", feature_column.size()},
                            {"type", "SCALAR"}});
  body.materials.push_back(
      {{"name", info.name},
       {"pbrMetallicRoughness",
        {{"baseColorFactor", {linear(info.rgb[0]), linear(info.rgb[1]), linear(info.rgb[2]), 1.0}},
         {"metallicFactor", 0.0},
         {"roughnessFactor", 1.0}}},
       {"doubleSided", true}});
  json attributes = {{"POSITION", position_accessor}, {"_FEATURE_ID_0", position_accessor + 1}};
  for (const ConfidenceProperty& property : confidence) {
    std::vector<float> column;
    for (const std::size_t f : faces) column.insert(column.end(), 3, property.value(f));
    attributes[property.names.attribute] = body.accessors.size();
    body.accessors.push_back({{"bufferView", body.bin.add(as_bytes(column), true)},
                              {"componentType", kFloat},
                              {"count", column.size()},
                              {"type", "SCALAR"}});
  }
  const json feature_ids = {{{"featureCount", present.size()}, {"attribute", 0}, {"propertyTable", 0}}};
  json extensions = {{"EXT_mesh_features", {{"featureIds", feature_ids}}}};
  if (!confidence.empty()) extensions["EXT_structural_metadata"] = {{"propertyAttributes", {0}}};
  body.primitives.push_back(
      {{"attributes", attributes}, {"material", body.materials.size() - 1}, {"extensions", extensions}});
}

/// The JSON chunk: one scene, node and mesh; the property table, and the confidence's property
/// attribute when the mesh has any; the georeference in the scene's extras.
std::string document(const Body& body, const FeatureTable& table, const std::vector<ConfidenceProperty>& confidence,
                     std::size_t buffer_length, const Vec3& origin, const std::string& crs) {
  json georeference = {{"origin", {origin.x(), origin.y(), origin.z()}}};
  if (!crs.empty()) georeference["crs"] = crs;
  json metadata = {{"schema", json::parse(table.schema_json)},
                   {"propertyTables", {json::parse(table.property_table_json)}}};
  if (!confidence.empty()) {
    metadata["schema"]["classes"][kConfidenceClass] = confidence_class();
    std::vector<ConfidenceName> names;
    for (const ConfidenceProperty& property : confidence) names.push_back(property.names);
    metadata["propertyAttributes"] = {confidence_attribute(names)};
  }
  const json gltf = {
      {"asset", {{"version", "2.0"}, {"generator", "semcollapse"}}},
      {"extensionsUsed", {"EXT_mesh_features", "EXT_structural_metadata"}},
      {"extensions", {{"EXT_structural_metadata", metadata}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}, {"extras", {{"georeference", georeference}}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", body.primitives}}}},
      {"materials", body.materials},
      {"accessors", body.accessors},
      {"bufferViews", body.bin.views()},
      {"buffers", {{{"byteLength", buffer_length}}}}};
  return gltf.dump();
}

}  // namespace

ConfidenceMetadata confidence_metadata() {
  return {kConfidenceClass, confidence_class().dump(), confidence_attribute({kShareName, kCountName}).dump()};
}

FeatureTable feature_table(const std::vector<Feature>& features, const ClassTable& classes, int first_view) {
  FeatureTable table;
  const json schema = {
      {"id", "semcollapse"},
      {"classes",
       {{kSchemaClass,
         {{"name", "Semantic feature"},
          {"description", "A class of the structured mesh's faces, and one instance of it"},
          {"properties",
           {{"class_code", {{"type", "SCALAR"}, {"componentType", "INT32"}, {"required", true}}},
            {"class_name", {{"type", "STRING"}, {"required", true}}},
            {"instance",
             {{"type", "SCALAR"},
              {"componentType", "INT32"},
              {"noData", -1},
              {"description", "Instance id; -1: none"}}}}}}}}}};
  std::vector<std::int32_t> codes, instances;
  std::vector<std::uint32_t> offsets = {0};
  for (const Feature& feature : features) {
    codes.push_back(feature.label);
    instances.push_back(feature.instance);
    table.columns[1] += classes.lookup(feature.label).name;
    offsets.push_back(static_cast<std::uint32_t>(table.columns[1].size()));
  }
  table.columns[0] = as_bytes(codes);
  table.columns[2] = as_bytes(offsets);
  table.columns[3] = as_bytes(instances);
  const json property_table = {
      {"name", "faces"},
      {"class", kSchemaClass},
      {"count", features.size()},
      {"properties",
       {{"class_code", {{"values", first_view}}},
        {"class_name", {{"values", first_view + 1}, {"stringOffsets", first_view + 2}}},
        {"instance", {{"values", first_view + 3}}}}}};
  table.schema_json = schema.dump();
  table.property_table_json = property_table.dump();
  return table;
}

std::string tileset_path(const std::string& glb_path) {
  std::filesystem::path path(glb_path);
  return (path.parent_path() / (path.stem().string() + ".tileset.json")).string();
}

void write_tileset(const std::string& path, const std::vector<TileContent>& contents,
                   const std::function<Vec3(const Vec3&)>& to_ecef) {
  if (contents.empty()) throw InputError(path + ": a tileset needs at least one glb");
  detail::write_file(path, tileset_json(contents, ecef_transform(contents.front().origin, to_ecef)), nullptr);
}

std::array<double, 16> ecef_transform(const Vec3& origin, const std::function<Vec3(const Vec3&)>& to_ecef) {
  // Central differences over 100 m: the curvature terms cancel, rounding stays far below a millimetre.
  constexpr double step = 100;
  std::array<double, 16> transform{};
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 delta = Vec3::Unit(axis) * step;
    const Vec3 column = (to_ecef(origin + delta) - to_ecef(origin - delta)) / (2 * step);
    for (int row = 0; row < 3; ++row) transform[4 * axis + row] = column[row];
  }
  const Vec3 centre = to_ecef(origin);
  for (int row = 0; row < 3; ++row) transform[12 + row] = centre[row];
  transform[15] = 1;
  for (const double value : transform)
    if (!std::isfinite(value)) throw InputError("the origin cannot be placed on the globe in this CRS");
  return transform;
}

void write_gltf(const std::string& path, const Mesh& mesh, const ClassTable& classes, const GltfOptions& options) {
  detail::check_length(path, mesh.face_labels.size(), mesh.faces.size(), "face_labels", "faces", true);
  detail::check_length(path, mesh.face_instances.size(), mesh.faces.size(), "face_instances", "faces", true);
  detail::check_length(path, mesh.face_label_share.size(), mesh.faces.size(), "face_label_share", "faces", true);
  detail::check_length(path, mesh.face_point_counts.size(), mesh.faces.size(), "face_point_counts", "faces", true);
  validate(mesh);
  const Vec3 origin = options.origin.value_or(default_origin(mesh));
  if (!origin.allFinite()) throw InputError(path + ": the origin is not finite");
  const FaceFeatures features = face_features(path, mesh);
  const std::vector<ConfidenceProperty> confidence = confidence_properties(path, mesh);
  Body body;
  for (const auto& [label, faces] : features.faces_of_class)
    add_class_primitive(body, path, mesh, origin, faces, features.ids, classes.lookup(label), confidence);
  const FeatureTable table = feature_table(features.features, classes, body.bin.view_count());
  for (const std::string& column : table.columns) body.bin.add(column, false);
  const std::string binary = body.bin.padded();
  const std::string json_text = document(body, table, confidence, binary.size(), origin, options.crs);

  // Everything that can fail on bad input (the CRS included) is done before the first file is written.
  std::string tileset;
  if (options.to_ecef) {
    const std::string name = std::filesystem::path(path).filename().string();
    tileset = tileset_json({{name, origin, body.local_box}}, ecef_transform(origin, options.to_ecef));
    detail::output_target(path);  // the glb's own problem named first
    detail::output_target(tileset_path(path));
  }
  detail::write_file(path, glb(json_text, binary), nullptr);
  if (options.to_ecef) {
    try {
      detail::write_file(tileset_path(path), tileset, nullptr);
    } catch (...) {
      std::remove(path.c_str());  // nothing written on failure: not the glb alone either
      throw;
    }
  }
}

}  // namespace semcollapse
