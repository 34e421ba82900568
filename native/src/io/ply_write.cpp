// Writing PLY meshes and point clouds: binary little-endian, or ascii.
#include <charconv>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse {
namespace {

using detail::check_length;
using detail::store;
using detail::write_file;

/// Appends a PLY data section to `out`: binary little-endian values, or ascii rows.
class DataWriter {
 public:
  DataWriter(std::string& out, bool binary) : out_(out), binary_(binary) {}

  template <class T>
  void put(T value) {
    if (binary_) {
      store(out_, value, false);
      return;
    }
    char text[32];
    out_.append(text, std::to_chars(text, text + sizeof text, value).ptr);  // shortest exact form
    out_ += ' ';
  }
  void end_row() {
    if (!binary_) out_.back() = '\n';
  }

 private:
  std::string& out_;
  bool binary_;
};

std::string header_start(bool binary, std::size_t vertices) {
  return std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
         " 1.0\ncomment written by semcollapse\nelement vertex " + std::to_string(vertices) + "\n";
}

/// Coordinates as they will be stored: a NaN or infinity (also a double beyond the
/// float range of a single-precision mesh) is refused before anything is written.
void check_storable(const std::string& path, const std::vector<Vec3>& points, bool double_precision,
                    const char* what) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!(double_precision ? points[i].allFinite() : points[i].cast<float>().allFinite()))
      throw InputError(path + ": " + what + " " + std::to_string(i) + " has a coordinate that is NaN or infinite" +
                       (double_precision ? "" : " as a float") + "; nothing written");
}

}  // namespace

void write_mesh(const std::string& path, const Mesh& mesh, const ClassTable& classes, bool binary,
                const Progress* progress) {
  check_storable(path, mesh.vertices, mesh.double_precision, "vertex");
  check_length(path, mesh.face_labels.size(), mesh.faces.size(), "face_labels", "faces", true);
  check_length(path, mesh.face_instances.size(), mesh.faces.size(), "face_instances", "faces", true);
  check_length(path, mesh.face_label_share.size(), mesh.faces.size(), "face_label_share", "faces", true);
  check_length(path, mesh.face_point_counts.size(), mesh.faces.size(), "face_point_counts", "faces", true);
  const bool instances = !mesh.face_instances.empty();
  const bool support = !mesh.face_label_share.empty(), counts = !mesh.face_point_counts.empty();
  std::string out = header_start(binary, mesh.vertices.size());
  for (const char* axis : {"x", "y", "z"})
    out += std::string("property ") + (mesh.double_precision ? "double " : "float ") + axis + "\n";
  out += "element face " + std::to_string(mesh.faces.size()) + "\n";
  out += "property list uchar int vertex_indices\nproperty int label\n";
  if (instances) out += "property int instance\n";
  if (support) out += "property float label_share\n";
  if (counts) out += "property int point_count\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  DataWriter data(out, binary);
  for (const Vec3& v : mesh.vertices) {
    for (int axis = 0; axis < 3; ++axis) {
      if (mesh.double_precision)
        data.put(v[axis]);
      else
        data.put(static_cast<float>(v[axis]));
    }
    data.end_row();
  }
  std::unordered_map<int, std::array<std::uint8_t, 3>> colours;  // one lookup per label, not per face
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const int label = mesh.face_labels.empty() ? -1 : mesh.face_labels[f];
    auto colour = colours.find(label);
    if (colour == colours.end()) colour = colours.emplace(label, classes.lookup(label).rgb).first;
    data.put(std::uint8_t{3});
    for (const int index : mesh.faces[f]) data.put(std::int32_t{index});
    data.put(std::int32_t{label});
    if (instances) data.put(std::int32_t{mesh.face_instances[f]});
    if (support) data.put(mesh.face_label_share[f]);
    if (counts) data.put(std::int32_t{mesh.face_point_counts[f]});
    for (const std::uint8_t channel : colour->second) data.put(channel);
    data.end_row();
  }
  write_file(path, out, progress);
}

void write_points(const std::string& path, const PointCloud& cloud, bool binary) {
  check_storable(path, cloud.points, true, "point");
  check_length(path, cloud.labels.size(), cloud.points.size(), "labels", "points", false);
  check_length(path, cloud.instances.size(), cloud.points.size(), "instances", "points", true);
  const bool instances = !cloud.instances.empty();
  std::string out = header_start(binary, cloud.points.size());
  out += "property double x\nproperty double y\nproperty double z\nproperty int label\n";
  if (instances) out += "property int instance\n";
  out += "end_header\n";
  DataWriter data(out, binary);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) data.put(cloud.points[i][axis]);
    data.put(std::int32_t{cloud.labels[i]});
    if (instances) data.put(std::int32_t{cloud.instances[i]});
    data.end_row();
  }
  write_file(path, out, nullptr);
}

}  // namespace semcollapse
