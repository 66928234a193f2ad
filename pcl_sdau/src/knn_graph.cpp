/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/impl/knn_graph.h>
#include <pcl/segmentation/sdau/impl/thread_count.h>

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace pcl
{
namespace sdau
{
namespace detail
{
namespace
{
// Points per kd-tree leaf, a cost constant (the lists are exact whatever it is): small leaves
// prune more, large ones cost fewer node visits. Not tuned.
constexpr std::size_t kKnnLeafSize = 16;

struct CloudAdaptor
{
  const pcl::PointCloud<pcl::PointXYZ>& cloud;

  std::size_t
  kdtree_get_point_count () const { return cloud.size (); }

  float
  kdtree_get_pt (std::size_t i, std::size_t dim) const { return cloud[i].data[dim]; }

  template <class Box>
  bool
  kdtree_get_bbox (Box&) const { return false; }
};

using CloudTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>, CloudAdaptor, 3, std::uint32_t>;

// The k smallest (squared distance, index) pairs, sorted. worstDist () is just above the
// k-th distance, so that the tree also offers the points at that distance and ties go by
// index, whatever order the tree visits them in.
class OrderedNeighbours
{
public:
  using DistanceType = float;
  using IndexType = std::uint32_t;

  OrderedNeighbours (std::size_t k, IndexType* indices, float* dists)
  : k_ (k), indices_ (indices), dists_ (dists)
  {}

  std::size_t
  size () const { return count_; }

  bool
  full () const { return count_ == k_; }

  float
  worstDist () const
  {
    return count_ < k_ ? std::numeric_limits<float>::infinity ()
                       : std::nextafter (dists_[k_ - 1], std::numeric_limits<float>::infinity ());
  }

  bool
  addPoint (float dist, IndexType index)
  {
    std::size_t i = count_;
    if (i == k_ && !(dist < dists_[k_ - 1] || (dist == dists_[k_ - 1] && index < indices_[k_ - 1])))
      return true;
    if (i == k_)
      --i;
    for (; i > 0 && (dists_[i - 1] > dist || (dists_[i - 1] == dist && indices_[i - 1] > index));
         --i)
    {
      dists_[i] = dists_[i - 1];
      indices_[i] = indices_[i - 1];
    }
    dists_[i] = dist;
    indices_[i] = index;
    if (count_ < k_)
      ++count_;
    return true;
  }

private:
  std::size_t k_, count_ = 0;
  IndexType* indices_;
  float* dists_;
};
} // namespace

void
nearestNeighbours (const pcl::PointCloud<pcl::PointXYZ>& points, int k, unsigned int threads,
                   NeighbourLists& knn)
{
  const std::size_t n = points.size ();
  const std::size_t stride = static_cast<std::size_t> (std::max (0, std::min<int> (k, n)));
  knn.indices.assign (n, {});
  knn.sqr_distances.assign (n, {});
  if (n == 0 || stride == 0)
    return;
  const CloudAdaptor adaptor{points};
  const CloudTree tree (3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams (kKnnLeafSize));
  // The queries write into flat arrays and the lists are made afterwards: a million small
  // lists allocated between the queries' own allocations fragment the heap.
  std::vector<std::uint32_t> flat (n * stride);
  std::vector<float> flat_d2 (n * stride);
  threads = threadCount (threads);
#pragma omp parallel for num_threads (threads) schedule (static)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t> (n); ++i)
  {
    OrderedNeighbours result (stride, &flat[i * stride], &flat_d2[i * stride]);
    tree.findNeighbors (result, points[i].data, nanoflann::SearchParams ());
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    knn.indices[i].assign (flat.begin () + i * stride, flat.begin () + (i + 1) * stride);
    knn.sqr_distances[i].assign (flat_d2.begin () + i * stride,
                                 flat_d2.begin () + (i + 1) * stride);
  }
}

std::vector<int>
voteLabels (const pcl::PointCloud<pcl::PointXYZ>& sample, const std::vector<int>& sample_labels,
            const pcl::PointCloud<pcl::PointXYZ>& points, int k, unsigned int threads)
{
  const std::size_t n = points.size ();
  const std::size_t voters = static_cast<std::size_t> (std::max (1, std::min<int> (k, sample.size ())));
  std::vector<int> labels (n, -1);
  if (sample.empty ())
    return labels;
  const CloudAdaptor adaptor{sample};
  const CloudTree tree (3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams (kKnnLeafSize));
  threads = threadCount (threads);
#pragma omp parallel num_threads (threads)
  {
    std::vector<std::uint32_t> found (voters);
    std::vector<float> found_d2 (voters);
#pragma omp for schedule (static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t> (n); ++i)
    {
      OrderedNeighbours result (voters, found.data (), found_d2.data ());
      tree.findNeighbors (result, points[i].data, nanoflann::SearchParams ());
      // The most votes; among labels with as many, the one of the nearest voter (the
      // voters come by increasing distance). Unlabelled voters do not vote.
      int best = -1, best_votes = 0;
      for (std::size_t a = 0; a < result.size (); ++a)
      {
        const int label = sample_labels[found[a]];
        if (label < 0 || label == best)
          continue;
        int votes = 0;
        for (std::size_t b = 0; b < result.size (); ++b)
          votes += sample_labels[found[b]] == label;
        if (votes > best_votes)
        {
          best = label;
          best_votes = votes;
        }
      }
      labels[i] = best;
    }
  }
  return labels;
}

pcl::decomp::CsrGraph
buildKnnGraph (const std::vector<pcl::Indices>& neighbours,
               const std::vector<std::vector<float>>& sqr_distances, double max_distance,
               unsigned int threads)
{
  const std::size_t n = neighbours.size ();
  const double max_sqr = max_distance > 0.0 ? max_distance * max_distance : -1.0;
  auto kept = [&] (std::size_t i, std::size_t j) {
    const pcl::index_t t = neighbours[i][j];
    if (t == static_cast<pcl::index_t> (i) || t < 0 || static_cast<std::size_t> (t) >= n)
      return false;
    const double d2 = sqr_distances[i][j];
    return std::isfinite (d2) && !(max_sqr > 0.0 && d2 > max_sqr);
  };
  // Each kept pair goes into both rows; counting first fills the rows in place, without
  // a global sort of all arcs (the kNN is not symmetric, so rows may hold a pair twice).
  std::vector<pcl::index_t> offsets (n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < neighbours[i].size (); ++j)
      if (kept (i, j))
      {
        ++offsets[i + 1];
        ++offsets[neighbours[i][j] + 1];
      }
  for (std::size_t v = 0; v < n; ++v)
    offsets[v + 1] += offsets[v];
  // Rows hold the squared float distances (half the memory of a double length; the order
  // and the final lengths are the same).
  std::vector<std::pair<pcl::index_t, float>> rows (offsets[n]);
  {
    std::vector<pcl::index_t> fill (offsets.begin (), offsets.end () - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < neighbours[i].size (); ++j)
        if (kept (i, j))
        {
          const pcl::index_t t = neighbours[i][j];
          const float d2 = sqr_distances[i][j];
          rows[fill[i]++] = {t, d2};
          rows[fill[t]++] = {static_cast<pcl::index_t> (i), d2};
        }
  }
  // Sort and deduplicate each row; the two copies of a pair have the same length.
  std::vector<pcl::index_t> row_size (n, 0);
  threads = threadCount (threads);
#pragma omp parallel for num_threads (threads) schedule (static)
  for (std::ptrdiff_t v = 0; v < static_cast<std::ptrdiff_t> (n); ++v)
  {
    const auto first = rows.begin () + offsets[v], last = rows.begin () + offsets[v + 1];
    std::sort (first, last, [] (const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : a.second < b.second;
    });
    row_size[v] = static_cast<pcl::index_t> (
        std::unique (first, last,
                     [] (const auto& a, const auto& b) { return a.first == b.first; }) -
        first);
  }
  std::vector<pcl::index_t> csr_offsets (n + 1, 0);
  for (std::size_t v = 0; v < n; ++v)
    csr_offsets[v + 1] = csr_offsets[v] + row_size[v];
  std::vector<pcl::index_t> targets (csr_offsets[n]);
  std::vector<double> weights (csr_offsets[n]);
  for (std::size_t v = 0; v < n; ++v)
    for (pcl::index_t a = 0; a < row_size[v]; ++a)
    {
      targets[csr_offsets[v] + a] = rows[offsets[v] + a].first;
      weights[csr_offsets[v] + a] = std::sqrt (static_cast<double> (rows[offsets[v] + a].second));
    }
  return pcl::decomp::CsrGraph (std::move (csr_offsets), std::move (targets),
                                std::move (weights));
}

pcl::decomp::CsrGraph
renumberGraph (const pcl::decomp::CsrGraph& graph, const std::vector<pcl::index_t>& new_id)
{
  const std::size_t n = graph.numNodes ();
  if (new_id.size () != n)
    return pcl::decomp::CsrGraph ();
  std::vector<pcl::index_t> offsets (n + 1, 0);
  for (std::size_t v = 0; v < n; ++v)
    offsets[new_id[v] + 1] = graph.degree (static_cast<pcl::index_t> (v));
  for (std::size_t v = 0; v < n; ++v)
    offsets[v + 1] += offsets[v];
  std::vector<pcl::index_t> targets (graph.numArcs ());
  std::vector<double> weights (graph.numArcs ());
  std::vector<std::pair<pcl::index_t, double>> row;
  for (std::size_t v = 0; v < n; ++v)
  {
    row.clear ();
    for (pcl::index_t a = graph.begin (static_cast<pcl::index_t> (v));
         a < graph.end (static_cast<pcl::index_t> (v)); ++a)
      row.emplace_back (new_id[graph.target (a)], graph.weight (a));
    std::sort (row.begin (), row.end ());
    pcl::index_t out = offsets[new_id[v]];
    for (const auto& arc : row)
    {
      targets[out] = arc.first;
      weights[out++] = arc.second;
    }
  }
  return pcl::decomp::CsrGraph (std::move (offsets), std::move (targets), std::move (weights));
}

double
meanSpacing (const std::vector<pcl::Indices>& neighbours,
             const std::vector<std::vector<float>>& sqr_distances)
{
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < neighbours.size (); ++i)
  {
    float best = -1.0f;
    for (std::size_t j = 0; j < neighbours[i].size (); ++j)
    {
      const float d2 = sqr_distances[i][j];
      if (neighbours[i][j] != static_cast<pcl::index_t> (i) && d2 > 0.0f && std::isfinite (d2) &&
          (best < 0.0f || d2 < best))
        best = d2;
    }
    if (best > 0.0f)
    {
      sum += std::sqrt (best);
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

double
medianNeighbourhoodRadius (const std::vector<std::vector<float>>& sqr_distances)
{
  std::vector<float> radius;
  radius.reserve (sqr_distances.size ());
  for (const auto& d : sqr_distances)
    if (!d.empty ())
      radius.push_back (*std::max_element (d.begin (), d.end ()));
  if (radius.empty ())
    return 0.0;
  auto mid = radius.begin () + radius.size () / 2;
  std::nth_element (radius.begin (), mid, radius.end ());
  return std::sqrt (*mid);
}

pcl::decomp::CsrGraph
neighbourGraph (const NeighbourLists& knn, double spacing,
                const SDAUParameters::Graph& parameters, unsigned int threads)
{
  const double max_distance =
      parameters.max_neighbour_distance > 0.0
          ? parameters.max_neighbour_distance * spacing
          : parameters.neighbour_radius_factor * medianNeighbourhoodRadius (knn.sqr_distances);
  return buildKnnGraph (knn.indices, knn.sqr_distances, max_distance, threads);
}

} // namespace detail
} // namespace sdau
} // namespace pcl
