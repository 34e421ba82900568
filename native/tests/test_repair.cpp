// The repair of real inputs (mesh/repair.hpp) and the weld (mesh/weld.hpp): each defect alone and
// all together, a clean mesh untouched, the half-edge mesh accepting every result, and the weld
// back giving the input's topology again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "mesh/adjacency.hpp"
#include "mesh/repair.hpp"
#include "mesh/trimesh.hpp"
#include "mesh/weld.hpp"
#include "semcollapse/errors.hpp"
#include "semcollapse/metrics.hpp"
#include "semcollapse/pipeline.hpp"
#include "synthetic.hpp"

using namespace semcollapse;

namespace {

using Key = std::array<double, 3>;
using FaceKey = std::array<Key, 3>;
Key key(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

FaceKey face_key(const Mesh& m, const Face& f) {
  FaceKey k{key(m.vertices[f[0]]), key(m.vertices[f[1]]), key(m.vertices[f[2]])};
  std::sort(k.begin(), k.end());
  return k;
}

bool zero_area(const Mesh& m, const Face& f) {
  const FaceKey k = face_key(m, f);
  return k[0] == k[1] || k[1] == k[2] ||
         area_normal(m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]) == Vec3::Zero();
}

/// The faces as sets of positions, sorted: the topology whatever the indices and orientations.
std::vector<FaceKey> faces_by_position(const Mesh& m) {
  std::vector<FaceKey> keys;
  for (const Face& f : m.faces) keys.push_back(face_key(m, f));
  std::sort(keys.begin(), keys.end());
  return keys;
}

/// The input as the repair must give it back once welded: vertices one per position, without its
/// zero-area faces and with each set of duplicate faces once (told apart by positions, not by the
/// repair's code).
Mesh reference(const Mesh& input) {
  Mesh out;
  std::map<Key, int> index;
  std::set<FaceKey> seen;
  for (const Face& f : input.faces) {
    if (zero_area(input, f) || !seen.insert(face_key(input, f)).second) continue;
    Face g;
    for (int k = 0; k < 3; ++k) {
      const auto [it, added] = index.emplace(key(input.vertices[f[k]]), static_cast<int>(out.vertices.size()));
      if (added) out.vertices.push_back(input.vertices[f[k]]);
      g[k] = it->second;
    }
    out.faces.push_back(g);
  }
  return out;
}

/// The border edges (of one face) as pairs of positions.
std::set<std::pair<Key, Key>> border_edges(const Mesh& m) {
  std::set<std::pair<Key, Key>> border;
  for (const MeshEdge& edge : edge_faces(m.faces))
    if (edge.faces.size() == 1)
      border.insert(std::minmax(key(m.vertices[edge.vertices[0]]), key(m.vertices[edge.vertices[1]])));
  return border;
}

void expect_same(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.face_labels, b.face_labels);
  EXPECT_EQ(a.face_instances, b.face_instances);
}

