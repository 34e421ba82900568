// `semcollapse simplify`: a dense mesh guided by a labeled point cloud into a
// structured mesh, written as PLY or glTF, with a summary and the metrics.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "georef.hpp"
#include "io_report.hpp"
#include "options.hpp"
#include "progress_display.hpp"
#include "semcollapse/classes.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/gltf.hpp"
#include "semcollapse/io.hpp"
#include "semcollapse/metrics.hpp"
#include "semcollapse/params.hpp"
#include "semcollapse/pipeline.hpp"
#include "semcollapse/surface.hpp"

namespace semcollapse_cli {

namespace {

/// Fails before the long run rather than after it: the output is writable and is none of the inputs.
void check_output(const std::string& output, const std::vector<std::string>& inputs) {
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (std::filesystem::equivalent(output, input, ec))
      throw UsageError("the output '" + output + "' is the input '" + input + "'");
  }
  sc::check_output(output);
}

struct SimplifyArgs {
  std::vector<std::string> files;
  std::string output;
  std::string preset = "complete";
  Overrides overrides;  ///< explicit Params options
  sc::PointReadOptions read;
  std::string classes = "asprs";
  std::string crs;  ///< of the coordinates; with a .glb output, also a 3D Tiles tileset
  bool quiet = false, no_metrics = false;
  double mesh_from_points = 0;  ///< > 0: FILE is a classified cloud, meshed with cells of this size
  double sample_density = 0;    ///< a labeled mesh alone: points sampled per square unit (0: default)
};

/// The mesh and the cloud a run takes: MESH and POINTS; a cloud alone, meshed
/// (--mesh-from-points); or a labeled mesh alone, its cloud sampled on its faces.
struct Inputs {
  sc::Mesh mesh;
  sc::PointCloud cloud;
  sc::ClassTable classes;  ///< the class table, with the mesh's class names it lacked
};

/// The mesh of `path`, its material or class names mapped through `classes`; a name the table
/// lacks gets a class of its own, said on stdout (never renamed silently). Its face labels are
/// merged by `class_map` as the points' are.
sc::Mesh read_labeled_mesh(const std::string& path, Inputs& in, const sc::ClassMap& class_map, bool verbose) {
  sc::MeshReadReport report;
  sc::Mesh mesh = sc::read_mesh(path, {in.classes}, &report);
  sc::map_classes(class_map, mesh.face_labels);
  in.classes = report.classes;
  if (verbose)
    for (const auto& [name, id] : report.added_classes)
      std::cout << "classes:   '" << name << "' is not in the class table: class " << id << "\n";
  return mesh;
}

Inputs read_inputs(const SimplifyArgs& args, const sc::ClassTable& classes, int unknown_label, bool verbose) {
  const std::vector<std::string>& files = args.files;
  Inputs in;
  in.classes = classes;
  if (files.size() == 2) {
    in.mesh = read_labeled_mesh(files[0], in, args.read.class_map, verbose);
    g_progress.check();
    in.cloud = read_labeled_points(files[1], args.read, verbose, unknown_label);
  } else if (args.mesh_from_points > 0) {
    in.cloud = read_labeled_points(files[0], args.read, verbose, unknown_label);
    sc::TinOptions tin;
    tin.cell = args.mesh_from_points;
    in.mesh = sc::mesh_from_points(in.cloud, tin);
    if (verbose) std::cout << "mesh:      " << in.mesh.faces.size() << " faces from the points (cells of " << tin.cell << ")\n";
  } else {
    in.mesh = read_labeled_mesh(files[0], in, args.read.class_map, verbose);
    if (in.mesh.face_labels.empty() && in.mesh.face_instances.empty())
      throw sc::InputError(files[0] + ": the mesh's faces carry no labels or instances: give POINTS, or a mesh "
                           "with face labels");
    // Instances alone (OBJ objects: buildings): one class, 0 (unclassified), the instances to follow.
    if (in.mesh.face_labels.empty()) in.mesh.face_labels.assign(in.mesh.faces.size(), 0);
    sc::SampleOptions sample;
    sample.density = args.sample_density;
    in.cloud = sc::sample_faces(in.mesh, sample);
    if (verbose) std::cout << "points:    " << in.cloud.points.size() << " sampled on the labeled faces\n";
  }
  g_progress.check();
  return in;
}

std::string preset_list() {
  std::string list;
  for (const char* const* name = sc::preset_names(); *name; ++name) list += (list.empty() ? "" : ", ") + std::string(*name);
  return list;
}

/// The options of a group that are not parameters, shown before its parameters.
void add_other_options(CLI::App& app, sc::ParamGroup group, SimplifyArgs& a) {
  const std::string title = sc::group_title(group);
  if (group == sc::ParamGroup::PointCloud) {
    add_point_options(app, a.read, title);
    app.add_option("--instance-property", a.read.instance_property,
                   "point property holding the instance ids (default: auto-detect)")
        ->option_text("NAME")->group(title);
  }
  if (group == sc::ParamGroup::Ablation)
    app.add_option("--preset", a.preset, "start from a preset: " + preset_list() +
                                           " (Table 1's rows; urban: beta and gamma / 1000 and occupancy poisson, for cities in metres); other options "
                                           "override it")
        ->option_text("NAME")->group(title);
}

void add_simplify_options(CLI::App& app, SimplifyArgs& a) {
  const char* output = "Output";
  app.add_option("-o, --output", a.output,
                 "the structured mesh: binary PLY, or glTF with the classes for a .glb; written only when the run "
                 "succeeds")
      ->option_text("OUT.ply|OUT.glb")->group(output);
  app.add_option("--crs", a.crs, "CRS of the coordinates, for a .glb: kept in it, plus OUT.tileset.json (3D Tiles)")
      ->option_text("EPSG:2154")->group(output);
  add_classes_option(app, a.classes, "the face colours", output);
  const char* input = "Input";
  app.add_option("--mesh-from-points", a.mesh_from_points,
                 "FILE is a classified cloud: simplify its first-surface mesh of cells this size (as semcollapse mesh)")
      ->option_text("CELL")->check(CLI::PositiveNumber)->group(input);
  app.add_option("--sample-density", a.sample_density,
                 "a labeled mesh alone: points sampled on its faces per square unit [40 per mean face area]")
      ->option_text("D")->check(CLI::PositiveNumber)->group(input);
  app.add_flag("--no-metrics", a.no_metrics, "skip evaluating the result against the input")->group(output);
  app.add_flag("--quiet", a.quiet, "no progress and no summary, errors only")->group(output);
  for (sc::ParamGroup group : sc::param_groups()) {
    add_other_options(app, group, a);
    for (const sc::ParamInfo& info : sc::param_table())
      if (info.group == group) add_param_option(app, info, a.overrides);
  }
}

const char* const kSimplifyUsage =
    "usage: semcollapse simplify MESH POINTS -o OUT.ply|OUT.glb (--edges N | --ratio X | --max-cost X) [options]\n"
    "       semcollapse simplify POINTS --mesh-from-points CELL -o OUT ...   (a classified cloud alone)\n"
    "       semcollapse simplify MESH -o OUT ...                             (a mesh with face labels alone)\n"
    "\n"
    "Simplifies the triangle mesh MESH (PLY, OBJ, OFF, STL, glTF/glb; repaired on reading) guided\n"
    "by the labeled point cloud POINTS (PLY, LAS, LAZ) into a structured mesh: one continuous mesh\n"
    "whose faces each carry one label (PLY face properties label, instance when the points have\n"
    "instances, and a class colour) and whose edges follow the label boundaries. Defaults, in\n"
    "brackets, are the paper's. The collapse cost is C = alpha Cg + beta Cs + gamma Cc + delta Cp\n"
    "(eq. 13); the first stopping criterion reached stops the run (at least one is needed).\n";

void print_summary(const sc::Mesh& input, const sc::Result& result, const std::string& output, double seconds) {
  const sc::RunStats& s = result.stats;
  char times[160];
  std::snprintf(times, sizeof times, "association %.2f, division %.2f, collapse %.2f, labeling %.2f, total %.2f",
                s.seconds_association, s.seconds_division, s.seconds_collapse, s.seconds_labeling, seconds);
  std::cout << "input:     " << input.faces.size() << " faces, " << sc::count_edges(input) << " edges\n";
  if (!s.repaired.empty()) std::cout << "repaired:  " << s.repaired << "\n";
  if (std::isfinite(s.surface_band))
    std::cout << "band:      " << s.points_off_surface << " points beyond " << s.surface_band
              << " of the input surface left out\n";
  std::cout << "support:   " << s.unsupported_labels << " point labels outvoted by their neighbours\n"
            << "cloud:     " << s.cloud_offset << " median distance to the surface"
            << (s.surface_distances ? ": Cg from the points' feet on it\n" : "\n")
            << "division:  " << s.faces_after_division << " faces (" << s.faces_divided << " divided, "
            << s.mixed_faces_left << " still mixed)\n"
            << "output:    " << result.mesh.faces.size() << " faces, " << sc::count_edges(result.mesh) << " edges -> "
            << output << "\n"
            << "collapses: " << s.collapses << ", " << s.svm_fits
            << " SVM fits, " << s.direct_searches << " direct searches\n"
            << "stars:     at most " << s.largest_star_points << " points, " << s.thinned_stars
            << " costed on a sample of them\n"
            << "stopped:   " << s.stop_reason << "\n"
            << "time (s):  " << times << "\n";
}

}  // namespace

