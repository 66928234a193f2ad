/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/minima_rule_growing.h>

#include <pcl/decomp/dijkstra.h>
#include <pcl/segmentation/sdau/detail/crease_folds.h>

#include <pcl/features/cubic_curvature_estimation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

namespace pcl
{
namespace sdau
{
namespace detail
{

std::vector<char>
minimaRuleBoundary (const std::vector<float>& k2, const std::vector<float>& variation,
                    double spacing, double concavity_threshold, double variation_threshold,
                    std::vector<char>& concave)
{
  const std::size_t n = k2.size ();
  std::vector<char> stop (n, 0);
  concave.assign (n, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (std::isfinite (k2[i]) && k2[i] * spacing < -concavity_threshold)
      concave[i] = stop[i] = 1;
    if (i < variation.size () && variation[i] > variation_threshold)
      stop[i] = 1;
  }
  return stop;
}

int
growRegions (const pcl::decomp::CsrGraph& graph, const std::vector<float>& curvature,
             const std::vector<char>& stop, const pcl::Indices& seeds, std::vector<int>& labels,
             const std::vector<float>& node_cost)
{
  const std::size_t n = graph.numNodes ();
  labels.assign (n, -1);
  if (n == 0)
    return 0;
  auto curv = [&] (pcl::index_t v) {
    const float c = v < static_cast<pcl::index_t> (curvature.size ()) ? curvature[v] : 0.0f;
    return std::isfinite (c) ? c : -std::numeric_limits<float>::max ();
  };
  auto higher = [&] (pcl::index_t a, pcl::index_t b) {
    return curv (a) != curv (b) ? curv (a) > curv (b) : a < b;
  };
  auto isStop = [&] (pcl::index_t v) {
    return v < static_cast<pcl::index_t> (stop.size ()) && stop[v] != 0;
  };

  pcl::Indices sorted_seeds;
  for (const auto s : seeds)
    if (s >= 0 && static_cast<std::size_t> (s) < n)
      sorted_seeds.push_back (s);
  std::sort (sorted_seeds.begin (), sorted_seeds.end ());
  sorted_seeds.erase (std::unique (sorted_seeds.begin (), sorted_seeds.end ()),
                      sorted_seeds.end ());
  std::sort (sorted_seeds.begin (), sorted_seeds.end (), higher);

  // Restart candidates in order of decreasing curvature; a cursor walks it once.
  pcl::Indices by_curvature (n);
  for (std::size_t v = 0; v < n; ++v)
    by_curvature[v] = static_cast<pcl::index_t> (v);
  std::sort (by_curvature.begin (), by_curvature.end (), higher);
  std::size_t cursor = 0;

  // The heap is ordered by (path length, node, region). A node's entry is only pushed when it
  // beats the best one pushed for it so far (length, then region): the entries left out
  // could never pop first, so the labels are those of pushing every arc, with far fewer
  // entries than arcs.
  using Entry = std::tuple<double, pcl::index_t, int>; // path length, node, region
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::vector<std::pair<double, int>> best (
      n, {std::numeric_limits<double>::infinity (), std::numeric_limits<int>::max ()});
  auto push = [&] (double d, pcl::index_t v, int region) {
    const std::pair<double, int> entry (d, region);
    if (!(entry < best[v]))
      return;
    best[v] = entry;
    heap.emplace (d, v, region);
  };
  std::vector<char> is_seed (n, 0);
  int count = 0;
  for (const auto s : sorted_seeds)
  {
    push (0.0, s, count++);
    is_seed[s] = 1;
  }
  for (;;)
  {
    while (!heap.empty ())
    {
      const auto [d, u, region] = heap.top ();
      heap.pop ();
      if (labels[u] >= 0)
        continue;
      labels[u] = region;
      if (isStop (u) && !is_seed[u])
        continue;
      for (pcl::index_t a = graph.begin (u); a < graph.end (u); ++a)
      {
        const pcl::index_t v = graph.target (a);
        if (labels[v] < 0)
          push (d + graph.weight (a) * (node_cost.empty () ? 1.0 : node_cost[v]), v, region);
      }
    }
    while (cursor < n && (labels[by_curvature[cursor]] >= 0 || isStop (by_curvature[cursor])))
      ++cursor;
    if (cursor == n)
      break;
    const pcl::index_t s = by_curvature[cursor];
    is_seed[s] = 1;
    push (0.0, s, count++);
  }

  // Stop points not reached from any region: nearest labelled point along the graph.
  pcl::Indices labelled;
  bool missing = false;
  for (std::size_t v = 0; v < n; ++v)
  {
    if (labels[v] >= 0)
      labelled.push_back (static_cast<pcl::index_t> (v));
    else
      missing = true;
  }
  if (missing && !labelled.empty ())
  {
    pcl::decomp::DijkstraSearch search (graph);
    search.run (labelled);
    for (std::size_t v = 0; v < n; ++v)
      if (labels[v] < 0 && search.origin (static_cast<pcl::index_t> (v)) >= 0)
        labels[v] = labels[search.origin (static_cast<pcl::index_t> (v))];
  }
  // Components made only of stop points: each grows from its own maximum, ignoring stops.
  for (const auto s : by_curvature)
  {
    if (labels[s] >= 0)
      continue;
    const int region = count++;
    std::vector<pcl::index_t> stack{s};
    labels[s] = region;
    while (!stack.empty ())
    {
      const pcl::index_t u = stack.back ();
      stack.pop_back ();
      for (pcl::index_t a = graph.begin (u); a < graph.end (u); ++a)
        if (labels[graph.target (a)] < 0)
        {
          labels[graph.target (a)] = region;
          stack.push_back (graph.target (a));
        }
    }
  }
  return count;
}

Growth
growParts (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::decomp::CsrGraph& graph,
           double spacing, const SurfaceEstimate& surface, const NoiseEstimate& noise,
           double fit_radius, const pcl::Indices& markers, const SDAUParameters& par)
{
  Growth growth;
  const std::size_t n = points.size ();
  std::vector<float> k2 (n), mean (n);
  for (std::size_t i = 0; i < n; ++i)
  {
    k2[i] = surface.curvatures[i].pc2;
    mean[i] = pcl::meanCurvature (surface.curvatures[i]);
  }
  double threshold = par.growing.concavity_threshold;
  if (par.noise.adaptive_scale)
  {
    // Above the fits' curvature noise, converted to the spacing the minima rule uses.
    const double to_spacing = noise.scale.spacing > 0.0 ? spacing / noise.scale.spacing : 1.0;
    threshold = std::max (threshold, par.growing.noise_factor * noise.scale.curvature_floor *
                                         to_spacing);
  }
  else if (par.growing.noise_factor > 0.0 && !surface.variation.empty ())
    threshold = std::max (threshold, par.growing.noise_factor * 0.5 *
                                         std::sqrt (static_cast<float> (noise.level)));
  growth.threshold = threshold;
  const double unit =
      spacing * std::sqrt (std::max (1.0, static_cast<double> (n) / par.growing.unit_points));
  const double max_depth = par.growing.max_concave_depth;
  if (par.growing.fold_angle > 0.0 && !noise.heavy)
  {
    const std::vector<char> fold =
        findConcaveFolds (points, surface.normals, graph, par.growing.fold_angle);
    const auto deepest = static_cast<float> (-max_depth * threshold / unit);
    for (std::size_t i = 0; i < n; ++i)
      if (fold[i] && !(k2[i] <= deepest))
        k2[i] = deepest;
  }
  const std::vector<char> stop = minimaRuleBoundary (
      k2, surface.variation, unit, threshold, par.growing.variation_threshold, growth.concave);
  if (!(par.growing.concave_penalty > 0.0))
  {
    growRegions (graph, mean, stop, markers, growth.labels);
    return growth;
  }
  std::vector<float> cost (n, 1.0f);
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite (k2[i]) && k2[i] < 0.0f)
      cost[i] = static_cast<float> (
          1.0 + par.growing.concave_penalty * std::min (max_depth, -k2[i] * unit / threshold));
  growRegions (graph, mean, std::vector<char> (), markers, growth.labels, cost);
  if (noise.heavy && fit_radius > 0.0 &&
      reseedTrappedMarkers (graph, markers, growth.labels, par.minPartPoints (n), fit_radius,
                            cost))
    growRegions (graph, mean, std::vector<char> (), markers, growth.labels, cost);
  return growth;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
