// The semcollapse command-line tool: `simplify` turns a dense mesh and a labeled
// point cloud into a structured mesh, `evaluate` measures a result with the
// paper's metrics (section 7, Table 1).
//
// Exit codes: 0 success, 1 failure (bad input file, I/O), 2 command-line
// mistake, 130 cancelled by Ctrl-C. Every failure is one line on stderr.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <future>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <variant>
#include <vector>

#include <CLI/CLI.hpp>

#include "georef.hpp"
#include "semcollapse/classes.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/gltf.hpp"
#include "semcollapse/io.hpp"
#include "semcollapse/metrics.hpp"
#include "semcollapse/params.hpp"
#include "semcollapse/pipeline.hpp"
#include "semcollapse/progress.hpp"
#include "semcollapse/version.hpp"

namespace sc = semcollapse;

namespace {

/// A mistake on the command line: reported like any failure, with exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs `f`, turning the library's InputError into a UsageError: used where the
/// library checks a value that came straight from the command line.
template <class F>
auto from_command_line(F&& f) {
  try {
    return f();
  } catch (const sc::InputError& e) {
    throw UsageError(e.what());
  }
}

// ------------------------------------------------------------- option tables

/// --help in the project's layout: "-o, --output OUT.ply  help", our usage text
/// first, one section per option group, defaults in the help texts.
class HelpFormatter : public CLI::Formatter {
 public:
  explicit HelpFormatter(std::string usage) : usage_(std::move(usage)) { column_width(36); }
  std::string make_usage(const CLI::App*, std::string) const override { return usage_ + "\n"; }
  std::string make_description(const CLI::App*) const override { return ""; }
  std::string make_option_name(const CLI::Option* option, bool) const override {
    std::string names;
    for (const auto& s : option->get_snames()) names += "-" + s + ", ";
    for (const auto& l : option->get_lnames()) names += "--" + l + ", ";
    return names.substr(0, names.size() - 2);
  }
  std::string make_group(std::string group, bool positional, std::vector<const CLI::Option*> options) const override {
    return CLI::Formatter::make_group(group, positional, options).substr(1);  // one blank line between groups
  }
  std::string make_option_opts(const CLI::Option* option) const override {
    return option->get_option_text().empty() ? "" : " " + option->get_option_text();
  }

