/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Internal: used by the SDAU class templates, no stability promise (namespace pcl::sdau::detail).
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau/knn_graph.h>
#include <pcl/segmentation/sdau_parameters.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief A given neighbour count clamped to kMaxNeighbours and to the n - 1 neighbours n
  * points have. Clouds of fewer than min_points points keep k, so that the caller refuses
  * them (fewer than k + 1 points) rather than building a graph of almost nothing. */
inline int
clampedNeighbours (int k, std::size_t n, std::size_t min_points)
{
  if (n < min_points || (k <= kMaxNeighbours && static_cast<std::size_t> (k) + 1 <= n))
    return k;
  return static_cast<int> (std::min<std::size_t> (kMaxNeighbours, n - 1));
}

/** \brief The k nearest neighbours of every point (the point itself may be among them). */
struct NeighbourLists
{
  std::vector<pcl::Indices> indices;             ///< one list per point
  std::vector<std::vector<float>> sqr_distances; ///< the matching squared distances
};

/** \brief The k nearest points of every point, the point itself included: SDAU's default
  * neighbour search (without a search method set by the caller).
  *
  * A list holds the k smallest pairs (squared distance, index) by increasing pair, so points at
  * equal distance are taken and listed by index: the lists are a function of the points alone,
  * not of the tree or the thread count. One kd-tree (nanoflann) over the points, queried in
  * the points' order, which should be spatial (spatialOrder) so that consecutive queries
  * walk the same leaves. O(n log n) to build, about O(k + log n) per query; 8 (k + 1) bytes
  * a point for the result.
  * \param[in] points finite positions
  * \param[in] k neighbours per list (at most the number of points)
  * \param[in] threads threads for the queries (0 = automatic); the lists are the same
  * \param[out] knn one list per point */
void
nearestNeighbours (const pcl::PointCloud<pcl::PointXYZ>& points, int k, unsigned int threads,
                   NeighbourLists& knn);

/** \brief Labels carried from a segmented sample to other points: each point takes the label
  * most of its k nearest sample points carry (unlabelled ones do not vote; among labels with as
  * many votes, the nearest voter's), -1 when none of them is labelled; k = 1 copies the
  * nearest sample point's label. Only points near a boundary can get a label other than the
  * nearest sample's. One kd-tree over the sample, O(n (k + log m)) for n points and m
  * samples, O(k) memory per thread.
  * \param[in] sample the segmented points
  * \param[in] sample_labels one label per sample point (-1: unlabelled)
  * \param[in] points the points to label
  * \param[in] k voters per point (clamped to [1, sample size])
  * \param[in] threads threads for the queries (0 = automatic); the labels are the same
  * \return one label per point */
std::vector<int>
voteLabels (const pcl::PointCloud<pcl::PointXYZ>& sample, const std::vector<int>& sample_labels,
            const pcl::PointCloud<pcl::PointXYZ>& points, int k, unsigned int threads);

/** \brief The undirected k-nearest-neighbour graph of a point cloud (SDAU step 1).
  * \param[in] neighbours one neighbour list per point (indices into the same point set; the
  *            point itself may appear and is skipped)
  * \param[in] sqr_distances the matching squared distances
  * \param[in] max_distance arcs longer than this are dropped (<= 0: no bound)
  * \param[in] threads threads for sorting the rows (0 = automatic); the graph is the same
  * \return a CsrGraph with one arc per direction of each kept pair, weighted by Euclidean
  *         length; duplicate points give arcs of length 0
  */
pcl::decomp::CsrGraph
buildKnnGraph (const std::vector<pcl::Indices>& neighbours,
               const std::vector<std::vector<float>>& sqr_distances, double max_distance,
               unsigned int threads = 1);

/** \brief The same graph with its nodes renumbered: node v becomes new_id[v].
  * Rows stay sorted by target (as buildKnnGraph makes them), so the result equals the graph
  * built directly in the new numbering.
  * \param[in] graph the graph
  * \param[in] new_id a permutation of 0..n-1
  */
pcl::decomp::CsrGraph
renumberGraph (const pcl::decomp::CsrGraph& graph, const std::vector<pcl::index_t>& new_id);

/** \brief Mean distance of a point to its nearest distinct neighbour (the point spacing).
  * Coincident points are ignored; returns 0 when no point has a distinct neighbour. */
double
meanSpacing (const std::vector<pcl::Indices>& neighbours,
             const std::vector<std::vector<float>>& sqr_distances);

/** \brief Median over the points of the distance to their farthest listed neighbour. */
double
medianNeighbourhoodRadius (const std::vector<std::vector<float>>& sqr_distances);

/** \brief The graph of SDAU step 1: the kNN graph without the arcs longer than
  * graph.max_neighbour_distance spacings or, when that is 0, longer than
  * graph.neighbour_radius_factor times the median kNN radius (long arcs would join parts that
  * touch only through sparse points).
  * \param[in] knn the neighbour lists
  * \param[in] spacing the mean point spacing (meanSpacing)
  * \param[in] parameters the graph group
  * \param[in] threads threads for sorting the rows (0 = automatic); the graph is the same */
pcl::decomp::CsrGraph
neighbourGraph (const NeighbourLists& knn, double spacing,
                const SDAUParameters::Graph& parameters, unsigned int threads);

} // namespace detail
} // namespace sdau
} // namespace pcl
