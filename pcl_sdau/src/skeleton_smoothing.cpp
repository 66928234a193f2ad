/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/skeleton_smoothing.h>

#include <algorithm>
#include <cmath>

namespace pcl
{
namespace sdau
{
namespace detail
{
namespace
{
double
turningAngle (const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c)
{
  const Eigen::Vector3d u = (b - a).cast<double> (), v = (c - b).cast<double> ();
  const double nu = u.norm (), nv = v.norm ();
  if (nu == 0.0 || nv == 0.0)
    return 0.0;
  return std::acos (std::clamp (u.dot (v) / (nu * nv), -1.0, 1.0));
}
} // namespace

int
smoothSkeleton (double max_angle, int max_passes, Skeleton& skeleton)
{
  const auto children = skeleton.children ();
  // Parents come before children, so node order is an order from O outwards.
  int moving_passes = 0;
  for (int pass = 0; pass < max_passes; ++pass)
  {
    bool moved = false;
    for (std::size_t v = 0; v < skeleton.size (); ++v)
    {
      const int u = skeleton.parent[v];
      if (u < 0 || children[v].size () != 1 || skeleton.kinds[v] == Skeleton::MARKER)
        continue;
      const int w = children[v].front ();
      if (turningAngle (skeleton.points[u], skeleton.points[v], skeleton.points[w]) > max_angle)
      {
        skeleton.points[v] = 0.5f * (skeleton.points[u] + skeleton.points[w]);
        moved = true;
      }
    }
    if (!moved)
      break;
    ++moving_passes;
  }
  return moving_passes;
}

double
maxTurningAngle (const Skeleton& skeleton)
{
  const auto children = skeleton.children ();
  double worst = 0.0;
  for (std::size_t v = 0; v < skeleton.size (); ++v)
    if (skeleton.parent[v] >= 0 && children[v].size () == 1)
      worst = std::max (worst, turningAngle (skeleton.points[skeleton.parent[v]], skeleton.points[v],
                                             skeleton.points[children[v].front ()]));
  return worst;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
