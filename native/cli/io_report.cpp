// What both commands read and print: see io_report.hpp.

#include "io_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <variant>

namespace semcollapse_cli {

namespace {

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

/// "12 of noise classes 7 (10), 18 (2)".
std::string noise_text(const std::map<int, std::size_t>& noise) {
  std::size_t total = 0;
  std::string classes;
  for (const auto& [label, count] : noise) {
    total += count;
    classes += (classes.empty() ? "" : ", ") + std::to_string(label) + " (" + std::to_string(count) + ")";
  }
  return std::to_string(total) + " of noise classes " + classes;
}

}  // namespace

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

sc::PointCloud read_labeled_points(const std::string& path, const sc::PointReadOptions& options, bool verbose,
                                   int unknown_label) {
  sc::PointCloud cloud = sc::read_points(path, options);
  if (verbose) {
    std::set<int> classes(cloud.labels.begin(), cloud.labels.end());
    const auto unlabeled = std::count(cloud.labels.begin(), cloud.labels.end(), unknown_label);
    classes.erase(unknown_label);
    std::cout << "points: " << cloud.points.size() << ", labels from property '" << cloud.label_property << "' ("
              << classes.size() << " classes)";
    if (unlabeled > 0)
      std::cout << "; " << unlabeled << " unlabeled (label " << unknown_label << "): they shape the mesh, "
                << "neither vote nor are scored";
    if (!cloud.instance_property.empty()) std::cout << ", instances from '" << cloud.instance_property << "'";
    if (cloud.withheld > 0) std::cout << "; " << cloud.withheld << " flagged withheld, left out";
    if (!cloud.noise.empty()) std::cout << "; " << noise_text(cloud.noise) << ", left out";
    std::cout << "\n";
  }
  return cloud;
}

}  // namespace semcollapse_cli
