/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/segmentation/sdau/noise_estimation.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Estimate the noise sigma and the noise-free spacing of a cloud sampled on a surface.
  *
  * On a sample of at most max_samples points (every n / max_samples-th, so the result does
  * not depend on the thread count), a local quadric (fitLocalQuadric) over the k nearest
  * neighbours gives the scatter about the surface: sigma is a lower quantile of the fits'
  * residual RMS (fits across creases or both sides of a thin part read high), scaled by the
  * same quantile of that RMS under pure noise (chi distribution, Wilson-Hilferty) and
  * corrected for the slice of the noise layer a neighbourhood of radius R holds (the
  * residual of a noisy plane reads sigma (1 - 1.6 (sigma / R)^2)). A neighbourhood must reach
  * `reach` sigmas: starting at k = 24, k grows by (reach sigma / radius)^2 until the radius
  * reaches reach * sigma (at most 4 rounds, k at most 512). The spacing comes from the
  * density at that scale: a disk of radius R on a surface of density rho holds
  * rho pi (R^2 - 2 sigma^2) points of the noisy layer (the query point and its neighbours
  * scatter by sigma each), and a uniform sample of density rho has a mean nearest-neighbour
  * distance 1 / (2 sqrt (rho)) (the median over the samples). The curvature of the surface
  * over the neighbourhood is absorbed by the quadric.
  * O(max_samples k log n) after an O(n log n) tree.
  * \param[in] points the cloud (finite points)
  * \param[in] reach neighbourhood radius in sigmas (> 1)
  * \param[in] lower_quantile the quantile of the fits' residuals taken, in (0, 0.5]
  * \param[in] max_samples points fitted (>= 1)
  * \param[in] threads OpenMP threads
  * \return the estimate (all zero for fewer than 25 points)
  */
SurfaceNoise
estimateSurfaceNoise (const pcl::PointCloud<pcl::PointXYZ>& points, double reach = 4.0,
               double lower_quantile = 0.25, std::size_t max_samples = 4000,
               unsigned int threads = 1);

} // namespace detail
} // namespace sdau
} // namespace pcl
