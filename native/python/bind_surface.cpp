// Real inputs: a TIN of a classified cloud (mesh_from_points), a labeled cloud sampled on
// a labeled mesh (sample_faces).

#include <optional>
#include <vector>

#include "arrays.hpp"
#include "semcollapse/surface.hpp"

namespace semcollapse::bindings {

using namespace pybind11::literals;

void bind_surface(py::module_& m) {
  m.def(
      "mesh_from_points",
      [](const Array<double>& points, const Array<int>& labels, double cell, double max_edge_cells,
         const std::vector<int>& excluded_labels) {
        const PointCloud cloud = make_cloud(points, labels);
        const TinOptions options{cell, max_edge_cells, excluded_labels};
        Mesh mesh;
        {
          py::gil_scoped_release release;
          mesh = mesh_from_points(cloud, options);
        }
        return mesh_dict(mesh);
      },
      py::arg("points"), py::arg("labels"), py::arg("cell"), py::arg("max_edge_cells"), py::arg("excluded_labels"));

  m.def(
      "sample_faces",
      [](const Array<double>& vertices, const Array<int>& faces, const Array<int>& face_labels,
         const std::optional<Array<int>>& face_instances, double density, unsigned seed) {
        const Mesh mesh = make_mesh(vertices, faces, face_labels, face_instances);
        PointCloud cloud;
        {
          py::gil_scoped_release release;
          cloud = sample_faces(mesh, {density, seed});
        }
        const Array<int> labels(static_cast<py::ssize_t>(cloud.labels.size()), cloud.labels.data());
        return py::dict("points"_a = from_points(cloud.points), "labels"_a = labels,
                        "instances"_a = from_ints(cloud.instances), "label_property"_a = cloud.label_property,
                        "instance_property"_a = cloud.instance_property);
      },
      py::arg("vertices"), py::arg("faces"), py::arg("face_labels"), py::arg("face_instances"), py::arg("density"),
      py::arg("seed"));
}

}  // namespace semcollapse::bindings
