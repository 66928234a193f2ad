/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/segmentation/sdau_skeleton.h>
#include <pcl/segmentation/sdau/impl/knn_graph.h>
#include <pcl/segmentation/sdau/impl/work_points.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

template <typename PointT>
void
pcl::SDAUSkeletonExtraction<PointT>::clearResults ()
{
  res_ = pcl::sdau::detail::SkeletonResults ();
  graph_ = pcl::decomp::CsrGraph ();
  spacing_ = 0.0;
  processed_.clear ();
  markers_.clear ();
  centrality_sources_.clear ();
  core_point_ = -1;
}

template <typename PointT>
bool
pcl::SDAUSkeletonExtraction<PointT>::setParameters (const SDAUSkeletonParameters& parameters)
{
  const std::string error = parameters.validate ();
  if (!error.empty ())
  {
    PCL_ERROR ("[pcl::SDAUSkeletonExtraction::setParameters] %s\n", error.c_str ());
    return false;
  }
  parameters_ = parameters;
  return true;
}

template <typename PointT>
bool
pcl::SDAUSkeletonExtraction<PointT>::checkInput () const
{
  const char* where = "[pcl::SDAUSkeletonExtraction::compute]";
  const std::size_t n = indices_->size ();
  if (n == 0)
  {
    PCL_ERROR ("%s the input has no points\n", where);
    return false;
  }
  if (labels_.size () != input_->size ())
  {
    PCL_ERROR ("%s %zu labels for %zu points\n", where, labels_.size (), input_->size ());
    return false;
  }
  if (input_normals_ && input_normals_->size () != input_->size ())
  {
    PCL_ERROR ("%s %zu normals for %zu points\n", where, input_normals_->size (), input_->size ());
    return false;
  }
  // A k beyond the locality limit or the n - 1 neighbours the points have is clamped as in
  // SDAUSegmentation; fewer points than the smallest k (4) + 1 are refused.
  const int k = sdau::detail::clampedNeighbours (parameters_.graph.neighbours, n, 5);
  if (k != parameters_.graph.neighbours)
    PCL_WARN ("%s %d neighbours asked for; %zu points and the limit of %d give k = %d\n", where,
              parameters_.graph.neighbours, n, sdau::kMaxNeighbours, k);
  if (n < static_cast<std::size_t> (k) + 1)
  {
    PCL_ERROR ("%s %zu points, fewer than k + 1 = %d\n", where, n, k + 1);
    return false;
  }
  return sdau::detail::checkIndices (*input_, *indices_, where);
}

template <typename PointT>
bool
pcl::SDAUSkeletonExtraction<PointT>::compute ()
{
  const char* where = "[pcl::SDAUSkeletonExtraction::compute]";
  clearResults ();
  if (!input_)
  {
    PCL_ERROR ("%s no input cloud\n", where);
    return false;
  }
  if (!initCompute ())
  {
    PCL_ERROR ("%s initialisation failed\n", where);
    return false;
  }
  const auto fail = [&] () {
    clearResults ();
    deinitCompute ();
    return false;
  };
  sdau::detail::WorkPoints work;
  pcl::PointCloud<pcl::PointXYZ>::Ptr points (new pcl::PointCloud<pcl::PointXYZ>);
  sdau::detail::SkeletonInput in;
  if (!checkInput () ||
      !sdau::detail::makeWorkPoints (*input_, *indices_, false, where, work, *points) ||
      !sdau::detail::toWork (work, user_markers_, where, in.markers))
    return fail ();
  const auto start = std::chrono::steady_clock::now ();
  const std::clock_t start_cpu = std::clock ();
  if (!makeGraph (work, *points))
    return fail ();
  const double knn_ms =
      std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start).count ();
  const double knn_cpu_ms = 1000.0 * static_cast<double> (std::clock () - start_cpu) / CLOCKS_PER_SEC;
  in.points = points;
  gatherInput (work, in);
  if (!sdau::detail::runSkeletonPipeline (in, graph_, parameters_, res_))
    return fail ();
  res_.timings.knn = knn_ms;
  res_.timings.total += knn_ms;
  res_.cpu_timings.knn = knn_cpu_ms;
  res_.cpu_timings.total += knn_cpu_ms;
  processed_ = *indices_;
  mapToInput ();
  deinitCompute ();
  return true;
}

