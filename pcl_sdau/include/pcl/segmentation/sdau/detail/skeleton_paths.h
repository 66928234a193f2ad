/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/dijkstra.h>
#include <pcl/segmentation/sdau/skeleton.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief The initial skeleton (SDAU section 5, step 2): the shortest path on the
  * neighbourhood graph from every critical marker to the core point O.
  *
  * One Dijkstra run from O gives all paths at once; their union is a tree whose nodes are
  * cloud points. Markers that O does not reach (another component) are left out with a
  * PCL_WARN; repeated markers give one branch.
  * \param[in] points positions, one per graph node
  * \param[in] from_core a DijkstraSearch whose last run started at the core point alone
  * \param[in] markers the critical markers (graph nodes)
  * \param[in] labels part label per node (may be empty: all 0)
  * \return the tree, root (O) first; empty when from_core has no single source settled
  */
Skeleton
buildInitialSkeleton (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::DijkstraSearch& from_core, const pcl::Indices& markers,
                      const std::vector<int>& labels);

} // namespace detail
} // namespace sdau
} // namespace pcl
