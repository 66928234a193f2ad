/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief A projection plane: origin and an orthonormal frame (u, v in the plane). */
struct ProjectionPlane
{
  Eigen::Vector3f origin = Eigen::Vector3f::Zero ();
  Eigen::Vector3f axis_u = Eigen::Vector3f::UnitX ();
  Eigen::Vector3f axis_v = Eigen::Vector3f::UnitY ();
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ ();
};

/** \brief Principal planes of a cloud through its centroid.
  * \param[in] points the cloud
  * \param[in] view 0: the representative plane (spanned by the two largest principal axes,
  *            the paper's choice); 1 and 2: the other two principal planes, which show what
  *            view 0 hides
  */
ProjectionPlane
principalPlane (const pcl::PointCloud<pcl::PointXYZ>& points, int view = 0);

/** \brief Project onto a plane: point i becomes (u, v, 0) in the plane's frame. */
void
projectToPlane (const pcl::PointCloud<pcl::PointXYZ>& points, const ProjectionPlane& plane,
                pcl::PointCloud<pcl::PointXYZ>& projected);

/** \brief Contour points of a planar point set (SDAU step 5).
  *
  * A point p is on the contour when, for some neighbour q with |pq| <= 2r, one of the two
  * circles of radius r through p and q holds no other point (an alpha-shape test with
  * alpha = r). With eps = 1e-4 r, a point counts as inside a circle when it is closer than
  * r - eps to its centre, and points within eps of p are ignored. A uniform grid of cell 2r
  * finds the candidates; interior points are told apart in O(m) by the angular cover of the
  * excluded circle centres, the rest by the full O(m^2) test, m the points within 2r.
  * \param[in] projected planar points (z ignored)
  * \param[in] radius the circle radius r (> 0), typically a few point spacings
  * \param[in] threads threads for the per-point test (0 = automatic); same result
  * \return indices of the contour points, increasing
  */
pcl::Indices
findContourPoints (const pcl::PointCloud<pcl::PointXYZ>& projected, float radius,
                   unsigned int threads = 1);

} // namespace detail
} // namespace sdau
} // namespace pcl