 private:
  std::string usage_;
};

/// A command's parser: its files positional, help in the project's layout.
std::unique_ptr<CLI::App> command_parser(const std::string& name, const std::string& usage,
                                         std::vector<std::string>& files) {
  auto app = std::make_unique<CLI::App>("", "semcollapse " + name);
  app->formatter(std::make_shared<HelpFormatter>(usage));
  app->set_help_flag();  // added last by parse(), to come last in --help
  app->add_option("files", files)->group("");  // hidden: the usage text names them
  return app;
}

/// Parses `argv` with `app`; false when it printed --help instead.
bool parse(CLI::App& app, const std::vector<std::string>& argv) {
  app.set_help_flag("-h, --help", "this help")->group("Help");
  for (const std::string& arg : argv) {  // CLI11 reads "--switch=value" as a switch set to value
    const CLI::Option* option = app.get_option_no_throw(arg.substr(0, arg.find('=')));
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos && option && option->get_expected_max() == 0)
      throw UsageError(arg.substr(0, arg.find('=')) + " takes no value");
  }
  std::vector<std::string> reversed(argv.rbegin(), argv.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return false;
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  return true;
}

/// Parses a command's `argv` into `args` (whose `files` take the positionals)
/// with the options `add_options` declares; false when it printed --help instead.
template <class Args>
bool parse_command(const std::string& name, const std::string& usage, const std::vector<std::string>& argv, Args& args,
                   void (*add_options)(CLI::App&, Args&)) {
  const auto app = command_parser(name, usage, args.files);
  add_options(*app, args);
  return parse(*app, argv);
}

/// Refuses a sign, which CLI11 would wrap around for an unsigned value.
const CLI::Validator kNonNegative(
    [](std::string& text) {
      return text.find('-') == std::string::npos ? "" : "expects a non-negative integer, not '" + text + "'";
    },
    "");

/// Refuses NaN and infinity, which strtod accepts.
const CLI::Validator kFinite(
    [](std::string& text) {
      return std::isfinite(std::strtod(text.c_str(), nullptr)) ? "" : "expects a finite number, not '" + text + "'";
    },
    "");

template <class T>
std::string to_text(T value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

using Overrides = std::vector<std::function<void(sc::Params&)>>;

/// The command-line option of one params.def row. Explicit options are kept as
/// overrides, applied over the preset wherever --preset appears.
void add_param_option(CLI::App& app, const sc::ParamInfo& info, Overrides& overrides) {
  const bool stop = info.group == sc::ParamGroup::Stop;  // 0 or inf means "off": no default shown
  std::visit(
      [&](auto member) {
        using T = std::decay_t<decltype(sc::Params{}.*member)>;
        const T fallback = sc::Params{}.*member;
        CLI::Option* option = nullptr;
        if constexpr (std::is_same_v<T, bool>) {  // a switch turns its default over
          option = app.add_flag_callback(
              info.option, [&overrides, member, fallback] { overrides.push_back([=](sc::Params& p) { p.*member = !fallback; }); },
              std::string(fallback ? "turns off: " : "") + info.help);
        } else if constexpr (std::is_enum_v<T>) {  // one of the names of its values
          const auto& names = sc::EnumNames<T>::names;
          std::string choices;
          for (const char* name : names) choices += (choices.empty() ? "" : "|") + std::string(name);
          const char* field = info.name;
          option = app.add_option_function<std::string>(
                          info.option,
                          [&overrides, member, field](const std::string& text) {
                            const T value = sc::parse_enum<T>(field, text);
                            overrides.push_back([=](sc::Params& p) { p.*member = value; });
                          },
                          std::string(info.help) + " [" + sc::enum_name(fallback) + "]")
                       ->option_text(choices)
                       ->check(CLI::IsMember(std::vector<std::string>(names.begin(), names.end())));
        } else {
          option = app.add_option_function<T>(
                          info.option, [&overrides, member](const T& value) { overrides.push_back([=](sc::Params& p) { p.*member = value; }); },
                          std::string(info.help) + (stop ? "" : " [" + to_text(fallback) + "]"))
                       ->option_text(std::is_floating_point_v<T> ? "X" : "N");
          if constexpr (std::is_floating_point_v<T>) option->check(kFinite);
          if constexpr (std::is_unsigned_v<T>) option->check(kNonNegative);
        }
        option->group(sc::group_title(info.group));
      },
      info.member);
}

// ------------------------------------------------------------------- metrics

/// The value as text; JSON has no NaN or infinity: those become null there.
std::string metric_text(const sc::Metrics& m, const sc::MetricInfo& info, bool json) {
  return std::visit(
      [&](auto member) {
        const auto value = m.*member;
        if constexpr (std::is_floating_point_v<decltype(value)>) {
          if (json && !std::isfinite(value)) return std::string("null");
          char text[32];
          std::snprintf(text, sizeof text, json ? "%.10g" : "%.6g", value);
          return std::string(text);
        } else {
          return std::to_string(value);
        }
      },
      info.member);
}

/// A table, or one JSON object whose keys are the metric names (metrics.def order).
void print_metrics(const sc::Metrics& m, bool json) {
  if (json) {
    std::cout << "{";
    const char* separator = "\n";
    for (const auto& info : sc::metric_table()) {
      std::cout << separator << "  \"" << info.name << "\": " << metric_text(m, info, true);
      separator = ",\n";
    }
    std::cout << "\n}\n";
    return;
  }
  for (const auto& info : sc::metric_table())
    std::cout << "  " << std::left << std::setw(34) << info.title << metric_text(m, info, false) << "\n";
}

// ---------------------------------------------------------------- inputs

sc::PointCloud read_labeled_points(const std::string& path, const sc::PointReadOptions& options, bool verbose) {
  sc::PointCloud cloud = sc::read_points(path, options);
  if (verbose) {
    const std::set<int> classes(cloud.labels.begin(), cloud.labels.end());
    std::cout << "points: " << cloud.points.size() << ", labels from property '" << cloud.label_property << "' ("
              << classes.size() << " classes)";
    if (!cloud.instance_property.empty()) std::cout << ", instances from '" << cloud.instance_property << "'";
    std::cout << "\n";
  }
  return cloud;
}

/// Fails before the long run rather than after it: the output is writable and is none of the inputs.
void check_output(const std::string& output, const std::vector<std::string>& inputs) {
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (std::filesystem::equivalent(output, input, ec))
      throw UsageError("the output '" + output + "' is the input '" + input + "'");
  }
  sc::check_output(output);
}

// ------------------------------------------------------------ running simplify

/// The command's progress, cancelled by Ctrl-C from main() on: a lock-free atomic
/// store, safe in a signal handler. Reading, the run, the metrics and the write all
/// stop at it (the reading once done), so that every Ctrl-C ends in "cancelled".
sc::Progress g_progress;
extern "C" void on_interrupt(int) { g_progress.cancel(); }

/// The first Ctrl-C cancels; SA_RESETHAND makes a second one kill the process as
/// usual, should the command not respond.
void cancel_on_interrupt() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}

