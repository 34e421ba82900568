#include "cloud/neighbours.hpp"

#include <algorithm>
#include <stdexcept>

#include <nanoflann.hpp>

#include "base/threads.hpp"

namespace semcollapse {
namespace {

// The adaptor nanoflann reads the points through.
struct PointsAdaptor {
  const std::vector<Vec3>& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][static_cast<int>(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>,
                                                   PointsAdaptor, 3, std::size_t>;

}  // namespace

Neighbourhoods::Neighbourhoods(const std::vector<Vec3>& points, int k, int threads) : count_(points.size()) {
  if (k < 1) throw std::invalid_argument("Neighbourhoods: k must be positive");
  width_ = count_ < 2 ? 0 : std::min<std::size_t>(static_cast<std::size_t>(k), count_ - 1);
  table_.resize(count_ * width_);
  if (width_ == 0) return;

  const PointsAdaptor adaptor{points};
  const KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  // width + 1: the point itself is among its nearest (a duplicate may come first, so skip it by index).
  const std::size_t query_count = width_ + 1;
  const long n = static_cast<long>(count_);
#pragma omp parallel num_threads(thread_count(threads))
  {
    std::vector<std::size_t> found(query_count);
    std::vector<double> sq_distances(query_count);
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      const std::size_t got = tree.knnSearch(points[i].data(), query_count, found.data(), sq_distances.data());
      int* row = table_.data() + static_cast<std::size_t>(i) * width_;
      std::size_t used = 0;
      for (std::size_t j = 0; j < got && used < width_; ++j)
        if (found[j] != static_cast<std::size_t>(i)) row[used++] = static_cast<int>(found[j]);
    }
  }
}

}  // namespace semcollapse
