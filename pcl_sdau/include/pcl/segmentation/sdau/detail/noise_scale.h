/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/segmentation/sdau/noise_estimation.h>

#include <cstddef>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief The scale of SDAU's local fits under noise, and the curvature noise left at it.
  *
  * The cubic fit (pcl::CubicCurvatureEstimation) on m neighbours of a surface with noise
  * sigma gives a curvature noise whose lower 2 % quantile of k2, in units of 1 / s (s the
  * noise-free spacing), is about gain * (sigma / s) * (17 / m)^1.5: the fit over a radius
  * r ~ sqrt (m) averages the heights of m points and divides them by r^2 (gain = 0.18, the
  * median over noisy planes with sigma / s from 0.14 to 2.1 and m from 17 to 136, range
  * 0.12 to 0.23: bench/noise_benchmark/bench_curvature_noise). The fits grow until that floor falls to the concavity threshold, up
  * to a limit, and the threshold rises above the floor that is left. */
struct NoiseScale
{
  int fit_neighbours = 0;     ///< neighbours per fit (normals and cubic fit)
  double curvature_floor = 0; ///< the fits' curvature noise, in units of 1 / s
  double spacing = 0;         ///< s, the noise-free spacing of the estimate (cloud units)
};

/** \brief Fit size and curvature noise floor for a noise estimate.
  * \param[in] noise the estimate (sigma and noise-free spacing)
  * \param[in] neighbours the kNN list size of the graph (k + 1): the smallest fit
  * \param[in] threshold the concavity threshold (units of 1 / s) the floor is brought to
  * \param[in] gain the curvature noise gain (0.18)
  * \param[in] growth_limit the fits hold at most growth_limit * neighbours points (>= 1)
  * \param[in] points the cloud's size (a fit holds at most all of it)
  */
NoiseScale
noiseScale (const SurfaceNoise& noise, int neighbours, double threshold, double gain,
            double growth_limit, std::size_t points);

} // namespace detail
} // namespace sdau
} // namespace pcl
