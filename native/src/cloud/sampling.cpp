// sample_faces (semcollapse/surface.hpp): uniform candidates by area, then a greedy
// Poisson-disk thinning in a seeded random order (dart throwing over the candidates, as
// MeshLab's Poisson-disk sampling after Corsini et al. 2012).

#include "cloud/sampling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "mesh/adjacency.hpp"
#include "mesh/geometry.hpp"
#include "semcollapse/errors.hpp"

namespace semcollapse {

namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

enum Stream : std::uint64_t { kOffset = 1, kPosition = 2, kOrder = 3 };  // kOrder + block: a block's order

/// Shuffles `items` (Fisher-Yates) with the random bits of (seed, stream).
template <class T>
void shuffle(std::vector<T>& items, std::uint64_t seed, std::uint64_t stream) {
  for (std::size_t i = items.size(); i > 1; --i) {
    const auto bits = static_cast<unsigned __int128>(random_bits(seed, stream, i));
    std::swap(items[i - 1], items[static_cast<std::size_t>((bits * i) >> 64)]);
  }
}

/// Accepted samples in cells of the Poisson radius, hashed into buckets (a spatial hash):
/// a candidate is kept when no sample in the buckets of the 27 cells around it is closer
/// than the radius. Cells sharing a bucket only lengthen its chain: distances decide.
class DiskGrid {
 public:
  DiskGrid(double radius, std::size_t expected) : radius_(radius) {
    std::size_t size = 1024;
    while (size < 2 * expected) size *= 2;
    heads_.assign(size, -1);
    mask_ = size - 1;
    points_.reserve(expected);
    next_.reserve(expected);
  }

  bool try_add(const Vec3& p) {
    const Cell c = cell_of(p);
    if (near(c, p)) return false;  // its own cell first: most candidates end there
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz)
          if ((dx || dy || dz) && near({c[0] + dx, c[1] + dy, c[2] + dz}, p)) return false;
    int& head = heads_[bucket(c)];
    points_.push_back(p);
    next_.push_back(head);
    head = static_cast<int>(points_.size()) - 1;
    return true;
  }

 private:
  using Cell = std::array<std::int64_t, 3>;
  Cell cell_of(const Vec3& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / radius_)), static_cast<std::int64_t>(std::floor(p.y() / radius_)),
            static_cast<std::int64_t>(std::floor(p.z() / radius_))};
  }
  std::size_t bucket(const Cell& c) const {
    const auto bits = [](std::int64_t v) { return static_cast<std::uint64_t>(v); };
    return splitmix(bits(c[0]) ^ splitmix(bits(c[1]) ^ splitmix(bits(c[2])))) & mask_;
  }
  /// A sample in cell c's bucket closer to p than the radius.
  bool near(const Cell& c, const Vec3& p) const {
    for (int s = heads_[bucket(c)]; s >= 0; s = next_[s])
      if ((points_[s] - p).squaredNorm() < radius_ * radius_) return true;
    return false;
  }

  double radius_;
  std::vector<int> heads_;  // per bucket: its last sample, -1 when empty
  std::size_t mask_ = 0;
  std::vector<Vec3> points_;
  std::vector<int> next_;  // the previous sample of the same bucket, -1 at the end
};

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

/// Candidate i of face f: uniform on the triangle (local coordinates).
Vec3 candidate(const Mesh& mesh, const Vec3& origin, int f, std::uint64_t i, std::uint64_t seed) {
  const double s = std::sqrt(unit_interval(random_bits(seed, kPosition, 2 * i)));
  const double t = unit_interval(random_bits(seed, kPosition, 2 * i + 1));
  const Face& face = mesh.faces[f];
  const Vec3 a = mesh.vertices[face[0]] - origin, b = mesh.vertices[face[1]] - origin,
             c = mesh.vertices[face[2]] - origin;
  return (1 - s) * a + s * (1 - t) * b + s * t * c;
}

/// The faces in blocks of space `side` wide (by their centroid), block after block in
/// lexicographic order: the thinning visits the blocks in turn, each in a random order of its
/// own, so that the samples it compares stay in cache. (block, face) pairs.
std::vector<std::pair<std::array<std::int64_t, 3>, int>> face_blocks(const Mesh& mesh, const Vec3& origin,
                                                                    double side) {
  std::vector<std::pair<std::array<std::int64_t, 3>, int>> blocks(mesh.faces.size());
  for (std::size_t f = 0; f < blocks.size(); ++f) {
    const Face& face = mesh.faces[f];
    const Vec3 centre = (mesh.vertices[face[0]] + mesh.vertices[face[1]] + mesh.vertices[face[2]]) / 3 - origin;
    for (int k = 0; k < 3; ++k) blocks[f].first[k] = static_cast<std::int64_t>(std::floor(centre[k] / side));
    blocks[f].second = static_cast<int>(f);
  }
  std::sort(blocks.begin(), blocks.end());
  return blocks;
}

}  // namespace

