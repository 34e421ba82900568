// `semcollapse evaluate`: the paper's metrics (section 7) of a structured mesh
// against the original mesh and the labeled points.

#include <cstddef>
#include <string>
#include <vector>

#include "commands.hpp"
#include "io_report.hpp"
#include "options.hpp"
#include "progress_display.hpp"
#include "semcollapse/classes.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/io.hpp"
#include "semcollapse/metrics.hpp"

namespace semcollapse_cli {

namespace {

struct EvaluateArgs {
  std::vector<std::string> files;
  sc::PointReadOptions read;
  std::string classes = "asprs";
  sc::MetricsOptions metrics;
  bool json = false;
};

void add_evaluate_options(CLI::App& app, EvaluateArgs& a) {
  const char* group = "Options";
  app.add_flag("--json", a.json, "print one JSON object (keys: the metric names) instead of a table")->group(group);
  add_point_options(app, a.read, group);
  add_classes_option(app, a.classes, "the class names of the meshes' materials", group);
  app.add_option("--samples", a.metrics.samples,
                 "samples of the result surface, at most " + std::to_string(sc::MetricsOptions::max_samples) +
                     ", 0: as many as original vertices [0]")
      ->option_text("N")->check(kNonNegative)->check(CLI::Range(std::size_t{0}, sc::MetricsOptions::max_samples))
      ->group(group);
  app.add_option("--seed", a.metrics.seed, "seed of the surface sampling [1]")
      ->option_text("S")->check(kNonNegative)->group(group);
  app.add_option("--on-surface", a.metrics.on_surface,
                 "points within this distance of ORIGINAL are on its surface, the others off it [0.3]")
      ->option_text("D")->check(CLI::NonNegativeNumber)->group(group);
  app.add_option("--unknown-label", a.metrics.unknown_label, "label of unknown faces, wrong for their points [-1]")
      ->option_text("N")->group(group);
}

const char* const kEvaluateUsage =
    "usage: semcollapse evaluate ORIGINAL POINTS RESULT [options]\n"
    "\n"
    "The paper's metrics (section 7) of the structured mesh RESULT against the mesh ORIGINAL and the\n"
    "labeled POINTS: distances both ways (original vertices to RESULT, RESULT surface samples to\n"
    "ORIGINAL), wrong points (points whose nearest RESULT face has another label; all, on and off\n"
    "the surface of ORIGINAL, and the floor: ORIGINAL labeled by its points' majority), contour\n"
    "length, and sanity counts. RESULT needs face labels (PLY face property 'label'). A class map\n"
    "merges the classes of POINTS and RESULT alike. LAS/LAZ points of noise classes (ASPRS 7 and 18)\n"
    "or flagged withheld are left out on reading: they are not scored.\n";

}  // namespace

int evaluate_command(const std::vector<std::string>& argv) {
  EvaluateArgs args;
  if (!parse_command("evaluate", kEvaluateUsage, argv, args, add_evaluate_options)) return 0;
  const std::vector<std::string>& inputs = args.files;
  if (inputs.size() != 3)
    throw UsageError("evaluate needs ORIGINAL, POINTS and RESULT, got " + std::to_string(inputs.size()) + " file(s)");

  const sc::ClassTable classes = load_classes(args.classes, args.read);
  const sc::Mesh original = sc::read_mesh(inputs[0], {classes});
  g_progress.check();
  const sc::PointCloud cloud = read_labeled_points(inputs[1], args.read, !args.json, args.metrics.unknown_label);
  g_progress.check();
  sc::Mesh result = sc::read_mesh(inputs[2], {classes});
  g_progress.check();
  if (result.face_labels.empty())
    throw sc::InputError("'" + inputs[2] + "' has no face labels (PLY face property 'label'): is it a structured mesh?");
  sc::map_classes(args.read.class_map, result.face_labels);  // scored on the merged classes on both sides
  const sc::Metrics metrics = sc::evaluate(original, cloud, result, args.metrics);
  g_progress.check();
  print_metrics(metrics, args.json);
  return 0;
}

}  // namespace semcollapse_cli
