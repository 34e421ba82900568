#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "mesh/association.hpp"
#include "semcollapse/errors.hpp"
#include "mesh/geometry.hpp"

using namespace semcollapse;

namespace {

struct Soup {
  std::vector<Vec3> vertices;
  std::vector<Face> faces;
};

/// Random triangles of varied size in the unit cube, with degenerate ones mixed in.
Soup random_soup(int count, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0, 1), size(0.001, 0.3);
  Soup soup;
  for (int f = 0; f < count; ++f) {
    const Vec3 centre(unit(random), unit(random), unit(random));
    const double s = size(random);
    const int v = static_cast<int>(soup.vertices.size());
    Vec3 a = centre + s * Vec3(unit(random), unit(random), unit(random));
    Vec3 b = centre + s * Vec3(unit(random), unit(random), unit(random));
    Vec3 c = centre + s * Vec3(unit(random), unit(random), unit(random));
    if (f % 17 == 0) c = a + 0.3 * (b - a);  // collinear
    if (f % 23 == 0) b = c = a;              // a point
    soup.vertices.insert(soup.vertices.end(), {a, b, c});
    soup.faces.push_back(f % 29 == 0 ? Face{v, v, v + 2} : Face{v, v + 1, v + 2});  // repeated index
  }
  return soup;
}

/// n x n vertex grid over the unit square, z perturbed, two triangles per cell.
Soup perturbed_grid(int n, std::mt19937& random) {
  std::uniform_real_distribution<double> bump(-0.02, 0.02);
  Soup grid;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) grid.vertices.emplace_back(double(i) / (n - 1), double(j) / (n - 1), bump(random));
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int v = j * n + i;
      grid.faces.push_back({v, v + 1, v + n + 1});
      grid.faces.push_back({v, v + n + 1, v + n});
    }
  return grid;
}

/// Queries around the mesh, far away, on its vertices, on its edges and inside its faces.
std::vector<Vec3> queries(const Soup& soup, int count, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0, 1), around(-0.5, 1.5), far(-100, 100);
  std::uniform_int_distribution<int> pick_face(0, static_cast<int>(soup.faces.size()) - 1);
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i) {
    const Face& f = soup.faces[pick_face(random)];
    const Vec3 &a = soup.vertices[f[0]], &b = soup.vertices[f[1]], &c = soup.vertices[f[2]];
    const double t = unit(random);
    switch (i % 5) {
      case 0: points.emplace_back(around(random), around(random), around(random)); break;
      case 1: points.emplace_back(far(random), far(random), far(random)); break;
      case 2: points.push_back(a); break;
      case 3: points.push_back(a + t * (b - a)); break;
      default: points.push_back(a + t * (b - a) + (1 - t) * unit(random) * (c - a));
    }
  }
  return points;
}

TriangleIndex::Hit brute_force(const Soup& soup, const Vec3& p) {
  TriangleIndex::Hit best;
  best.sq_distance = std::numeric_limits<double>::infinity();
  for (int f = 0; f < static_cast<int>(soup.faces.size()); ++f) {
    const Face& t = soup.faces[f];
    const double d = point_triangle_sq_distance(p, soup.vertices[t[0]], soup.vertices[t[1]], soup.vertices[t[2]]);
    if (d < best.sq_distance) best = {f, d, Vec3::Zero()};
  }
  return best;
}

void expect_matches_brute_force(const Soup& soup, const std::vector<Vec3>& points) {
  const TriangleIndex index(soup.vertices, soup.faces);
  for (const Vec3& p : points) {
    const TriangleIndex::Hit hit = index.nearest(p), expected = brute_force(soup, p);
    ASSERT_NEAR(hit.sq_distance, expected.sq_distance, 1e-12 * expected.sq_distance) << p.transpose();
    // Both evaluate the same exact function per face: the first minimum is the same face.
    ASSERT_EQ(hit.face, expected.face) << p.transpose();
    ASSERT_NEAR((hit.closest - p).squaredNorm(), hit.sq_distance, 1e-12 * (1 + hit.sq_distance));
  }
}

}  // namespace

TEST(Association, MatchesBruteForceOnTriangleSoups) {
  std::mt19937 random(7);
  for (int count : {1, 3, 5, 40, 1000}) {
    const Soup soup = random_soup(count, random);
    expect_matches_brute_force(soup, queries(soup, 3000, random));
  }
}

TEST(Association, MatchesBruteForceOnPerturbedGrid) {
  std::mt19937 random(11);
  const Soup grid = perturbed_grid(40, random);
  expect_matches_brute_force(grid, queries(grid, 5000, random));
}

TEST(Association, EquallyCloseFacesGiveTheSmallestIndex) {
  // The same triangle many times over, and a far one first: every query ties on faces 1..50.
  Soup soup;
  soup.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {10, 10, 10}, {11, 10, 10}, {10, 11, 10}};
  soup.faces.push_back({3, 4, 5});
  for (int i = 0; i < 50; ++i) soup.faces.push_back(i % 2 ? Face{0, 1, 2} : Face{2, 0, 1});
  const TriangleIndex index(soup.vertices, soup.faces);
  for (const Vec3& p : {Vec3(0.2, 0.2, 1), Vec3(0, 0, 0), Vec3(-3, 0.5, 0), Vec3(0.5, 0.5, 0)})
    EXPECT_EQ(index.nearest(p).face, 1);
}

TEST(Association, AssociateGivesNearestOfEveryPoint) {
  std::mt19937 random(3);
  const Soup grid = perturbed_grid(20, random);
  const std::vector<Vec3> points = queries(grid, 2000, random);
  const TriangleIndex index(grid.vertices, grid.faces);
  const std::vector<int> face = associate(index, points);
  ASSERT_EQ(face.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(face[i], index.nearest(points[i]).face);
}

TEST(Association, EmptyIndexFindsNothing) {
  const TriangleIndex index({}, {});
  EXPECT_EQ(index.nearest(Vec3::Zero()).face, -1);
  EXPECT_EQ(associate(index, {Vec3::Zero()}), std::vector<int>{-1});
}

TEST(Association, RejectsFaceOutOfRange) {
  EXPECT_THROW(TriangleIndex({{0, 0, 0}, {1, 0, 0}}, {{0, 1, 2}}), InputError);
}
