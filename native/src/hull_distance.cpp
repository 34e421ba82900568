#include "hull_distance.hpp"

#include <limits>
#include <stdexcept>

#include <Eigen/Dense>

namespace semcollapse {
namespace {

// A vertex of the simplex: a point of the difference and the pair it comes from.
struct Vertex {
  Vec3 w = Vec3::Zero();
  int a = 0, b = 0;
};

struct Simplex {
  std::array<Vertex, 4> vertices;
  std::array<double, 4> weights{};
  int count = 0;
  void add(const Vertex& v, double weight) { vertices[count] = v, weights[count++] = weight; }
  Vec3 point() const {
    Vec3 p = Vec3::Zero();
    for (int i = 0; i < count; ++i) p += weights[i] * vertices[i].w;
    return p;
  }
};

// The point of segment AB nearest the origin, as the sub-simplex that holds it.
Simplex nearest_on_segment(const Vertex& A, const Vertex& B) {
  Simplex s;
  const Vec3 ab = B.w - A.w;
  const double t = -A.w.dot(ab), length2 = ab.squaredNorm();
  if (t <= 0)
    s.add(A, 1);
  else if (t >= length2)
    s.add(B, 1);
  else
    s.add(A, 1 - t / length2), s.add(B, t / length2);
  return s;
}

// The same for triangle ABC, by its Voronoi regions (Ericson, Real-Time Collision Detection, 5.1.5).
Simplex nearest_on_triangle(const Vertex& A, const Vertex& B, const Vertex& C) {
  Simplex s;
  const Vec3 &a = A.w, &b = B.w, &c = C.w;
  const Vec3 ab = b - a, ac = c - a;
  const double d1 = -ab.dot(a), d2 = -ac.dot(a);
  if (d1 <= 0 && d2 <= 0) return s.add(A, 1), s;
  const double d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= 0 && d4 <= d3) return s.add(B, 1), s;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double t = d1 / (d1 - d3);
    return s.add(A, 1 - t), s.add(B, t), s;
  }
  const double d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= 0 && d5 <= d6) return s.add(C, 1), s;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return s.add(A, 1 - t), s.add(C, t), s;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return s.add(B, 1 - t), s.add(C, t), s;
  }
  const double v = vb / (va + vb + vc), w = vc / (va + vb + vc);
  return s.add(A, 1 - v - w), s.add(B, v), s.add(C, w), s;
}

// The same for a tetrahedron: the nearest of the faces the origin lies beyond, or, with the
// origin inside, the whole (count 4: the hulls meet).
Simplex nearest_on_tetrahedron(const Simplex& t) {
  static constexpr int kFaces[4][4] = {{0, 1, 2, 3}, {0, 3, 1, 2}, {0, 2, 3, 1}, {1, 3, 2, 0}};  // face, opposite
  Simplex best = t;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const auto& f : kFaces) {
    const Vec3& p = t.vertices[f[0]].w;
    const Vec3 normal = (t.vertices[f[1]].w - p).cross(t.vertices[f[2]].w - p);
    if (-p.dot(normal) * (t.vertices[f[3]].w - p).dot(normal) >= 0) continue;  // origin on the inner side
    const Simplex s = nearest_on_triangle(t.vertices[f[0]], t.vertices[f[1]], t.vertices[f[2]]);
    const double distance = s.point().squaredNorm();
    if (distance < best_distance) best_distance = distance, best = s;
  }
  return best;
}

// Relative tolerance of the stopping test and a bound on the steps (a few suffice in 3-D).
constexpr double kTolerance = 1e-12;
constexpr int kMaxSteps = 64;

}  // namespace

NearestHullPoints nearest_hull_points(const std::vector<Vec3>& first, const std::vector<Vec3>& second) {
  if (first.empty() || second.empty()) throw std::invalid_argument("nearest_hull_points: empty point set");
  NearestHullPoints result;
  Simplex simplex;
  simplex.add({first[0] - second[0], 0, 0}, 1);
  Vec3 v = simplex.vertices[0].w;
  for (int step = 0;; ++step) {
    if (step == kMaxSteps) return result;
    // The support point of the difference in direction -v.
    int ia = 0, ib = 0;
    double min_a = first[0].dot(v), max_b = second[0].dot(v);
    for (int i = 1; i < static_cast<int>(first.size()); ++i)
      if (const double d = first[i].dot(v); d < min_a) min_a = d, ia = i;
    for (int i = 1; i < static_cast<int>(second.size()); ++i)
      if (const double d = second[i].dot(v); d > max_b) max_b = d, ib = i;
    const double vv = v.squaredNorm();
    if (vv - (min_a - max_b) <= kTolerance * vv) break;  // no point of the difference nearer along v
    bool known = false;
    for (int k = 0; k < simplex.count; ++k) known |= simplex.vertices[k].a == ia && simplex.vertices[k].b == ib;
    if (known) break;  // rounding: the support point is already in the simplex
    simplex.add({first[ia] - second[ib], ia, ib}, 0);
    simplex = simplex.count == 2   ? nearest_on_segment(simplex.vertices[0], simplex.vertices[1])
              : simplex.count == 3 ? nearest_on_triangle(simplex.vertices[0], simplex.vertices[1], simplex.vertices[2])
                                   : nearest_on_tetrahedron(simplex);
    if (simplex.count == 4) return result;  // the origin inside: the hulls meet
    v = simplex.point();
    if (!(v.squaredNorm() > 0)) return result;
  }
  result.apart = true;
  result.count = simplex.count;
  for (int k = 0; k < simplex.count; ++k) {
    const Vertex& x = simplex.vertices[k];
    result.pairs[k] = {x.a, x.b, simplex.weights[k]};
    result.a += simplex.weights[k] * first[x.a];
    result.b += simplex.weights[k] * second[x.b];
  }
  return result;
}

}  // namespace semcollapse
