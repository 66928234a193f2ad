/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Internal: used by the SDAU class templates, no stability promise (namespace pcl::sdau::detail).
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau_skeleton_parameters.h>
#include <pcl/segmentation/sdau/reeb_loops.h>
#include <pcl/segmentation/sdau/semantic_graph.h>
#include <pcl/segmentation/sdau/skeleton.h>
#include <pcl/segmentation/sdau/timings.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Everything the skeleton pipeline computes, indexed by point (graph node). */
struct SkeletonResults
{
  pcl::PointCloud<pcl::Normal> normals;
  std::vector<double> centrality;
  pcl::Indices centrality_sources;
  pcl::index_t core_point = -1;
  pcl::Indices markers;
  std::vector<double> core_distance;
  Skeleton initial, contracted, smoothed, simplified;
  std::vector<ReebLoop> loops;
  SemanticGraph graph;
  SDAUSkeletonTimings timings;
  /** The same stages in processor time (std::clock): on a shared machine the wall time also
    * counts the time other processes hold the cores. */
  SDAUSkeletonTimings cpu_timings;
};

/** \brief What the skeleton pipeline starts from (beside the graph). */
struct SkeletonInput
{
  /// Finite positions, one per graph node (shared with the contraction's k-d tree).
  pcl::PointCloud<pcl::PointXYZ>::ConstPtr points;
  std::vector<int> labels;              ///< one part label per point (< 0: unlabelled)
  double spacing = 0.0;                 ///< the mean point spacing (> 0)
  pcl::PointCloud<pcl::Normal> normals; ///< outward normals, one per point; empty: estimated
  pcl::Indices markers;                 ///< critical markers; empty: geodesic extremities
};

/** \brief Steps 1 to 7 on finite points with their kNN graph.
  * \param[in] input the points, labels, spacing and optional normals and markers
  * \param[in] graph the kNN graph over the points (arc weight = length)
  * \param[in] parameters the settings
  * \param[out] results all results; cleared on failure
  * \return false (after PCL_ERROR) on invalid input
  */
bool
runSkeletonPipeline (const SkeletonInput& input, const pcl::decomp::CsrGraph& graph,
                     const SDAUSkeletonParameters& parameters, SkeletonResults& results);

} // namespace detail
} // namespace sdau
} // namespace pcl
