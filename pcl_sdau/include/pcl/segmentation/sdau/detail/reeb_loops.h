/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau/reeb_loops.h>

#include <cstddef>
#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Loops of a shape from the Reeb graph of a scalar field (beyond the paper: the 2016
  * follow-up reports that the SDAU skeleton fails on shapes with handles).
  *
  * A tree of shortest paths cannot hold a loop, so loops are found on the level sets of the
  * field instead (typically the geodesic distance from O): the nodes are cut into bins of
  * width bin_width, each bin into connected pieces (graph arcs inside the bin), and pieces of
  * different bins joined by an arc are adjacent. On a closed surface of genus g this graph
  * has g independent cycles, one per handle. Pieces with fewer than min_piece_size nodes are
  * dropped (which can break a cycle but never make one). Cycles come from a breadth-first
  * spanning tree started at the lowest bin; a cycle is kept when it spans at least
  * min_span_bins bins (short cycles are sampling noise around saddles), and a cycle sharing
  * more than half of its pieces with a kept one is the same handle seen twice.
  * O(m alpha(n) + cycles * pieces).
  * \param[in] graph the neighbourhood graph
  * \param[in] field one value per node (non-finite: ignored)
  * \param[in] bin_width the width of a level-set bin (> 0)
  * \param[in] min_piece_size smallest level-set piece kept (>= 1)
  * \param[in] min_span_bins shortest loop kept, in bins (>= 2)
  * \return the loops, ordered by their closing point
  */
std::vector<ReebLoop>
findReebLoops (const pcl::decomp::CsrGraph& graph, const std::vector<double>& field,
               double bin_width, std::size_t min_piece_size, int min_span_bins);

} // namespace detail
} // namespace sdau
} // namespace pcl
