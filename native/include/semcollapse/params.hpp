// Every weight and switch of the method, with the paper's defaults
// (Semantic Edge Collapse, section 7 and Table 1): the rows of params.def.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <variant>
#include <vector>

namespace semcollapse {

/// Which point property mesh boundaries must follow.
enum class Boundaries { Label, Instance, Both };
/// How the labeling rule finds the points a face is expected to hold (section 7):
/// Paper, one density for the whole mesh; Auto, densities fitted to the input by
/// face orientation (see src/density.hpp); Poisson, as Auto, and a face falls short
/// only where chance explains it poorly on uniform clouds too.
enum class Occupancy { Paper, Auto, Poisson };

/// The names of an enum parameter's values, in declaration order: names[i] names value i.
template <class E>
struct EnumNames;
template <>
struct EnumNames<Boundaries> {
  static constexpr std::array<const char*, 3> names{"label", "instance", "both"};
};
template <>
struct EnumNames<Occupancy> {
  static constexpr std::array<const char*, 3> names{"paper", "auto", "poisson"};
};

template <class E>
const char* enum_name(E value) {
  return EnumNames<E>::names[static_cast<std::size_t>(value)];
}
/// Index of `name` among `names`; InputError naming the field and its choices for another name.
std::size_t enum_index(const char* field, const char* const* names, std::size_t count, const std::string& name);
/// The value of parameter `field` named `name`; InputError for another name.
template <class E>
E parse_enum(const char* field, const std::string& name) {
  const auto& names = EnumNames<E>::names;
  return static_cast<E>(enum_index(field, names.data(), names.size(), name));
}

struct Params {
#define SEMCOLLAPSE_PARAM(type, name, value, ...) type name = value;
#include "params.def"
#undef SEMCOLLAPSE_PARAM

  /// Throws InputError naming the first out-of-range value.
  void validate() const;
  /// Whether the run knows when to stop: target_edges, target_ratio or a finite max_cost.
  bool has_stopping_criterion() const;
};

/// Where a parameter is shown: its command-line --help section and panel group.
enum class ParamGroup { Stop, PointCloud, Cost, Placement, Division, Labeling, Ablation, Run };
const char* group_title(ParamGroup group);
/// Every group, in the order interfaces show them.
const std::vector<ParamGroup>& param_groups();

/// One row of params.def, for the interfaces derived from it.
struct ParamInfo {
  using Member = std::variant<double Params::*, int Params::*, unsigned Params::*, std::size_t Params::*,
                              bool Params::*, Boundaries Params::*, Occupancy Params::*>;
  const char* name;
  Member member;
  ParamGroup group;
  const char* option;  ///< command-line option; "--no-..." turns a default-on switch off
  const char* symbol;  ///< the paper's symbol, or ""
  const char* label;   ///< short title
  const char* help;    ///< lower-case phrase
};
/// The rows of params.def, in its order.
const std::vector<ParamInfo>& param_table();

/// The rows of the paper's Table 1, by name: "complete", "without_point_cloud",
/// "without_segmentation_placement", "without_direct_search",
/// "without_initial_division", "without_edge_points"; and "urban", for cities in metres.
/// Throws InputError for another name.
Params preset(const std::string& name);
/// The preset names: Table 1's rows in its order, then "urban"; null-terminated.
const char* const* preset_names();
/// One line saying what a preset is, for menus. Throws InputError for an unknown name.
const char* preset_description(const std::string& name);

}  // namespace semcollapse
