/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/segmentation/sdau_segmentation.h>
#include <pcl/decomp/label_compaction.h>
#include <pcl/decomp/part_colors.h>
#include <pcl/segmentation/sdau/impl/knn_graph.h>
#include <pcl/segmentation/sdau/impl/thread_count.h>
#include <pcl/segmentation/sdau/impl/work_points.h>

#include <pcl/console/print.h>
#include <pcl/common/point_tests.h>
#include <pcl/type_traits.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace pcl
{
namespace sdau
{
namespace detail
{
/** \brief Wall-clock milliseconds since start. */
inline double
millisecondsSince (std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - start)
      .count ();
}
} // namespace detail
} // namespace sdau
} // namespace pcl

template <typename PointT>
void
pcl::SDAUSegmentation<PointT>::clearResults ()
{
  labels_.clear ();
  markers_.clear ();
  contour_.clear ();
  hull_.clear ();
  processed_.clear ();
  normals_.clear ();
  curvatures_.clear ();
  variation_.clear ();
  variation_variance_.clear ();
  graph_ = pcl::decomp::CsrGraph ();
  work_graph_ = pcl::decomp::CsrGraph ();
  work_position_.clear ();
  spacing_ = 0.0;
  used_concavity_threshold_ = 0.0;
  noise_level_ = 0.0;
  fit_neighbours_ = 0;
  surface_noise_ = pcl::sdau::SurfaceNoise ();
  projected_ = false;
  timings_ = SDAUStageTimings ();
}

template <typename PointT>
bool
pcl::SDAUSegmentation<PointT>::setParameters (const SDAUParameters& parameters)
{
  const std::string error = parameters.validate ();
  if (!error.empty ())
  {
    PCL_ERROR ("[pcl::SDAUSegmentation::setParameters] %s\n", error.c_str ());
    return false;
  }
  parameters_ = parameters;
  return true;
}

template <typename PointT>
bool
pcl::SDAUSegmentation<PointT>::segment (std::vector<pcl::PointIndices>& parts)
{
  parts.clear ();
  clearResults ();
  const bool ok = progress_.run ([&] { return segmentInput (parts); });
  if (!ok)
  {
    parts.clear ();
    clearResults ();
  }
  return ok;
}

template <typename PointT>
bool
pcl::SDAUSegmentation<PointT>::segmentInput (std::vector<pcl::PointIndices>& parts)
{
  const char* where = "[pcl::SDAUSegmentation::segment]";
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
  // deinitCompute () on every way out, a stop by the progress callback included.
  struct Deinit
  {
    SDAUSegmentation& self;
    ~Deinit () { self.deinitCompute (); }
  } deinit{*this};
  const auto start = std::chrono::steady_clock::now ();
  // The work points are in Morton order: the kNN graph, the Dijkstra runs, the orientation
  // tree and the growth then walk memory in step with space. Every result is mapped back;
  // the steps whose result depends on a scan order get the original one.
  sdau::detail::WorkPoints work;
  sdau::detail::PipelineInput in;
  if (!checkInput () ||
      !sdau::detail::makeWorkPoints (*input_, *indices_, true, where, work, in.points))
    return false;
  sdau::detail::SampledWork whole;
  const bool sampled = sampleWork (work, in.points, whole);
  progress_.report ("neighbours", 0.0);
  findNeighbours (work, in.points, in.neighbours);
  const double knn_ms = sdau::detail::millisecondsSince (start);
  if (!gatherInput (work, in))
    return false;
  sdau::detail::PipelineResults res;
  if (!sdau::detail::runPipeline (in, parameters_, res, progress_))
    return false;
  if (sampled)
    res.labels = sdau::detail::voteLabels (in.points, res.labels, whole.all_points,
                                           parameters_.resolution.transfer_neighbours,
                                           sdau::detail::threadCount (parameters_.run.threads));
  in = sdau::detail::PipelineInput (); // the neighbour lists go before the graph is copied
  storeResults (work, res);
  timings_.knn += knn_ms;
  timings_.total = sdau::detail::millisecondsSince (start);
  assembleParts (sampled ? whole.all : work, res.labels, parts);
  progress_.report ("done", 1.0);
  return true;
}

