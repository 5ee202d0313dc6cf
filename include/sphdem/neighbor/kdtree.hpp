#pragma once
/// \file
/// \brief Host kd-tree over a point set (nanoflann), for neighbor queries and
/// geometry work (nearest surface point, overlap tests) on the host.
#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "sphdem/core/types.hpp"

namespace sphdem::neighbor {

/// \brief Static kd-tree over host points; the points must outlive the tree.
template <class Real, int Dim>
class KdTree {
 public:
  using Point = Vec<Real, Dim>;

  explicit KdTree(const std::vector<Point>& points, int leaf_size = 16)
      : cloud_{&points},
        index_(std::make_unique<Index_>(Dim, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(leaf_size))) {
    if (!points.empty()) index_->buildIndex();
  }

  /// Ids of the points within `radius` of `x` (inclusive), in ascending id order.
  std::vector<Index> within(const Point& x, Real radius) const {
    std::vector<Index> ids;
    if (cloud_.points->empty()) return ids;
    std::vector<std::pair<std::size_t, Real>> hits;
    nanoflann::SearchParams params;
    params.sorted = false;
    index_->radiusSearch(x.data(), radius * radius, hits, params);
    ids.reserve(hits.size());
    for (const auto& h : hits) ids.push_back(static_cast<Index>(h.first));
    std::sort(ids.begin(), ids.end());
    return ids;
  }

  /// Nearest point id and its distance; id -1 for an empty tree.
  std::pair<Index, Real> nearest(const Point& x) const {
    if (cloud_.points->empty()) return {-1, Real(0)};
    std::size_t id = 0;
    Real d2 = 0;
    nanoflann::KNNResultSet<Real> result(1);
    result.init(&id, &d2);
    index_->findNeighbors(result, x.data(), nanoflann::SearchParams());
    return {static_cast<Index>(id), std::sqrt(d2)};
  }

 private:
  struct Cloud {
    const std::vector<Point>* points;
    std::size_t kdtree_get_point_count() const { return points->size(); }
    Real kdtree_get_pt(std::size_t i, std::size_t d) const { return (*points)[i][static_cast<int>(d)]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const { return false; }
  };
  using Index_ = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<Real, Cloud>, Cloud, Dim, std::size_t>;
  Cloud cloud_;
  std::unique_ptr<Index_> index_;
};

}  // namespace sphdem::neighbor
