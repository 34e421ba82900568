// Which reader a file goes to, by its content, not its extension.
#include "io/detail.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse {

using detail::has_ply_magic;
using detail::load_file;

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

Mesh read_mesh_bytes(const std::string& path, const std::string& bytes) { return detail::read_ply_mesh(path, bytes); }

Mesh read_mesh(const std::string& path) { return read_mesh_bytes(path, load_file(path)); }

PointCloud read_points(const std::string& path, const PointReadOptions& options) {
  return read_points_bytes(path, load_file(path), options);
}

PointCloud read_points_bytes(const std::string& path, const std::string& bytes, const PointReadOptions& options) {
  if (bytes.compare(0, 4, "LASF") == 0) return detail::read_las_points(path, bytes, options);
  if (has_ply_magic(bytes)) return detail::read_ply_points(path, bytes, options);
  throw InputError(path + ": neither a PLY nor a LAS file");
}

}  // namespace semcollapse
