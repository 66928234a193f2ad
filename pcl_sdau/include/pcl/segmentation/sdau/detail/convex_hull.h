/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief The vertices of the convex hull of points (Qhull with its default precision
  * handling, as pcl::ConvexHull runs it in 3D), in Qhull's vertex order. Qhull itself,
  * without libpcl_surface: that library brings VTK, whose loading costs a tool more than
  * segmenting a small cloud.
  * \param[in] points at least 4 points not in one plane (the caller checks)
  * \return indices into points; empty when Qhull fails (it reports why on stderr) */
pcl::Indices
convexHullVertices3D (const pcl::PointCloud<pcl::PointXYZ>& points);

/** \brief The convex hull of the points' (x, y), as the ring of its vertices in the order
  * pcl::ConvexHull gives in 2D: by decreasing angle around the vertices' centroid.
  * \param[in] points at least 3 points not on one line in (x, y) (the caller checks)
  * \return indices into points; empty when Qhull fails */
pcl::Indices
convexHullRing2D (const pcl::PointCloud<pcl::PointXYZ>& points);

} // namespace detail
} // namespace sdau
} // namespace pcl
