/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>

#include <vector>

namespace pcl
{
namespace sdau
{

/** \brief What refineLimbBoundaries did. */
struct LimbBoundaryStats
{
  std::size_t limbs = 0;   ///< parts with a single neighbour that were examined
  std::size_t moved = 0;   ///< limbs whose boundary moved
  std::size_t changed = 0; ///< points whose label changed
};

/** \brief Move the boundary of every limb (a part with one neighbouring part) to where its
  * cross-section widens into the body.
  *
  * Heavy noise blurs the concave crease where a limb meets the body, so the minima rule stops
  * the limb's growth short of it. The cross-section does not blur: walking from the limb's tip
  * (its point farthest from the boundary), the number of points per geodesic ring stays at the
  * limb's perimeter along the limb and rises where the rings spread over the body, or has a
  * minimum at a neck. Within window spacings of the current boundary the new boundary is the
  * farthest ring whose (smoothed) count stays within tolerance of the narrowest ring there.
  * O(sum over limbs of (limb + window) log) with one Dijkstra search per limb.
  * \param[in] graph the kNN graph (weights: distances)
  * \param[in] spacing the mean point spacing (ring width and window unit)
  * \param[in] window_factor half width of the search window, in spacings
  * \param[in] tolerance a ring is as narrow as the narrowest when its count is at most
  *            (1 + tolerance) times it
  * \param[in,out] labels one label per point, >= 0
  */
LimbBoundaryStats
refineLimbBoundaries (const pcl::decomp::CsrGraph& graph, double spacing, double window_factor,
                      double tolerance, std::vector<int>& labels);

} // namespace sdau
} // namespace pcl
