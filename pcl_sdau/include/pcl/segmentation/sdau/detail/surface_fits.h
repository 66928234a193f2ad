/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Normals by principal component analysis of each neighbourhood (SDAU step 2): what
  * pcl::NormalEstimation::computePointNormal does, with the covariance local to each point so
  * that threads can share the points. NaN where a neighbourhood has fewer than 3 points.
  * O(n k).
  * \param[in] points the cloud
  * \param[in] neighbourhoods one list per point
  * \param[in] threads OpenMP threads; same result
  * \param[out] normals one per point, unoriented */
void
estimateNormals (const pcl::PointCloud<pcl::PointXYZ>& points,
                 const std::vector<pcl::Indices>& neighbourhoods, unsigned int threads,
                 pcl::PointCloud<pcl::Normal>& normals);

/** \brief Principal curvatures by cubic surface fitting on each neighbourhood (SDAU step 3,
  * pcl::CubicCurvatureEstimation). O(n k).
  * \param[in] points the cloud
  * \param[in] normals oriented normals, one per point
  * \param[in] neighbourhoods one list per point
  * \param[in] threads OpenMP threads; same result
  * \param[out] curvatures one per point (pc1 >= pc2, the principal direction of pc1) */
void
fitCurvatures (const pcl::PointCloud<pcl::PointXYZ>& points,
               const pcl::PointCloud<pcl::Normal>& normals,
               const std::vector<pcl::Indices>& neighbourhoods, unsigned int threads,
               pcl::PointCloud<pcl::PrincipalCurvatures>& curvatures);

} // namespace detail
} // namespace sdau
} // namespace pcl
