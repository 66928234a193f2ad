/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

namespace pcl
{
namespace sdau
{

/** \brief The noise of a cloud and the spacing of the surface sample under it, estimated
  * apart (noise makes the nearest-neighbour spacing of a cloud grow, so the one does not
  * tell the other): SDAUSegmentation::getNoiseEstimate (); the estimator is described in
  * sdau/detail/noise_estimation.h. */
struct SurfaceNoise
{
  /// sigma of the points' scatter about the surface, along its normal (cloud units): for
  /// Gaussian noise of sigma per coordinate, that sigma
  double sigma = 0.0;
  /// Mean nearest-neighbour distance the sample would have without noise (cloud units)
  double spacing = 0.0;
  double diagonal = 0.0;  ///< bounding-box diagonal of the points
  int neighbours = 0;     ///< neighbourhood size of the final fits
  double radius = 0.0;    ///< median radius of those neighbourhoods

  /** \brief The noise level: sigma as a fraction of the bounding-box diagonal. */
  double
  level () const
  {
    return diagonal > 0.0 ? sigma / diagonal : 0.0;
  }
};

} // namespace sdau
} // namespace pcl
