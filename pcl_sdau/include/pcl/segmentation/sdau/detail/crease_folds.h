/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Points on sharp concave folds (beyond the paper).
  *
  * Where two parts meet in a sharp crease, the kNN graph has arcs that jump across the
  * crease's wedge between points whose cubic fits see only their own side: both look convex,
  * and the region growing leaks through such a hole in the concave band (a head grows into the
  * torso through its neck). The normals still tell: an arc u-v folds concavely when each end
  * lies on the outer side of the other's tangent plane, (p_v - p_u) . n_u > 0 and
  * (p_u - p_v) . n_v > 0, and the normals turn by more than min_angle. Both ends of such an
  * arc are marked. Convex edges (each end below the other's tangent plane) and the two sheets
  * of a thin plate (normals opposite, each end below) are not marked.
  * \param[in] points positions
  * \param[in] normals oriented unit normals, one per point (NaN normals mark nothing)
  * \param[in] graph the kNN graph over points
  * \param[in] min_angle smallest turn of the normals, in degrees (0 < min_angle < 180)
  * \return 1 for points on a sharp concave fold, one entry per point
  */
std::vector<char>
findConcaveFolds (const pcl::PointCloud<pcl::PointXYZ>& points,
                  const pcl::PointCloud<pcl::Normal>& normals, const pcl::decomp::CsrGraph& graph,
                  double min_angle);

} // namespace detail
} // namespace sdau
} // namespace pcl