template <typename PointT>
bool
pcl::SDAUSegmentation<PointT>::gatherInput (const sdau::detail::WorkPoints& work,
                                            sdau::detail::PipelineInput& in) const
{
  const char* where = "[pcl::SDAUSegmentation::segment]";
  if (!sdau::detail::toWork (work, user_markers_, where, in.markers))
    return false;
  if (input_normals_)
    sdau::detail::gatherWork (work, *input_normals_, in.normals);
  else if (pcl::traits::has_normal_v<PointT> &&
           !sdau::detail::gatherPointNormals (work, *input_, in.normals))
    PCL_WARN ("%s the points' normals are not all finite and non-zero: they are estimated\n", where);
  in.scan_order.resize (work.position.size ());
  for (std::size_t w = 0; w < work.position.size (); ++w)
    in.scan_order[work.position[w]] = static_cast<pcl::index_t> (w);
  return true;
}

template <typename PointT>
bool
pcl::SDAUSegmentation<PointT>::checkInput () const
{
  const char* where = "[pcl::SDAUSegmentation::segment]";
  const std::size_t n = indices_->size ();
  if (n == 0)
  {
    PCL_ERROR ("%s the input has no points\n", where);
    return false;
  }
  if (!sdau::detail::checkIndices (*input_, *indices_, where))
    return false;
  if (input_normals_ && input_normals_->size () != input_->size ())
  {
    PCL_ERROR ("%s %zu normals for %zu points\n", where, input_normals_->size (),
               input_->size ());
    return false;
  }
  if (input_normals_)
    for (const auto i : *indices_)
      if (!pcl::isNormalFinite ((*input_normals_)[i]))
      {
        PCL_ERROR ("%s normal %d is not finite\n", where, static_cast<int> (i));
        return false;
      }
  const int k = parameters_.neighboursFor (n);
  if (parameters_.graph.neighbours > 0 && k != parameters_.graph.neighbours)
    PCL_WARN ("%s %d neighbours asked for; %zu points and the limit of %d give k = %d\n", where,
              parameters_.graph.neighbours, n, sdau::kMaxNeighbours, k);
  if (n < static_cast<std::size_t> (k) + 1)
  {
    PCL_ERROR ("%s %zu points, fewer than k + 1 = %d\n", where, n, k + 1);
    return false;
  }
  return true;
}

template <typename PointT>
bool
pcl::SDAUSegmentation<PointT>::sampleWork (sdau::detail::WorkPoints& work,
                                           pcl::PointCloud<pcl::PointXYZ>& points,
                                           sdau::detail::SampledWork& whole) const
{
  const std::size_t n = work.input.size (), most = parameters_.resolution.max_points;
  if (most == 0 || n <= most)
    return false;
  whole.stride = (n + most - 1) / most;
  whole.all = std::move (work);
  whole.all_points = std::move (points);
  work = sdau::detail::WorkPoints ();
  points.clear ();
  work.to_work.assign (whole.all.to_work.size (), -1);
  // (position among the processed indices, sample index): the sample's own positions.
  std::vector<std::pair<pcl::index_t, pcl::index_t>> by_position;
  for (std::size_t w = 0; w < n; w += whole.stride)
  {
    const auto s = static_cast<pcl::index_t> (work.input.size ());
    work.input.push_back (whole.all.input[w]);
    work.to_work[whole.all.input[w]] = s;
    points.push_back (whole.all_points[w]);
    by_position.emplace_back (whole.all.position[w], s);
  }
  std::sort (by_position.begin (), by_position.end ());
  work.position.resize (by_position.size ());
  for (std::size_t r = 0; r < by_position.size (); ++r)
    work.position[by_position[r].second] = static_cast<pcl::index_t> (r);
  return true;
}