/// What holds for every repair of an input welded exactly (weld_distance 0).
void check_repair(const Mesh& input, const RepairedMesh& r) {
  const RepairReport& report = r.report;
  // OpenMesh takes the sheets.
  const TriMesh tri = to_trimesh(r.mesh);
  EXPECT_EQ(tri.n_faces(), r.mesh.faces.size());
  EXPECT_EQ(tally_edges(r.mesh).non_manifold, 0u);
  // Every input face is kept, merged into a face on the same corners, or of zero area.
  ASSERT_EQ(r.input_face.size(), input.faces.size());
  ASSERT_EQ(r.source_face.size(), r.mesh.faces.size());
  std::size_t kept = 0, merged = 0, dropped = 0;
  for (std::size_t f = 0; f < input.faces.size(); ++f) {
    const int out = r.input_face[f];
    if (out < 0) {
      ++dropped;
      EXPECT_TRUE(zero_area(input, input.faces[f])) << "face " << f;
      continue;
    }
    EXPECT_EQ(face_key(r.mesh, r.mesh.faces[out]), face_key(input, input.faces[f])) << "face " << f;
    ++(r.source_face[out] == static_cast<int>(f) ? kept : merged);
  }
  EXPECT_EQ(kept, r.mesh.faces.size());
  EXPECT_EQ(merged, report.duplicate_faces);
  EXPECT_EQ(dropped, report.zero_area_faces);
  for (std::size_t f = 1; f < r.source_face.size(); ++f) EXPECT_LT(r.source_face[f - 1], r.source_face[f]);
  for (std::size_t f = 0; f < r.mesh.face_labels.size(); ++f)
    EXPECT_EQ(r.mesh.face_labels[f], input.face_labels[r.source_face[f]]);
  // Each vertex stands for an input vertex at its position; the split ones are locked.
  ASSERT_EQ(r.source_vertex.size(), r.mesh.vertices.size());
  ASSERT_EQ(r.locked.size(), r.mesh.vertices.size());
  for (std::size_t v = 0; v < r.mesh.vertices.size(); ++v)
    EXPECT_EQ(r.mesh.vertices[v], input.vertices[r.source_vertex[v]]);
  const std::size_t originals = r.mesh.vertices.size() - report.vertex_copies;
  std::set<int> split(r.source_vertex.begin() + originals, r.source_vertex.end());
  EXPECT_EQ(static_cast<std::size_t>(std::count(r.locked.begin(), r.locked.end(), 1)),
            report.vertex_copies + split.size());
  for (std::size_t v = 0; v < r.mesh.vertices.size(); ++v)
    EXPECT_EQ(r.locked[v] != 0, v >= originals || split.count(r.source_vertex[v]) > 0) << "vertex " << v;
  // The weld back: the input's topology, its non-manifold edges and no new border edge.
  const Mesh welded = weld_vertices(r.mesh, r.locked);
  const Mesh expected = reference(input);
  EXPECT_EQ(welded.vertices.size(), r.mesh.vertices.size() - report.vertex_copies);
  EXPECT_EQ(faces_by_position(welded), faces_by_position(expected));
  EXPECT_EQ(tally_edges(welded).non_manifold, tally_edges(expected).non_manifold);
  EXPECT_EQ(border_edges(welded), border_edges(expected));
}

Mesh flat_grid(int n, bool labels = true) {
  Mesh m = test::height_field(n, n, [](double, double) { return 0.0; });
  if (labels)
    for (std::size_t f = 0; f < m.faces.size(); ++f) m.face_labels.push_back(static_cast<int>(f % 3));
  return m;
}

/// b's vertices and faces after a's (b moved by `offset`).
Mesh join(Mesh a, const Mesh& b, const Vec3& offset) {
  const int base = static_cast<int>(a.vertices.size());
  for (const Vec3& p : b.vertices) a.vertices.push_back(p + offset);
  for (Face f : b.faces) {
    for (int& v : f) v += base;
    a.faces.push_back(f);
  }
  a.face_labels.resize(a.faces.size(), 7);
  return a;
}

/// A Moebius strip of n quads: no orientation agrees across all of its edges.
Mesh moebius(int n) {
  Mesh m;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const Vec3 radial(std::cos(t), std::sin(t), 0), across = std::cos(t / 2) * radial + std::sin(t / 2) * Vec3::UnitZ();
    m.vertices.push_back(4 * radial + across);
    m.vertices.push_back(4 * radial - across);
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1;
    const int c = i + 1 < n ? 2 * i + 3 : 0, d = i + 1 < n ? 2 * i + 2 : 1;  // the twist: sides swap
    m.faces.push_back({a, b, c});
    m.faces.push_back({a, c, d});
  }
  return m;
}

}  // namespace

TEST(Repair, CleanMeshComesOutIdentical) {
  Mesh grid = test::height_field(8, 8, test::bumps);
  grid.face_labels.assign(grid.faces.size(), 2);
  grid.face_instances.assign(grid.faces.size(), 4);
  for (const double distance : {0.0, 1e-3}) {
    const RepairedMesh r = repair_mesh(grid, {distance});
    expect_same(r.mesh, grid);
    EXPECT_FALSE(r.report.any());
    EXPECT_EQ(r.report.summary(), "nothing to repair");
    EXPECT_EQ(r.locked, std::vector<char>(grid.vertices.size(), 0));
    std::vector<int> identity(grid.vertices.size());
    std::iota(identity.begin(), identity.end(), 0);
    EXPECT_EQ(r.source_vertex, identity);
    check_repair(grid, r);
    expect_same(weld_vertices(r.mesh, r.locked), grid);
  }
}

