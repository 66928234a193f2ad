/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief A coarse version of a graph: the geodesic Voronoi cells of every stride-th node.
  *
  * One multi-source Dijkstra run from the seeds gives each node its cell and its distance
  * to the cell's seed; two cells are adjacent when an arc joins them. The coarse arc is the
  * straight seed-to-seed distance when positions are given, otherwise the shortest
  * seed-to-seed path through a joining arc (d(seed, u) + w(u, v) + d(v, seed')). The latter
  * zig-zags through the cells: measured on the star, humanoid and table of the tests, coarse
  * geodesics are 6-16 % longer than the fine ones that way and 0-5 % with positions.
  * O((n + m) log n) for the run plus O(m log m) for the arcs.
  */
struct CoarseGraph
{
  pcl::decomp::CsrGraph graph;       ///< one node per cell, in seed order
  pcl::Indices seeds;                ///< fine node of each cell's seed, increasing
  std::vector<pcl::index_t> cell;    ///< cell of each fine node (-1: no seed in its component)
  std::vector<double> seed_distance; ///< distance of each fine node to its seed
  std::vector<double> mass;          ///< fine nodes per cell
};

/** \brief The Voronoi cells of nodes 0, stride, 2 stride, ... (see CoarseGraph).
  * \param[in] graph the neighbourhood graph
  * \param[in] stride every stride-th node is a seed (>= 1)
  * \param[in] points the position of every node, or nullptr (coarse arcs through the cells)
  */
CoarseGraph
coarsenGraph (const pcl::decomp::CsrGraph& graph, std::size_t stride,
              const pcl::PointCloud<pcl::PointXYZ>* points = nullptr);

/** \brief Centrality f(p) = sum over the points q of d(p, q)^2, d the geodesic distance on the
  * neighbourhood graph (SDAU section 5, step 1); the core point O is its minimum.
  *
  * The exact sum needs one Dijkstra run per point, O(n (n + m) log n). Since d is symmetric,
  * the sum over q can be replaced by a quadrature over a few sources s with weights w_s:
  *   f(p) ~= sum over s of w_s d(s, p)^2.
  * The sources are chosen by farthest-point sampling (the first one drawn by std::mt19937
  * seeded with seed; each next one the point farthest from those chosen, so every component
  * gets one once there are enough), and w_s is the number of points whose nearest source is
  * s (its geodesic Voronoi cell). This stratified quadrature is much more accurate than a
  * uniform random sample of the same size (the error is measured in the tests); its cost is
  * one Dijkstra run per source plus s floats per point. With num_sources <= 0 or >= n every
  * point is a source of weight 1 and f is exact. Points no source reaches get +infinity.
  *
  * Graphs of more than max_nodes nodes (when max_nodes > 0 and the estimate is sampled) are
  * first coarsened (coarsenGraph) to about max_nodes cells, each weighted by its number of
  * points; the quadrature runs on the coarse graph, and a point at distance r from its
  * cell's seed gets f(cell) + n r^2 (the second-order growth of the sum of squares, so O is
  * a seed). The cost becomes one full Dijkstra run plus num_sources runs on the coarse
  * graph, instead of num_sources full runs.
  * \param[in] graph the neighbourhood graph (arc weight = length)
  * \param[in] num_sources sources of the estimate (<= 0: all points, exact)
  * \param[in] seed seed of the first source
  * \param[out] sources the sources used, increasing (may be nullptr)
  * \param[in] max_nodes coarsen graphs larger than this (0: never)
  * \param[in] points node positions for the coarse arcs (see coarsenGraph), or nullptr
  * \return f per node, in node order (empty for an empty graph)
  */
std::vector<double>
estimateCentrality (const pcl::decomp::CsrGraph& graph, int num_sources, unsigned seed,
                    pcl::Indices* sources = nullptr, std::size_t max_nodes = 0,
                    const pcl::PointCloud<pcl::PointXYZ>* points = nullptr);

/** \brief The core point O: the minimum of f on the largest connected component (ties: the
  * smaller index). \return -1 when the graph is empty or f does not match it. */
pcl::index_t
findCorePoint (const pcl::decomp::CsrGraph& graph, const std::vector<double>& f);

} // namespace detail
} // namespace sdau
} // namespace pcl
