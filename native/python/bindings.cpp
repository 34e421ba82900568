// semcollapse._core: the native library on numpy arrays.
//
// This layer only converts. The package (python/semcollapse) checks shapes,
// dtypes and ranges first and hands over C-contiguous float64 / int32 arrays;
// the shape checks here only keep a direct caller of _core from reading out of
// bounds. Every long call copies its inputs while it holds the GIL, then
// releases it: the native code never touches a Python object.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cctype>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "arrays.hpp"
#include "semcollapse/classes.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/gltf.hpp"
#include "semcollapse/io.hpp"
#include "semcollapse/metrics.hpp"
#include "semcollapse/params.hpp"
#include "semcollapse/pipeline.hpp"
#include "semcollapse/progress.hpp"
#include "semcollapse/version.hpp"

namespace semcollapse::bindings {
namespace {

std::string sentence(const std::string& help, const std::string& symbol = "") {
  std::string text = help;
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text + (symbol.empty() ? "" : " (paper: " + symbol + ")") + ".";
}

/// Params' attributes, one per params.def row, and the table itself as _core.param_table.
}  // namespace

void bind_params(py::module_& m) {
  py::class_<Params> params(m, "Params", "Every weight and switch of the method (params.def).");
  params.def(py::init<>());
  py::list fields, rows;
  for (const ParamInfo& info : param_table()) {
    const std::string doc = sentence(info.help, info.symbol);
    py::dict row;
    std::visit(
        [&](auto member) {
          using T = std::decay_t<decltype(Params{}.*member)>;
          py::tuple choices;
          if constexpr (std::is_enum_v<T>) {  // an enum reads and writes as the names of its values
            const char* field = info.name;
            params.def_property(
                info.name, [member](const Params& p) { return std::string(enum_name(p.*member)); },
                [member, field](Params& p, const std::string& name) { p.*member = parse_enum<T>(field, name); },
                doc.c_str());
            choices = py::cast(std::vector<std::string>(EnumNames<T>::names.begin(), EnumNames<T>::names.end()));
          } else {
            params.def_readwrite(info.name, member, doc.c_str());
          }
          row["choices"] = choices;
        },
        info.member);
    fields.append(info.name);
    row["name"] = info.name;
    row["group"] = group_title(info.group);
    row["option"] = info.option;
    row["symbol"] = info.symbol;
    row["label"] = info.label;
    row["help"] = sentence(info.help);
    rows.append(row);
  }
  params.attr("_fields") = py::tuple(fields);
  params.def("validate", &Params::validate, "Raises ValueError naming the first out-of-range value.");
  // The rows of params.def: name, group, option, symbol, label, help, choices (an enum's value names, else empty).
  m.attr("param_table") = py::tuple(rows);

  m.def("preset", &preset, py::arg("name"), "The parameters of a Table 1 row, or of \"urban\".");
  m.def(
      "preset_names",
      [] {
        std::vector<std::string> names;
        for (const char* const* name = preset_names(); *name; ++name) names.emplace_back(*name);
        return names;
      },
      "The preset names: Table 1's rows in its order, then \"urban\".");
  m.def("preset_description", &preset_description, py::arg("name"), "One line saying what a preset is.");
}

void bind_progress(py::module_& m) {
  py::class_<Progress>(m, "Progress", "Progress and cancellation of one native run, shared across threads.")
      .def(py::init<>())
      .def_property_readonly("fraction", &Progress::fraction)
      .def_property_readonly("phase", [](const Progress& p) { return phase_name(p.phase()); })
      .def_property_readonly("cancelled", &Progress::cancelled)
      .def("cancel", &Progress::cancel);
}

void bind_classes(py::module_& m) {
  using Entry = std::pair<std::string, std::array<std::uint8_t, 3>>;
  py::class_<ClassTable>(m, "ClassTable", "Semantic class id -> (name, colour).")
      .def(py::init([](const std::map<int, Entry>& entries) {
             std::map<int, ClassInfo> classes;
             for (const auto& [id, entry] : entries) classes[id] = {entry.first, entry.second};
             return ClassTable(std::move(classes));
           }),
           py::arg("classes"))
      .def_static("asprs", &ClassTable::asprs)
      .def_static("sum", &ClassTable::sum)
      .def_static("named", &ClassTable::named, py::arg("name"))
      .def_static("from_json", &ClassTable::from_json, py::arg("path"))
      .def_static("load", &ClassTable::load, py::arg("name_or_path"))
      .def_static("standard_tables",
                  [] {
                    py::list tables;
                    for (const StandardClassTable& t : standard_class_tables())
                      tables.append(py::make_tuple(t.name, t.title, t.description));
                    return tables;
                  })
      .def(
          "lookup",
          [](const ClassTable& t, int id) {
            const ClassInfo info = t.lookup(id);
            return py::make_tuple(info.name, py::make_tuple(info.rgb[0], info.rgb[1], info.rgb[2]));
          },
          py::arg("id"))
      .def("noise_labels", &ClassTable::noise_labels)
      .def("class_map", &ClassTable::class_map)
      .def("items", [](const ClassTable& t) {
        py::list items;
        for (const auto& [id, info] : t.classes())
          items.append(py::make_tuple(id, info.name, py::make_tuple(info.rgb[0], info.rgb[1], info.rgb[2])));
        return items;
      });
}

py::dict stats_dict(const RunStats& s) {
  py::dict d;
  d["input_faces"] = s.input_faces;
  d["repaired"] = s.repaired;
  d["unsupported_labels"] = s.unsupported_labels;
  d["surface_band"] = s.surface_band;
  d["points_off_surface"] = s.points_off_surface;
  d["cloud_offset"] = s.cloud_offset;
  d["surface_distances"] = s.surface_distances;
  d["faces_after_division"] = s.faces_after_division;
  d["faces_divided"] = s.faces_divided;
  d["mixed_faces_left"] = s.mixed_faces_left;
  d["collapses"] = s.collapses;
  d["svm_fits"] = s.svm_fits;
  d["direct_searches"] = s.direct_searches;
  d["largest_star_points"] = s.largest_star_points;
  d["thinned_stars"] = s.thinned_stars;
  d["seconds_association"] = s.seconds_association;
  d["seconds_division"] = s.seconds_division;
  d["seconds_collapse"] = s.seconds_collapse;
  d["seconds_labeling"] = s.seconds_labeling;
  d["stop_reason"] = s.stop_reason;
  return d;
}

py::dict metrics_dict(const Metrics& metrics) {
  py::dict d;
  for (const MetricInfo& info : metric_table())
    std::visit([&](auto member) { d[info.name] = metrics.*member; }, info.member);
  return d;
}

/// simplify(): arrays in, the structured mesh and the run's stats out, without the GIL.
void bind_simplify(py::module_& m) {
  m.def(
      "simplify",
      [](const Array<double>& vertices, const Array<int>& faces, const Array<double>& points,
         const Array<int>& labels, const std::optional<Array<int>>& instances,
         const std::optional<Array<std::uint8_t>>& locked, const Params& params, Progress& progress) {
        const Mesh mesh = make_mesh(vertices, faces);
        const PointCloud cloud = make_cloud(points, labels, instances);
        std::vector<char> lock_mask;
        if (locked) {
          if (locked->ndim() != 1) throw InputError("locked must be one-dimensional");
          lock_mask.assign(locked->data(), locked->data() + locked->size());
        }
        Result result;
        {
          py::gil_scoped_release release;
          result = simplify(mesh, cloud, params, &progress, lock_mask);
        }
        py::dict d = mesh_dict(result.mesh);
        d["stats"] = stats_dict(result.stats);
        return d;
      },
      py::arg("vertices"), py::arg("faces"), py::arg("points"), py::arg("labels"), py::arg("instances"),
      py::arg("locked"), py::arg("params"), py::arg("progress"));
}

/// label_faces() and evaluate() on arrays.
void bind_analysis(py::module_& m) {
  m.def(
      "label_faces",
      [](const Array<double>& vertices, const Array<int>& faces, const Array<double>& points,
         const Array<int>& labels, const std::string& occupancy, double min_occupancy, int unknown) {
        const LabelingOptions options{parse_enum<Occupancy>("occupancy", occupancy), min_occupancy, unknown};
        const Mesh mesh = make_mesh(vertices, faces);
        const PointCloud cloud = make_cloud(points, labels);
        std::vector<int> face_labels;
        {
          py::gil_scoped_release release;
          face_labels = label_faces(mesh, cloud, options);
        }
        return Array<int>(static_cast<py::ssize_t>(face_labels.size()), face_labels.data());
      },
      py::arg("vertices"), py::arg("faces"), py::arg("points"), py::arg("labels"), py::arg("occupancy"),
      py::arg("min_occupancy"),
      py::arg("unknown"));

  m.def(
      "evaluate",
      [](const Array<double>& original_vertices, const Array<int>& original_faces, const Array<double>& points,
         const Array<int>& labels, const Array<double>& result_vertices, const Array<int>& result_faces,
         const Array<int>& result_face_labels, std::size_t samples, unsigned seed, int unknown, double on_surface) {
        const Mesh original = make_mesh(original_vertices, original_faces);
        const PointCloud cloud = make_cloud(points, labels);
        const Mesh result = make_mesh(result_vertices, result_faces, result_face_labels);
        Metrics metrics;
        {
          py::gil_scoped_release release;
          metrics = evaluate(original, cloud, result, {samples, seed, unknown, on_surface});
        }
        return metrics_dict(metrics);
      },
      py::arg("original_vertices"), py::arg("original_faces"), py::arg("points"), py::arg("labels"),
      py::arg("result_vertices"), py::arg("result_faces"), py::arg("result_face_labels"), py::arg("samples"),
      py::arg("seed"), py::arg("unknown"), py::arg("on_surface"));

  m.def(
      "check_overlap",
      [](const Array<double>& vertices, const Array<int>& faces, const Array<double>& points) {
        check_overlap(make_mesh(vertices, faces), to_points(points, "points"));
      },
      py::arg("vertices"), py::arg("faces"), py::arg("points"));
}

/// read_mesh's mesh and report: the class table with the names it added, the format, the welded corners.
py::dict read_mesh_dict(const std::string& path, const ClassTable& classes) {
  Mesh mesh;
  MeshReadReport report;
  {
    py::gil_scoped_release release;
    mesh = read_mesh(path, {classes}, &report);
  }
  py::dict d = mesh_dict(mesh);
  d["format"] = report.format;
  d["welded_corners"] = report.welded_corners;
  d["added_classes"] = report.added_classes;
  d["classes"] = report.classes;
  return d;
}

/// Reading and writing PLY and LAS files.
void bind_io(py::module_& m) {
  m.def("label_property_names", &label_property_names);
  m.def("instance_property_names", &instance_property_names);
  m.def("read_mesh", &read_mesh_dict, py::arg("path"), py::arg("classes"));

  m.def(
      "read_points",
      [](const std::string& path, const std::string& label_property, const std::string& instance_property,
         const std::string& class_map, const std::vector<int>& noise_labels) {
        const PointReadOptions options{label_property, instance_property, parse_class_map(class_map), noise_labels};
        PointCloud cloud;
        {
          py::gil_scoped_release release;
          cloud = read_points(path, options);
        }
        py::dict d;
        d["points"] = from_points(cloud.points);
        d["labels"] = Array<int>(static_cast<py::ssize_t>(cloud.labels.size()), cloud.labels.data());
        d["instances"] = from_ints(cloud.instances);
        d["label_property"] = cloud.label_property;
        d["instance_property"] = cloud.instance_property;
        d["withheld"] = cloud.withheld;
        d["noise"] = cloud.noise;
        return d;
      },
      py::arg("path"), py::arg("label_property"), py::arg("instance_property"), py::arg("class_map"),
      py::arg("noise_labels"));

  m.def(
      "write_mesh",
      [](const std::string& path, const Array<double>& vertices, const Array<int>& faces,
         const std::optional<Array<int>>& face_labels, const std::optional<Array<int>>& face_instances,
         const std::optional<Array<float>>& face_label_share, const std::optional<Array<int>>& face_point_counts,
         const ClassTable& classes, bool double_precision) {
        Mesh mesh = make_mesh(vertices, faces, face_labels, face_instances);
        add_confidence(mesh, face_label_share, face_point_counts);
        validate(mesh);
        mesh.double_precision = double_precision;
        py::gil_scoped_release release;
        write_mesh(path, mesh, classes);
      },
      py::arg("path"), py::arg("vertices"), py::arg("faces"), py::arg("face_labels"), py::arg("face_instances"),
      py::arg("face_label_share"), py::arg("face_point_counts"), py::arg("classes"), py::arg("double_precision"));

  m.def(
      "write_points",
      [](const std::string& path, const Array<double>& points, const Array<int>& labels,
         const std::optional<Array<int>>& instances) {
        const PointCloud cloud = make_cloud(points, labels, instances);
        py::gil_scoped_release release;
        write_points(path, cloud);
      },
      py::arg("path"), py::arg("points"), py::arg("labels"), py::arg("instances"));
}

/// glTF output.
void bind_gltf(py::module_& m) {
  m.def(
      "write_gltf",
      [](const std::string& path, const Array<double>& vertices, const Array<int>& faces,
         const std::optional<Array<int>>& face_labels, const std::optional<Array<int>>& face_instances,
         const std::optional<Array<float>>& face_label_share, const std::optional<Array<int>>& face_point_counts,
         const ClassTable& classes, const std::optional<std::array<double, 3>>& origin, const std::string& crs,
         const std::optional<py::function>& to_ecef) {
        Mesh mesh = make_mesh(vertices, faces, face_labels, face_instances);
        add_confidence(mesh, face_label_share, face_point_counts);
        GltfOptions options;
        if (origin) options.origin = Vec3((*origin)[0], (*origin)[1], (*origin)[2]);
        options.crs = crs;
        if (to_ecef)  // called back from the released section: takes the GIL for each point
          options.to_ecef = [f = *to_ecef](const Vec3& p) {
            py::gil_scoped_acquire gil;
            const auto xyz = f(p.x(), p.y(), p.z()).cast<std::array<double, 3>>();
            return Vec3(xyz[0], xyz[1], xyz[2]);
          };
        py::gil_scoped_release release;
        write_gltf(path, mesh, classes, options);
      },  // `options` (holding the Python callable) dies after the GIL is back
      py::arg("path"), py::arg("vertices"), py::arg("faces"), py::arg("face_labels"), py::arg("face_instances"),
      py::arg("face_label_share"), py::arg("face_point_counts"), py::arg("classes"), py::arg("origin"),
      py::arg("crs"), py::arg("to_ecef"));

}

/// 3D Tiles, and the metadata a glTF writer of one's own needs.
void bind_tiles(py::module_& m) {
  m.def("tileset_path", &tileset_path, py::arg("glb_path"));

  m.def(
      "write_tileset",
      [](const std::string& path, const std::vector<std::tuple<std::string, std::array<double, 3>,
                                                               std::array<double, 3>, std::array<double, 3>>>& tiles,
         const py::function& to_ecef) {
        std::vector<TileContent> contents;
        for (const auto& [file, origin, lo, hi] : tiles)
          contents.push_back({file, Vec3(origin[0], origin[1], origin[2]), {Vec3(lo[0], lo[1], lo[2]),
                                                                             Vec3(hi[0], hi[1], hi[2])}});
        write_tileset(path, contents, [&](const Vec3& p) {  // called with the GIL held: a few points only
          const auto xyz = to_ecef(p.x(), p.y(), p.z()).cast<std::array<double, 3>>();
          return Vec3(xyz[0], xyz[1], xyz[2]);
        });
      },
      py::arg("path"), py::arg("tiles"), py::arg("to_ecef"));

  m.def(
      "feature_table",
      [](const Array<int>& labels, const Array<int>& instances, const ClassTable& classes) {
        const std::vector<int> l = to_ints(labels, "labels"), i = to_ints(instances, "instances");
        if (l.size() != i.size()) throw InputError("labels and instances differ in length");
        std::vector<Feature> features;
        for (std::size_t k = 0; k < l.size(); ++k) features.push_back({l[k], i[k]});
        const FeatureTable table = feature_table(features, classes, 0);
        py::list columns;
        for (const std::string& column : table.columns) columns.append(py::bytes(column));
        return py::make_tuple(table.schema_json, table.property_table_json, columns);
      },
      py::arg("labels"), py::arg("instances"), py::arg("classes"));

  m.def("confidence_metadata", [] {
    const ConfidenceMetadata metadata = confidence_metadata();
    return py::make_tuple(metadata.class_id, metadata.class_json, metadata.property_attribute_json);
  });
}

}  // namespace semcollapse::bindings

PYBIND11_MODULE(_core, m) {
  using namespace semcollapse;
  using namespace semcollapse::bindings;
  m.doc() = "Native core of semcollapse; use the semcollapse package, not this module.";
  m.attr("__version__") = kVersion;
  py::list metric_names;
  for (const MetricInfo& info : metric_table()) metric_names.append(info.name);
  m.attr("metric_fields") = py::tuple(metric_names);  // metrics.def's names, in its order

  py::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const InputError& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    }
  });
  py::register_exception<Cancelled>(m, "Cancelled").doc() =
      "Raised by simplify() when its CancelToken was cancelled.";

  bind_params(m);
  bind_progress(m);
  bind_classes(m);

  bind_simplify(m);
  bind_analysis(m);
  bind_io(m);
  bind_gltf(m);
  bind_tiles(m);
  bind_surface(m);
  bind_weld(m);
}