template <typename PointT>
bool
pcl::SDAUSkeletonExtraction<PointT>::makeGraph (const sdau::detail::WorkPoints& work,
                                                const pcl::PointCloud<pcl::PointXYZ>& points)
{
  const char* where = "[pcl::SDAUSkeletonExtraction::compute]";
  const std::size_t n = work.input.size ();
  if (input_graph_.numNodes () > 0)
  {
    if (input_graph_.numNodes () != n || !(input_spacing_ > 0.0))
    {
      PCL_ERROR ("%s the given kNN graph has %zu nodes for %zu points (or spacing <= 0)\n", where,
                 input_graph_.numNodes (), n);
      return false;
    }
    graph_ = input_graph_;
    spacing_ = input_spacing_;
    return true;
  }
  const int k = sdau::detail::clampedNeighbours (parameters_.graph.neighbours, n, 5);
  sdau::detail::NeighbourLists knn;
  if (!search_)
    sdau::detail::nearestNeighbours (points, k + 1, 1, knn);
  else
    searchNeighbours (work, k, knn);
  spacing_ = sdau::detail::meanSpacing (knn.indices, knn.sqr_distances);
  if (!(spacing_ > 0.0))
  {
    PCL_ERROR ("%s all points coincide: no point spacing\n", where);
    return false;
  }
  // As in SDAUSegmentation: long arcs would join parts that only nearly touch.
  const double max_distance = parameters_.graph.neighbour_radius_factor *
                              sdau::detail::medianNeighbourhoodRadius (knn.sqr_distances);
  graph_ = sdau::detail::buildKnnGraph (knn.indices, knn.sqr_distances, max_distance);
  return true;
}

template <typename PointT>
void
pcl::SDAUSkeletonExtraction<PointT>::searchNeighbours (const sdau::detail::WorkPoints& work,
                                                       int k, sdau::detail::NeighbourLists& knn)
{
  search_->setInputCloud (input_, indices_);
  const std::size_t n = work.input.size ();
  knn.indices.resize (n);
  knn.sqr_distances.resize (n);
  for (std::size_t w = 0; w < n; ++w)
  {
    pcl::Indices& nn = knn.indices[w];
    std::vector<float>& d2 = knn.sqr_distances[w];
    search_->nearestKSearch ((*input_)[work.input[w]], k + 1, nn, d2);
    std::size_t kept = 0;
    for (std::size_t j = 0; j < nn.size (); ++j)
      if (work.to_work[nn[j]] >= 0)
      {
        nn[kept] = work.to_work[nn[j]];
        d2[kept++] = d2[j];
      }
    nn.resize (kept);
    d2.resize (kept);
  }
}

template <typename PointT>
void
pcl::SDAUSkeletonExtraction<PointT>::gatherInput (const sdau::detail::WorkPoints& work,
                                                  sdau::detail::SkeletonInput& in) const
{
  in.spacing = spacing_;
  in.labels.resize (work.input.size ());
  for (std::size_t w = 0; w < work.input.size (); ++w)
    in.labels[w] = labels_[work.input[w]];
  if (input_normals_)
    sdau::detail::gatherWork (work, *input_normals_, in.normals);
  else if (pcl::traits::has_normal_v<PointT> &&
           !sdau::detail::gatherPointNormals (work, *input_, in.normals))
    PCL_WARN ("[pcl::SDAUSkeletonExtraction::compute] the points' normals are not all finite and "
              "non-zero: they are estimated\n");
}

template <typename PointT>
void
pcl::SDAUSkeletonExtraction<PointT>::mapToInput ()
{
  auto toInput = [&] (pcl::index_t v) { return v >= 0 ? processed_[v] : v; };
  for (Skeleton* s : {&res_.initial, &res_.contracted, &res_.smoothed, &res_.simplified})
    for (auto& v : s->source)
      v = toInput (v);
  // Sorted again: setIndices need not be increasing.
  for (auto& node : res_.graph.nodes)
  {
    for (auto& m : node.markers)
      m = toInput (m);
    std::sort (node.markers.begin (), node.markers.end ());
  }
  for (auto& loop : res_.loops)
  {
    for (auto& v : loop.points)
      v = toInput (v);
    std::sort (loop.points.begin (), loop.points.end ());
    loop.closing_point = toInput (loop.closing_point);
  }
  res_.graph.core_point = toInput (res_.graph.core_point);
  core_point_ = toInput (res_.core_point);
  for (const auto m : res_.markers)
    markers_.push_back (toInput (m));
  for (const auto q : res_.centrality_sources)
    centrality_sources_.push_back (toInput (q));
}

#define PCL_INSTANTIATE_SDAUSkeletonExtraction(T)                                              \
  template class PCL_EXPORTS pcl::SDAUSkeletonExtraction<T>;
