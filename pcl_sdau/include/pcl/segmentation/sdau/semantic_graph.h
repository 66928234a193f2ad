/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/types.h>

#include <Eigen/Core>

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace pcl
{
namespace sdau
{

/** \brief A part of the shape: node of the semantic graph. */
struct SemanticNode
{
  int label = -1;                ///< the part label in the input
  std::size_t size = 0;          ///< number of points
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero ();
  pcl::Indices markers;          ///< the critical markers inside the part (increasing)
  /** Principal axes (columns), by decreasing variance. */
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity ();
  /** Extent of the part along each principal axis (max - min of the projections). */
  Eigen::Vector3f extent = Eigen::Vector3f::Zero ();
  bool holds_core_point = false; ///< the core point O lies in this part
};

/** \brief A connection between two parts (or a part and itself, for a loop inside it). */
struct SemanticEdge
{
  enum Kind : int
  {
    SKELETON = 0,  ///< a skeleton joint joins the parts and the kNN graph confirms contact
    ADJACENCY = 1, ///< no skeleton path between them: the strongest contact attaches a part
    LOOP = 2       ///< closes a loop (a handle) found on the level sets
  };
  int source = -1, target = -1; ///< node indices (source <= target)
  int kind = SKELETON;
  std::size_t contact_arcs = 0;   ///< kNN arcs between the two parts
  int contact_components = 0;     ///< separate contact zones between them
  Eigen::Vector3f position = Eigen::Vector3f::Zero (); ///< the joint, or the contact centroid
};

/** \brief A loop of the shape and the parts it runs through. */
struct SemanticLoop
{
  std::vector<int> nodes;  ///< node indices, by decreasing share of the loop's points
  std::size_t points = 0;  ///< points on the loop's level-set pieces
};

/** \brief The semantic graph G = <V, E> of a labelled shape (SDAU section 5, step 6). */
struct SemanticGraph
{
  std::vector<SemanticNode> nodes; ///< one per part, by increasing label
  std::vector<SemanticEdge> edges; ///< parallel edges and self-loops represent loops
  std::vector<SemanticLoop> loops;
  /// The core node V_O: the part holding O when it is the largest part, otherwise the largest
  /// part (SemanticNode::holds_core_point tells which)
  int core = -1;
  pcl::index_t core_point = -1;    ///< the core point O
  std::size_t rejected_skeleton_edges = 0; ///< skeleton joints without kNN contact

  /** \brief Node index of a part label, or -1. */
  int
  nodeOfLabel (int label) const;

  /** \brief Edges at a node (a self-loop counts twice, as in graph theory). */
  int
  degree (int node) const;

  /** \brief Independent cycles: edges - nodes + connected components. */
  int
  cycleRank () const;
};

/** \brief Write the graph in GraphViz DOT: one node per part (label, size, extent; the core
  * node filled and bold), one edge per connection (solid: skeleton, dashed: adjacency, bold
  * red: loop). Numbers in full; the file is written whole or not at all.
  * \return false with error set when the file cannot be written. */
bool
writeSemanticGraphDot (const std::string& path, const SemanticGraph& graph, std::string& error);

/** \brief writeSemanticGraphDot to a stream (its state tells whether it worked). */
void
writeSemanticGraphDot (std::ostream& out, const SemanticGraph& graph);

/** \brief Write the graph as JSON: {"core": i, "core_point": p, "nodes": [{"label", "size",
  * "centroid", "markers", "axes", "extent", "holds_core_point"}], "edges": [{"source",
  * "target", "kind", "contact_arcs", "contact_components", "position"}], "loops": [{"nodes",
  * "points"}]}. Numbers in full; the file is written whole or not at all. */
bool
writeSemanticGraphJson (const std::string& path, const SemanticGraph& graph, std::string& error);

/** \brief writeSemanticGraphJson to a stream. */
void
writeSemanticGraphJson (std::ostream& out, const SemanticGraph& graph);

} // namespace sdau
} // namespace pcl
