// `semcollapse mesh`: a 2.5D first-surface TIN of a classified cloud, for LiDAR that
// comes without a mesh (semcollapse/surface.hpp, mesh_from_points).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "io_report.hpp"
#include "options.hpp"
#include "progress_display.hpp"
#include "semcollapse/classes.hpp"
#include "semcollapse/io.hpp"
#include "semcollapse/surface.hpp"

namespace semcollapse_cli {

namespace {

struct MeshArgs {
  std::vector<std::string> files;
  std::string output;
  sc::TinOptions tin;
  bool exclude_given = false;  ///< else tin.excluded_labels become the class table's noise classes
  sc::PointReadOptions read;
  std::string classes = "asprs";
  bool quiet = false;
};

/// "7,18" as labels; "none" or "" as none.
std::vector<int> parse_labels(const std::string& text) {
  std::vector<int> labels;
  if (text == "none") return labels;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    std::size_t used = 0;
    int label = 0;
    try {
      label = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size())
      throw UsageError("--exclude: expected labels such as 7,18 or 'none', got '" + text + "'");
    labels.push_back(label);
  }
  return labels;
}

void add_mesh_options(CLI::App& app, MeshArgs& a) {
  const char* group = "Options";
  app.add_option("-o, --output", a.output, "the TIN: binary PLY, double coordinates; written only on success")
      ->option_text("MESH.ply")->group(group);
  app.add_option("--cell", a.tin.cell, "grid cell size in x/y, in the cloud's units: one vertex per cell [0.5]")
      ->option_text("SIZE")->check(kFinite)->check(CLI::PositiveNumber)->group(group);
  app.add_option("--max-edge", a.tin.max_edge_cells,
                 "drop triangles with a horizontal edge longer than this many cells: the hull's slivers, bridges "
                 "over gaps [4]")
      ->option_text("CELLS")->check(CLI::PositiveNumber)->group(group);
  app.add_option_function<std::string>(
         "--exclude",
         [&a](const std::string& text) {
           a.exclude_given = true;
           a.tin.excluded_labels = parse_labels(text);
         },
         "labels whose points never build the surface, or 'none' [the class table's noise classes, asprs: 7,18, "
         "which LAS/LAZ points leave out on reading already]")
      ->option_text("L1,L2")->group(group);
  add_point_options(app, a.read, group);
  add_classes_option(app, a.classes, "the mesh's colours", group);
  app.add_flag("--quiet", a.quiet, "no summary, errors only")->group(group);
}

const char* const kMeshUsage =
    "usage: semcollapse mesh POINTS -o MESH.ply [options]\n"
    "\n"
    "A mesh for a classified cloud that has none (LiDAR): the first surface of POINTS (PLY, LAS, LAZ),\n"
    "the highest point of each grid cell in x/y, Delaunay-triangulated in x/y, facing up. The\n"
    "vertices are input points, coordinates unchanged. Noise (ASPRS 7 and 18) never builds it:\n"
    "LAS/LAZ points of noise classes, and those flagged withheld (the LAS specification's deleted\n"
    "points), are left out on reading; a PLY cloud's points of the --exclude labels are skipped.\n";

}  // namespace

int mesh_command(const std::vector<std::string>& argv) {
  MeshArgs args;
  if (!parse_command("mesh", kMeshUsage, argv, args, add_mesh_options)) return 0;
  if (args.files.size() != 1) throw UsageError("mesh needs POINTS, got " + std::to_string(args.files.size()) + " file(s)");
  if (args.output.empty()) throw UsageError("mesh needs -o MESH.ply");
  const sc::ClassTable classes = load_classes(args.classes, args.read);
  if (!args.exclude_given) args.tin.excluded_labels = args.read.noise_labels;  // 7,18 for asprs
  std::error_code same;
  if (std::filesystem::equivalent(args.output, args.files[0], same))
    throw UsageError("the output '" + args.output + "' is the input '" + args.files[0] + "'");
  sc::check_output(args.output);

  const bool verbose = !args.quiet;
  const auto start = std::chrono::steady_clock::now();
  const sc::PointCloud cloud = read_labeled_points(args.files[0], args.read, verbose);
  g_progress.check();
  const sc::Mesh mesh = sc::mesh_from_points(cloud, args.tin);
  g_progress.check();
  sc::write_mesh(args.output, mesh, classes, true, &g_progress);
  if (!verbose) return 0;

  const std::vector<int>& excluded = args.tin.excluded_labels;
  const auto noise = std::count_if(cloud.labels.begin(), cloud.labels.end(), [&](int label) {
    return std::find(excluded.begin(), excluded.end(), label) != excluded.end();
  });
  std::string labels;
  for (const int label : excluded) labels += (labels.empty() ? "" : ",") + std::to_string(label);
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  char time[32];
  std::snprintf(time, sizeof time, "%.2f", seconds.count());
  std::cout << "excluded: " << noise << " points (labels " << (labels.empty() ? "none" : labels) << ")\n"
            << "output:   " << mesh.vertices.size() << " vertices, " << mesh.faces.size() << " faces -> " << args.output
            << "\n"
            << "time (s): " << time << "\n";
  return 0;
}

}  // namespace semcollapse_cli