TEST(Repair, WeldsEqualVertices) {
  const Mesh grid = flat_grid(6);
  const Mesh soup = test::triangle_soup(grid, 0);
  const RepairedMesh r = repair_mesh(soup);
  EXPECT_EQ(r.report.welded_vertices, soup.vertices.size() - grid.vertices.size());
  EXPECT_EQ(r.mesh.vertices.size(), grid.vertices.size());
  EXPECT_EQ(r.report.summary(), "welded " + std::to_string(r.report.welded_vertices) + " vertices");
  EXPECT_EQ(faces_by_position(r.mesh), faces_by_position(grid));
  for (std::size_t f = 0; f < grid.faces.size(); ++f)  // faces in order, each from its first corner
    for (int k = 0; k < 3; ++k) EXPECT_EQ(r.mesh.vertices[r.mesh.faces[f][k]], grid.vertices[grid.faces[f][k]]);
  check_repair(soup, r);
}

TEST(Repair, WeldsVerticesWithinTheDistance) {
  const Mesh grid = flat_grid(6);
  const Mesh soup = test::triangle_soup(grid, 1e-6);
  const RepairedMesh exact = repair_mesh(soup);
  EXPECT_EQ(exact.report.welded_vertices, 0u);
  EXPECT_EQ(tally_edges(exact.mesh).border, 3 * grid.faces.size());  // still a soup
  const RepairedMesh r = repair_mesh(soup, {1e-4});
  EXPECT_EQ(r.report.welded_vertices, soup.vertices.size() - grid.vertices.size());
  const EdgeTally got = tally_edges(r.mesh), want = tally_edges(grid);
  EXPECT_EQ(got.edges, want.edges);
  EXPECT_EQ(got.border, want.border);
  EXPECT_FALSE(r.report.vertex_copies);
  EXPECT_NO_THROW(to_trimesh(r.mesh));
  for (std::size_t v = 0; v < r.mesh.vertices.size(); ++v)  // each kept vertex where it was
    EXPECT_EQ(r.mesh.vertices[v], soup.vertices[r.source_vertex[v]]);
  EXPECT_THROW(repair_mesh(soup, {-1}), InputError);
  EXPECT_THROW(repair_mesh(soup, {NAN}), InputError);
}

TEST(Repair, CloseVerticesJoinTheLowestKeptVertex) {
  // 0 and 2 within reach of 1, not of each other: 1 joins 0, 2 stays; 3 equals 2.
  const std::vector<Vec3> points{{0, 0, 0}, {0.9, 0, 0}, {1.8, 0, 0}, {1.8, 0, 0}, {-0.0, 0, 0}};
  EXPECT_EQ(close_vertices(points, 1.0), (std::vector<int>{0, 0, 2, 2, 0}));
  EXPECT_EQ(close_vertices(points, 0.0), (std::vector<int>{0, 1, 2, 2, 0}));
}

TEST(Repair, DropsZeroAreaFaces) {
  const Mesh grid = flat_grid(4);
  Mesh input = grid;
  test::add_face(input, {0, 0, 6});
  test::add_face(input, {0, 1, 2});  // along the grid's first row: collinear
  test::add_face(input, {7, 8, 7});
  const RepairedMesh r = repair_mesh(input);
  EXPECT_EQ(r.report.zero_area_faces, 3u);
  EXPECT_EQ(r.report.summary(), "dropped 3 zero-area faces");
  expect_same(r.mesh, grid);
  check_repair(input, r);
}

TEST(Repair, DropsUnreferencedVertices) {
  const Mesh grid = flat_grid(4);
  Mesh input = grid;
  input.vertices.insert(input.vertices.begin(), 2, Vec3(50, 50, 50));  // two in front, one between, one after
  input.vertices.insert(input.vertices.begin() + 10, Vec3(60, 50, 50));
  input.vertices.push_back(Vec3(70, 50, 50));
  for (Face& f : input.faces)
    for (int& v : f) v += v + 2 >= 10 ? 3 : 2;
  const RepairedMesh r = repair_mesh(input);
  EXPECT_EQ(r.report.unreferenced_vertices, 3u);  // and one welded to its equal in front
  EXPECT_EQ(r.report.welded_vertices, 1u);
  expect_same(r.mesh, grid);
  check_repair(input, r);
}

