/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief 3D extremity markers from a geodesic field (beyond the paper).
  *
  * The paper's contour markers come from one projection and miss protrusions hidden in that
  * view. Here the field is the average geodesic distance (AGD) on the neighbourhood graph to
  * num_sources far-apart sources (farthest-point sampling, started at the point farthest
  * from the component's first point), computed with DijkstraSearch. Protrusion tips are the
  * maxima of this field; they are found by 0-dimensional persistence of its super-level sets
  * (nodes in decreasing field order, merged with union-find): a maximum is kept when its
  * persistence is at least min_persistence times the field's range on its component, and at
  * least min_absolute_persistence (a noise floor in the units of the arc weights). Every
  * component larger than min_component_size also keeps its global maximum. Cost:
  * num_sources + 1 Dijkstra runs plus a sort, O(s (n + m) log n).
  * \param[in] graph the neighbourhood graph (arc weight = length)
  * \param[in] num_sources sources of the AGD field (>= 1)
  * \param[in] min_persistence relative persistence threshold in [0, 1]
  * \param[in] min_component_size components with fewer nodes get no marker
  * \param[out] field the AGD value per node (0 on components below min_component_size)
  * \param[in] node_order the order in which the nodes are scanned (a permutation of 0..n-1;
  *            empty: index order). It picks the first point, and each sampling step
  *            takes a node farther than the best one so far while it updates the distances,
  *            so the order also picks the next source. A caller that renumbers its points
  *            (for locality) passes its original order to keep the result of that order.
  * \param[in] min_absolute_persistence smallest persistence kept, in length units (default 0:
  *            no floor). Noisy graphs have noisy path lengths, and so maxima made by noise.
  * \return the extremity nodes, by decreasing persistence (ties: smaller index first)
  */
pcl::Indices
findGeodesicExtremities (const pcl::decomp::CsrGraph& graph, int num_sources,
                         double min_persistence, std::size_t min_component_size,
                         std::vector<double>& field,
                         const std::vector<pcl::index_t>& node_order = {},
                         double min_absolute_persistence = 0.0);

} // namespace detail
} // namespace sdau
} // namespace pcl
