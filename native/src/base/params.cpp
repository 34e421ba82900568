#include "semcollapse/params.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <omp.h>

#include "semcollapse/errors.hpp"

namespace semcollapse {

namespace {

struct PresetInfo {
  const char* name;
  const char* description;
};
const PresetInfo kPresets[] = {
    {"complete", "Table 1 row 'complete'"},
    {"without_point_cloud", "Table 1 row 'without point cloud'"},
    {"without_segmentation_placement", "Table 1 row 'without segmentation placement'"},
    {"without_direct_search", "Table 1 row 'without direct search'"},
    {"without_initial_division", "Table 1 row 'without initial division'"},
    {"without_edge_points", "Table 1 row 'without edge points'"},
    {"urban", "Semantic weights a thousandth of the paper's and the Poisson occupancy test, for cities in metres"},
    {"lidar", "Labels weigh in the collapse cost only (no label planes, no division), for airborne LiDAR"},
};

std::string known_presets() {
  std::string known;
  for (const PresetInfo& p : kPresets) known += std::string(known.empty() ? "" : ", ") + p.name;
  return known;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("invalid parameter: " + what);
}

}  // namespace

std::size_t enum_index(const char* field, const char* const* names, std::size_t count, const std::string& name) {
  std::string choices;
  for (std::size_t i = 0; i < count; ++i) {
    if (name == names[i]) return i;
    choices += std::string(i == 0 ? "" : i + 1 == count ? " or " : ", ") + "'" + names[i] + "'";
  }
  throw InputError(std::string(field) + " must be " + choices + ", not '" + name + "'");
}

const char* group_title(ParamGroup group) {
  switch (group) {
    case ParamGroup::Stop: return "Stopping criteria";
    case ParamGroup::PointCloud: return "Point cloud";
    case ParamGroup::Cost: return "Collapse cost (eq. 13)";
    case ParamGroup::Placement: return "Placement objectives (eq. 1-8)";
    case ParamGroup::Division: return "Face division (section 6)";
    case ParamGroup::Labeling: return "Final labeling (section 7)";
    case ParamGroup::Ablation: return "Ablation (Table 1)";
    case ParamGroup::Run: return "Run";
  }
  return "";
}

const std::vector<ParamGroup>& param_groups() {
  static const std::vector<ParamGroup> groups = {ParamGroup::Stop,     ParamGroup::PointCloud, ParamGroup::Cost,
                                                 ParamGroup::Placement, ParamGroup::Division,  ParamGroup::Labeling,
                                                 ParamGroup::Ablation, ParamGroup::Run};
  return groups;
}

const std::vector<ParamInfo>& param_table() {
  static const std::vector<ParamInfo> table = {
#define SEMCOLLAPSE_PARAM(type, name, value, group, option, symbol, label, help) \
  {#name, &Params::name, ParamGroup::group, option, symbol, label, help},
#include "semcollapse/params.def"
#undef SEMCOLLAPSE_PARAM
  };
  return table;
}

void Params::validate() const {
  for (auto [name, value] : {std::pair{"lambda1", lambda1}, {"lambda2", lambda2}, {"lambda3", lambda3},
                             {"lambda4", lambda4}, {"lambda5", lambda5}, {"lambda6", lambda6},
                             {"lambda7", lambda7}, {"alpha", alpha}, {"beta", beta}, {"gamma", gamma},
                             {"delta", delta}})
    require(std::isfinite(value) && value >= 0, std::string(name) + " must be a finite number >= 0");
  require(svm_c > 0 && std::isfinite(svm_c), "svm_c must be > 0");
  require(svm_max_error >= 0 && svm_max_error <= 1, "svm_max_error must be in [0, 1]");
  require(edge_point_neighbours >= 1, "edge_point_neighbours must be >= 1");
  require(label_support >= 0 && label_support <= edge_point_neighbours,
          "label_support must be between 0 and edge_point_neighbours (" + std::to_string(edge_point_neighbours) + ")");
  require(max_fold_angle > 0 && max_fold_angle <= 180, "max_fold_angle must be in (0, 180] degrees");
  require(division_angle >= 0 && division_angle < 90, "division_angle must be in [0, 90) degrees");
  require(max_division_rounds >= 0, "max_division_rounds must be >= 0");
  require(point_fraction > 0 && point_fraction <= 1, "point_fraction must be in (0, 1]");
  require(surface_band >= 0, "surface_band must be >= 0 (0: derived from the cloud, inf: off)");
  require(weld_distance >= 0 && std::isfinite(weld_distance), "weld_distance must be a finite distance >= 0");
  require(min_occupancy >= 0 && min_occupancy <= 1, "min_occupancy must be in [0, 1]");
  require(target_ratio >= 0 && target_ratio <= 1, "target_ratio must be in (0, 1] (0: not used)");
  require(!std::isnan(max_cost), "max_cost must not be NaN");
  // More threads than cores only slow the run down, and far more exhaust the machine.
  const int cores = omp_get_num_procs();
  require(threads >= 0 && threads <= cores,
          "threads must be between 0 and " + std::to_string(cores) + ", the cores of this machine (0: all)");
  require(has_stopping_criterion(),
          "no stopping criterion: give target_edges, target_ratio or max_cost");
}

bool Params::has_stopping_criterion() const {
  return target_edges > 0 || target_ratio > 0 || std::isfinite(max_cost);
}

Params preset(const std::string& name) {
  Params p;
  if (name == "complete") return p;
  if (name == "without_point_cloud") {  // Table 1: lambda6 = lambda7 = alpha = beta = gamma = 0, delta = 1
    p.use_point_cloud = false;
    p.segmentation_placement = false;
    p.lambda6 = p.lambda7 = 0;
    p.alpha = p.beta = p.gamma = 0;
    p.delta = 1;
    p.initial_division = false;
    p.surface_band = INFINITY;  // every point votes for the final labels, as the paper's geometry-only
    return p;
  }
  if (name == "without_segmentation_placement") {  // Table 1: lambda6 = lambda7 = 0
    p.segmentation_placement = false;
    p.lambda6 = p.lambda7 = 0;
    return p;
  }
  if (name == "without_direct_search") return p.direct_search = false, p;
  if (name == "without_initial_division") return p.initial_division = false, p;
  if (name == "without_edge_points") return p.edge_points = false, p;
  if (name == "urban") {
    // Not in the paper (README, "Cities"; docs/results.md, the urban preset). Its weights make one
    // mislabeled point worth 100 m of contour and 0.5 m2 of squared distance: on a city in metres,
    // with many labeled features and boundaries ragged at the point spacing, the labels then take
    // the vertices the terrain needs. With a thousandth of them the generated cities still have a
    // fifth or less of geometry-only's wrong points.
    // A city's cloud holds a few points per m2: faces empty by chance are not unknown (density.hpp).
    p.beta /= 1000;
    p.gamma /= 1000;
    p.occupancy = Occupancy::Poisson;
    return p;
  }
  if (name == "lidar") {
    // Not in the paper (README, "Airborne LiDAR"; docs/results.md, real data). Where the classes
    // of airborne LiDAR interleave, no plane separates them: SVM fits and direct searches (95 % of
    // the complete method's time there) and the division they drive buy little. Without them the
    // labels still steer which edges collapse, through Cs at three times the paper's weight. Every
    // face is labeled by its points however few: a face called unknown makes all of them wrong.
    p.segmentation_placement = false;
    p.lambda6 = p.lambda7 = 0;
    p.initial_division = false;
    p.beta *= 3;
    p.min_occupancy = 0;
    return p;
  }
  throw InputError("unknown preset '" + name + "' (known: " + known_presets() + ")");
}

const char* const* preset_names() {
  static const std::vector<const char*> names = [] {
    std::vector<const char*> out;
    for (const PresetInfo& p : kPresets) out.push_back(p.name);
    out.push_back(nullptr);
    return out;
  }();
  return names.data();
}

const char* preset_description(const std::string& name) {
  for (const PresetInfo& p : kPresets)
    if (name == p.name) return p.description;
  throw InputError("unknown preset '" + name + "' (known: " + known_presets() + ")");
}

}  // namespace semcollapse