TEST(Repair, MergesDuplicateFacesInAnyOrientation) {
  const Mesh grid = flat_grid(4);
  Mesh input = grid;
  const Face a = grid.faces[3], b = grid.faces[5], c = grid.faces[7];
  test::add_face(input, a, grid.face_labels[3]);
  test::add_face(input, {b[0], b[2], b[1]}, grid.face_labels[5]);  // turned over
  test::add_face(input, {c[1], c[2], c[0]}, grid.face_labels[7] + 1);  // another label
  test::add_face(input, {a[2], a[1], a[0]}, grid.face_labels[3]);
  const RepairedMesh r = repair_mesh(input);
  EXPECT_EQ(r.report.duplicate_faces, 4u);
  EXPECT_EQ(r.report.conflicting_duplicates, 1u);
  EXPECT_EQ(r.report.flipped_faces, 0u);
  EXPECT_EQ(r.report.summary(), "merged 4 duplicate faces (1 with another label or instance)");
  expect_same(r.mesh, grid);
  EXPECT_EQ(r.input_face[grid.faces.size() + 2], 7);
  check_repair(input, r);
}

TEST(Repair, TurnsTheMinorityOfAComponent) {
  const Mesh grid = flat_grid(6);
  const int n = static_cast<int>(grid.faces.size());
  Mesh minority = grid;
  test::flip_faces(minority, 0, n / 3);
  const RepairedMesh r = repair_mesh(minority);
  EXPECT_EQ(r.report.flipped_faces, static_cast<std::size_t>(n / 3));
  expect_same(r.mesh, grid);
  check_repair(minority, r);

  Mesh majority = grid;
  test::flip_faces(majority, n / 3, n);  // most turned: the first third, the first face with it, follows
  Mesh all_turned = grid;
  test::flip_faces(all_turned, 0, n);
  const RepairedMesh turned = repair_mesh(majority);
  EXPECT_EQ(turned.report.flipped_faces, static_cast<std::size_t>(n / 3));
  expect_same(turned.mesh, all_turned);
}

TEST(Repair, LeavesEachComponentItsOwnOrientation) {
  Mesh grid = flat_grid(3);
  Mesh other = flat_grid(3);
  test::flip_faces(other, 0, static_cast<int>(other.faces.size()));
  const Mesh two = join(grid, other, Vec3(10, 0, 0));
  const RepairedMesh r = repair_mesh(two);
  EXPECT_FALSE(r.report.any());
  expect_same(r.mesh, two);
}

TEST(Repair, CutsTheEdgesOfAJunctionOfThreeSheets) {
  const Mesh input = test::t_junction(6, 3);
  EXPECT_EQ(tally_edges(input).non_manifold, 6u);
  EXPECT_THROW(to_trimesh(input), InputError);
  const RepairedMesh r = repair_mesh(input);
  EXPECT_EQ(r.report.non_manifold_edges, 6u);
  EXPECT_EQ(r.report.bow_tie_vertices, 0u);
  EXPECT_EQ(r.report.vertex_copies, 14u);  // each of the line's 7 vertices: one per sheet
  EXPECT_EQ(std::count(r.locked.begin(), r.locked.end(), 1), 21);
  EXPECT_EQ(r.report.summary(), "split 6 non-manifold edges (14 vertex copies)");
  for (std::size_t v = 0; v < r.mesh.vertices.size(); ++v)
    EXPECT_EQ(r.locked[v] != 0, r.mesh.vertices[v].y() == 3 && r.mesh.vertices[v].z() == 0) << v;
  for (std::size_t v = 0; v < input.vertices.size(); ++v) EXPECT_EQ(r.mesh.vertices[v], input.vertices[v]);
  EXPECT_EQ(tally_edges(r.mesh).border, tally_edges(input).border + 3 * 6);
  check_repair(input, r);
}

