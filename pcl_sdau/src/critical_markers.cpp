/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/critical_markers.h>
#include <pcl/segmentation/sdau/detail/convex_hull.h>

#include <pcl/decomp/union_find.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace pcl
{
namespace sdau
{
namespace detail
{
namespace
{
float
segmentDistance (const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b)
{
  const Eigen::Vector2f ab = b - a;
  const float len2 = ab.squaredNorm ();
  const float t = len2 > 0.0f ? std::clamp ((p - a).dot (ab) / len2, 0.0f, 1.0f) : 0.0f;
  return (a + t * ab - p).norm ();
}

// Qhull fails on collinear input; reject it here with a clear answer instead.
bool
isDegenerate (const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  if (cloud.size () < 3)
    return true;
  Eigen::Vector2f lo (cloud[0].x, cloud[0].y), hi = lo;
  for (const auto& p : cloud)
  {
    lo = lo.cwiseMin (Eigen::Vector2f (p.x, p.y));
    hi = hi.cwiseMax (Eigen::Vector2f (p.x, p.y));
  }
  const float scale = (hi - lo).norm ();
  if (!(scale > 0.0f))
    return true;
  const Eigen::Vector2f a (cloud[0].x, cloud[0].y);
  std::size_t far = 0;
  float best = 0.0f;
  for (std::size_t i = 0; i < cloud.size (); ++i)
  {
    const float d = (Eigen::Vector2f (cloud[i].x, cloud[i].y) - a).norm ();
    if (d > best)
    {
      best = d;
      far = i;
    }
  }
  const Eigen::Vector2f dir = (Eigen::Vector2f (cloud[far].x, cloud[far].y) - a).normalized ();
  for (const auto& p : cloud)
  {
    const Eigen::Vector2f d = Eigen::Vector2f (p.x, p.y) - a;
    if (std::abs (d.x () * dir.y () - d.y () * dir.x ()) > 1e-4f * scale)
      return false;
  }
  return true;
}
} // namespace

pcl::Indices
findHullPoints (const pcl::PointCloud<pcl::PointXYZ>& projected, const pcl::Indices& contour,
                float tolerance)
{
  pcl::Indices result;
  pcl::PointCloud<pcl::PointXYZ> subset;
  subset.reserve (contour.size ());
  for (const auto i : contour)
  {
    pcl::PointXYZ p = projected[i];
    p.z = 0.0f;
    subset.push_back (p);
  }
  if (isDegenerate (subset))
    return result;
  const pcl::Indices corners = convexHullRing2D (subset);
  if (corners.size () < 3)
    return result;
  std::vector<Eigen::Vector2f> ring;
  for (const auto v : corners)
    ring.emplace_back (subset[v].x, subset[v].y);
  for (std::size_t k = 0; k < contour.size (); ++k)
  {
    const Eigen::Vector2f p (subset[k].x, subset[k].y);
    float best = std::numeric_limits<float>::max ();
    for (std::size_t e = 0; e < ring.size () && best > tolerance; ++e)
      best = std::min (best, segmentDistance (p, ring[e], ring[(e + 1) % ring.size ()]));
    if (best <= tolerance)
      result.push_back (contour[k]);
  }
  std::sort (result.begin (), result.end ());
  return result;
}

std::vector<pcl::Indices>
clusterByDistance (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::Indices& candidates,
                   float threshold, std::size_t min_size)
{
  std::vector<pcl::Indices> clusters;
  const std::size_t h = candidates.size ();
  if (h == 0 || !(threshold > 0.0f))
    return clusters;
  std::vector<std::size_t> by_x (h);
  for (std::size_t i = 0; i < h; ++i)
    by_x[i] = i;
  std::sort (by_x.begin (), by_x.end (), [&] (std::size_t a, std::size_t b) {
    const float xa = points[candidates[a]].x, xb = points[candidates[b]].x;
    return xa != xb ? xa < xb : candidates[a] < candidates[b];
  });
  pcl::decomp::UnionFind sets (h);
  const float t2 = threshold * threshold;
  for (std::size_t a = 0; a < h; ++a)
  {
    const Eigen::Vector3f pa = points[candidates[by_x[a]]].getVector3fMap ();
    for (std::size_t b = a + 1; b < h; ++b)
    {
      const Eigen::Vector3f pb = points[candidates[by_x[b]]].getVector3fMap ();
      if (pb.x () - pa.x () > threshold)
        break;
      if ((pb - pa).squaredNorm () < t2)
        sets.unite (static_cast<pcl::index_t> (by_x[a]), static_cast<pcl::index_t> (by_x[b]));
    }
  }
  std::map<pcl::index_t, pcl::Indices> groups;
  for (std::size_t i = 0; i < h; ++i)
    groups[sets.find (static_cast<pcl::index_t> (i))].push_back (candidates[i]);
  for (auto& g : groups)
    if (g.second.size () >= min_size)
    {
      std::sort (g.second.begin (), g.second.end ());
      clusters.push_back (std::move (g.second));
    }
  std::sort (clusters.begin (), clusters.end (),
             [] (const pcl::Indices& a, const pcl::Indices& b) { return a[0] < b[0]; });
  return clusters;
}

pcl::Indices
clusterRepresentatives (const pcl::PointCloud<pcl::PointXYZ>& points,
                        const std::vector<pcl::Indices>& clusters, const Eigen::Vector3f& centre)
{
  pcl::Indices markers;
  for (const auto& c : clusters)
  {
    pcl::index_t best = -1;
    float best_d = -1.0f;
    for (const auto i : c)
    {
      const float d = (points[i].getVector3fMap () - centre).squaredNorm ();
      if (d > best_d || (d == best_d && i < best))
      {
        best_d = d;
        best = i;
      }
    }
    if (best >= 0)
      markers.push_back (best);
  }
  return markers;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