template <typename PointT>
void
pcl::SDAUSegmentation<PointT>::findNeighbours (const sdau::detail::WorkPoints& work,
                                               const pcl::PointCloud<pcl::PointXYZ>& points,
                                               sdau::detail::NeighbourLists& knn)
{
  const std::size_t n = work.input.size ();
  const int k = parameters_.neighboursFor (n);
  const unsigned int threads = sdau::detail::threadCount (parameters_.run.threads);
  if (!search_ || n != indices_->size ())
  {
    sdau::detail::nearestNeighbours (points, k + 1, threads, knn);
    return;
  }
  search_->setInputCloud (input_, indices_);
  // Queries are independent and the search is only read: PCL's OMP features share it too.
  // Two passes: the queries write into flat arrays, the lists are made afterwards. The
  // search's temporary allocations interleaved with a million small lists fragmented the
  // heap to three times the lists' size.
  const std::size_t stride = static_cast<std::size_t> (k) + 1;
  pcl::Indices flat (n * stride);
  std::vector<float> flat_d2 (n * stride);
  std::vector<pcl::index_t> count (n, 0);
#pragma omp parallel num_threads (threads)
  {
    pcl::Indices found;
    std::vector<float> found_d2;
#pragma omp for schedule (static)
    for (std::ptrdiff_t w = 0; w < static_cast<std::ptrdiff_t> (n); ++w)
    {
      search_->nearestKSearch ((*input_)[work.input[w]], k + 1, found, found_d2);
      // A search honouring other indices could return points outside the processed set.
      std::size_t m = 0;
      for (std::size_t j = 0; j < found.size () && m < stride; ++j)
        if (work.to_work[found[j]] >= 0)
        {
          flat[w * stride + m] = work.to_work[found[j]];
          flat_d2[w * stride + m++] = found_d2[j];
        }
      count[w] = static_cast<pcl::index_t> (m);
    }
  }
  knn.indices.resize (n);
  knn.sqr_distances.resize (n);
  for (std::size_t w = 0; w < n; ++w)
  {
    knn.indices[w].assign (flat.begin () + w * stride, flat.begin () + w * stride + count[w]);
    knn.sqr_distances[w].assign (flat_d2.begin () + w * stride,
                                 flat_d2.begin () + w * stride + count[w]);
  }
}

template <typename PointT>
void
pcl::SDAUSegmentation<PointT>::storeResults (const sdau::detail::WorkPoints& work,
                                             sdau::detail::PipelineResults& res)
{
  processed_.resize (work.input.size ());
  for (std::size_t w = 0; w < work.input.size (); ++w)
    processed_[work.position[w]] = work.input[w];
  // The lists were built sorted by work index; contour and hull are sets (sorted again by
  // input index), markers keep their order (it ranks them).
  auto toInput = [&] (const pcl::Indices& list, bool sorted) {
    pcl::Indices out;
    out.reserve (list.size ());
    for (const auto w : list)
      out.push_back (work.input[w]);
    if (sorted)
      std::sort (out.begin (), out.end ());
    return out;
  };
  markers_ = toInput (res.markers, false);
  contour_ = toInput (res.contour, true);
  hull_ = toInput (res.hull, true);
  // Per-point arrays back to the order of the processed indices.
  const std::size_t n = work.position.size ();
  const sdau::detail::SurfaceEstimate& surface = res.surface;
  normals_.resize (n);
  curvatures_.resize (n);
  variation_.resize (surface.variation.size () == n ? n : 0);
  variation_variance_.resize (surface.variation_variance.size () == n ? n : 0);
  for (std::size_t w = 0; w < n; ++w)
  {
    const pcl::index_t p = work.position[w];
    normals_[p] = surface.normals[w];
    curvatures_[p] = surface.curvatures[w];
    if (!variation_.empty ())
      variation_[p] = surface.variation[w];
    if (!variation_variance_.empty ())
      variation_variance_[p] = surface.variation_variance[w];
  }
  res.surface = sdau::detail::SurfaceEstimate ();
  work_graph_ = std::move (res.graph);
  work_position_ = work.position;
  res.graph = pcl::decomp::CsrGraph ();
  spacing_ = res.spacing;
  used_concavity_threshold_ = res.concavity_threshold;
  noise_level_ = res.noise_level;
  fit_neighbours_ = res.fit_neighbours;
  surface_noise_ = res.surface_noise;
  projected_ = res.projected;
  timings_ = res.timings;
}

