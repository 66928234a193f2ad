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

namespace
{
/** Nodes ordered by decreasing curvature (NaN lowest; ties: index). */
struct CurvatureOrder
{
  const std::vector<float>& curvature;

  float
  value (pcl::index_t v) const
  {
    const float c = v < static_cast<pcl::index_t> (curvature.size ()) ? curvature[v] : 0.0f;
    return std::isfinite (c) ? c : -std::numeric_limits<float>::max ();
  }

  bool
  operator() (pcl::index_t a, pcl::index_t b) const
  {
    return value (a) != value (b) ? value (a) > value (b) : a < b;
  }

  /** All n nodes in this order. */
  pcl::Indices
  sorted (std::size_t n) const
  {
    pcl::Indices nodes (n);
    for (std::size_t v = 0; v < n; ++v)
      nodes[v] = static_cast<pcl::index_t> (v);
    std::sort (nodes.begin (), nodes.end (), *this);
    return nodes;
  }
};

/** The valid seeds, each once, in curvature order. */
pcl::Indices
orderedSeeds (const pcl::Indices& seeds, std::size_t n, const CurvatureOrder& higher)
{
  pcl::Indices sorted;
  for (const auto s : seeds)
    if (s >= 0 && static_cast<std::size_t> (s) < n)
      sorted.push_back (s);
  std::sort (sorted.begin (), sorted.end ());
  sorted.erase (std::unique (sorted.begin (), sorted.end ()), sorted.end ());
  std::sort (sorted.begin (), sorted.end (), higher);
  return sorted;
}

/** The points no region reached: the label of the nearest labelled point along the graph;
  * components without any labelled point each grow from their own maximum (by_curvature
  * order), ignoring stops. Returns the new region count. */
int
labelUnreached (const pcl::decomp::CsrGraph& graph, const pcl::Indices& by_curvature,
                std::vector<int>& labels, int count)
{
  const std::size_t n = graph.numNodes ();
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
} // namespace

int
growRegions (const pcl::decomp::CsrGraph& graph, const std::vector<float>& curvature,
             const std::vector<char>& stop, const pcl::Indices& seeds, std::vector<int>& labels,
             const std::vector<float>& node_cost)
{
  const std::size_t n = graph.numNodes ();
  labels.assign (n, -1);
  if (n == 0)
    return 0;
  const CurvatureOrder higher{curvature};
  auto isStop = [&] (pcl::index_t v) {
    return v < static_cast<pcl::index_t> (stop.size ()) && stop[v] != 0;
  };
  const pcl::Indices sorted_seeds = orderedSeeds (seeds, n, higher);
  // Restart candidates in order of decreasing curvature; a cursor walks it once.
  const pcl::Indices by_curvature = higher.sorted (n);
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

  return labelUnreached (graph, by_curvature, labels, count);
}

int
growRegionsSeedBySeed (const pcl::PointCloud<pcl::PointXYZ>& points,
                       const pcl::decomp::CsrGraph& graph, const std::vector<float>& curvature,
                       const std::vector<char>& stop, const std::vector<float>& variation_variance,
                       double variation_threshold, double seed_radius, const pcl::Indices& markers,
                       std::vector<int>& labels)
{
  const std::size_t n = graph.numNodes ();
  labels.assign (n, -1);
  if (n == 0)
    return 0;
  const CurvatureOrder higher{curvature};
  auto grows = [&] (pcl::index_t v) {
    return labels[v] < 0 && !(v < static_cast<pcl::index_t> (stop.size ()) && stop[v] != 0);
  };
  // Breadth first from the seed through the points that grow; a region is done before the
  // next starts, so the order inside it does not matter.
  std::vector<pcl::index_t> queue;
  auto flood = [&] (pcl::index_t seed, int region) {
    queue.assign (1, seed);
    labels[seed] = region;
    for (std::size_t q = 0; q < queue.size (); ++q)
      for (pcl::index_t a = graph.begin (queue[q]); a < graph.end (queue[q]); ++a)
      {
        const pcl::index_t v = graph.target (a);
        if (grows (v))
        {
          labels[v] = region;
          queue.push_back (v);
        }
      }
  };
  // The marker's neighbours: the points within seed_radius reached through the graph.
  std::vector<char> in_ball (n, 0);
  std::vector<pcl::index_t> ball;
  auto seedNear = [&] (pcl::index_t marker) {
    const Eigen::Vector3f centre = points[marker].getVector3fMap ();
    const auto r2 = static_cast<float> (seed_radius * seed_radius);
    ball.assign (1, marker);
    in_ball[marker] = 1;
    pcl::index_t best = -1;
    for (std::size_t q = 0; q < ball.size (); ++q)
    {
      const pcl::index_t u = ball[q];
      const bool smooth = variation_variance.empty () || variation_variance[u] < variation_threshold;
      if (grows (u) && smooth && (best < 0 || higher (u, best)))
        best = u;
      for (pcl::index_t a = graph.begin (u); a < graph.end (u); ++a)
      {
        const pcl::index_t v = graph.target (a);
        if (!in_ball[v] && (points[v].getVector3fMap () - centre).squaredNorm () <= r2)
        {
          in_ball[v] = 1;
          ball.push_back (v);
        }
      }
    }
    for (const auto v : ball)
      in_ball[v] = 0;
    return best;
  };

  int count = 0;
  for (const auto marker : orderedSeeds (markers, n, higher))
  {
    const pcl::index_t seed = seedNear (marker);
    if (seed >= 0)
      flood (seed, count++);
  }
  const pcl::Indices by_curvature = higher.sorted (n);
  for (const auto v : by_curvature)
    if (grows (v))
      flood (v, count++);
  return labelUnreached (graph, by_curvature, labels, count);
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
      par.growing.unit_points > 0.0
          ? spacing * std::sqrt (std::max (1.0, static_cast<double> (n) / par.growing.unit_points))
          : spacing;
  const double max_depth = par.growing.max_concave_depth;
  if (par.growing.fold_angle > 0.0 && !(noise.heavy && par.noise.drop_folds))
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
  if (par.growing.seed_by_seed)
  {
    growRegionsSeedBySeed (points, graph, mean, stop, surface.variation_variance,
                           par.growing.variation_threshold, par.markers.marker_distance * spacing,
                           markers, growth.labels);
    return growth;
  }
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
  if (noise.heavy && par.noise.reseed_trapped && fit_radius > 0.0 &&
      reseedTrappedMarkers (graph, markers, growth.labels, par.minPartPoints (n), fit_radius,
                            cost))
    growRegions (graph, mean, std::vector<char> (), markers, growth.labels, cost);
  return growth;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