TEST(Repair, GivesABowTieVertexACopyPerFan) {
  const Mesh input = test::bow_tie(3);
  const RepairedMesh r = repair_mesh(input);
  EXPECT_EQ(r.report.bow_tie_vertices, 1u);
  EXPECT_EQ(r.report.vertex_copies, 1u);
  EXPECT_EQ(r.report.summary(), "split 1 bow-tie vertex (1 vertex copy)");
  ASSERT_EQ(r.mesh.vertices.size(), input.vertices.size() + 1);
  EXPECT_EQ(r.mesh.vertices.back(), Vec3(3, 3, 0));
  EXPECT_EQ(std::count(r.locked.begin(), r.locked.end(), 1), 2);
  check_repair(input, r);
}

TEST(Repair, CutsWhereNoOrientationAgrees) {
  const Mesh input = moebius(12);
  const RepairedMesh r = repair_mesh(input);
  EXPECT_GE(r.report.opposed_edges, 1u);
  EXPECT_EQ(r.report.non_manifold_edges, 0u);
  check_repair(input, r);
}

/// Every defect at once: a junction, a bow-tie, a turned patch, duplicates both ways (one with
/// another label), zero-area faces, everything as a soup of copies, and an unreferenced vertex.
Mesh all_defects(bool collinear = true) {
  Mesh m = join(test::t_junction(6, 3), test::bow_tie(2), Vec3(20, 0, 0));
  for (std::size_t f = 0; f < m.faces.size(); ++f) m.face_labels[f] = static_cast<int>(f % 4);
  test::flip_faces(m, 10, 16);
  for (const int f : {2, 40, 90}) {
    const Face t = m.faces[f];
    test::add_face(m, {t[0], t[2], t[1]}, m.face_labels[f] + (f == 40));
    test::add_face(m, t, m.face_labels[f]);
  }
  auto at = [&m](const Vec3& p) { return static_cast<int>(std::find(m.vertices.begin(), m.vertices.end(), p) - m.vertices.begin()); };
  test::add_face(m, {0, 0, 1});
  if (collinear) test::add_face(m, {at({0, 0, 0}), at({1, 0, 0}), at({2, 0, 0})});  // along the ground's rim
  m = test::triangle_soup(m, 0);
  m.vertices.push_back(Vec3(-5, -5, -5));
  return m;
}

TEST(Repair, AllDefectsTogether) {
  const Mesh input = all_defects();
  const RepairedMesh r = repair_mesh(input);
  const RepairReport& report = r.report;
  EXPECT_EQ(report.zero_area_faces, 2u);
  EXPECT_EQ(report.duplicate_faces, 6u);
  EXPECT_EQ(report.conflicting_duplicates, 1u);
  EXPECT_EQ(report.unreferenced_vertices, 1u);
  EXPECT_EQ(report.flipped_faces, 6u);
  EXPECT_EQ(report.non_manifold_edges, 6u);
  EXPECT_EQ(report.bow_tie_vertices, 1u);
  EXPECT_EQ(report.vertex_copies, 15u);
  check_repair(input, r);
  const RepairedMesh again = repair_mesh(input);
  expect_same(again.mesh, r.mesh);
  EXPECT_EQ(again.locked, r.locked);
}

TEST(Repair, AllDefectsWithCopiesMovedWithinTheDistance) {
  const RepairedMesh exact = repair_mesh(all_defects());
  Mesh moved = all_defects(false);
  std::mt19937 random(9);
  std::uniform_real_distribution<double> u(-1e-7, 1e-7);
  for (Vec3& p : moved.vertices) p += Vec3(u(random), u(random), u(random));
  const RepairedMesh r = repair_mesh(moved, {1e-5});
  EXPECT_EQ(r.report.welded_vertices, exact.report.welded_vertices - 3);  // the collinear face's corners
  EXPECT_EQ(r.report.vertex_copies, exact.report.vertex_copies);
  EXPECT_EQ(r.mesh.faces, exact.mesh.faces);
  EXPECT_EQ(r.locked, exact.locked);
  EXPECT_NO_THROW(to_trimesh(r.mesh));
  EXPECT_EQ(tally_edges(weld_vertices(r.mesh, r.locked)).non_manifold, 6u);
}

