/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Normal variation (SDAU step 4).
  *
  * k_p = lambda0 / (lambda0 + lambda1 + lambda2), lambda0 the smallest eigenvalue of the
  * covariance of p's neighbourhood (0 on a plane, at most 1/3), and V_kp the population
  * variance (divided by the count) of the neighbours' k_p. The neighbourhood is p's list as
  * given: p counts only when the list holds it. Sharp edges and creases have a high k_p.
  * \param[in] points the point positions
  * \param[in] neighbours one neighbour list per point (into points)
  * \param[out] variation k_p, one value per point (0 for fewer than 3 neighbours)
  * \param[out] variance V_kp, one value per point
  * \param[in] threads threads for the per-point work (0 = automatic); same result
  */
void
computeNormalVariation (const pcl::PointCloud<pcl::PointXYZ>& points,
                        const std::vector<pcl::Indices>& neighbours,
                        std::vector<float>& variation, std::vector<float>& variance,
                        unsigned int threads = 1);

} // namespace detail
} // namespace sdau
} // namespace pcl
