/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/semantic_graph.h>
#include <pcl/segmentation/sdau/detail/semantic_graph.h>

#include <pcl/decomp/union_find.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <map>
#include <utility>

namespace pcl
{
namespace sdau
{

int
SemanticGraph::nodeOfLabel (int label) const
{
  for (std::size_t i = 0; i < nodes.size (); ++i)
    if (nodes[i].label == label)
      return static_cast<int> (i);
  return -1;
}

int
SemanticGraph::degree (int node) const
{
  int d = 0;
  for (const auto& e : edges)
    d += (e.source == node ? 1 : 0) + (e.target == node ? 1 : 0);
  return d;
}

int
SemanticGraph::cycleRank () const
{
  pcl::decomp::UnionFind sets (nodes.size ());
  int components = static_cast<int> (nodes.size ());
  for (const auto& e : edges)
    if (sets.unite (e.source, e.target) >= 0)
      --components;
  return static_cast<int> (edges.size ()) - static_cast<int> (nodes.size ()) + components;
}

namespace detail
{
namespace
{

/** Contact between two parts: arcs, points and zones. */
struct Contact
{
  std::size_t arcs = 0;
  pcl::Indices points;
  int zones = 0;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero ();
};

void
principalExtent (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::Indices& members,
                 SemanticNode& node)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero ();
  for (const auto i : members)
    mean += points[i].getVector3fMap ().cast<double> ();
  mean /= static_cast<double> (members.size ());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero ();
  for (const auto i : members)
  {
    const Eigen::Vector3d d = points[i].getVector3fMap ().cast<double> () - mean;
    cov += d * d.transpose ();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig (cov);
  Eigen::Matrix3d axes;
  for (int c = 0; c < 3; ++c)
    axes.col (c) = eig.eigenvectors ().col (2 - c); // decreasing variance
  if (axes.determinant () < 0.0)
    axes.col (2) = -axes.col (2);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant (std::numeric_limits<double>::infinity ());
  Eigen::Vector3d hi = -lo;
  for (const auto i : members)
  {
    const Eigen::Vector3d q = axes.transpose () * (points[i].getVector3fMap ().cast<double> () - mean);
    lo = lo.cwiseMin (q);
    hi = hi.cwiseMax (q);
  }
  node.centroid = mean.cast<float> ();
  node.axes = axes.cast<float> ();
  node.extent = (hi - lo).cast<float> ();
}

} // namespace

SemanticGraph
buildSemanticGraph (const pcl::PointCloud<pcl::PointXYZ>& points,
                    const pcl::decomp::CsrGraph& graph, const std::vector<int>& labels,
                    const Skeleton& simplified, const pcl::Indices& markers,
                    pcl::index_t core_point, const std::vector<ReebLoop>& loops,
                    const SemanticGraphParameters& par)
{
  SemanticGraph g;
  const std::size_t n = points.size ();
  if (n == 0 || labels.size () != n || graph.numNodes () != n)
    return g;

  // Nodes, by increasing label. Labels may be any values up to INT_MAX (a label file):
  // nodes are indexed by rank among the distinct labels, never by the label's value.
  std::vector<int> distinct;
  for (const int l : labels)
    if (l >= 0)
      distinct.push_back (l);
  std::sort (distinct.begin (), distinct.end ());
  distinct.erase (std::unique (distinct.begin (), distinct.end ()), distinct.end ());
  auto nodeOf = [&] (int label) {
    const auto it = std::lower_bound (distinct.begin (), distinct.end (), label);
    return label >= 0 && it != distinct.end () && *it == label ? static_cast<int> (it - distinct.begin ()) : -1;
  };
  std::vector<pcl::Indices> members (distinct.size ());
  for (std::size_t i = 0; i < n; ++i)
    if (labels[i] >= 0)
      members[nodeOf (labels[i])].push_back (static_cast<pcl::index_t> (i));
  for (std::size_t r = 0; r < distinct.size (); ++r)
  {
    SemanticNode node;
    node.label = distinct[r];
    node.size = members[r].size ();
    principalExtent (points, members[r], node);
    g.nodes.push_back (node);
  }
  pcl::Indices sorted_markers = markers;
  std::sort (sorted_markers.begin (), sorted_markers.end ());
  sorted_markers.erase (std::unique (sorted_markers.begin (), sorted_markers.end ()),
                        sorted_markers.end ());
  for (const auto m : sorted_markers)
    if (m >= 0 && static_cast<std::size_t> (m) < n && nodeOf (labels[m]) >= 0)
      g.nodes[nodeOf (labels[m])].markers.push_back (m);

  // Contacts: kNN arcs between parts, and their zones.
  std::map<std::pair<int, int>, Contact> contacts;
  for (std::size_t u = 0; u < n; ++u)
    for (auto a = graph.begin (u); a < graph.end (u); ++a)
    {
      const auto v = graph.target (a);
      const int lu = labels[u], lv = labels[v];
      if (lu < 0 || lv < 0 || lu == lv)
        continue;
      Contact& c = contacts[{nodeOf (std::min (lu, lv)), nodeOf (std::max (lu, lv))}];
      if (static_cast<pcl::index_t> (u) < v)
        ++c.arcs;
      c.points.push_back (static_cast<pcl::index_t> (u));
    }
  std::vector<int> stamp (n, -1), local (n, -1);
  int pair_id = 0;
  for (auto& [pair, c] : contacts)
  {
    std::sort (c.points.begin (), c.points.end ());
    c.points.erase (std::unique (c.points.begin (), c.points.end ()), c.points.end ());
    for (std::size_t i = 0; i < c.points.size (); ++i)
    {
      stamp[c.points[i]] = pair_id;
      local[c.points[i]] = static_cast<int> (i);
    }
    pcl::decomp::UnionFind zones (c.points.size ());
    Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
    // Contact points sharing a neighbour are in one zone too: the contact band is one or
    // two points wide and has gaps on a random sample.
    for (std::size_t i = 0; i < c.points.size (); ++i)
    {
      const auto u = c.points[i];
      sum += points[u].getVector3fMap ().cast<double> ();
      for (auto a = graph.begin (u); a < graph.end (u); ++a)
      {
        const auto v = graph.target (a);
        if (stamp[v] == pair_id)
          zones.unite (static_cast<pcl::index_t> (i), local[v]);
        for (auto b = graph.begin (v); b < graph.end (v); ++b)
          if (stamp[graph.target (b)] == pair_id)
            zones.unite (static_cast<pcl::index_t> (i), local[graph.target (b)]);
      }
    }
    c.centroid = (sum / static_cast<double> (c.points.size ())).cast<float> ();
    std::size_t largest = 0;
    for (std::size_t i = 0; i < c.points.size (); ++i)
      largest = std::max (largest, zones.setSize (static_cast<pcl::index_t> (i)));
    const std::size_t min_zone =
        std::max<std::size_t> (par.min_contact_points,
                               static_cast<std::size_t> (par.min_contact_fraction * largest));
    for (std::size_t i = 0; i < c.points.size (); ++i)
      if (zones.find (static_cast<pcl::index_t> (i)) == static_cast<pcl::index_t> (i) &&
          zones.setSize (static_cast<pcl::index_t> (i)) >= min_zone)
        ++c.zones;
    ++pair_id;
  }
  auto addEdge = [&] (int a, int b, int kind, const Eigen::Vector3f& position) {
    SemanticEdge e;
    e.source = std::min (a, b);
    e.target = std::max (a, b);
    e.kind = kind;
    const auto it = contacts.find ({e.source, e.target});
    if (it != contacts.end ())
    {
      e.contact_arcs = it->second.arcs;
      e.contact_components = it->second.zones;
    }
    e.position = position;
    g.edges.push_back (e);
  };
  auto edgeCount = [&] (int a, int b) {
    int count = 0;
    for (const auto& e : g.edges)
      count += (e.source == std::min (a, b) && e.target == std::max (a, b)) ? 1 : 0;
    return count;
  };

  // Skeleton edges, checked against contact.
  pcl::decomp::UnionFind joined (g.nodes.size ());
  for (std::size_t j = 0; j < simplified.size (); ++j)
  {
    if (simplified.kinds[j] != Skeleton::JOINT)
      continue;
    const int a = nodeOf (simplified.labels[j]), b = nodeOf (simplified.other_labels[j]);
    if (a < 0 || b < 0 || a == b || edgeCount (a, b) > 0)
      continue;
    if (contacts.count ({std::min (a, b), std::max (a, b)}) == 0)
    {
      ++g.rejected_skeleton_edges;
      continue;
    }
    addEdge (a, b, SemanticEdge::SKELETON, simplified.points[j]);
    joined.unite (a, b);
  }

  // Parts the skeleton left out: strongest contacts first.
  std::vector<std::pair<std::pair<int, int>, const Contact*>> by_strength;
  for (const auto& [pair, c] : contacts)
    by_strength.push_back ({pair, &c});
  std::stable_sort (by_strength.begin (), by_strength.end (),
                    [] (const auto& x, const auto& y) { return x.second->arcs > y.second->arcs; });
  for (const auto& [pair, c] : by_strength)
    if (c->zones > 0 && joined.unite (pair.first, pair.second) >= 0)
      addEdge (pair.first, pair.second, SemanticEdge::ADJACENCY, c->centroid);

  // A part attached to another at two separate places closes a loop (a handle).
  for (const auto& [pair, c] : contacts)
    if (c.zones >= 2 && edgeCount (pair.first, pair.second) > 0)
    {
      for (int z = edgeCount (pair.first, pair.second); z < c.zones; ++z)
        addEdge (pair.first, pair.second, SemanticEdge::LOOP, c.centroid);
      SemanticLoop sl;
      sl.nodes = {pair.first, pair.second};
      sl.points = c.points.size ();
      g.loops.push_back (sl);
    }

  // Loops on the level sets.
  for (const auto& loop : loops)
  {
    std::map<int, std::size_t> count;
    for (const auto p : loop.points)
      if (static_cast<std::size_t> (p) < n && nodeOf (labels[p]) >= 0)
        ++count[nodeOf (labels[p])];
    SemanticLoop sl;
    sl.points = loop.points.size ();
    std::vector<std::pair<std::size_t, int>> share;
    for (const auto& [node, c] : count)
      if (static_cast<double> (c) >= par.min_loop_part_fraction * static_cast<double> (sl.points))
        share.push_back ({c, node});
    if (share.empty ())
      continue;
    std::stable_sort (share.begin (), share.end (),
                      [] (const auto& x, const auto& y) { return x.first > y.first; });
    for (const auto& s : share)
      sl.nodes.push_back (s.second);
    bool known = false; // the same parts already hold a loop (two contact zones)
    for (const auto& other : g.loops)
    {
      std::vector<int> x = other.nodes, y = sl.nodes;
      std::sort (x.begin (), x.end ());
      std::sort (y.begin (), y.end ());
      known = known || x == y;
    }
    if (known)
      continue;
    const Eigen::Vector3f closing = loop.closing_point >= 0
                                        ? Eigen::Vector3f (points[loop.closing_point].getVector3fMap ())
                                        : g.nodes[sl.nodes.front ()].centroid;
    for (std::size_t i = 0; i < sl.nodes.size (); ++i)
      for (std::size_t k = i + 1; k < sl.nodes.size (); ++k)
      {
        const int a = std::min (sl.nodes[i], sl.nodes[k]), b = std::max (sl.nodes[i], sl.nodes[k]);
        const auto it = contacts.find ({a, b});
        if (it == contacts.end ())
          continue;
        for (int z = edgeCount (a, b); z < std::max (it->second.zones, 1); ++z)
          addEdge (a, b, SemanticEdge::LOOP, it->second.centroid);
      }
    // The loop is represented once the edges among its parts hold a cycle.
    std::vector<char> in_loop (g.nodes.size (), 0);
    for (const int v : sl.nodes)
      in_loop[v] = 1;
    pcl::decomp::UnionFind among (g.nodes.size ());
    int rank = 0;
    for (const auto& e : g.edges)
      if (in_loop[e.source] && in_loop[e.target] && among.unite (e.source, e.target) < 0)
        ++rank;
    const bool closed = rank > 0;
    if (!closed)
      addEdge (sl.nodes.front (), sl.nodes.front (), SemanticEdge::LOOP, closing);
    g.loops.push_back (std::move (sl));
  }

  // The core node.
  g.core_point = core_point;
  int largest = -1;
  for (std::size_t i = 0; i < g.nodes.size (); ++i)
    if (largest < 0 || g.nodes[i].size > g.nodes[largest].size)
      largest = static_cast<int> (i);
  const int holding = core_point >= 0 && static_cast<std::size_t> (core_point) < n
                          ? nodeOf (labels[core_point])
                          : -1;
  if (holding >= 0)
    g.nodes[holding].holds_core_point = true;
  g.core = holding >= 0 && g.nodes[holding].size == g.nodes[largest].size ? holding : largest;
  return g;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