/// Points on every face, labeled by the face's plane: ground or wall.
PointCloud cloud_on(const Mesh& m, int per_face) {
  PointCloud cloud;
  std::mt19937 random(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (const Face& f : m.faces)
    for (int k = 0; k < per_face; ++k) {
      double a = u(random), b = u(random);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const Vec3 p = m.vertices[f[0]] + a * (m.vertices[f[1]] - m.vertices[f[0]]) + b * (m.vertices[f[2]] - m.vertices[f[0]]);
      cloud.points.push_back(p);
      cloud.labels.push_back(std::abs(p.z()) < 1e-9 ? 2 : 6);
    }
  cloud.label_property = "label";
  return cloud;
}

TEST(Repair, SimplifiedSheetsWeldBackToTheJunction) {
  const Mesh input = test::t_junction(12, 4);
  const RepairedMesh r = repair_mesh(input);
  Params params;
  params.target_edges = 150;
  params.repair = false;  // the sheets as they are: simplify's own repair would weld the copies first
  const Result result = simplify(r.mesh, cloud_on(input, 20), params, nullptr, r.locked);
  ASSERT_LT(result.mesh.faces.size(), r.mesh.faces.size() / 2);
  std::set<Key> split;
  for (std::size_t v = 0; v < r.locked.size(); ++v)
    if (r.locked[v]) split.insert(key(r.mesh.vertices[v]));
  std::vector<char> candidates(result.mesh.vertices.size());
  for (std::size_t v = 0; v < candidates.size(); ++v) candidates[v] = split.count(key(result.mesh.vertices[v])) > 0;
  EXPECT_EQ(std::count(candidates.begin(), candidates.end(), 1), 3 * 13);  // every copy kept, in place
  const Mesh welded = weld_vertices(result.mesh, candidates);
  EXPECT_EQ(tally_edges(welded).non_manifold, 12u);
}

TEST(Weld, ByIdInTheTiledOrder) {
  // Two pieces as _tiles_weld._weld joins them: sources 5, -1, 2 and 2, 7, -1, 5.
  Mesh m;
  for (int v = 0; v < 7; ++v) m.vertices.push_back(Vec3(v, 0, 0));
  m.faces = {{0, 1, 2}, {3, 4, 5}, {6, 5, 3}};
  m.face_labels = {1, 2, 3};
  const std::vector<std::int64_t> source{5, -1, 2, 2, 7, -1, 5};
  std::vector<int> index;
  const Mesh tiled = weld_by_id(m, source, WeldOrder::SharedFirst, &index);
  EXPECT_EQ(index, (std::vector<int>{1, 3, 0, 0, 2, 4, 1}));  // ids 2, 5, 7, then the pieces' own
  EXPECT_EQ(tiled.vertices, (std::vector<Vec3>{{2, 0, 0}, {0, 0, 0}, {4, 0, 0}, {1, 0, 0}, {5, 0, 0}}));
  EXPECT_EQ(tiled.faces, (std::vector<Face>{{1, 3, 0}, {0, 2, 4}, {1, 4, 0}}));
  EXPECT_EQ(tiled.face_labels, m.face_labels);
  const Mesh stable = weld_by_id(m, source, WeldOrder::Stable, &index);
  EXPECT_EQ(index, (std::vector<int>{0, 1, 2, 2, 3, 4, 0}));
  EXPECT_EQ(stable.vertices.size(), 5u);
  EXPECT_THROW(weld_by_id(m, {1, 2}), InputError);
}

TEST(Weld, OnlyCandidatesOfBitIdenticalPositions) {
  Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {-0.0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  m.faces = {{0, 1, 2}, {3, 4, 5}};
  const Mesh welded = weld_vertices(m, {1, 1, 1, 1, 1, 0});
  EXPECT_EQ(welded.vertices.size(), 4u);  // 4 joins 0, 3 joins 1; -0 and the other 1 (not a candidate) stay
  EXPECT_EQ(welded.faces, (std::vector<Face>{{0, 1, 2}, {1, 0, 3}}));
  EXPECT_THROW(weld_vertices(m, {1}), InputError);
}

TEST(Repair, TallyCountsBorderAndNonManifoldEdges) {
  const EdgeTally t = tally_edges(test::t_junction(2, 1));
  EXPECT_EQ(t.non_manifold, 2u);
  EXPECT_EQ(t.border, 8u + 4u);  // the ground's rim, the wall's other three sides
  EXPECT_EQ(t.edges, count_edges(test::t_junction(2, 1)));
}
