/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief A height function h (u, v) = c0 + c1 u + c2 v + c3 u^2 + c4 u v + c5 v^2 over the
  * tangent plane of a neighbourhood (the plane of its weighted principal components). */
struct LocalQuadric
{
  Eigen::Vector3d origin = Eigen::Vector3d::Zero (); ///< the weighted centroid
  Eigen::Vector3d u = Eigen::Vector3d::UnitX (), v = Eigen::Vector3d::UnitY (),
                  normal = Eigen::Vector3d::UnitZ (); ///< tangent frame and (unsigned) normal
  Eigen::Matrix<double, 6, 1> coefficients = Eigen::Matrix<double, 6, 1>::Zero ();
  /// Root mean square of the height residuals, with the six fitted coefficients' degrees of
  /// freedom taken out (sum of w r^2 / sum of w times m / (m - 6), m points)
  double rms = 0.0;
  bool valid = false;

  /** \brief The point of the fitted surface above (or below) p, along the normal. */
  Eigen::Vector3d
  project (const Eigen::Vector3d& p) const;
};

/** \brief Weighted least-squares quadric over a neighbourhood (the local surface of moving
  * least squares, Levin 1998; Alexa et al. 2003): the frame from the weighted covariance,
  * then the height function by weighted least squares. Needs at least 10 points; the
  * result is invalid (valid = false) for fewer or a degenerate system.
  * \param[in] points the cloud
  * \param[in] neighbours the neighbourhood (indices into points)
  * \param[in] weights one weight > 0 per neighbour, or empty for equal weights
  */
LocalQuadric
fitLocalQuadric (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::Indices& neighbours,
                 const std::vector<double>& weights);

} // namespace detail
} // namespace sdau
} // namespace pcl
