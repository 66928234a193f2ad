/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/segmentation/sdau/noise_estimation.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Denoising by projection on the local surface (moving least squares, Alexa et al.
  * 2003): each point moves onto the quadric (fitLocalQuadric) fitted to the points within
  * radius_factor * sigma of it, weighted by exp (-d^2 / (radius_factor sigma / 2)^2). The
  * radius follows the noise, so the features the noise leaves readable are kept: a
  * neighbourhood averages the noise over about rho pi R^2 points. Where the neighbourhood
  * would hold fewer than min_points (light noise: R below about two spacings), the points are
  * left as they are. All fits use the input positions (one Jacobi sweep), so the result does
  * not depend on the thread count. O(n k log n), k ~ rho pi R^2.
  * \param[in] points the cloud
  * \param[in] noise its noise estimate (estimateSurfaceNoise)
  * \param[in] radius_factor the neighbourhood radius in sigmas (> 0)
  * \param[in] min_points the fewest points a fit may use (>= 10)
  * \param[in] threads OpenMP threads
  * \param[out] projected the moved points, in input order (a copy of points when nothing moves)
  * \return whether the points were moved
  */
bool
projectOnLocalSurface (const pcl::PointCloud<pcl::PointXYZ>& points, const SurfaceNoise& noise,
                       double radius_factor, int min_points, unsigned int threads,
                       pcl::PointCloud<pcl::PointXYZ>& projected);

} // namespace detail
} // namespace sdau
} // namespace pcl
