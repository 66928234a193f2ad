/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/heavy_noise.h>

#include <pcl/decomp/dijkstra.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>

namespace pcl
{
namespace sdau
{
namespace detail
{

NoiseEstimate
estimateNoise (const pcl::PointCloud<pcl::PointXYZ>& points,
               const std::vector<pcl::Indices>& neighbours, const std::vector<float>& variation,
               const SDAUParameters::Noise& parameters, unsigned int threads)
{
  NoiseEstimate noise;
  if (!variation.empty ())
  {
    std::vector<float> kp (variation);
    std::nth_element (kp.begin (), kp.begin () + kp.size () / 2, kp.end ());
    noise.level = std::max (0.0f, kp[kp.size () / 2]);
  }
  noise.heavy = noise.level > parameters.heavy_noise_level;
  if (noise.heavy)
    noise.thickness = layerThickness (points, neighbours, variation, threads);
  return noise;
}

FitNeighbourhoods
fitNeighbourhoods (const pcl::PointCloud<pcl::PointXYZ>& points,
                   const std::vector<pcl::Indices>& neighbours, const NoiseEstimate& noise,
                   const SDAUParameters::Noise& parameters, unsigned int threads)
{
  FitNeighbourhoods fit;
  const std::size_t n = points.size ();
  fit.neighbours = neighbours.empty () ? 0 : static_cast<int> (neighbours[0].size ());
  if (neighbours.empty ())
    return fit;
  int k_wide = 0; // the wider fits' size (0: none)
  if (parameters.adaptive_scale)
  {
    if (noise.scale.fit_neighbours > static_cast<int> (neighbours[0].size ()))
      k_wide = noise.scale.fit_neighbours;
  }
  else if (parameters.noise_neighbours > 1 && noise.heavy)
    k_wide = static_cast<int> (std::min<std::size_t> (
        n, static_cast<std::size_t> (parameters.noise_neighbours) * neighbours[0].size ()));
  if (k_wide == 0)
    return fit;
  pcl::PointCloud<pcl::PointXYZ>::Ptr shared (new pcl::PointCloud<pcl::PointXYZ> (points));
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud (shared);
  fit.wide.resize (n);
  std::vector<float> radius (n, 0.0f);
#pragma omp parallel num_threads (threads)
  {
    std::vector<float> d2;
#pragma omp for schedule (static)
    for (std::ptrdiff_t t = 0; t < static_cast<std::ptrdiff_t> (n); ++t)
    {
      tree.nearestKSearch ((*shared)[t], k_wide, fit.wide[t], d2);
      radius[t] = d2.empty () ? 0.0f : std::sqrt (d2.back ());
    }
  }
  std::nth_element (radius.begin (), radius.begin () + n / 2, radius.end ());
  fit.radius = radius[n / 2];
  fit.neighbours = k_wide;
  return fit;
}

double
layerThickness (const pcl::PointCloud<pcl::PointXYZ>& points,
                const std::vector<pcl::Indices>& neighbours, const std::vector<float>& variation,
                unsigned int threads)
{
  const auto n = static_cast<std::ptrdiff_t> (std::min (neighbours.size (), variation.size ()));
  if (n == 0)
    return 0.0;
  std::vector<double> smallest (n, 0.0);
#pragma omp parallel for num_threads (threads) schedule (static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
  {
    const pcl::Indices& nb = neighbours[i];
    if (nb.empty ())
      continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero ();
    double sum2 = 0.0;
    for (const auto q : nb)
    {
      const Eigen::Vector3d d =
          (points[q].getVector3fMap () - points[i].getVector3fMap ()).cast<double> ();
      sum += d;
      sum2 += d.squaredNorm ();
    }
    const double m = static_cast<double> (nb.size ());
    const double trace = std::max (0.0, sum2 / m - (sum / m).squaredNorm ());
    smallest[i] = variation[i] * trace;
  }
  std::nth_element (smallest.begin (), smallest.begin () + n / 2, smallest.end ());
  return std::sqrt (smallest[n / 2]);
}

std::vector<char>
noiseCaps (const pcl::decomp::CsrGraph& graph, const std::vector<double>& field,
           const pcl::Indices& tips, double depth)
{
  std::vector<char> cap (graph.numNodes (), 0);
  std::vector<pcl::index_t> stack;
  for (const auto t : tips)
  {
    const double level = field[t] - depth;
    // A node in an earlier tip's cap may belong to this one too: each cap is walked on its own.
    std::vector<pcl::index_t> visited{t};
    stack.assign (1, t);
    cap[t] |= 2;
    while (!stack.empty ())
    {
      const pcl::index_t u = stack.back ();
      stack.pop_back ();
      for (pcl::index_t a = graph.begin (u); a < graph.end (u); ++a)
      {
        const pcl::index_t v = graph.target (a);
        if (!(cap[v] & 2) && field[v] >= level)
        {
          cap[v] |= 2;
          visited.push_back (v);
          stack.push_back (v);
        }
      }
    }
    for (const auto v : visited)
      cap[v] = 1;
  }
  return cap;
}

bool
reseedTrappedMarkers (const pcl::decomp::CsrGraph& graph, const pcl::Indices& markers,
                      const std::vector<int>& labels, std::size_t min_size, double radius,
                      std::vector<float>& cost)
{
  std::vector<std::size_t> size;
  for (const int l : labels)
    if (l >= 0)
    {
      if (static_cast<std::size_t> (l) >= size.size ())
        size.resize (l + 1, 0);
      ++size[l];
    }
  pcl::decomp::DijkstraSearch search (graph);
  pcl::decomp::DijkstraSearch::Options bounded;
  bounded.max_distance = radius;
  bool reseeded = false;
  for (const auto m : markers)
  {
    if (labels[m] < 0 || size[labels[m]] >= min_size)
      continue;
    search.run ({m}, bounded);
    for (const auto v : search.settled ())
      cost[v] = 0.0f;
    reseeded = true;
  }
  return reseeded;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
