// What both commands read and print: the labeled points, with a line about them,
// and the paper's metrics, as a table or JSON.
#pragma once

#include <string>

#include "semcollapse/io.hpp"
#include "semcollapse/mesh.hpp"
#include "semcollapse/metrics.hpp"

namespace semcollapse_cli {

namespace sc = semcollapse;

/// The points of `path`; when `verbose`, one line on stdout: their count, labels (those of
/// `unknown_label`: unlabeled) and instances.
sc::PointCloud read_labeled_points(const std::string& path, const sc::PointReadOptions& options, bool verbose,
                                   int unknown_label = -1);

/// A table, or one JSON object whose keys are the metric names (metrics.def order).
void print_metrics(const sc::Metrics& m, bool json);

}  // namespace semcollapse_cli
