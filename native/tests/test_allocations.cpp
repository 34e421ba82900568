// The costing of a candidate collapse allocates nothing once its scratch is warm:
// a counting global operator new watches the inner loop.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "mesh/association.hpp"
#include "collapse/cost.hpp"
#include "collapse/legality.hpp"
#include "collapse/star.hpp"
#include "synthetic.hpp"

namespace {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

}  // namespace

void* operator new(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace semcollapse;

namespace {

/// Allocations made by f().
template <class F>
long allocations_of(F&& f) {
  allocations = 0;
  counting = true;
  f();
  counting = false;
  return allocations.load();
}

}  // namespace

TEST(Allocations, CostingACandidateAllocatesNothingOnceWarm) {
  const Mesh grid = test::height_field(8, 8, test::bumps);
  const PointCloud cloud = test::sample_cloud(4000, 8, test::bumps, [](double x, double y) { return x + y < 8; });
  TriMesh mesh = to_trimesh(grid);
  LabeledFaces labeled(cloud.points, cloud.labels);
  labeled.assign(associate(TriangleIndex(grid.vertices, grid.faces), cloud.points, 1));
  const Params params;
  labeled.label_all(mesh, params);
  const std::vector<char> free_vertices;  // Legality keeps references
  const std::vector<int> no_groups;
  const Legality legality(mesh, params, free_vertices, no_groups);
  const CollapseCost cost(mesh, &labeled, params);
  Star star;
  CostScratch scratch;
  const LeastSquares ls(Vec3::Zero());
  // Every interior edge: the star, its points, three placements, as the collapse loop costs them.
  const auto cost_all = [&] {
    double total = 0;
    for (auto he : mesh.halfedges()) {
      if (mesh.is_boundary(mesh.edge_handle(he)) || !legality.removable(he)) continue;
      gather_star(mesh, &labeled, he, star);
      const Vec3 &v0 = star.geometry.v0, &v1 = star.geometry.v1;
      cost.start(star, scratch);
      for (const Vec3& x : {v0, v1, Vec3(0.5 * (v0 + v1))})
        if (legality.placement_ok(x, star)) total += cost.cost(x, ls, star, scratch);
    }
    return total;
  };
  EXPECT_GT(allocations_of([] {  // the counter sees allocations
    std::vector<int> v;
    v.reserve(100);
    asm volatile("" : : "g"(v.data()) : "memory");
  }), 0);
  const double warm = cost_all();  // the scratch grows to the largest star
  double again = 0;
  EXPECT_EQ(allocations_of([&] { again = cost_all(); }), 0);
  EXPECT_EQ(again, warm);
}