/// The run's progress on stderr: redrawn in place on a terminal; otherwise (logs)
/// one line per phase change and per 10 %.
class ProgressDisplay {
 public:
  explicit ProgressDisplay(bool enabled) : enabled_(enabled), terminal_(isatty(STDERR_FILENO)) {}

  void update(const sc::Progress& progress) {
    const sc::Phase phase = progress.phase();
    if (!enabled_ || phase == sc::Phase::Idle) return;
    const int percent = std::clamp(static_cast<int>(progress.fraction() * 100), 0, 100);
    if (terminal_) {
      std::cerr << "\r" << sc::phase_name(phase) << " " << std::setw(3) << percent << "%\x1b[K" << std::flush;
      drawn_ = true;
    } else if (phase != phase_ || percent / 10 != decile_) {
      std::cerr << sc::phase_name(phase) << " " << percent << "%" << std::endl;
      phase_ = phase;
      decile_ = percent / 10;
    }
  }
  /// Clears the redrawn line so that what follows starts on a clean one.
  void finish() {
    if (drawn_) std::cerr << "\r\x1b[K" << std::flush;
  }

 private:
  bool enabled_, terminal_, drawn_ = false;
  sc::Phase phase_ = sc::Phase::Idle;
  int decile_ = -1;
};

/// simplify() in a worker thread while this one shows progress.
sc::Result run_with_progress(const sc::Mesh& mesh, const sc::PointCloud& cloud, const sc::Params& params,
                             bool show_progress) {
  std::packaged_task<sc::Result()> task([&] { return sc::simplify(mesh, cloud, params, &g_progress); });
  std::future<sc::Result> result = task.get_future();
  std::thread worker(std::move(task));
  ProgressDisplay display(show_progress);
  while (result.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) display.update(g_progress);
  worker.join();
  display.finish();
  g_progress.check();  // even when the run ended meanwhile: the user asked not to write
  return result.get();
}

// ------------------------------------------------------------------- simplify

struct SimplifyArgs {
  std::vector<std::string> files;
  std::string output;
  std::string preset = "complete";
  Overrides overrides;  ///< explicit Params options
  sc::PointReadOptions read;
  std::string classes = "asprs";
  std::string crs;  ///< of the coordinates; with a .glb output, also a 3D Tiles tileset
  bool quiet = false, no_metrics = false;
};

std::string preset_list() {
  std::string list;
  for (const char* const* name = sc::preset_names(); *name; ++name) list += (list.empty() ? "" : ", ") + std::string(*name);
  return list;
}

