// What the binding units share: numpy arrays to and from the core's types, checked.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "semcollapse/errors.hpp"
#include "semcollapse/mesh.hpp"

namespace semcollapse::bindings {

namespace py = pybind11;

template <class T>
using Array = py::array_t<T, py::array::c_style>;

/// The rows of an (n, 3) array as Row (Vec3 or Face).
template <class Row, class T>
inline std::vector<Row> to_rows(const Array<T>& a, const char* name, const char* shape) {
  if (a.ndim() != 2 || a.shape(1) != 3) throw InputError(std::string(name) + " must have shape " + shape);
  const auto v = a.template unchecked<2>();
  std::vector<Row> out(v.shape(0));
  for (py::ssize_t i = 0; i < v.shape(0); ++i) out[i] = {v(i, 0), v(i, 1), v(i, 2)};
  return out;
}

inline std::vector<Vec3> to_points(const Array<double>& a, const char* name) { return to_rows<Vec3>(a, name, "(n, 3)"); }
inline std::vector<Face> to_faces(const Array<int>& a, const char* name) { return to_rows<Face>(a, name, "(m, 3)"); }

inline std::vector<int> to_ints(const std::optional<Array<int>>& a, const char* name) {
  if (!a) return {};
  if (a->ndim() != 1) throw InputError(std::string(name) + " must be one-dimensional");
  return std::vector<int>(a->data(), a->data() + a->size());
}

/// An (n, 3) array of T from rows of three (Vec3 or Face).
template <class T, class Row>
inline Array<T> from_rows(const std::vector<Row>& rows) {
  Array<T> a({static_cast<py::ssize_t>(rows.size()), py::ssize_t{3}});
  auto v = a.template mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < v.shape(0); ++i)
    for (int k = 0; k < 3; ++k) v(i, k) = rows[i][k];
  return a;
}

inline Array<double> from_points(const std::vector<Vec3>& points) { return from_rows<double>(points); }
inline Array<int> from_faces(const std::vector<Face>& faces) { return from_rows<int>(faces); }

/// None for an empty vector: the package maps "absent" to None, never to an empty array.
inline py::object from_ints(const std::vector<int>& values) {
  if (values.empty()) return py::none();
  return Array<int>(static_cast<py::ssize_t>(values.size()), values.data());
}

/// None for an empty vector, as from_ints.
inline py::object from_floats(const std::vector<float>& values) {
  if (values.empty()) return py::none();
  return Array<float>(static_cast<py::ssize_t>(values.size()), values.data());
}

inline py::dict mesh_dict(const Mesh& mesh) {
  py::dict d;
  d["vertices"] = from_points(mesh.vertices);
  d["faces"] = from_faces(mesh.faces);
  d["face_labels"] = from_ints(mesh.face_labels);
  d["face_instances"] = from_ints(mesh.face_instances);
  d["face_label_share"] = from_floats(mesh.face_label_share);
  d["face_point_counts"] = from_ints(mesh.face_point_counts);
  d["double_precision"] = mesh.double_precision;
  return d;
}

inline Mesh make_mesh(const Array<double>& vertices, const Array<int>& faces,
               const std::optional<Array<int>>& face_labels = std::nullopt,
               const std::optional<Array<int>>& face_instances = std::nullopt) {
  Mesh mesh;
  mesh.vertices = to_points(vertices, "vertices");
  mesh.faces = to_faces(faces, "faces");
  mesh.face_labels = to_ints(face_labels, "face_labels");
  mesh.face_instances = to_ints(face_instances, "face_instances");
  validate(mesh);
  return mesh;
}

/// Adds each face's label share and point count (either may be None) to a mesh of make_mesh.
inline void add_confidence(Mesh& mesh, const std::optional<Array<float>>& face_label_share,
                    const std::optional<Array<int>>& face_point_counts) {
  if (face_label_share)
    mesh.face_label_share.assign(face_label_share->data(), face_label_share->data() + face_label_share->size());
  mesh.face_point_counts = to_ints(face_point_counts, "face_point_counts");
}

inline PointCloud make_cloud(const Array<double>& points, const Array<int>& labels,
                      const std::optional<Array<int>>& instances = std::nullopt) {
  PointCloud cloud;
  cloud.points = to_points(points, "points");
  cloud.labels = to_ints(labels, "labels");
  cloud.instances = to_ints(instances, "instances");
  validate(cloud);
  return cloud;
}

/// A table's help phrase as a docstring sentence.

/// The binding units, each adding its functions to the module.
void bind_params(py::module_& m);
void bind_progress(py::module_& m);
void bind_classes(py::module_& m);
void bind_simplify(py::module_& m);
void bind_analysis(py::module_& m);
void bind_io(py::module_& m);
void bind_gltf(py::module_& m);
void bind_tiles(py::module_& m);
void bind_surface(py::module_& m);
void bind_weld(py::module_& m);

}  // namespace semcollapse::bindings
