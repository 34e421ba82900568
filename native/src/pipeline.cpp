#include "semcollapse/pipeline.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <random>
#include <set>

#include "base/unlabeled.hpp"
#include "mesh/association.hpp"
#include "mesh/repair.hpp"
#include "mesh/weld.hpp"
#include "collapse/loop.hpp"
#include "division/division.hpp"
#include "cloud/edge_points.hpp"
#include "cloud/label_support.hpp"
#include "cloud/surface_band.hpp"
#include "semcollapse/errors.hpp"
#include "labels/final_labels.hpp"
#include "mesh/trimesh.hpp"

namespace semcollapse {

namespace {

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Each value replaced by its rank among the distinct values. The order is kept, so
/// ties break alike; and the collapse's markers for faces without a label, which are
/// negative, can equal no rank, whatever labels a file holds.
std::vector<int> ranks(const std::vector<int>& values) {
  std::vector<int> distinct = values;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<int> rank(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    rank[i] = static_cast<int>(std::lower_bound(distinct.begin(), distinct.end(), values[i]) - distinct.begin());
  return rank;
}

/// The per-point values mesh boundaries must follow, as ranks >= 0 (see ranks()):
/// labels, instances, or each distinct (label, instance) pair.
std::vector<int> boundary_values(const std::vector<int>& labels, const std::vector<int>& instances,
                                 Boundaries boundaries) {
  if (boundaries == Boundaries::Label) return ranks(labels);
  if (instances.empty()) throw InputError("boundaries follow instances, but the point cloud has no instance ids");
  if (boundaries == Boundaries::Instance) return ranks(instances);
  std::map<std::pair<int, int>, int> ids;
  std::vector<int> values(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i)
    values[i] = ids.emplace(std::pair{labels[i], instances[i]}, static_cast<int>(ids.size())).first->second;
  return values;
}

/// The values that `keep` flags.
template <class T>
std::vector<T> kept(const std::vector<T>& values, const std::vector<char>& keep) {
  std::vector<T> out;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (keep[i]) out.push_back(values[i]);
  return out;
}

/// The points (with their labels and instances) that `keep` flags.
PointCloud subset(const PointCloud& cloud, const std::vector<char>& keep) {
  PointCloud out;
  out.points = kept(cloud.points, keep);
  out.labels = kept(cloud.labels, keep);
  out.instances = kept(cloud.instances, keep);
  return out;
}

/// Each point's nearest input face and its foot on it (associate()); empty: not measured yet.
struct Nearest {
  std::vector<int> faces;
  std::vector<Vec3> feet;
};

/// The cloud in the local frame, subsampled to params.point_fraction.
PointCloud local_cloud(const PointCloud& cloud, const Vec3& origin, const Params& params) {
  std::vector<char> keep(cloud.points.size(), 1);
  if (params.point_fraction < 1) {
    std::mt19937 random(params.seed);
    std::bernoulli_distribution draw(params.point_fraction);
    for (char& k : keep) k = draw(random);
  }
  PointCloud local = subset(cloud, keep);
  if (local.points.empty()) throw InputError("point_fraction leaves no point");
  translate(local.points, -origin);
  return local;
}

/// The points within Params::surface_band of the input surface (cloud/surface_band.hpp), and
/// their `nearest` faces and feet when measuring the band found them.
PointCloud near_surface(const Mesh& mesh, PointCloud points, const Params& params, RunStats& stats, Nearest& nearest) {
  SurfaceBand band = surface_band(mesh, points.points, params.surface_band, params.threads);
  stats.surface_band = band.band;
  stats.points_off_surface = band.outside;
  if (band.outside == 0) {
    nearest = {std::move(band.faces), std::move(band.feet)};
    return points;
  }
  nearest = {kept(band.faces, band.inside), kept(band.feet, band.inside)};
  PointCloud near = subset(points, band.inside);
  if (near.points.empty()) throw InputError("no point lies within the surface band");
  return near;
}

/// One flag per TriMesh vertex: locked by the caller's mask or, with lock_border, on the border.
std::vector<char> vertex_locks(const TriMesh& tri, const std::vector<int>& input_vertex,
                               const std::vector<char>& locked, bool lock_border) {
  std::vector<char> flags(tri.n_vertices(), 0);
  for (auto v : tri.vertices())
    flags[v.idx()] = (!locked.empty() && locked[input_vertex[v.idx()]]) || (lock_border && tri.is_boundary(v));
  return flags;
}

void check_inputs(const Mesh& input, const PointCloud& cloud, const Params& params, const std::vector<char>& locked) {
  params.validate();
  validate(input);
  validate(cloud);
  if (!locked.empty() && locked.size() != input.vertices.size())
    throw InputError("the lock mask has " + std::to_string(locked.size()) + " flags for " +
                     std::to_string(input.vertices.size()) + " vertices");
  check_some_labeled(cloud, params.unknown_label);
}

double mean_edge_length(const Mesh& mesh) {
  double length = 0;
  for (const Face& f : mesh.faces)
    for (int k = 0; k < 3; ++k) length += (mesh.vertices[f[k]] - mesh.vertices[f[(k + 1) % 3]]).norm();
  return length / (3.0 * mesh.faces.size());
}

/// The median distance of the points to their feet on the input surface.
double median_offset(const std::vector<Vec3>& points, const std::vector<Vec3>& feet) {
  std::vector<double> distance(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) distance[i] = (feet[i] - points[i]).norm();
  const auto median = distance.begin() + distance.size() / 2;
  std::nth_element(distance.begin(), median, distance.end());
  return *median;
}

/// Params::surface_distances: C_g measures the points' feet on the input surface
/// when the cloud lies off it, its median distance above this share of the mesh's
/// mean edge length. A cloud sampled on the surface (the paper's objects: 2e-5 to
/// 4e-5, float rounding) keeps the paper's C_g on the points, bit for bit; a noisy
/// one (2 cm on the 1 m mesh of a generated city: 1.4e-2) is measured from its feet.
constexpr double kOffSurface = 1e-3;

/// Section 6: splits the faces whose points mix labels.
void divide(TriMesh& tri, LabeledFaces& labeled, const Params& params, const std::vector<char>& locks,
            Progress* progress, RunStats& stats) {
  progress->set(Phase::Division, 0);
  DivisionOptions options;
  options.svm_c = params.svm_c;
  options.min_angle = params.division_angle;
  options.max_rounds = params.max_division_rounds;
  options.locked = locks;
  const DivisionStats division = divide_mixed_faces(tri, labeled, options, progress);
  stats.faces_divided = division.faces_divided;
  stats.mixed_faces_left = division.mixed_faces_left;
}

/// What the mesh follows (division, costs, SVM planes, the collapse's labels): the
/// boundary values where the neighbourhood supports them; `svm_points` flags the points the
/// label planes train on; a point of the unknown label is kUnlabeled. The final labels and the
/// metrics keep the labels as given.
std::vector<int> followed_values(const PointCloud& points, const Params& params, std::vector<char>& svm_points,
                                 RunStats& stats) {
  std::vector<int> values = boundary_values(points.labels, points.instances, params.boundaries);
  if (params.boundaries != Boundaries::Instance)
    for (std::size_t i = 0; i < values.size(); ++i)
      if (points.labels[i] == params.unknown_label) values[i] = kUnlabeled;
  if (params.use_point_cloud) {
    if (params.label_support > 0 || params.edge_points) {
      const Neighbourhoods neighbourhoods(points.points, params.edge_point_neighbours, params.threads);
      values = supported_values(neighbourhoods, values, params.label_support, &stats.unsupported_labels);
      if (params.edge_points) svm_points = find_edge_points(neighbourhoods, values);
    }
    if (!params.edge_points) svm_points.assign(points.points.size(), 1);
  }
  return values;
}

/// Each point to its nearest face of `mesh` (`nearest`, when the surface band measured it); the
/// points' feet kept when the cloud lies off the surface (Params::surface_distances).
void associate_points(const Mesh& mesh, const PointCloud& points, const Params& params, LabeledFaces& labeled,
                      RunStats& stats, Nearest nearest) {
  if (nearest.faces.empty())
    nearest.faces = associate(TriangleIndex(mesh.vertices, mesh.faces), points.points, params.threads,
                              params.surface_distances ? &nearest.feet : nullptr);
  labeled.assign(std::move(nearest.faces));
  if (params.surface_distances) {
    stats.cloud_offset = median_offset(points.points, nearest.feet);
    stats.surface_distances = stats.cloud_offset > kOffSurface * mean_edge_length(mesh);
    if (stats.surface_distances) labeled.set_feet(std::move(nearest.feet));
  }
}

/// The indexed result with its final labels from an exact association of every
/// point to it (section 7), back in the input frame.
Mesh final_mesh(TriMesh& tri, const PointCloud& points, const Params& params, const Mesh& input, const Vec3& origin,
                const std::vector<char>& locks, const std::vector<int>& input_vertex) {
  // Locked vertices get their input coordinates back bit for bit (the round trip
  // through the local frame may round): tag them before garbage collection renumbers.
  OpenMesh::VPropHandleT<int> locked_input;
  tri.add_property(locked_input);
  for (auto v : tri.vertices())
    tri.property(locked_input, v) = static_cast<std::size_t>(v.idx()) < locks.size() && locks[v.idx()]
                                        ? input_vertex[v.idx()] : -1;
  tri.garbage_collection();
  Mesh mesh = to_mesh(tri);
  const std::vector<int> point_face =
      associate(TriangleIndex(mesh.vertices, mesh.faces), points.points, params.threads);
  const LabelingOptions labeling{params.occupancy, params.min_occupancy, params.unknown_label};
  LabelingOptions by_labels = labeling;
  by_labels.unlabeled_points = true;
  mesh.face_labels = label_faces(mesh, point_face, points.labels, by_labels);
  std::vector<int> voting_face = point_face;  // the confidence is that of the labeled points
  for (std::size_t i = 0; i < voting_face.size(); ++i)
    if (points.labels[i] == params.unknown_label) voting_face[i] = -1;
  FaceConfidence support = face_confidence(mesh.face_labels, voting_face, points.labels);
  mesh.face_label_share = std::move(support.share);
  mesh.face_point_counts = std::move(support.count);
  if (!points.instances.empty()) mesh.face_instances = label_faces(mesh, point_face, points.instances, labeling);
  translate(mesh.vertices, origin);
  for (auto v : tri.vertices())
    if (tri.property(locked_input, v) >= 0) mesh.vertices[v.idx()] = input.vertices[tri.property(locked_input, v)];
  mesh.double_precision = input.double_precision;
  return mesh;
}

/// Per TriMesh vertex, the weld group of its input vertex (`weld_group`: one per input vertex, or empty).
std::vector<int> vertex_groups(const std::vector<int>& input_vertex, const std::vector<int>& weld_group) {
  std::vector<int> groups;
  if (weld_group.empty()) return groups;
  for (const int v : input_vertex) groups.push_back(weld_group[v]);
  return groups;
}

/// The method on a mesh the half-edge mesh accepts (manifold sheets). `weld_group` (empty, or
/// one per vertex): the locked vertices welded into one after the run share an id >= 0.
Result simplify_sheets(const Mesh& input, const PointCloud& cloud, const Params& params, Progress* progress,
                       const std::vector<char>& locked, const std::vector<int>& weld_group = {}) {
  Progress quiet;
  if (!progress) progress = &quiet;
  Result result;
  RunStats& stats = result.stats;
  stats.input_faces = input.faces.size();
  Stopwatch clock;

  // Work around the bounding-box centre: national-grid coordinates keep their precision.
  const Vec3 origin = bounding_box(input).centre();
  Mesh mesh;
  mesh.vertices = input.vertices;
  mesh.faces = input.faces;
  translate(mesh.vertices, -origin);
  PointCloud local = local_cloud(cloud, origin, params);
  check_overlap(mesh, local.points);
  Nearest nearest;
  const PointCloud points = near_surface(mesh, std::move(local), params, stats, nearest);
  std::vector<int> input_vertex;
  TriMesh tri = to_trimesh(mesh, &input_vertex);  // face i of `mesh` is face handle i of `tri`
  const std::vector<char> locks = vertex_locks(tri, input_vertex, locked, params.lock_border);

  progress->set(Phase::Association, 0);
  std::vector<char> svm_points;
  const std::vector<int> values = followed_values(points, params, svm_points, stats);
  LabeledFaces labeled(points.points, values);
  if (params.use_point_cloud) associate_points(mesh, points, params, labeled, stats, std::move(nearest));
  stats.seconds_association = clock.lap();
  progress->check();

  if (params.use_point_cloud && params.initial_division) divide(tri, labeled, params, locks, progress, stats);
  stats.faces_after_division = tri.n_faces();
  stats.seconds_division = clock.lap();

  const CollapseStats collapse = collapse_edges(tri, labeled, svm_points, params, input.faces.size(), progress, locks,
                                                vertex_groups(input_vertex, weld_group));
  stats.collapses = collapse.collapses;
  stats.svm_fits = collapse.svm_fits;
  stats.direct_searches = collapse.direct_searches;
  stats.largest_star_points = collapse.largest_star_points;
  stats.thinned_stars = collapse.thinned_stars;
  stats.stop_reason = collapse.stop_reason;
  stats.seconds_collapse = clock.lap();

  progress->set(Phase::Labeling, 0);
  result.mesh = final_mesh(tri, points, params, input, origin, locks, input_vertex);
  stats.seconds_labeling = clock.lap();
  progress->set(Phase::Done, 1);
  return result;
}

/// The result's vertices at a split vertex's position: the copies the repair made, locked through
/// the collapse (so they kept their input coordinates bit for bit), to be welded again.
std::vector<char> split_copies(const Mesh& result, const RepairedMesh& repaired) {
  std::set<std::array<double, 3>> split;
  for (std::size_t v = 0; v < repaired.mesh.vertices.size(); ++v)
    if (repaired.locked[v]) {
      const Vec3& p = repaired.mesh.vertices[v];
      split.insert({p.x(), p.y(), p.z()});
    }
  std::vector<char> candidates(result.vertices.size(), 0);
  for (std::size_t v = 0; v < result.vertices.size(); ++v) {
    const Vec3& p = result.vertices[v];
    candidates[v] = split.count({p.x(), p.y(), p.z()}) > 0;
  }
  return candidates;
}

}  // namespace

void check_overlap(const Mesh& mesh, const std::vector<Vec3>& points) {
  const BoundingBox box = bounding_box(mesh);
  const Vec3 margin = Vec3::Constant(0.05 * box.diagonal());
  std::size_t near = 0;
  for (const Vec3& p : points)
    near += (p.array() >= (box.lo - margin).array()).all() && (p.array() <= (box.hi + margin).array()).all();
  if (2 * near < points.size())
    throw InputError("only " + std::to_string(100 * near / points.size()) +
                     "% of the points lie within the mesh's bounding box: the point cloud does not overlap "
                     "the mesh (different coordinate systems?)");
}

std::vector<int> label_faces(const Mesh& input, const PointCloud& cloud, const LabelingOptions& options) {
  Mesh mesh;
  mesh.vertices = input.vertices;
  mesh.faces = input.faces;
  const Vec3 origin = bounding_box(mesh.vertices).centre();
  translate(mesh.vertices, -origin);
  std::vector<Vec3> points = cloud.points;
  translate(points, -origin);
  LabelingOptions labeling = options;
  labeling.unlabeled_points = true;
  return label_faces(mesh, associate(TriangleIndex(mesh.vertices, mesh.faces), points), cloud.labels, labeling);
}

Result simplify(const Mesh& input, const PointCloud& cloud, const Params& params, Progress* progress,
                const std::vector<char>& locked) {
  check_inputs(input, cloud, params, locked);
  if (!params.repair) return simplify_sheets(input, cloud, params, progress, locked);
  const RepairedMesh repaired = repair_mesh(input, {params.weld_distance});
  if (!repaired.report.any()) return simplify_sheets(input, cloud, params, progress, locked);
  // The collapse runs on the manifold sheets with the cuts' vertices locked; the result is welded
  // back at them, so it has the input's topology there: no crack, no hole.
  std::vector<char> locks = repaired.locked;
  if (!locked.empty())
    for (std::size_t v = 0; v < locks.size(); ++v) locks[v] = locks[v] || locked[repaired.source_vertex[v]];
  // The cut edges' copies never collapse and go in the weld: a target edge count is the welded result's.
  Params run = params;
  if (run.target_edges > 0)
    run.target_edges += tally_edges(repaired.mesh).edges - tally_edges(weld_vertices(repaired.mesh, repaired.locked)).edges;
  std::vector<int> weld_group(locks.size(), -1);  // a split vertex's copies: its input vertex
  for (std::size_t v = 0; v < weld_group.size(); ++v)
    if (repaired.locked[v]) weld_group[v] = repaired.source_vertex[v];
  Result result = simplify_sheets(repaired.mesh, cloud, run, progress, locks, weld_group);
  if (repaired.report.vertex_copies > 0) result.mesh = weld_vertices(result.mesh, split_copies(result.mesh, repaired));
  result.stats.input_faces = input.faces.size();
  result.stats.repaired = repaired.report.summary();
  return result;
}

}  // namespace semcollapse
