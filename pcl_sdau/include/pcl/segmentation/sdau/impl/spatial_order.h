/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Internal: used by the SDAU class templates, no stability promise (namespace pcl::sdau::detail).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief The points' indices along a Morton (Z-order) curve over their bounding box.
  *
  * Per-point steps that read the neighbours of each point (kNN queries, normals, cubic fit)
  * visit the points in this order: neighbouring points are then visited close together in
  * time and their data stays in cache, which matters from about a million points on. The
  * results do not depend on the order; only the memory traffic does. O(n log n).
  * \param[in] points finite positions
  * \param[in] indices the points to order (all when nullptr)
  * \return a permutation of 0..n-1 (positions in indices when given)
  */
template <typename PointT>
std::vector<pcl::index_t>
spatialOrder (const pcl::PointCloud<PointT>& points, const pcl::Indices* indices = nullptr)
{
  const std::size_t n = indices ? indices->size () : points.size ();
  auto at = [&] (std::size_t i) -> const PointT& {
    return indices ? points[(*indices)[i]] : points[i];
  };
  std::vector<pcl::index_t> order (n);
  if (n == 0)
    return order;
  Eigen::Array3f lo = at (0).getArray3fMap (), hi = lo;
  for (std::size_t i = 1; i < n; ++i)
  {
    lo = lo.min (at (i).getArray3fMap ());
    hi = hi.max (at (i).getArray3fMap ());
  }
  const float extent = std::max ((hi - lo).maxCoeff (), 1e-30f);
  // 21 bits per axis, interleaved into 63.
  auto spread = [] (std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  std::vector<std::pair<std::uint64_t, pcl::index_t>> keys (n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Array3f u = (at (i).getArray3fMap () - lo) / extent * 2097151.0f;
    const auto c = u.max (0.0f).min (2097151.0f).cast<std::uint64_t> ();
    keys[i] = {spread (c (0)) | spread (c (1)) << 1 | spread (c (2)) << 2,
               static_cast<pcl::index_t> (i)};
  }
  std::sort (keys.begin (), keys.end ());
  for (std::size_t i = 0; i < n; ++i)
    order[i] = keys[i].second;
  return order;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
