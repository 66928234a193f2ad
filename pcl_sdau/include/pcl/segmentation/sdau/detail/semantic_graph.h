/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau_skeleton_parameters.h>
#include <pcl/segmentation/sdau/reeb_loops.h>
#include <pcl/segmentation/sdau/semantic_graph.h>
#include <pcl/segmentation/sdau/skeleton.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Parameters of buildSemanticGraph (SDAUSkeletonParameters::SemanticGraph). */
using SemanticGraphParameters = pcl::SDAUSkeletonParameters::SemanticGraph;

/** \brief Build the semantic graph of a labelled cloud.
  *
  * Nodes: one per label >= 0 with size, centroid, markers and principal extent (PCA).
  * Edges: a pair of parts whose labels meet at a joint of the simplified skeleton is an edge
  * when kNN arcs join them (contact); a joint without contact is rejected (counted). Parts the
  * skeleton leaves unconnected (no marker inside) are attached by their strongest contacts
  * (most arcs first, a maximum spanning forest). Each contact pair's zones are the connected
  * pieces of its contact points (points sharing a neighbour count as joined; zones below
  * min_contact_points or min_contact_fraction of the pair's largest are noise); a handle
  * attached at two places has two. Loops: a joined pair with z >= 2 zones gets z - 1
  * parallel LOOP edges and a SemanticLoop (the cup's handle: body and handle twice); each
  * ReebLoop gives a SemanticLoop of the parts holding its points (unless the same parts
  * already hold one), and when the edges among those parts hold no cycle yet, a loop inside
  * one part becomes a self-loop edge and a loop across parts gets the missing edges.
  * The core node V_O is the part holding O when it is the largest part; otherwise the
  * largest part (holds_core_point tells which case holds).
  * \param[in] points positions, one per graph node
  * \param[in] graph the kNN graph
  * \param[in] labels one part label per point (< 0: unlabelled)
  * \param[in] simplified the simplified skeleton (its joints give the skeleton edges)
  * \param[in] markers the critical markers (point indices)
  * \param[in] core_point O (point index, or -1)
  * \param[in] loops the loops of the shape (may be empty)
  * \param[in] parameters thresholds
  */
SemanticGraph
buildSemanticGraph (const pcl::PointCloud<pcl::PointXYZ>& points,
                    const pcl::decomp::CsrGraph& graph, const std::vector<int>& labels,
                    const Skeleton& simplified, const pcl::Indices& markers,
                    pcl::index_t core_point, const std::vector<ReebLoop>& loops,
                    const SemanticGraphParameters& parameters);

} // namespace detail
} // namespace sdau
} // namespace pcl
