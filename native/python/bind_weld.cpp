// The one weld (semcollapse/weld.hpp), for the tiled runs' pieces.

#include <string>
#include <vector>

#include "arrays.hpp"
#include "semcollapse/weld.hpp"

namespace semcollapse::bindings {

using namespace pybind11::literals;

void bind_weld(py::module_& m) {
  m.def(
      "weld_by_id",
      [](const Array<double>& vertices, const Array<int>& faces, const Array<std::int64_t>& ids,
         const std::string& order) {
        if (order != "stable" && order != "shared_first")
          throw InputError("order must be 'stable' or 'shared_first', not '" + order + "'");
        if (ids.ndim() != 1) throw InputError("ids must be one-dimensional");
        const Mesh mesh = make_mesh(vertices, faces);
        const std::vector<std::int64_t> id(ids.data(), ids.data() + ids.size());
        std::vector<int> new_index;
        Mesh welded;
        {
          py::gil_scoped_release release;
          welded = weld_by_id(mesh, id, order == "stable" ? WeldOrder::Stable : WeldOrder::SharedFirst, &new_index);
        }
        return py::dict("vertices"_a = from_points(welded.vertices), "faces"_a = from_faces(welded.faces),
                        "new_index"_a = Array<int>(static_cast<py::ssize_t>(new_index.size()), new_index.data()));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("ids"), py::arg("order"));
}

}  // namespace semcollapse::bindings
