/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/surface_projection.h>
#include <pcl/segmentation/sdau/detail/local_surface_fit.h>
#include <pcl/segmentation/sdau/impl/thread_count.h>

#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>

namespace pcl
{
namespace sdau
{
namespace detail
{

bool
projectOnLocalSurface (const pcl::PointCloud<pcl::PointXYZ>& points, const SurfaceNoise& noise,
                       double radius_factor, int min_points, unsigned int threads,
                       pcl::PointCloud<pcl::PointXYZ>& projected)
{
  projected = points;
  const std::size_t n = points.size ();
  const double radius = radius_factor * noise.sigma;
  if (n < 11 || !(radius > 0.0) || !(noise.spacing > 0.0) || min_points < 10)
    return false;
  // Points of the noisy layer within the radius: rho pi (R^2 - 2 sigma^2), rho = 1 / (2 s)^2.
  const double expected = M_PI * (radius * radius - 2.0 * noise.sigma * noise.sigma) /
                          (4.0 * noise.spacing * noise.spacing);
  if (!(expected >= min_points))
    return false;
  const int k = static_cast<int> (std::min<double> (static_cast<double> (n - 1), std::ceil (2.0 * expected)));
  pcl::PointCloud<pcl::PointXYZ>::Ptr shared (new pcl::PointCloud<pcl::PointXYZ> (points));
  pcl::search::KdTree<pcl::PointXYZ> tree (false);
  tree.setInputCloud (shared);
  const double bandwidth2 = 0.25 * radius * radius;
  threads = threadCount (threads);
#pragma omp parallel num_threads (threads)
  {
    pcl::Indices nb, within;
    std::vector<float> d2;
    std::vector<double> weights;
#pragma omp for schedule (static)
    for (std::ptrdiff_t t = 0; t < static_cast<std::ptrdiff_t> (n); ++t)
    {
      tree.nearestKSearch ((*shared)[t], k, nb, d2);
      within.clear ();
      weights.clear ();
      for (std::size_t j = 0; j < nb.size (); ++j)
        if (d2[j] <= radius * radius)
        {
          within.push_back (nb[j]);
          weights.push_back (std::exp (-static_cast<double> (d2[j]) / bandwidth2));
        }
      if (static_cast<int> (within.size ()) < min_points)
        continue;
      const LocalQuadric q = fitLocalQuadric (points, within, weights);
      if (!q.valid)
        continue;
      const Eigen::Vector3d p = q.project (points[t].getVector3fMap ().cast<double> ());
      projected[t].x = static_cast<float> (p.x ());
      projected[t].y = static_cast<float> (p.y ());
      projected[t].z = static_cast<float> (p.z ());
    }
  }
  return true;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
