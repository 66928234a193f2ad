/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/surface_fits.h>

#include <pcl/features/cubic_curvature_estimation.h>
#include <pcl/features/normal_3d.h>

#include <limits>

namespace pcl
{
namespace sdau
{
namespace detail
{

void
estimateNormals (const pcl::PointCloud<pcl::PointXYZ>& points,
                 const std::vector<pcl::Indices>& neighbourhoods, unsigned int threads,
                 pcl::PointCloud<pcl::Normal>& normals)
{
  const std::size_t n = points.size ();
  normals.resize (n);
#pragma omp parallel for num_threads (threads) schedule (static)
  for (std::ptrdiff_t t = 0; t < static_cast<std::ptrdiff_t> (n); ++t)
  {
    const auto i = static_cast<pcl::index_t> (t);
    pcl::Normal& nrm = normals[i];
    EIGEN_ALIGN16 Eigen::Matrix3f covariance;
    Eigen::Vector4f centroid;
    if (neighbourhoods[i].size () < 3 ||
        pcl::computeMeanAndCovarianceMatrix (points, neighbourhoods[i], covariance, centroid) == 0)
    {
      nrm.normal_x = nrm.normal_y = nrm.normal_z = nrm.curvature =
          std::numeric_limits<float>::quiet_NaN ();
      continue;
    }
    pcl::solvePlaneParameters (covariance, nrm.normal_x, nrm.normal_y, nrm.normal_z,
                               nrm.curvature);
  }
}

void
fitCurvatures (const pcl::PointCloud<pcl::PointXYZ>& points,
               const pcl::PointCloud<pcl::Normal>& normals,
               const std::vector<pcl::Indices>& neighbourhoods, unsigned int threads,
               pcl::PointCloud<pcl::PrincipalCurvatures>& curvatures)
{
  const std::size_t n = points.size ();
  pcl::CubicCurvatureEstimation<pcl::PointXYZ, pcl::Normal> cubic;
  curvatures.resize (n);
#pragma omp parallel for num_threads (threads) schedule (static)
  for (std::ptrdiff_t t = 0; t < static_cast<std::ptrdiff_t> (n); ++t)
  {
    const auto i = static_cast<pcl::index_t> (t);
    float k1, k2;
    Eigen::Vector3f dir;
    cubic.computePointCurvatures (points[i].getVector3fMap (), normals[i].getNormalVector3fMap (),
                                  points, normals, neighbourhoods[i], k1, k2, dir);
    pcl::PrincipalCurvatures& c = curvatures[i];
    c.principal_curvature_x = dir.x ();
    c.principal_curvature_y = dir.y ();
    c.principal_curvature_z = dir.z ();
    c.pc1 = k1;
    c.pc2 = k2;
  }
}

} // namespace detail
} // namespace sdau
} // namespace pcl