template <typename PointT>
void
pcl::SDAUSegmentation<PointT>::assembleParts (const sdau::detail::WorkPoints& work,
                                              const std::vector<int>& work_labels,
                                              std::vector<pcl::PointIndices>& parts)
{
  // Parts numbered by their first point in input order.
  labels_.assign (input_->size (), -1);
  for (std::size_t i = 0; i < input_->size (); ++i)
    if (work.to_work[i] >= 0)
      labels_[i] = work_labels[work.to_work[i]];
  parts.resize (static_cast<std::size_t> (pcl::decomp::compactLabels (labels_)));
  for (std::size_t i = 0; i < labels_.size (); ++i)
    if (labels_[i] >= 0)
      parts[labels_[i]].indices.push_back (static_cast<pcl::index_t> (i));
  for (auto& p : parts)
    p.header = input_->header;
}

template <typename PointT>
pcl::PointCloud<pcl::PointXYZL>::Ptr
pcl::SDAUSegmentation<PointT>::getLabeledCloud () const
{
  pcl::PointCloud<pcl::PointXYZL>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZL>);
  if (!input_ || labels_.size () != input_->size ())
    return cloud;
  cloud->resize (input_->size ());
  for (std::size_t i = 0; i < input_->size (); ++i)
  {
    (*cloud)[i].x = (*input_)[i].x;
    (*cloud)[i].y = (*input_)[i].y;
    (*cloud)[i].z = (*input_)[i].z;
    (*cloud)[i].label = labels_[i] < 0 ? std::numeric_limits<std::uint32_t>::max ()
                                       : static_cast<std::uint32_t> (labels_[i]);
  }
  cloud->width = input_->width;
  cloud->height = input_->height;
  cloud->header = input_->header;
  return cloud;
}

template <typename PointT>
template <typename ColoredPoint>
typename pcl::PointCloud<ColoredPoint>::Ptr
pcl::SDAUSegmentation<PointT>::coloredCloud () const
{
  if (!input_ || labels_.size () != input_->size ())
    return nullptr;
  typename pcl::PointCloud<ColoredPoint>::Ptr cloud (new pcl::PointCloud<ColoredPoint>);
  cloud->resize (input_->size ());
  for (std::size_t i = 0; i < input_->size (); ++i)
  {
    ColoredPoint& q = (*cloud)[i];
    q.x = (*input_)[i].x;
    q.y = (*input_)[i].y;
    q.z = (*input_)[i].z;
    const auto c = pcl::decomp::partColor (labels_[i]);
    q.r = c[0];
    q.g = c[1];
    q.b = c[2];
    q.a = 255;
  }
  cloud->width = input_->width;
  cloud->height = input_->height;
  cloud->header = input_->header;
  return cloud;
}

template <typename PointT>
pcl::PointCloud<pcl::PointXYZRGB>::Ptr
pcl::SDAUSegmentation<PointT>::getColoredCloud () const
{
  return coloredCloud<pcl::PointXYZRGB> ();
}

template <typename PointT>
pcl::PointCloud<pcl::PointXYZRGBA>::Ptr
pcl::SDAUSegmentation<PointT>::getColoredCloudRGBA () const
{
  return coloredCloud<pcl::PointXYZRGBA> ();
}

#define PCL_INSTANTIATE_SDAUSegmentation(T) template class PCL_EXPORTS pcl::SDAUSegmentation<T>;
