/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Hull points H_p (SDAU step 6): the contour points on or near the 2D convex hull.
  *
  * The hull of the contour points is computed by Qhull (convexHullRing2D). Its
  * vertices alone are a handful of corners; keeping every contour point within tolerance of
  * a hull edge gives each protrusion tip a cluster of points, which step 7 needs.
  * \param[in] projected planar points (z = 0), e.g. from projectToPlane ()
  * \param[in] contour indices of the contour points in projected
  * \param[in] tolerance distance to the hull boundary (>= 0, same unit as the points)
  * \return indices (into projected) of the hull points, increasing; empty when the contour
  *         has fewer than 3 points or is degenerate (collinear)
  */
pcl::Indices
findHullPoints (const pcl::PointCloud<pcl::PointXYZ>& projected, const pcl::Indices& contour,
                float tolerance);

/** \brief Single-linkage clusters of candidate points (SDAU step 7).
  *
  * Two candidates closer than threshold are in the same cluster; clusters with fewer than
  * min_size members are dropped. Sweep over the candidates sorted by x: O(h log h + h w) for
  * w candidates per threshold-wide slab.
  * \param[in] points positions (3D, or projected)
  * \param[in] candidates indices into points
  * \param[in] threshold the linkage distance D_th (> 0)
  * \param[in] min_size the smallest cluster kept (>= 1)
  * \return the clusters, each sorted, ordered by their smallest index
  */
std::vector<pcl::Indices>
clusterByDistance (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::Indices& candidates,
                   float threshold, std::size_t min_size);

/** \brief One marker per cluster: the member farthest from centre (the protrusion's tip),
  * ties to the smaller index. */
pcl::Indices
clusterRepresentatives (const pcl::PointCloud<pcl::PointXYZ>& points,
                        const std::vector<pcl::Indices>& clusters, const Eigen::Vector3f& centre);

} // namespace detail
} // namespace sdau
} // namespace pcl
