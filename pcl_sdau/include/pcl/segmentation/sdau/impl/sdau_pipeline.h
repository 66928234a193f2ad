/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Internal: used by the SDAU class templates, no stability promise (namespace pcl::sdau::detail).
#pragma once

#include <pcl/decomp/progress.h>
#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau/impl/knn_graph.h>
#include <pcl/segmentation/sdau/impl/surface_estimate.h>
#include <pcl/segmentation/sdau/noise_estimation.h>
#include <pcl/segmentation/sdau/timings.h>
#include <pcl/segmentation/sdau_parameters.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief What the pipeline starts from: finite points with their kNN lists. */
struct PipelineInput
{
  /// Finite positions, best in a spatially coherent order: every step walks them in index
  /// order (SDAUSegmentation passes them in Morton order).
  pcl::PointCloud<pcl::PointXYZ> points;
  NeighbourLists neighbours;            ///< kNN lists into points
  pcl::PointCloud<pcl::Normal> normals; ///< one per point, or empty: estimated
  pcl::Indices markers;                 ///< marker points (indices into points); empty: computed
  /// The points in the caller's own order when it renumbered them (empty: index order); the
  /// geodesic sampling scans them in this order.
  std::vector<pcl::index_t> scan_order;
};

/** \brief Everything the pipeline computes; per-point arrays are in the order of points. */
struct PipelineResults
{
  std::vector<int> labels;
  pcl::Indices markers, contour, hull;
  SurfaceEstimate surface;
  pcl::decomp::CsrGraph graph;
  double spacing = 0.0;
  double concavity_threshold = 0.0; ///< the threshold used, after the noise adaptation
  double noise_level = 0.0;         ///< median normal variation k_p (noise estimate)
  /// Heavy noise only (noise_level > noise.heavy_noise_level): thickness of the point layer,
  /// the root of the median smallest kNN covariance eigenvalue (0 otherwise)
  double noise_thickness = 0.0;
  int fit_neighbours = 0;           ///< neighbours per point of the normals and cubic fit
  SurfaceNoise surface_noise;       ///< sigma and noise-free spacing (sdau/noise_estimation.h)
  bool projected = false;           ///< the steps worked on the projected points
  SDAUStageTimings timings;
};

/** \brief The noise step (sdau/detail/noise_step.h), steps 1 (graph) to 8 of SDAU and the merging,
  * on finite points with their kNN lists.
  * \param[in] input the points, their neighbour lists, optional normals and markers
  * \param[in] parameters the settings
  * \param[out] results all results; cleared on failure
  * \param[in,out] progress told of each step (its share of the run: steps after the kNN
  *                search, which comes first); it throws to stop the run
  * \return false (after PCL_ERROR) when the points are degenerate (all coincident)
  */
bool
runPipeline (const PipelineInput& input, const SDAUParameters& parameters,
             PipelineResults& results, pcl::decomp::detail::ProgressReporter& progress);

} // namespace detail
} // namespace sdau
} // namespace pcl
