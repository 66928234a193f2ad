/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/noise_step.h>
#include <pcl/segmentation/sdau/detail/noise_estimation.h>
#include <pcl/segmentation/sdau/detail/surface_projection.h>

#include <pcl/search/kdtree.h>

namespace pcl
{
namespace sdau
{
namespace detail
{

void
runNoiseStep (const PipelineInput& in, const SDAUParameters::Noise& parameters,
              unsigned int threads, NoiseStepResult& result)
{
  result = NoiseStepResult ();
  result.estimate = estimateSurfaceNoise (in.points, parameters.estimate_reach,
                                          parameters.estimate_quantile, 4000, threads);
  PipelineInput& moved = result.input;
  if (!(parameters.projection_radius > 0.0) ||
      !projectOnLocalSurface (in.points, result.estimate, parameters.projection_radius,
                              parameters.projection_min_points, threads, moved.points))
  {
    moved = PipelineInput ();
    return;
  }
  result.projected = true;
  moved.normals = in.normals;
  moved.markers = in.markers;
  moved.scan_order = in.scan_order;
  const std::size_t n = in.points.size ();
  pcl::PointCloud<pcl::PointXYZ>::Ptr shared (new pcl::PointCloud<pcl::PointXYZ> (moved.points));
  pcl::search::KdTree<pcl::PointXYZ> tree (true);
  tree.setInputCloud (shared);
  moved.neighbours.indices.resize (n);
  moved.neighbours.sqr_distances.resize (n);
#pragma omp parallel for num_threads (threads) schedule (static)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t> (n); ++i)
  {
    const int k = static_cast<int> (in.neighbours.indices[i].size ());
    if (k > 0)
      tree.nearestKSearch ((*shared)[i], k, moved.neighbours.indices[i],
                           moved.neighbours.sqr_distances[i]);
  }
}

} // namespace detail
} // namespace sdau
} // namespace pcl
