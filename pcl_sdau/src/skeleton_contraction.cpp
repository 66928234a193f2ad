/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/skeleton_contraction.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl
{
namespace sdau
{
namespace detail
{

Eigen::Vector3d
repulsiveForce (const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::Vector3f& x,
                const pcl::Indices& neighbours)
{
  const Eigen::Vector3d xd = x.cast<double> ();
  double nearest = std::numeric_limits<double>::infinity ();
  for (const auto q : neighbours)
    nearest = std::min (nearest, (xd - points[q].getVector3fMap ().cast<double> ()).squaredNorm ());
  const double skip = 1e-12 * (std::isfinite (nearest) ? nearest : 0.0);
  Eigen::Vector3d force = Eigen::Vector3d::Zero ();
  for (const auto q : neighbours)
  {
    const Eigen::Vector3d d = xd - points[q].getVector3fMap ().cast<double> ();
    const double d2 = d.squaredNorm ();
    if (d2 > skip && d2 > 0.0)
      force += d / d2;
  }
  return force;
}

bool
contractSkeleton (const pcl::PointCloud<pcl::PointXYZ>& points,
                  const pcl::PointCloud<pcl::Normal>& normals, const NeighbourQuery& query,
                  const ContractionParameters& par, Skeleton& skeleton)
{
  if (!(par.step > 0.0) || !(par.push >= 0.0) || par.neighbours < 3 || par.max_iterations < 1 ||
      !query)
  {
    PCL_ERROR ("[pcl::sdau::detail::contractSkeleton] step must be > 0, push >= 0, neighbours >= 3, "
               "iterations >= 1 and a search given\n");
    return false;
  }
  if (!normals.empty () && normals.size () != points.size ())
  {
    PCL_ERROR ("[pcl::sdau::detail::contractSkeleton] %zu normals for %zu points\n", normals.size (),
               points.size ());
    return false;
  }
  const int k = std::min<int> (par.neighbours, static_cast<int> (points.size ()));
  pcl::Indices nn;
  std::vector<float> d2;
  // x is outside when it lies beyond the tangent plane of its nearest point (outward
  // normals); outside, |W_F| only falls, so nothing else would stop the walk.
  const auto outside = [&] (const Eigen::Vector3f& x) {
    if (normals.empty () || nn.empty ())
      return false;
    const auto nearest = std::min_element (d2.begin (), d2.end ()) - d2.begin ();
    const pcl::index_t q = nn[nearest];
    const Eigen::Vector3f nq = normals[q].getNormalVector3fMap ();
    return nq.allFinite () && (points[q].getVector3fMap () - x).dot (nq) < 0.0f;
  };
  for (std::size_t i = 0; i < skeleton.size (); ++i)
  {
    const pcl::index_t s = skeleton.source[i];
    if (s < 0 || static_cast<std::size_t> (s) >= points.size ())
      continue;
    Eigen::Vector3f x = points[s].getVector3fMap ();
    if (!normals.empty ())
    {
      const Eigen::Vector3f n = normals[s].getNormalVector3fMap ();
      if (n.allFinite () && n.norm () > 0.0f)
        x -= static_cast<float> (par.push) * n.normalized ();
    }
    query (x, k, nn, d2);
    Eigen::Vector3d force = repulsiveForce (points, x, nn);
    double magnitude = force.norm ();
    // |W_F| is noisy near a randomly sampled surface, so a rise counts only once it has
    // fallen to half its peak, near the balance; a reversal of W_F means the medial axis was
    // crossed. Either way the step is halved and retried (a line search for the balance)
    // until it is e. Steps start at half the distance to the nearest point, which cannot
    // leave the shape, so thick parts need few iterations.
    double peak = magnitude;
    double step = std::max (par.step, 0.5 * std::sqrt (static_cast<double> (d2.empty () ? 0.0f : d2.front ())));
    for (int it = 0; it < par.max_iterations && magnitude > 0.0; ++it)
    {
      const Eigen::Vector3f next = x + static_cast<float> (step) * (force / magnitude).cast<float> ();
      query (next, k, nn, d2);
      const Eigen::Vector3d next_force = repulsiveForce (points, next, nn);
      const double next_magnitude = next_force.norm ();
      if (next_force.dot (force) < 0.0 || (magnitude < 0.5 * peak && !(next_magnitude < magnitude)) ||
          outside (next))
      {
        if (step <= par.step)
          break;
        step = std::max (par.step, 0.5 * step);
        continue;
      }
      x = next;
      force = next_force;
      magnitude = next_magnitude;
      peak = std::max (peak, magnitude);
      if (!d2.empty ())
        step = std::max (std::min (step * 2.0, 0.5 * std::sqrt (static_cast<double> (d2.front ()))), par.step);
    }
    skeleton.points[i] = x;
  }
  return true;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