/// The options of a group that are not parameters, shown before its parameters.
void add_other_options(CLI::App& app, sc::ParamGroup group, SimplifyArgs& a) {
  const std::string title = sc::group_title(group);
  if (group == sc::ParamGroup::PointCloud) {
    app.add_option("--label-property", a.read.label_property, "point property holding the labels (default: auto-detect)")
        ->option_text("NAME")->group(title);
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
  app.add_option("--classes", a.classes, "class table for the face colours [asprs]")
      ->option_text("asprs|sum|generic")->group(output);
  app.add_flag("--no-metrics", a.no_metrics, "skip evaluating the result against the input")
->group(output);
  app.add_flag("--quiet", a.quiet, "no progress and no summary, errors only")->group(output);
  for (sc::ParamGroup group : sc::param_groups()) {
    add_other_options(app, group, a);
    for (const sc::ParamInfo& info : sc::param_table())
      if (info.group == group) add_param_option(app, info, a.overrides);
  }
}

const char* const kSimplifyUsage =
    "usage: semcollapse simplify MESH POINTS -o OUT.ply|OUT.glb (--edges N | --ratio X | --max-cost X) [options]\n"
    "\n"
    "Simplifies the triangle mesh MESH (PLY) guided by the labeled point cloud POINTS (PLY or LAS)\n"
    "into a structured mesh: one continuous mesh whose faces each carry one label (PLY face\n"
    "properties label, instance when the points have instances, and a class colour) and whose\n"
    "edges follow the label boundaries. Defaults, in brackets, are the paper's. The collapse cost\n"
    "is C = alpha Cg + beta Cs + gamma Cc + delta Cp (eq. 13); the first stopping criterion reached\n"
    "stops the run (at least one is needed).\n";

void print_summary(const sc::Mesh& input, const sc::Result& result, const std::string& output, double seconds) {
  const sc::RunStats& s = result.stats;
  char times[160];
  std::snprintf(times, sizeof times, "association %.2f, division %.2f, collapse %.2f, labeling %.2f, total %.2f",
                s.seconds_association, s.seconds_division, s.seconds_collapse, s.seconds_labeling, seconds);
  std::cout << "input:     " << input.faces.size() << " faces, " << sc::count_edges(input) << " edges\n"
            << "support:   " << s.unsupported_labels << " point labels outvoted by their neighbours\n"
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

int simplify(const std::vector<std::string>& argv) {
  SimplifyArgs args;
  if (!parse_command("simplify", kSimplifyUsage, argv, args, add_simplify_options)) return 0;
  const std::vector<std::string>& inputs = args.files;
  if (inputs.size() != 2) throw UsageError("simplify needs MESH and POINTS, got " + std::to_string(inputs.size()) + " file(s)");
  if (args.output.empty()) throw UsageError("simplify needs -o OUT.ply");
  sc::Params params = from_command_line([&] { return sc::preset(args.preset); });
  for (const auto& apply : args.overrides) apply(params);
  if (!params.has_stopping_criterion())
    throw UsageError("simplify needs a stopping criterion: --edges N, --ratio X or --max-cost X");
  from_command_line([&] { params.validate(); });
  const sc::ClassTable classes = from_command_line([&] { return sc::ClassTable::named(args.classes); });
  const bool gltf = std::filesystem::path(args.output).extension() == ".glb";
  if (!args.crs.empty() && !gltf) throw UsageError("--crs needs a .glb output");
  sc::GltfOptions georeference;
  georeference.crs = args.crs;
  if (!args.crs.empty()) georeference.to_ecef = from_command_line([&] { return proj_to_ecef(args.crs); });
  check_output(args.output, inputs);
  if (!args.crs.empty()) check_output(sc::tileset_path(args.output), inputs);

  const bool verbose = !args.quiet;
  const sc::Mesh mesh = sc::read_mesh(inputs[0]);
  g_progress.check();
  const sc::PointCloud cloud = read_labeled_points(inputs[1], args.read, verbose);
  g_progress.check();

  const auto start = std::chrono::steady_clock::now();
  const sc::Result result = run_with_progress(mesh, cloud, params, verbose);
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  // The metrics come before the write, so that the output exists only once all succeeded.
  const bool metrics = verbose && !args.no_metrics;
  const sc::Metrics m = metrics ? sc::evaluate(mesh, cloud, result.mesh, {0, params.seed, params.unknown_label})
                                : sc::Metrics{};
  g_progress.check();
  if (gltf)
    sc::write_gltf(args.output, result.mesh, classes, georeference);
  else
    sc::write_mesh(args.output, result.mesh, classes, true, &g_progress);
  if (!verbose) return 0;

  print_summary(mesh, result, args.output, seconds.count());
  if (metrics) {
    std::cout << "metrics (result against the input mesh and points):\n";
    print_metrics(m, false);
  }
  return 0;
}

// ------------------------------------------------------------------- evaluate

struct EvaluateArgs {
  std::vector<std::string> files;
  sc::PointReadOptions read;
  sc::MetricsOptions metrics;
  bool json = false;
};

void add_evaluate_options(CLI::App& app, EvaluateArgs& a) {
  const char* group = "Options";
  app.add_flag("--json", a.json, "print one JSON object (keys: the metric names) instead of a table")
->group(group);
  app.add_option("--label-property", a.read.label_property, "point property holding the labels (default: auto-detect)")
      ->option_text("NAME")->group(group);
  app.add_option("--samples", a.metrics.samples,
                 "samples of the result surface, at most " + std::to_string(sc::MetricsOptions::max_samples) +
                     ", 0: as many as original vertices [0]")
      ->option_text("N")->check(kNonNegative)->check(CLI::Range(std::size_t{0}, sc::MetricsOptions::max_samples))
      ->group(group);
  app.add_option("--seed", a.metrics.seed, "seed of the surface sampling [1]")
      ->option_text("S")->check(kNonNegative)->group(group);
  app.add_option("--unknown-label", a.metrics.unknown_label, "label of unknown faces, wrong for their points [-1]")
      ->option_text("N")->group(group);
}

const char* const kEvaluateUsage =
    "usage: semcollapse evaluate ORIGINAL POINTS RESULT [options]\n"
    "\n"
    "The paper's metrics (section 7) of the structured mesh RESULT against the mesh ORIGINAL and the\n"
    "labeled POINTS: distances both ways (original vertices to RESULT, RESULT surface samples to\n"
    "ORIGINAL), wrong points (points whose nearest RESULT face has another label), contour length,\n"
    "and sanity counts. RESULT needs face labels (PLY face property 'label').\n";

int evaluate(const std::vector<std::string>& argv) {
  EvaluateArgs args;
  if (!parse_command("evaluate", kEvaluateUsage, argv, args, add_evaluate_options)) return 0;
  const std::vector<std::string>& inputs = args.files;
  if (inputs.size() != 3)
    throw UsageError("evaluate needs ORIGINAL, POINTS and RESULT, got " + std::to_string(inputs.size()) + " file(s)");

  const sc::Mesh original = sc::read_mesh(inputs[0]);
  g_progress.check();
  const sc::PointCloud cloud = read_labeled_points(inputs[1], args.read, !args.json);
  g_progress.check();
  const sc::Mesh result = sc::read_mesh(inputs[2]);
  g_progress.check();
  if (result.face_labels.empty())
    throw sc::InputError("'" + inputs[2] + "' has no face labels (PLY face property 'label'): is it a structured mesh?");
  const sc::Metrics metrics = sc::evaluate(original, cloud, result, args.metrics);
  g_progress.check();
  print_metrics(metrics, args.json);
  return 0;
}

// ------------------------------------------------------------------------ main

const char* const kUsage =
    "usage: semcollapse COMMAND [options]\n"
    "\n"
    "Semantic edge collapse: simplifies a dense mesh guided by a labeled point cloud into a\n"
    "structured mesh, one continuous mesh whose faces each carry one semantic class and whose\n"
    "edges follow the label boundaries.\n"
    "\n"
    "commands:\n"
    "  simplify MESH POINTS -o OUT.ply   simplify MESH into a structured mesh\n"
    "  evaluate ORIGINAL POINTS RESULT   the paper's metrics of a structured mesh\n"
    "\n"
    "semcollapse COMMAND --help shows a command's options; semcollapse --version its version.\n"
    "A whole city in tiles on Dask: python3 -m semcollapse tiles MESH POINTS -o OUT.ply --ratio R.\n";

int run(const std::vector<std::string>& argv) {
  if (argv.empty()) throw UsageError("no command: simplify or evaluate");
  const std::string& command = argv[0];
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (command == "simplify") return simplify(rest);
  if (command == "evaluate") return evaluate(rest);
  if (command == "--help" || command == "-h") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "semcollapse " << sc::kVersion << "\n";
    return 0;
  }
  throw UsageError("unknown command '" + command + "': simplify or evaluate");
}

int fail(const std::string& message, int code) {
  std::string line = message;
  std::replace(line.begin(), line.end(), '\n', ' ');  // one line, whatever the library said
  std::cerr << "semcollapse: error: " << line << std::endl;
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  cancel_on_interrupt();
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    return fail(std::string(e.what()) + " (see --help)", 2);
  } catch (const sc::Cancelled&) {
    return fail("cancelled", 130);
  } catch (const std::exception& e) {
    // After a Ctrl-C, a failure it caused (a read interrupted, say) is the cancellation.
    return g_progress.cancelled() ? fail("cancelled", 130) : fail(e.what(), 1);
  }
}
