/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/geodesic_extremities.h>

#include <pcl/decomp/dijkstra.h>
#include <pcl/decomp/union_find.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace pcl
{
namespace sdau
{
namespace detail
{

pcl::Indices
findGeodesicExtremities (const pcl::decomp::CsrGraph& graph, int num_sources,
                         double min_persistence, std::size_t min_component_size,
                         std::vector<double>& field,
                         const std::vector<pcl::index_t>& node_order,
                         double min_absolute_persistence)
{
  const std::size_t n = graph.numNodes ();
  field.assign (n, 0.0);
  pcl::Indices extremities;
  if (n == 0)
    return extremities;
  num_sources = std::max (1, num_sources);
  std::vector<pcl::index_t> component;
  const std::size_t num_components = pcl::decomp::connectedComponents (graph, component);
  std::vector<pcl::Indices> members (num_components);
  const bool ordered = node_order.size () == n;
  for (std::size_t t = 0; t < n; ++t)
  {
    const pcl::index_t v = ordered ? node_order[t] : static_cast<pcl::index_t> (t);
    members[component[v]].push_back (v);
  }

  pcl::decomp::DijkstraSearch search (graph);
  std::vector<double> nearest (n);
  std::vector<std::tuple<double, double, pcl::index_t>> found; // persistence, birth, node
  pcl::decomp::UnionFind sets (n); // components are disjoint: one structure serves them all
  std::vector<pcl::index_t> peak (n, -1);
  std::vector<char> processed (n, 0);
  for (std::size_t c = 0; c < num_components; ++c)
  {
    const pcl::Indices& nodes = members[c];
    if (nodes.size () < std::max<std::size_t> (min_component_size, 2))
      continue;
    // Farthest-point sampling; the first run only finds a far starting point.
    search.run ({nodes[0]});
    pcl::index_t source = nodes[0];
    for (const auto v : nodes)
      if (search.distance (v) > search.distance (source))
        source = v;
    for (const auto v : nodes)
      nearest[v] = pcl::decomp::DijkstraSearch::infinity;
    for (int s = 0; s < num_sources; ++s)
    {
      search.run ({source});
      pcl::index_t next = source;
      for (const auto v : nodes)
      {
        const double d = search.distance (v);
        field[v] += d / num_sources;
        nearest[v] = std::min (nearest[v], d);
        if (nearest[v] > nearest[next])
          next = v;
      }
      source = next;
    }

    pcl::Indices order (nodes);
    std::sort (order.begin (), order.end (), [&] (pcl::index_t a, pcl::index_t b) {
      return field[a] != field[b] ? field[a] > field[b] : a < b;
    });
    const double range = field[order.front ()] - field[order.back ()];
    // Union-find over processed nodes; the root's peak is the highest node of its set.
    for (const auto v : order)
    {
      processed[v] = 1;
      peak[v] = v;
      for (pcl::index_t a = graph.begin (v); a < graph.end (v); ++a)
      {
        const pcl::index_t u = graph.target (a);
        if (!processed[u])
          continue;
        const pcl::index_t ru = sets.find (u), rv = sets.find (v);
        if (ru == rv)
          continue;
        const pcl::index_t pu = peak[ru], pv = peak[rv];
        // The set with the lower peak dies here (elder rule).
        const bool u_higher = field[pu] > field[pv] || (field[pu] == field[pv] && pu < pv);
        const pcl::index_t dying = u_higher ? pv : pu, surviving = u_higher ? pu : pv;
        if (dying != v)
          found.emplace_back (field[dying] - field[v], field[dying], dying);
        const pcl::index_t root = sets.unite (ru, rv);
        peak[root] = surviving;
      }
    }
    found.emplace_back (pcl::decomp::DijkstraSearch::infinity, field[order.front ()],
                        order.front ());
    // Keep only this component's maxima above the threshold.
    auto first = std::remove_if (found.begin (), found.end (), [&] (const auto& f) {
      return component[std::get<2> (f)] == static_cast<pcl::index_t> (c) &&
             std::get<0> (f) < std::max (min_persistence * range, min_absolute_persistence);
    });
    found.erase (first, found.end ());
  }
  std::sort (found.begin (), found.end (), [] (const auto& a, const auto& b) {
    if (std::get<0> (a) != std::get<0> (b))
      return std::get<0> (a) > std::get<0> (b);
    return std::get<2> (a) < std::get<2> (b);
  });
  for (const auto& f : found)
    extremities.push_back (std::get<2> (f));
  return extremities;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
