#include "semcollapse/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Geometry>  // cross(), used by geometry.hpp

#include "mesh/adjacency.hpp"
#include "mesh/association.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/pipeline.hpp"
#include "mesh/geometry.hpp"

namespace semcollapse {

namespace {

std::vector<Vec3> referenced_vertices(const Mesh& mesh) {
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const Face& f : mesh.faces)
    for (int v : f) used[v] = 1;
  std::vector<Vec3> points;
  for (std::size_t v = 0; v < used.size(); ++v)
    if (used[v]) points.push_back(mesh.vertices[v]);
  return points;
}

/// Area-uniform random points on the surface (none when it has no area).
std::vector<Vec3> sample_surface(const Mesh& mesh, std::size_t count, unsigned seed) {
  std::vector<double> cumulative(mesh.faces.size());
  double total = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const Face& t = mesh.faces[f];
    total += triangle_area(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    cumulative[f] = total;
  }
  if (!(total > 0)) return {};

  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Vec3> samples(count);
  for (Vec3& s : samples) {
    const auto above = std::upper_bound(cumulative.begin(), cumulative.end(), uniform(random) * total);
    // The min guards against the product rounding up to the total.
    const std::size_t f = std::min<std::size_t>(above - cumulative.begin(), cumulative.size() - 1);
    // sqrt of the first variate makes the barycentric point uniform over the triangle.
    const double r = std::sqrt(uniform(random)), t = uniform(random);
    const Face& tri = mesh.faces[f];
    s = (1 - r) * mesh.vertices[tri[0]] + r * (1 - t) * mesh.vertices[tri[1]] + r * t * mesh.vertices[tri[2]];
  }
  return samples;
}

/// Mean and maximum distance from the points to the indexed surface.
std::pair<double, double> distance_to(const TriangleIndex& surface, const std::vector<Vec3>& points) {
  std::vector<double> distance(points.size());
  const auto n = static_cast<long>(points.size());
  // Waking threads costs more than a small input takes.
#pragma omp parallel for schedule(dynamic, 256) if (n > 1024)
  for (long i = 0; i < n; ++i) distance[i] = std::sqrt(surface.nearest(points[i]).sq_distance);
  if (distance.empty()) return {0, 0};
  double sum = 0, max = 0;  // summed in order: the same figure whatever the thread count
  for (double d : distance) {
    sum += d;
    max = std::max(max, d);
  }
  return {sum / distance.size(), max};
}

/// A point is wrong when its face is unknown or of another label.
bool wrong(int face_label, int point_label, int unknown) { return face_label == unknown || face_label != point_label; }

double percent(std::size_t part, std::size_t whole) { return whole ? 100.0 * part / whole : 0; }

/// The wrong points against the result (all, on and off the original surface) and against the floor,
/// among the labeled points: one of the unknown label is unlabeled, not scored.
void score_points(const Mesh& original, const TriangleIndex& original_surface, const PointCloud& cloud,
                  const Mesh& result, const TriangleIndex& result_surface, const MetricsOptions& options,
                  Metrics& m) {
  const std::vector<int> result_face = associate(result_surface, cloud.points);
  std::vector<Vec3> feet;
  const std::vector<int> original_face = associate(original_surface, cloud.points, 0, &feet);
  const std::vector<int> floor_labels = label_faces(original, cloud, {Occupancy::Auto, 0.1, options.unknown_label});
  std::size_t all = 0, on = 0, off = 0, floor = 0, floor_on = 0, n = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (cloud.labels[i] == options.unknown_label) continue;
    ++n;
    const bool result_wrong = wrong(result.face_labels[result_face[i]], cloud.labels[i], options.unknown_label);
    all += result_wrong;
    const bool floor_wrong = wrong(floor_labels[original_face[i]], cloud.labels[i], options.unknown_label);
    floor += floor_wrong;
    const bool off_surface = (feet[i] - cloud.points[i]).norm() > options.on_surface;
    m.off_surface_points += off_surface;
    (off_surface ? off : on) += result_wrong;
    floor_on += floor_wrong && !off_surface;
  }
  m.wrong_point_percent = percent(all, n);
  m.floor_wrong_point_percent = percent(floor, n);
  m.on_surface_wrong_point_percent = percent(on, n - m.off_surface_points);
  m.off_surface_wrong_point_percent = percent(off, m.off_surface_points);
  m.floor_on_surface_wrong_point_percent = percent(floor_on, n - m.off_surface_points);
  m.floor_off_surface_wrong_point_percent = percent(floor - floor_on, m.off_surface_points);
}

}  // namespace

const std::vector<MetricInfo>& metric_table() {
  static const std::vector<MetricInfo> table = {
#define SEMCOLLAPSE_METRIC(type, name, title, help) {#name, &Metrics::name, title, help},
#include "semcollapse/metrics.def"
#undef SEMCOLLAPSE_METRIC
  };
  return table;
}

std::size_t count_edges(const Mesh& mesh) { return edge_faces(mesh.faces).size(); }

Metrics evaluate(const Mesh& original, const PointCloud& cloud, const Mesh& result,
                 const MetricsOptions& options) {
  validate(original);
  validate(cloud);
  validate(result);
  check_some_labeled(cloud, options.unknown_label);
  if (options.samples > MetricsOptions::max_samples)
    throw InputError("samples must be at most " + std::to_string(MetricsOptions::max_samples) + ", not " +
                     std::to_string(options.samples));
  if (result.face_labels.empty()) throw InputError("the result mesh has no face labels to evaluate");

  Metrics m;
  const TriangleIndex original_surface(original.vertices, original.faces);
  const TriangleIndex result_surface(result.vertices, result.faces);

  const std::vector<Vec3> original_points = referenced_vertices(original);
  std::tie(m.mean_original_to_result, m.max_original_to_result) = distance_to(result_surface, original_points);
  const std::size_t samples = options.samples ? options.samples : original_points.size();
  std::tie(m.mean_result_to_original, m.max_result_to_original) =
      distance_to(original_surface, sample_surface(result, samples, options.seed));
  m.mean_distance = 0.5 * (m.mean_original_to_result + m.mean_result_to_original);
  m.max_distance = std::max(m.max_original_to_result, m.max_result_to_original);

  if (!(options.on_surface >= 0)) throw InputError("on_surface must be a distance >= 0");
  score_points(original, original_surface, cloud, result, result_surface, options, m);

  const std::vector<MeshEdge> edges = edge_faces(result.faces);
  for (const MeshEdge& edge : edges) {
    const std::vector<int>& around = edge.faces;
    if (around.size() > 2) ++m.non_manifold_edges;
    if (around.size() == 1) ++m.border_edges;
    if (around.size() == 2 && result.face_labels[around[0]] != result.face_labels[around[1]])
      m.contour_length += (result.vertices[edge.vertices[0]] - result.vertices[edge.vertices[1]]).norm();
  }

  const std::vector<Vec3> result_points = referenced_vertices(result);
  Vec3 lo = result_points.front(), hi = lo;
  for (const Vec3& p : result_points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double min_area = 1e-12 * (hi - lo).squaredNorm();
  for (std::size_t f = 0; f < result.faces.size(); ++f) {
    const Face& t = result.faces[f];
    const bool repeats = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    if (repeats || triangle_area(result.vertices[t[0]], result.vertices[t[1]], result.vertices[t[2]]) <= min_area)
      ++m.degenerate_faces;
    if (result.face_labels[f] == options.unknown_label) ++m.unknown_faces;
  }

  m.vertices = result_points.size();
  m.edges = edges.size();
  m.faces = result.faces.size();
  return m;
}

}  // namespace semcollapse