std::uint64_t random_bits(std::uint64_t seed, std::uint64_t stream, std::uint64_t i) {
  return splitmix(splitmix(splitmix(seed) ^ stream) + i);
}

std::vector<double> face_areas(const Mesh& mesh, const Vec3& origin) {
  std::vector<double> areas(mesh.faces.size());
  for (std::size_t f = 0; f < areas.size(); ++f) {
    const Face& face = mesh.faces[f];
    areas[f] = triangle_area(mesh.vertices[face[0]] - origin, mesh.vertices[face[1]] - origin,
                             mesh.vertices[face[2]] - origin);
  }
  return areas;
}

double resolve_density(double density, const std::vector<double>& areas) {
  if (!(std::isfinite(density) && density >= 0))
    throw InputError("density: expected a finite number of points per square unit >= 0 (0: the default), got " +
                     number(density));
  if (density > 0) return density;
  double total = 0;
  std::size_t faces = 0;
  for (double a : areas)
    if (a > 0) {
      total += a;
      ++faces;
    }
  return kDefaultPointsPerFace * static_cast<double>(faces) / total;
}

std::vector<std::uint64_t> candidates_per_face(const std::vector<double>& areas, std::uint64_t total, double offset) {
  double area = 0;
  for (double a : areas) area += a;
  std::vector<std::uint64_t> first(areas.size() + 1, 0);
  double cumulative = 0;
  for (std::size_t f = 0; f < areas.size(); ++f) {
    cumulative += areas[f];
    const double expected = static_cast<double>(total) * std::min(1.0, cumulative / area);
    first[f + 1] = std::max(first[f], std::min(total, static_cast<std::uint64_t>(std::floor(expected + offset))));
  }
  first.back() = total;  // rounding: the last face takes what is left
  return first;
}

PointCloud sample_faces(const Mesh& mesh, const SampleOptions& options) {
  validate(mesh);
  if (mesh.face_labels.empty())
    throw InputError("the mesh has no face labels: each sample takes the label of its face");
  const Vec3 origin = bounding_box(mesh).centre();  // national grids keep their precision
  std::vector<double> areas = face_areas(mesh, origin);
  // A repeated face is the same surface: sampled once, with its first copy's label and instance.
  const std::vector<int> copy_of = first_copies(mesh.faces);
  for (std::size_t f = 0; f < areas.size(); ++f)
    if (copy_of[f] != static_cast<int>(f)) areas[f] = 0;
  double area = 0;
  for (double a : areas) area += a;
  if (!(area > 0 && std::isfinite(area))) throw InputError("the mesh has no area to sample");
  const double density = resolve_density(options.density, areas);
  const double expected = density * area;
  if (!(expected <= kMaxSamples))
    throw InputError("density " + number(density) + " on an area of " + number(area) + " makes " + number(expected) +
                     " points, more than " + number(kMaxSamples));
  const std::uint64_t seed = options.seed;
  const auto total = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(kOversampling * expected)));
  const std::vector<std::uint64_t> first = candidates_per_face(areas, total, unit_interval(random_bits(seed, kOffset, 0)));

  // Candidate i of face f for i in [first[f], first[f + 1]); kept: (candidate, face).
  const double radius = poisson_radius(density);
  DiskGrid grid(radius, static_cast<std::size_t>(expected));
  const auto blocks = face_blocks(mesh, origin, kBlockRadii * radius);
  std::vector<std::pair<std::uint64_t, int>> kept, block;
  for (std::size_t b = 0; b < blocks.size();) {
    block.clear();
    std::size_t end = b;
    for (; end < blocks.size() && blocks[end].first == blocks[b].first; ++end)
      for (std::uint64_t i = first[blocks[end].second]; i < first[blocks[end].second + 1]; ++i)
        block.emplace_back(i, blocks[end].second);
    shuffle(block, seed, kOrder + b);
    for (const auto& [i, f] : block)
      if (grid.try_add(candidate(mesh, origin, f, i, seed))) kept.emplace_back(i, f);
    b = end;
  }
  std::sort(kept.begin(), kept.end());  // by face, in candidate order

  PointCloud cloud;
  cloud.label_property = "label";
  if (!mesh.face_instances.empty()) cloud.instance_property = "instance";
  for (const auto& [i, f] : kept) {
    cloud.points.push_back(candidate(mesh, origin, f, i, seed) + origin);
    cloud.labels.push_back(mesh.face_labels[f]);
    if (!mesh.face_instances.empty()) cloud.instances.push_back(mesh.face_instances[f]);
  }
  return cloud;
}

}  // namespace semcollapse
