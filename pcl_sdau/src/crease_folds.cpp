/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/crease_folds.h>

#include <cmath>

namespace pcl
{
namespace sdau
{
namespace detail
{

std::vector<char>
findConcaveFolds (const pcl::PointCloud<pcl::PointXYZ>& points,
                  const pcl::PointCloud<pcl::Normal>& normals, const pcl::decomp::CsrGraph& graph,
                  double min_angle)
{
  const std::size_t n = graph.numNodes ();
  std::vector<char> fold (n, 0);
  if (points.size () < n || normals.size () < n || !(min_angle > 0.0 && min_angle < 180.0))
    return fold;
  const float max_cos = static_cast<float> (std::cos (min_angle * M_PI / 180.0));
  for (std::size_t u = 0; u < n; ++u)
  {
    const Eigen::Vector3f nu = normals[u].getNormalVector3fMap ();
    for (pcl::index_t a = graph.begin (u); a < graph.end (u); ++a)
    {
      const pcl::index_t v = graph.target (a);
      if (static_cast<std::size_t> (v) <= u)
        continue; // each arc once; both ends are marked
      const Eigen::Vector3f nv = normals[v].getNormalVector3fMap ();
      const Eigen::Vector3f d = points[v].getVector3fMap () - points[u].getVector3fMap ();
      // Comparisons with NaN are false: unknown normals mark nothing.
      if (nu.dot (nv) < max_cos && d.dot (nu) > 0.0f && d.dot (nv) < 0.0f)
        fold[u] = fold[v] = 1;
    }
  }
  return fold;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
