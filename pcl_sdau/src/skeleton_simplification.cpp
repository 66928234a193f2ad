/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/skeleton_simplification.h>

#include <algorithm>

namespace pcl
{
namespace sdau
{
namespace detail
{

Skeleton
simplifySkeleton (const Skeleton& in, int min_run, std::vector<int>* cleaned_labels)
{
  Skeleton out;
  const std::size_t n = in.size ();
  if (cleaned_labels)
    cleaned_labels->clear ();
  if (n == 0 || in.root () < 0)
    return out;
  const auto children = in.children ();
  min_run = std::max (1, min_run);

  // Length of the run of a node's label towards the markers (the longest such chain).
  std::vector<int> down_run (n, 1);
  for (std::size_t i = n; i-- > 0;)
    for (const int c : children[i])
      if (in.labels[c] == in.labels[i])
        down_run[i] = std::max (down_run[i], down_run[c] + 1);

  std::vector<int> clean (n, -1), anchor (n, -1);
  for (std::size_t v = 0; v < n; ++v)
  {
    const int u = in.parent[v];
    const bool keep = u < 0 || in.kinds[v] == Skeleton::MARKER || children[v].empty ();
    if (u < 0)
    {
      clean[v] = in.labels[v];
      anchor[v] = out.addNode (in.points[v], -1, in.source[v], clean[v], Skeleton::CORE);
      continue;
    }
    int a = anchor[u];
    const int l = in.labels[v];
    if (l >= 0 && l != clean[u] && down_run[v] >= min_run)
    {
      clean[v] = l;
      a = out.addNode (0.5f * (in.points[v] + in.points[u]), a, -1, l, Skeleton::JOINT, clean[u]);
    }
    else
      clean[v] = clean[u];
    // Kept nodes below the root are the markers (every leaf is one).
    anchor[v] = keep ? out.addNode (in.points[v], a, in.source[v], clean[v], Skeleton::MARKER) : a;
  }
  for (const auto& branch : in.branches)
  {
    if (branch.empty ())
      continue;
    std::vector<int> chain;
    for (int v = anchor[branch.front ()]; v >= 0; v = out.parent[v])
      chain.push_back (v);
    out.branches.push_back (std::move (chain));
  }
  if (cleaned_labels)
    *cleaned_labels = std::move (clean);
  return out;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
