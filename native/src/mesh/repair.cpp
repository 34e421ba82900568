#include "mesh/repair.hpp"

#include <algorithm>
#include <utility>

#include "mesh/adjacency.hpp"
#include "mesh/geometry.hpp"
#include "mesh/weld.hpp"

namespace semcollapse {

namespace {

bool zero_area(const std::vector<Vec3>& vertices, const Face& f) {
  if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) return true;
  return area_normal(vertices[f[0]], vertices[f[1]], vertices[f[2]]) == Vec3::Zero();
}

bool same_data(const Mesh& mesh, int f, int g) {
  const bool labels = mesh.face_labels.empty() || mesh.face_labels[f] == mesh.face_labels[g];
  return labels && (mesh.face_instances.empty() || mesh.face_instances[f] == mesh.face_instances[g]);
}

/// Steps 2 and 3. Per input face (corners welded): itself when kept, the kept face it merges into
/// when a duplicate (always a lower face), -1 when of zero area.
std::vector<int> face_fates(const Mesh& input, const std::vector<Face>& welded, RepairReport& report) {
  // A face's copies have its corners, hence its area: a kept face merges into a kept one.
  std::vector<int> fate = first_copies(welded);
  for (int f = 0; f < static_cast<int>(welded.size()); ++f) {
    if (zero_area(input.vertices, welded[f])) {
      ++report.zero_area_faces;
      fate[f] = -1;
    } else if (fate[f] != f) {
      ++report.duplicate_faces;
      if (!same_data(input, f, fate[f])) ++report.conflicting_duplicates;
    }
  }
  return fate;
}

void copy_face_data(const Mesh& from, int f, Mesh& to) {
  if (!from.face_labels.empty()) to.face_labels.push_back(from.face_labels[f]);
  if (!from.face_instances.empty()) to.face_instances.push_back(from.face_instances[f]);
  if (!from.face_label_share.empty()) to.face_label_share.push_back(from.face_label_share[f]);
  if (!from.face_point_counts.empty()) to.face_point_counts.push_back(from.face_point_counts[f]);
}

/// The kept faces and the vertices they use, both in input order.
void keep(const Mesh& input, const std::vector<int>& to, const std::vector<Face>& welded,
          const std::vector<int>& fate, RepairedMesh& out) {
  std::vector<int> index(input.vertices.size(), -1);
  for (std::size_t f = 0; f < welded.size(); ++f)
    if (fate[f] == static_cast<int>(f))
      for (const int v : welded[f]) index[v] = 0;
  for (std::size_t v = 0; v < index.size(); ++v) {
    if (index[v] < 0) {
      if (to[v] == static_cast<int>(v)) ++out.report.unreferenced_vertices;
      continue;
    }
    index[v] = static_cast<int>(out.mesh.vertices.size());
    out.mesh.vertices.push_back(input.vertices[v]);
    out.source_vertex.push_back(static_cast<int>(v));
  }
  out.input_face.assign(welded.size(), -1);
  for (std::size_t f = 0; f < welded.size(); ++f) {
    if (fate[f] != static_cast<int>(f)) {
      if (fate[f] >= 0) out.input_face[f] = out.input_face[fate[f]];
      continue;
    }
    out.input_face[f] = static_cast<int>(out.mesh.faces.size());
    out.mesh.faces.push_back({index[welded[f][0]], index[welded[f][1]], index[welded[f][2]]});
    out.source_face.push_back(static_cast<int>(f));
    copy_face_data(input, static_cast<int>(f), out.mesh);
  }
  out.mesh.double_precision = input.double_precision;
}

/// Whether face f runs from a to b.
bool runs(const Face& f, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (f[k] == a && f[(k + 1) % 3] == b) return true;
  return false;
}

/// Step 4; returns the number of faces turned.
std::size_t orient(std::vector<Face>& faces) {
  // Across each edge of two faces: the neighbour, and whether the two run alike there (disagree).
  std::vector<std::vector<std::pair<int, bool>>> across(faces.size());
  for (const MeshEdge& edge : edge_faces(faces)) {
    if (edge.faces.size() != 2) continue;
    const int f = edge.faces[0], g = edge.faces[1], a = edge.vertices[0], b = edge.vertices[1];
    const bool alike = runs(faces[f], a, b) == runs(faces[g], a, b);
    across[f].emplace_back(g, alike);
    across[g].emplace_back(f, alike);
  }
  std::vector<signed char> turn(faces.size(), -1);  // -1: not reached yet
  std::vector<int> component;
  std::size_t turned = 0;
  for (int start = 0; start < static_cast<int>(faces.size()); ++start) {
    if (turn[start] >= 0) continue;
    component.assign(1, start);
    turn[start] = 0;
    for (std::size_t i = 0; i < component.size(); ++i)  // breadth first
      for (const auto& [g, alike] : across[component[i]])
        if (turn[g] < 0) {
          turn[g] = static_cast<signed char>(turn[component[i]] ^ alike);
          component.push_back(g);
        }
    std::size_t count = 0;
    for (const int f : component) count += turn[f];
    const signed char back = 2 * count > component.size();
    for (const int f : component)
      if (turn[f] != back) {
        std::swap(faces[f][1], faces[f][2]);
        ++turned;
      }
  }
  return turned;
}

/// Union-find over the corners (3 face + k) of a mesh, the lowest corner the root.
struct Corners {
  std::vector<int> parent;
  explicit Corners(std::size_t faces) : parent(3 * faces) {
    for (std::size_t c = 0; c < parent.size(); ++c) parent[c] = static_cast<int>(c);
  }
  int root(int c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  }
  void join(int a, int b) {
    a = root(a);
    b = root(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

int corner(const std::vector<Face>& faces, int f, int v) {
  const Face& t = faces[f];
  return 3 * f + (t[0] == v ? 0 : t[1] == v ? 1 : 2);
}

/// At both ends of an edge, its faces' corners joined.
void join_edge(const std::vector<Face>& faces, const MeshEdge& edge, Corners& corners) {
  for (const int v : edge.vertices)
    for (std::size_t i = 1; i < edge.faces.size(); ++i)
      corners.join(corner(faces, edge.faces[0], v), corner(faces, edge.faces[i], v));
}

/// The corners of each vertex, increasing: corner ids from starts[v] to starts[v + 1].
std::vector<int> corners_by_vertex(const std::vector<Face>& faces, std::size_t vertices, std::vector<int>& starts) {
  starts.assign(vertices + 1, 0);
  for (const Face& f : faces)
    for (const int v : f) ++starts[v + 1];
  for (std::size_t v = 0; v < vertices; ++v) starts[v + 1] += starts[v];
  std::vector<int> fill(starts.begin(), starts.end() - 1), corners(3 * faces.size());
  for (int c = 0; c < static_cast<int>(corners.size()); ++c) corners[fill[faces[c / 3][c % 3]]++] = c;
  return corners;
}

/// The distinct roots of the corners, in the order first met.
std::vector<int> fans(Corners& corners, const int* begin, const int* end) {
  std::vector<int> roots;
  for (const int* c = begin; c != end; ++c)
    if (std::find(roots.begin(), roots.end(), corners.root(*c)) == roots.end()) roots.push_back(corners.root(*c));
  return roots;
}

/// A copy of vertex v for each fan but the first, locked with v.
void split_vertex(int v, const std::vector<int>& roots, Corners& fan, const int* begin, const int* end,
                  RepairedMesh& out) {
  out.locked[v] = 1;
  for (std::size_t j = 1; j < roots.size(); ++j) {
    const int copy = static_cast<int>(out.mesh.vertices.size());
    out.mesh.vertices.push_back(out.mesh.vertices[v]);
    out.source_vertex.push_back(out.source_vertex[v]);
    out.locked.push_back(1);
    for (const int* c = begin; c != end; ++c)
      if (fan.root(*c) == roots[j]) out.mesh.faces[*c / 3][*c % 3] = copy;
  }
  out.report.vertex_copies += roots.size() - 1;
}

/// Step 5.
void split(RepairedMesh& out) {
  std::vector<Face>& faces = out.mesh.faces;
  const std::size_t vertices = out.mesh.vertices.size();
  Corners fan(faces.size()), touch(faces.size());  // fan: across the edges kept; touch: across every edge
  for (const MeshEdge& edge : edge_faces(faces)) {
    join_edge(faces, edge, touch);
    if (edge.faces.size() > 2) {
      ++out.report.non_manifold_edges;
    } else if (edge.faces.size() == 2) {
      const int a = edge.vertices[0], b = edge.vertices[1];
      if (runs(faces[edge.faces[0]], a, b) != runs(faces[edge.faces[1]], a, b))
        join_edge(faces, edge, fan);
      else
        ++out.report.opposed_edges;
    }
  }
  std::vector<int> starts;
  const std::vector<int> corners = corners_by_vertex(faces, vertices, starts);
  out.locked.assign(vertices, 0);
  for (std::size_t v = 0; v < vertices; ++v) {
    const int *begin = corners.data() + starts[v], *end = corners.data() + starts[v + 1];
    if (fans(touch, begin, end).size() > 1) ++out.report.bow_tie_vertices;
    const std::vector<int> roots = fans(fan, begin, end);
    if (roots.size() > 1) split_vertex(static_cast<int>(v), roots, fan, begin, end, out);
  }
}

std::string counted(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// "a", "a and b", "a, b and c".
std::string listed(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i)
    text += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return text;
}

}  // namespace

bool RepairReport::any() const {
  return welded_vertices || zero_area_faces || duplicate_faces || unreferenced_vertices || flipped_faces ||
         non_manifold_edges || opposed_edges || bow_tie_vertices || vertex_copies;
}

std::string RepairReport::summary() const {
  std::vector<std::string> parts, cuts;
  if (welded_vertices) parts.push_back("welded " + counted(welded_vertices, "vertex", "vertices"));
  if (zero_area_faces) parts.push_back("dropped " + counted(zero_area_faces, "zero-area face", "zero-area faces"));
  if (duplicate_faces) {
    parts.push_back("merged " + counted(duplicate_faces, "duplicate face", "duplicate faces"));
    if (conflicting_duplicates)
      parts.back() += " (" + std::to_string(conflicting_duplicates) + " with another label or instance)";
  }
  if (unreferenced_vertices)
    parts.push_back("dropped " + counted(unreferenced_vertices, "unreferenced vertex", "unreferenced vertices"));
  if (flipped_faces) parts.push_back("flipped " + counted(flipped_faces, "face", "faces"));
  if (non_manifold_edges) cuts.push_back(counted(non_manifold_edges, "non-manifold edge", "non-manifold edges"));
  if (opposed_edges) cuts.push_back(counted(opposed_edges, "edge", "edges") + " between opposite faces");
  if (bow_tie_vertices) cuts.push_back(counted(bow_tie_vertices, "bow-tie vertex", "bow-tie vertices"));
  if (vertex_copies) {
    if (cuts.empty()) cuts.push_back("vertices");
    parts.push_back("split " + listed(cuts) + " (" + counted(vertex_copies, "vertex copy", "vertex copies") + ")");
  }
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : ", ") + part;
  return text.empty() ? "nothing to repair" : text;
}

RepairedMesh repair_mesh(const Mesh& input, const RepairOptions& options) {
  validate(input);
  RepairedMesh out;
  const std::vector<int> to = close_vertices(input.vertices, options.weld_distance);
  for (std::size_t v = 0; v < to.size(); ++v) out.report.welded_vertices += to[v] != static_cast<int>(v);
  std::vector<Face> welded = input.faces;
  for (Face& f : welded)
    for (int& c : f) c = to[c];
  keep(input, to, welded, face_fates(input, welded, out.report), out);
  out.report.flipped_faces = orient(out.mesh.faces);
  split(out);
  return out;
}

EdgeTally tally_edges(const Mesh& mesh) {
  EdgeTally tally;
  for (const MeshEdge& edge : edge_faces(mesh.faces)) {
    ++tally.edges;
    tally.border += edge.faces.size() == 1;
    tally.non_manifold += edge.faces.size() > 2;
  }
  return tally;
}

}  // namespace semcollapse
