/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/convex_hull.h>

#include <pcl/common/centroid.h>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{
namespace
{
// The hull's vertices (indices of the input coordinates) in Qhull's order, with the options
// pcl::ConvexHull passes ("qhull ": default merging of facets that are not clearly convex).
// coordinates: dimension values per point, allocated with malloc; Qhull frees them.
pcl::Indices
qhullVertices (coordT* coordinates, int dimension, int n)
{
  qhT qh_qh;
  qhT* qh = &qh_qh;
  QHULL_LIB_CHECK
  qh_zero (qh, stderr);
  char flags[] = "qhull ";
  const int exit_code = qh_new_qhull (qh, dimension, n, coordinates, True, flags, nullptr, stderr);
  pcl::Indices ids;
  if (exit_code == 0)
  {
    if (dimension == 3)
      qh_triangulate (qh);
    vertexT* vertex;
    FORALLvertices
      ids.push_back (static_cast<pcl::index_t> (qh_pointid (qh, vertex->point)));
  }
  qh_freeqhull (qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort (qh, &curlong, &totlong);
  return ids;
}

coordT*
coordinates (const pcl::PointCloud<pcl::PointXYZ>& points, int dimension)
{
  auto* c = static_cast<coordT*> (std::calloc (points.size () * dimension, sizeof (coordT)));
  for (std::size_t i = 0; i < points.size (); ++i)
    for (int d = 0; d < dimension; ++d)
      c[dimension * i + d] = static_cast<coordT> (points[i].data[d]);
  return c;
}
} // namespace

pcl::Indices
convexHullVertices3D (const pcl::PointCloud<pcl::PointXYZ>& points)
{
  const int n = static_cast<int> (points.size ());
  return qhullVertices (coordinates (points, 3), 3, n);
}

pcl::Indices
convexHullRing2D (const pcl::PointCloud<pcl::PointXYZ>& points)
{
  const int n = static_cast<int> (points.size ());
  const pcl::Indices ids = qhullVertices (coordinates (points, 2), 2, n);
  if (ids.empty ())
    return ids;
  pcl::PointCloud<pcl::PointXYZ> corners;
  for (const auto i : ids)
    corners.push_back (points[i]);
  Eigen::Vector4f centre;
  pcl::compute3DCentroid (corners, centre);
  std::vector<std::pair<pcl::index_t, Eigen::Vector2f>> ring;
  for (std::size_t k = 0; k < ids.size (); ++k)
    ring.emplace_back (ids[k], Eigen::Vector2f (corners[k].x - centre[0], corners[k].y - centre[1]));
  // Decreasing angle in float, as pcl::ConvexHull orders its 2D polygon.
  std::sort (ring.begin (), ring.end (), [] (const auto& a, const auto& b) {
    return std::atan2 (a.second[1], a.second[0]) + M_PI > std::atan2 (b.second[1], b.second[0]) + M_PI;
  });
  pcl::Indices order;
  for (const auto& r : ring)
    order.push_back (r.first);
  return order;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