int simplify_command(const std::vector<std::string>& argv) {
  SimplifyArgs args;
  if (!parse_command("simplify", kSimplifyUsage, argv, args, add_simplify_options)) return 0;
  const std::vector<std::string>& inputs = args.files;
  if (inputs.empty() || inputs.size() > 2)
    throw UsageError("simplify needs MESH and POINTS, POINTS with --mesh-from-points, or a labeled MESH; got " +
                     std::to_string(inputs.size()) + " file(s)");
  if (inputs.size() == 2 && args.mesh_from_points > 0) throw UsageError("--mesh-from-points takes POINTS alone");
  if (args.output.empty()) throw UsageError("simplify needs -o OUT.ply");
  sc::Params params = from_command_line([&] { return sc::preset(args.preset); });
  for (const auto& apply : args.overrides) apply(params);
  if (!params.has_stopping_criterion())
    throw UsageError("simplify needs a stopping criterion: --edges N, --ratio X or --max-cost X");
  from_command_line([&] { params.validate(); });
  const sc::ClassTable classes = load_classes(args.classes, args.read);
  const bool gltf = std::filesystem::path(args.output).extension() == ".glb";
  if (!args.crs.empty() && !gltf) throw UsageError("--crs needs a .glb output");
  sc::GltfOptions georeference;
  georeference.crs = args.crs;
  if (!args.crs.empty()) georeference.to_ecef = from_command_line([&] { return proj_to_ecef(args.crs); });
  check_output(args.output, inputs);
  if (!args.crs.empty()) check_output(sc::tileset_path(args.output), inputs);

  const bool verbose = !args.quiet;
  const Inputs in = read_inputs(args, classes, params.unknown_label, verbose);
  const sc::Mesh& mesh = in.mesh;
  const sc::PointCloud& cloud = in.cloud;

  const auto start = std::chrono::steady_clock::now();
  const sc::Result result = run_with_progress(mesh, cloud, params, verbose);
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  // The metrics come before the write, so that the output exists only once all succeeded.
  const bool metrics = verbose && !args.no_metrics;
  const sc::Metrics m = metrics ? sc::evaluate(mesh, cloud, result.mesh, {0, params.seed, params.unknown_label})
                                : sc::Metrics{};
  g_progress.check();
  if (gltf)
    sc::write_gltf(args.output, result.mesh, in.classes, georeference);
  else
    sc::write_mesh(args.output, result.mesh, in.classes, true, &g_progress);
  if (!verbose) return 0;

  print_summary(mesh, result, args.output, seconds.count());
  if (metrics) {
    std::cout << "metrics (result against the input mesh and points):\n";
    print_metrics(m, false);
  }
  return 0;
}

}  // namespace semcollapse_cli
