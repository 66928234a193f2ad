/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/centrality.h>

#include <pcl/decomp/dijkstra.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace pcl
{
namespace sdau
{
namespace detail
{

namespace
{
/** f(v) = sum over q of mass(q) d(q, v)^2, estimated from farthest-point sources with the
  * mass of their geodesic Voronoi cells as weights (exact when num_sources <= 0). */
std::vector<double>
weightedCentrality (const pcl::decomp::CsrGraph& graph, const std::vector<double>& mass,
                    int num_sources, unsigned seed, pcl::Indices& chosen)
{
  const std::size_t n = graph.numNodes ();
  const double inf = std::numeric_limits<double>::infinity ();
  std::vector<double> f (n, 0.0);
  pcl::decomp::DijkstraSearch search (graph);
  chosen.clear ();

  if (num_sources <= 0 || static_cast<std::size_t> (num_sources) >= n)
  {
    // Exact: every node is a source.
    for (std::size_t q = 0; q < n; ++q)
    {
      search.run ({static_cast<pcl::index_t> (q)});
      for (const auto v : search.settled ())
        f[v] += mass[q] * search.distance (v) * search.distance (v);
      chosen.push_back (static_cast<pcl::index_t> (q));
    }
    return f;
  }

  const std::size_t s = static_cast<std::size_t> (num_sources);
  std::vector<std::vector<float>> distance;
  std::vector<double> nearest (n, inf);
  std::vector<int> cell (n, -1);
  std::mt19937 rng (seed);
  pcl::index_t next = static_cast<pcl::index_t> (rng () % n);
  while (chosen.size () < s && next >= 0)
  {
    const int id = static_cast<int> (chosen.size ());
    chosen.push_back (next);
    search.run ({next});
    distance.emplace_back (n, std::numeric_limits<float>::infinity ());
    for (const auto v : search.settled ())
    {
      const double d = search.distance (v);
      distance.back ()[v] = static_cast<float> (d);
      if (d < nearest[v])
      {
        nearest[v] = d;
        cell[v] = id;
      }
    }
    // Farthest point next; unreached nodes (other components) come first.
    next = -1;
    for (std::size_t v = 0; v < n; ++v)
      if (nearest[v] > 0.0 && (next < 0 || nearest[v] > nearest[next]))
        next = static_cast<pcl::index_t> (v);
  }
  std::vector<double> weight (chosen.size (), 0.0);
  for (std::size_t v = 0; v < n; ++v)
    if (cell[v] >= 0)
      weight[cell[v]] += mass[v];
  for (std::size_t v = 0; v < n; ++v)
  {
    bool reached = false;
    for (std::size_t k = 0; k < chosen.size (); ++k)
    {
      const double d = distance[k][v];
      if (std::isfinite (d))
      {
        f[v] += weight[k] * d * d;
        reached = true;
      }
    }
    if (!reached)
      f[v] = inf;
  }
  return f;
}
} // namespace

CoarseGraph
coarsenGraph (const pcl::decomp::CsrGraph& graph, std::size_t stride,
              const pcl::PointCloud<pcl::PointXYZ>* points)
{
  CoarseGraph coarse;
  const std::size_t n = graph.numNodes ();
  if (n == 0 || (points && points->size () != n))
    return coarse;
  stride = std::max<std::size_t> (stride, 1);
  for (std::size_t v = 0; v < n; v += stride)
    coarse.seeds.push_back (static_cast<pcl::index_t> (v));
  // One multi-source run gives every node its nearest seed (its cell) and the distance.
  pcl::decomp::DijkstraSearch search (graph);
  search.run (coarse.seeds);
  std::vector<pcl::index_t> cell_of_seed (n, -1);
  for (std::size_t c = 0; c < coarse.seeds.size (); ++c)
    cell_of_seed[coarse.seeds[c]] = static_cast<pcl::index_t> (c);
  coarse.cell.assign (n, -1);
  coarse.seed_distance.assign (n, std::numeric_limits<double>::infinity ());
  coarse.mass.assign (coarse.seeds.size (), 0.0);
  for (std::size_t v = 0; v < n; ++v)
    if (search.origin (v) >= 0)
    {
      coarse.cell[v] = cell_of_seed[search.origin (v)];
      coarse.seed_distance[v] = search.distance (v);
      coarse.mass[coarse.cell[v]] += 1.0;
    }
  // Cells joined by an arc are adjacent; the coarse arc is the shortest seed-to-seed path
  // through that arc.
  std::vector<pcl::decomp::WeightedArc> arcs;
  for (std::size_t u = 0; u < n; ++u)
    for (auto a = graph.begin (u); a < graph.end (u); ++a)
    {
      const pcl::index_t v = graph.target (a);
      const pcl::index_t cu = coarse.cell[u], cv = coarse.cell[v];
      if (cu < 0 || cv < 0 || cu >= cv)
        continue;
      const double w =
          points ? ((*points)[coarse.seeds[cu]].getVector3fMap () -
                    (*points)[coarse.seeds[cv]].getVector3fMap ()).norm ()
                 : coarse.seed_distance[u] + graph.weight (a) + coarse.seed_distance[v];
      arcs.push_back ({cu, cv, w});
    }
  std::sort (arcs.begin (), arcs.end (), [] (const auto& a, const auto& b) {
    if (a.source != b.source)
      return a.source < b.source;
    return a.target != b.target ? a.target < b.target : a.weight < b.weight;
  });
  arcs.erase (std::unique (arcs.begin (), arcs.end (),
                           [] (const auto& a, const auto& b) {
                             return a.source == b.source && a.target == b.target;
                           }),
              arcs.end ());
  coarse.graph = pcl::decomp::CsrGraph (coarse.seeds.size (), std::move (arcs), true);
  return coarse;
}

std::vector<double>
estimateCentrality (const pcl::decomp::CsrGraph& graph, int num_sources, unsigned seed,
                    pcl::Indices* sources, std::size_t max_nodes,
                    const pcl::PointCloud<pcl::PointXYZ>* points)
{
  const std::size_t n = graph.numNodes ();
  if (sources)
    sources->clear ();
  if (n == 0)
    return {};
  pcl::Indices chosen;
  if (points && points->size () != n)
    points = nullptr;
  if (num_sources <= 0 || max_nodes == 0 || n <= max_nodes)
  {
    const std::vector<double> f =
        weightedCentrality (graph, std::vector<double> (n, 1.0), num_sources, seed, chosen);
    if (sources)
    {
      sources->assign (chosen.begin (), chosen.end ());
      std::sort (sources->begin (), sources->end ());
    }
    return f;
  }
  const CoarseGraph coarse = coarsenGraph (graph, (n + max_nodes - 1) / max_nodes, points);
  const std::vector<double> fc =
      weightedCentrality (coarse.graph, coarse.mass, num_sources, seed, chosen);
  // A point r from its cell's seed: f grows by about n r^2 (the second-order term of the sum
  // of squares, whose first-order term vanishes at the minimum), so O is a seed.
  std::vector<double> f (n, std::numeric_limits<double>::infinity ());
  for (std::size_t v = 0; v < n; ++v)
    if (coarse.cell[v] >= 0)
      f[v] = fc[coarse.cell[v]] + static_cast<double> (n) * coarse.seed_distance[v] *
                                      coarse.seed_distance[v];
  if (sources)
  {
    for (const auto c : chosen)
      sources->push_back (coarse.seeds[c]);
    std::sort (sources->begin (), sources->end ());
  }
  return f;
}

pcl::index_t
findCorePoint (const pcl::decomp::CsrGraph& graph, const std::vector<double>& f)
{
  const std::size_t n = graph.numNodes ();
  if (n == 0 || f.size () != n)
    return -1;
  std::vector<pcl::index_t> component;
  const std::size_t num_components = pcl::decomp::connectedComponents (graph, component);
  std::vector<std::size_t> size (num_components, 0);
  for (const auto c : component)
    ++size[c];
  const auto largest = static_cast<pcl::index_t> (
      std::max_element (size.begin (), size.end ()) - size.begin ());
  pcl::index_t best = -1;
  for (std::size_t v = 0; v < n; ++v)
    if (component[v] == largest && std::isfinite (f[v]) && (best < 0 || f[v] < f[best]))
      best = static_cast<pcl::index_t> (v);
  return best;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
