/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/normal_variation.h>
#include <pcl/segmentation/sdau/impl/thread_count.h>

#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>

#include <algorithm>

namespace pcl
{
namespace sdau
{
namespace detail
{

void
computeNormalVariation (const pcl::PointCloud<pcl::PointXYZ>& points,
                        const std::vector<pcl::Indices>& neighbours,
                        std::vector<float>& variation, std::vector<float>& variance,
                        unsigned int threads)
{
  const std::size_t n = points.size ();
  variation.assign (n, 0.0f);
  variance.assign (n, 0.0f);
  const auto m = static_cast<std::ptrdiff_t> (std::min (n, neighbours.size ()));
  threads = threadCount (threads);
#pragma omp parallel for num_threads (threads) schedule (static)
  for (std::ptrdiff_t i = 0; i < m; ++i)
  {
    if (neighbours[i].size () < 3)
      continue;
    EIGEN_ALIGN16 Eigen::Matrix3f covariance;
    Eigen::Vector4f centroid;
    if (pcl::computeMeanAndCovarianceMatrix (points, neighbours[i], covariance, centroid) < 3)
      continue;
    Eigen::Vector3f eigenvalues;
    pcl::eigen33 (covariance, eigenvalues);
    const float sum = eigenvalues.sum ();
    variation[i] = sum > 0.0f ? std::max (0.0f, eigenvalues (0)) / sum : 0.0f;
  }
#pragma omp parallel for num_threads (threads) schedule (static)
  for (std::ptrdiff_t i = 0; i < m; ++i)
  {
    if (neighbours[i].empty ())
      continue;
    double s = 0.0, s2 = 0.0;
    for (const auto q : neighbours[i])
    {
      s += variation[q];
      s2 += double (variation[q]) * variation[q];
    }
    const double mean = s / neighbours[i].size ();
    variance[i] = static_cast<float> (std::max (0.0, s2 / neighbours[i].size () - mean * mean));
  }
}

} // namespace detail
} // namespace sdau
} // namespace pcl
