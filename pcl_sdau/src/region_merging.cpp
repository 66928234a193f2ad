/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/region_merging.h>

#include <pcl/decomp/label_compaction.h>
#include <pcl/decomp/region_adjacency.h>

#include <algorithm>

namespace pcl
{
namespace sdau
{
namespace detail
{

namespace
{
// compactLabels, with per-region values that name regions (-1: none) renumbered alike.
void
compactCarrying (std::vector<int>& labels, std::vector<int>& per_region)
{
  const std::vector<int> before = labels;
  pcl::decomp::compactLabels (labels);
  std::vector<int> to (per_region.size (), -1);
  for (std::size_t i = 0; i < labels.size (); ++i)
    if (before[i] >= 0 && static_cast<std::size_t> (before[i]) < to.size ())
      to[before[i]] = labels[i];
  std::vector<int> moved (per_region.size (), -1);
  for (std::size_t a = 0; a < per_region.size (); ++a)
    if (to[a] >= 0 && per_region[a] >= 0)
      moved[to[a]] = to[per_region[a]];
  per_region = moved;
}
} // namespace

int
mergeNonConcaveRegions (const pcl::decomp::CsrGraph& graph, const std::vector<char>& concave,
                        const ConcaveMergeCriteria& criteria, const LimbContext& limbs,
                        std::vector<int>& labels)
{
  const double max_concave_fraction = criteria.max_concave_fraction;
  const std::size_t min_arcs = criteria.min_arcs;
  const int k = pcl::decomp::compactLabels (labels);
  if (k <= 1 || max_concave_fraction <= 0.0)
    return k;
  // Per arc: 1 when it touches a concave point; a boundary's weight is then its concave arcs.
  std::vector<double> touches_concave (graph.numArcs (), 0.0);
  auto isConcave = [&] (std::size_t v) { return v < concave.size () && concave[v]; };
  for (std::size_t u = 0; u < graph.numNodes (); ++u)
    for (pcl::index_t a = graph.begin (u); a < graph.end (u); ++a)
      touches_concave[a] = isConcave (u) || isConcave (graph.target (a)) ? 1.0 : 0.0;
  pcl::decomp::RegionAdjacency adjacency (graph, labels, touches_concave);

  std::vector<int> body (k, -1);
  for (int a = 0; a < k && a < static_cast<int> (limbs.body_of.size ()); ++a)
    body[a] = limbs.body_of[a];
  // A pair is a candidate, the least concave boundary first, when it shares a boundary (not a
  // point contact) and is no limb with the body it widens into (its cross-section, not the
  // noisy curvature, placed that boundary); it stands while its concave fraction holds.
  auto consider = [&] (const pcl::decomp::RegionAdjacency& g, int a, int b,
                       std::vector<pcl::decomp::MergeCandidate>& out) {
    const pcl::decomp::RegionBoundary& s = *g.between (a, b);
    if (s.arcs < min_arcs || body[a] == b || body[b] == a)
      return;
    const double f = s.weight / double (s.arcs);
    if (f < max_concave_fraction)
      out.push_back ({f, std::min (a, b), std::max (a, b)});
  };
  pcl::decomp::GreedyMergeRule rule;
  rule.propose = [&] (const pcl::decomp::RegionAdjacency& g, int a, bool initial,
                      std::vector<pcl::decomp::MergeCandidate>& out) {
    for (const auto& nb : g.neighbours (a))
      if (!initial || a < nb.first)
        consider (g, a, nb.first, out);
  };
  rule.confirm = [] (const pcl::decomp::RegionAdjacency& g, pcl::decomp::MergeCandidate& c) {
    if (!g.isAlive (c.into) || !g.isAlive (c.from))
      return false;
    const pcl::decomp::RegionBoundary* s = g.between (c.into, c.from);
    return s && s->arcs > 0 && s->weight / double (s->arcs) == c.cost;
  };
  rule.merged = [&] (int from, int into) {
    if (body[into] < 0)
      body[into] = body[from];
    std::replace (body.begin (), body.end (), from, into);
  };
  pcl::decomp::greedyMerge (adjacency, rule);
  adjacency.relabel (labels);
  return pcl::decomp::compactLabels (labels);
}

int
mergeSmallRegions (const pcl::decomp::CsrGraph& graph, std::size_t min_size,
                   std::vector<int>& labels)
{
  const int k = pcl::decomp::compactLabels (labels);
  if (k <= 1 || min_size <= 1)
    return k;
  pcl::decomp::RegionAdjacency adjacency (graph, labels);
  pcl::decomp::mergeLightRegions (adjacency, static_cast<double> (min_size));
  adjacency.relabel (labels);
  return pcl::decomp::compactLabels (labels);
}

void
mergeParts (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::decomp::CsrGraph& graph,
            double spacing, const std::vector<char>& concave, const NoiseEstimate& noise,
            const pcl::Indices& tips, const SDAUParameters& par, std::vector<int>& labels)
{
  const std::size_t min_size = par.minPartPoints (points.size ());
  const bool limb_boundaries = noise.heavy && par.noise.limb_window > 0.0;
  LimbContext limbs;
  limbs.extremities = tips;
  limbs.extremities_known = true;
  mergeSmallRegions (graph, min_size, labels);
  if (limb_boundaries)
  {
    refineLimbBoundaries (points, graph, spacing, par.noise, labels, limbs);
    compactCarrying (labels, limbs.body_of);
  }
  ConcaveMergeCriteria criteria;
  criteria.max_concave_fraction = par.merging.merge_concave_fraction;
  criteria.min_arcs = static_cast<std::size_t> (par.merging.min_boundary_arcs);
  mergeNonConcaveRegions (graph, concave, criteria, limbs, labels);
  mergeSmallRegions (graph, min_size, labels);
  if (limb_boundaries)
  {
    refineLimbBoundaries (points, graph, spacing, par.noise, labels, limbs);
    mergeSmallRegions (graph, min_size, labels);
  }
}

} // namespace detail
} // namespace sdau
} // namespace pcl
