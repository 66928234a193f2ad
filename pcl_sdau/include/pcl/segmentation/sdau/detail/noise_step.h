/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/segmentation/sdau/noise_estimation.h>
#include <pcl/segmentation/sdau/impl/sdau_pipeline.h>
#include <pcl/segmentation/sdau_parameters.h>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief What the noise step hands to the rest of the pipeline. */
struct NoiseStepResult
{
  SurfaceNoise estimate;  ///< sigma and the noise-free spacing
  bool projected = false; ///< the points moved: `input` replaces the caller's
  /// When projected: the moved points with their own kNN lists (each as long as the caller's
  /// list of the same point) and the caller's normals, markers and scan order
  PipelineInput input;

  /** \brief The input the later steps work on. */
  const PipelineInput&
  work (const PipelineInput& caller) const { return projected ? input : caller; }
};

/** \brief The first step of SDAU: the noise estimate (estimateSurfaceNoise, parameters
  * estimate_reach and estimate_quantile) and, when parameters.projection_radius > 0, the
  * projection of the points on their local surface (projectOnLocalSurface) with new kNN lists
  * of the moved points. O(n k log n).
  * \param[in] in the caller's points and kNN lists (their lengths are kept)
  * \param[in] parameters the noise group
  * \param[in] threads OpenMP threads (>= 1)
  * \param[out] result the estimate, and the moved input when projected
  */
void
runNoiseStep (const PipelineInput& in, const SDAUParameters::Noise& parameters,
              unsigned int threads, NoiseStepResult& result);

} // namespace detail
} // namespace sdau
} // namespace pcl
