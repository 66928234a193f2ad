/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/skeleton_paths.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <unordered_map>

namespace pcl
{
namespace sdau
{
namespace detail
{

Skeleton
buildInitialSkeleton (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::DijkstraSearch& from_core, const pcl::Indices& markers,
                      const std::vector<int>& labels)
{
  Skeleton skeleton;
  const auto& settled = from_core.settled ();
  if (settled.empty () || points.size () != from_core.graph ().numNodes ())
    return skeleton;
  const pcl::index_t core = settled.front ();
  auto label = [&] (pcl::index_t v) { return labels.empty () ? 0 : labels[v]; };
  std::unordered_map<pcl::index_t, int> node_of;
  node_of[core] = skeleton.addNode (points[core].getVector3fMap (), -1, core, label (core),
                                    Skeleton::CORE);
  std::vector<char> is_marker (points.size (), 0);
  for (const auto m : markers)
    if (m >= 0 && static_cast<std::size_t> (m) < points.size ())
      is_marker[m] = 1;

  for (const auto m : markers)
  {
    if (m < 0 || static_cast<std::size_t> (m) >= points.size () || !from_core.isSettled (m))
    {
      PCL_WARN ("[pcl::sdau::detail::buildInitialSkeleton] marker %d is not connected to the core "
                "point; it gets no branch\n",
                static_cast<int> (m));
      continue;
    }
    const auto found = node_of.find (m);
    if (found != node_of.end () && skeleton.kinds[found->second] == Skeleton::MARKER)
    {
      bool has_branch = false;
      for (const auto& b : skeleton.branches)
        has_branch = has_branch || b.front () == found->second;
      if (has_branch)
        continue;
    }
    // pathTo gives O first, so every parent exists before its child is added.
    const std::vector<pcl::index_t> path = from_core.pathTo (m);
    int previous = -1;
    for (const auto v : path)
    {
      auto it = node_of.find (v);
      if (it == node_of.end ())
        it = node_of
                 .emplace (v, skeleton.addNode (points[v].getVector3fMap (), previous, v, label (v),
                                                is_marker[v] ? Skeleton::MARKER : Skeleton::PATH))
                 .first;
      previous = it->second;
    }
    std::vector<int> branch;
    for (int v = previous; v >= 0; v = skeleton.parent[v])
      branch.push_back (v);
    skeleton.branches.push_back (std::move (branch));
  }
  return skeleton;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
