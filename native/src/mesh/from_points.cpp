// mesh_from_points (semcollapse/surface.hpp): the highest point per grid cell, Delaunay-
// triangulated in x/y by Qhull, slivers dropped, bow-tie vertices split.

#include "mesh/from_points.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <tuple>
#include <utility>

#include "semcollapse/errors.hpp"

// Last: Qhull's headers define macros (True, False, minimize_, ...).
#include <libqhull_r/qhull_ra.h>

namespace semcollapse {

namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string label_list(const std::vector<int>& labels) {
  std::string text;
  for (int label : labels) text += (text.empty() ? "" : ", ") + std::to_string(label);
  return text.empty() ? "none" : text;
}

/// The points whose label is not excluded.
std::vector<int> kept_points(const PointCloud& cloud, const std::vector<int>& excluded) {
  std::vector<int> sorted = excluded;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> ids;
  ids.reserve(cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i)
    if (!std::binary_search(sorted.begin(), sorted.end(), cloud.labels[i])) ids.push_back(static_cast<int>(i));
  return ids;
}

/// The first line of Qhull's report that names an error ("QH6154 Qhull precision error: ..."), or "".
std::string qhull_message(const char* report) {
  const std::string text = report ? report : "";
  std::size_t at = text.find("QH");
  if (at == std::string::npos) return "";
  const std::size_t end = text.find('\n', at);
  return text.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

/// Qhull's run on `coordinates` (x, y pairs): the lower Delaunay facets' vertex ids. Qhull
/// reports errors to a memory stream; its exit code and first error line come back in `error`.
std::vector<Face> run_qhull(std::vector<double>& coordinates, int& exit_code, std::string& error) {
  char* report = nullptr;
  std::size_t report_size = 0;
  FILE* errors = open_memstream(&report, &report_size);
  qhT qh_qh;
  qhT* qh = &qh_qh;
  qh_zero(qh, errors);
  // d: Delaunay by lifting to a paraboloid; Qbb: scale the lifted coordinate (precision);
  // Qc: keep coplanar (duplicate) points out of the vertices; Qz: a point at infinity
  // (cocircular input such as grids); Q12: allow wide facets; Qt: triangulated output.
  char command[] = "qhull d Qbb Qc Qz Q12 Qt";
  const int count = static_cast<int>(coordinates.size() / 2);
  exit_code = qh_new_qhull(qh, 2, count, coordinates.data(), False, command, nullptr, errors);
  std::vector<Face> faces;
  if (exit_code == qh_ERRnone) {
    facetT* facet;
    vertexT *vertex, **vertexp;
    FORALLfacets {
      if (facet->upperdelaunay || qh_setsize(qh, facet->vertices) != 3) continue;
      Face f{};
      int k = 0;
      FOREACHvertex_(facet->vertices) f[k++] = qh_pointid(qh, vertex->point);
      if (std::all_of(f.begin(), f.end(), [&](int id) { return id >= 0 && id < count; })) faces.push_back(f);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int long_left = 0, long_total = 0;
  qh_memfreeshort(qh, &long_left, &long_total);
  std::fclose(errors);
  error = qhull_message(report);
  std::free(report);
  return faces;
}

}  // namespace

void check_tin_options(const TinOptions& options) {
  if (!(std::isfinite(options.cell) && options.cell > 0))
    throw InputError("cell: expected a finite size > 0, got " + number(options.cell));
  if (!(options.max_edge_cells > 0))
    throw InputError("max_edge_cells: expected a value > 0 (infinity keeps every triangle), got " +
                     number(options.max_edge_cells));
}

std::vector<int> highest_per_cell(const std::vector<Vec3>& points, const std::vector<int>& ids, double cell) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (int i : ids) {
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  // Cells at multiples of `cell` in the cloud's own coordinates, numbered from the lowest;
  // a key of (row, column) fits in 64 bits below 2^31 cells a side.
  const Eigen::Array2d first = (lo.head<2>() / cell).array().floor(), last = (hi.head<2>() / cell).array().floor();
  const bool fits = (last - first).maxCoeff() < 2147483647.0 && first.abs().maxCoeff() < 0x1.0p52 &&
                    last.abs().maxCoeff() < 0x1.0p52;
  if (!ids.empty() && !fits)
    throw InputError("cell " + number(cell) + " is too small for the cloud's extent (" + number(hi.x() - lo.x()) +
                     " x " + number(hi.y() - lo.y()) + ")");
  struct Entry {
    std::int64_t key;
    int id;
  };
  std::vector<Entry> entries;
  entries.reserve(ids.size());
  for (int i : ids) {
    const auto column = static_cast<std::int64_t>(std::floor(points[i].x() / cell) - first.x());
    const auto row = static_cast<std::int64_t>(std::floor(points[i].y() / cell) - first.y());
    entries.push_back({(row << 32) | column, i});
  }
  // By cell, then highest first, then first in the cloud.
  std::sort(entries.begin(), entries.end(), [&](const Entry& a, const Entry& b) {
    if (a.key != b.key) return a.key < b.key;
    if (points[a.id].z() != points[b.id].z()) return points[a.id].z() > points[b.id].z();
    return a.id < b.id;
  });
  std::vector<int> best;
  for (std::size_t k = 0; k < entries.size(); ++k)
    if (k == 0 || entries[k].key != entries[k - 1].key) best.push_back(entries[k].id);
  std::sort(best.begin(), best.end());
  return best;
}

std::vector<Face> delaunay_xy(const std::vector<Vec3>& points, const std::vector<int>& ids) {
  if (ids.size() < 3)
    throw InputError("only " + std::to_string(ids.size()) + " grid cell(s) hold a point: a surface needs 3");
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = Eigen::Vector2d::Constant(-INFINITY);
  for (int i : ids) {
    lo = lo.cwiseMin(points[i].head<2>());
    hi = hi.cwiseMax(points[i].head<2>());
  }
  const Eigen::Vector2d origin = 0.5 * (lo + hi);  // national grids: x ~ 8.7e5, y ~ 6.6e6
  std::vector<double> local(2 * ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    local[2 * k] = points[ids[k]].x() - origin.x();
    local[2 * k + 1] = points[ids[k]].y() - origin.y();
  }
  int code = 0;
  std::string error;
  std::vector<Face> triangles = run_qhull(local, code, error);
  if (code == qh_ERRsingular)
    throw InputError("the points are collinear in x/y (Qhull: " + error + "): no surface to triangulate");
  if (code != qh_ERRnone)
    throw InputError("the Delaunay triangulation failed (Qhull exit code " + std::to_string(code) + ": " + error + ")");
  std::vector<Face> faces;
  faces.reserve(triangles.size());
  for (Face t : triangles) {
    const auto at = [&](int k) { return Eigen::Vector2d(local[2 * t[k]], local[2 * t[k] + 1]); };
    const Eigen::Vector2d a = at(0), b = at(1), c = at(2);
    const double twice_area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!(std::abs(twice_area) > 1e-12 * longest)) continue;  // zero area: collinear points on the hull
    if (twice_area < 0) std::swap(t[1], t[2]);
    faces.push_back({ids[t[0]], ids[t[1]], ids[t[2]]});
  }
  return faces;
}

std::vector<Face> drop_long_edges(const std::vector<Vec3>& points, const std::vector<Face>& faces, double max_edge) {
  const double limit = max_edge * max_edge;
  std::vector<Face> kept;
  kept.reserve(faces.size());
  for (const Face& f : faces) {
    bool short_edges = true;
    for (int k = 0; k < 3; ++k) {
      // Differences of nearby national-grid coordinates are exact: no local origin needed.
      const Eigen::Vector2d d = points[f[(k + 1) % 3]].head<2>() - points[f[k]].head<2>();
      short_edges = short_edges && d.squaredNorm() <= limit;
    }
    if (short_edges) kept.push_back(f);
  }
  return kept;
}

Mesh manifold_mesh(const std::vector<Vec3>& points, const std::vector<Face>& faces) {
  // Corner 3f + k is face f at vertex faces[f][k]; corners of one vertex whose faces share an
  // edge through it are one fan (union-find), and each fan one output vertex.
  const std::size_t corners = 3 * faces.size();
  std::vector<int> parent(corners);
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  struct Spoke {
    int vertex, other, corner;
  };
  std::vector<Spoke> spokes;
  spokes.reserve(2 * corners);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      for (int j : {1, 2})
        spokes.push_back({faces[f][k], faces[f][(k + j) % 3], static_cast<int>(3 * f + k)});
  const auto by_edge = [](const Spoke& a, const Spoke& b) {
    return std::tie(a.vertex, a.other, a.corner) < std::tie(b.vertex, b.other, b.corner);
  };
  std::sort(spokes.begin(), spokes.end(), by_edge);
  for (std::size_t s = 1; s < spokes.size(); ++s)
    if (spokes[s].vertex == spokes[s - 1].vertex && spokes[s].other == spokes[s - 1].other)
      parent[root(spokes[s].corner)] = root(spokes[s - 1].corner);
  // Fans in order of their point, then of their first corner (spokes are sorted by vertex).
  std::vector<int> fan_of(corners, -1), order(corners);
  std::iota(order.begin(), order.end(), 0);
  // By point, then by corner: the order a stable sort gives, without its temporary buffer.
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return std::pair(faces[a / 3][a % 3], a) < std::pair(faces[b / 3][b % 3], b);
  });
  Mesh mesh;
  std::vector<int> vertex_of_root(corners, -1);
  for (int c : order) {
    int& vertex = vertex_of_root[root(c)];
    if (vertex < 0) {
      vertex = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(points[faces[c / 3][c % 3]]);
    }
    fan_of[c] = vertex;
  }
  mesh.faces.resize(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) mesh.faces[f][k] = fan_of[3 * f + k];
  mesh.double_precision = true;
  return mesh;
}

Mesh mesh_from_points(const PointCloud& cloud, const TinOptions& options) {
  check_tin_options(options);
  validate(cloud);
  const std::vector<int> kept = kept_points(cloud, options.excluded_labels);
  if (kept.empty())
    throw InputError("no point is left once the labels " + label_list(options.excluded_labels) + " are excluded");
  const std::vector<int> cells = highest_per_cell(cloud.points, kept, options.cell);
  const std::vector<Face> triangles = delaunay_xy(cloud.points, cells);
  const double max_edge = options.max_edge_cells * options.cell;
  const std::vector<Face> faces = drop_long_edges(cloud.points, triangles, max_edge);
  if (faces.empty())
    throw InputError("no triangle is left once those with an edge longer than " + number(max_edge) +
                     " (max_edge_cells x cell) are dropped");
  return manifold_mesh(cloud.points, faces);
}

}  // namespace semcollapse
