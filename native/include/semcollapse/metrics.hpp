// The paper's evaluation (section 7, Table 1) and mesh sanity counts.
#pragma once

#include <cstddef>
#include <variant>
#include <vector>

#include "mesh.hpp"

namespace semcollapse {

/// The rows of metrics.def.
struct Metrics {
#define SEMCOLLAPSE_METRIC(type, name, ...) type name = 0;
#include "metrics.def"
#undef SEMCOLLAPSE_METRIC
};

/// One row of metrics.def, for the interfaces derived from it.
struct MetricInfo {
  const char* name;
  std::variant<double Metrics::*, std::size_t Metrics::*> member;
  const char* title;  ///< for a table
  const char* help;
};
/// The rows of metrics.def, in display order.
const std::vector<MetricInfo>& metric_table();

struct MetricsOptions {
  /// Most samples allowed: each takes about 32 bytes while the distances are measured.
  static constexpr std::size_t max_samples = 10'000'000;
  std::size_t samples = 0;  ///< result-surface samples, at most max_samples; 0: as many as original vertices
  unsigned seed = 1;
  /// Faces with this label count as wrong for their points; points with it are unlabeled, not scored.
  int unknown_label = -1;
  /// Points within this distance of the original surface are on it (the on/off-surface figures):
  /// in the data's units, 0.3 m for airborne LiDAR in metres. Fixed, never a run's own band.
  double on_surface = 0.3;
};

/// `result.face_labels` must be set. Coordinates of all three inputs share one frame.
/// Distances are to the exact surfaces; samples are drawn with std::mt19937(seed).
/// Throws InputError for invalid inputs.
Metrics evaluate(const Mesh& original, const PointCloud& cloud, const Mesh& result,
                 const MetricsOptions& options = {});

/// Number of edges of an indexed mesh (unique vertex pairs).
std::size_t count_edges(const Mesh& mesh);

}  // namespace semcollapse
