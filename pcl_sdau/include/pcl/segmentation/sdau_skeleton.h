/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau_skeleton_parameters.h>
#include <pcl/segmentation/sdau/impl/knn_graph.h>
#include <pcl/segmentation/sdau/impl/skeleton_pipeline.h>
#include <pcl/segmentation/sdau/impl/work_points.h>
#include <pcl/segmentation/sdau/reeb_loops.h>
#include <pcl/segmentation/sdau/semantic_graph.h>
#include <pcl/segmentation/sdau/skeleton.h>
#include <pcl/segmentation/sdau/timings.h>
#include <pcl/pcl_base.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <string>
#include <vector>

namespace pcl
{
/** \brief Curve skeleton and semantic graph of a labelled point cloud (SDAU section 5).
  *
  * Works on any labelled cloud: the labels can come from pcl::SDAUSegmentation, another
  * segmentation or ground truth. The stages, each a function in pcl/segmentation/sdau/detail/:
  *  1. centrality f(p) = sum of squared geodesic distances on the kNN graph, estimated from
  *     a seeded sample of sources; the core point O is its minimum (centrality.h);
  *  2. the initial skeleton: shortest paths from every critical marker to O (skeleton_paths.h);
  *  3. contraction by repulsive force: push inward along the reverse normal, then
  *     p <- p + e * normalize(W_F(p)) until |W_F| grows (skeleton_contraction.h);
  *  4. smoothing of sharp turns from O outwards (skeleton_smoothing.h);
  *  5. label-driven simplification: joints where the part label changes
  *     (skeleton_simplification.h);
  *  6. the semantic graph: a node per part, edges from the skeleton checked against kNN
  *     contact, the core node (semantic_graph.h);
  *  7. loops (handles) from the Reeb graph of the distance from O, represented as cycles in
  *     the semantic graph (reeb_loops.h) -- the 2016 follow-up reports that the original
  *     fails on such shapes.
  *
  * Inputs: the cloud, one label per point (setPointLabels), optionally outward normals
  * (estimated by pcl::NormalEstimation on the kNN graph and oriented along a minimum
  * spanning tree when absent), optionally markers (the extremities of the average geodesic
  * distance when absent, sdau/detail/geodesic_extremities.h), optionally a precomputed kNN graph
  * (e.g. SDAUSegmentation::getKnnGraph () with getSpacing (), to skip the search).
  * Lengths are multiples of the mean point spacing s, so the defaults do not depend on unit
  * or density. Per-point results are indexed like SDAUSegmentation's (entry i belongs to
  * input point getProcessedIndices ()[i]); skeleton sources, markers, O, the loops' points
  * and the graph's markers and core point refer to the input cloud.
  *
  * \code
  * pcl::SDAUSkeletonExtraction<pcl::PointXYZ> skeleton;
  * skeleton.setInputCloud (cloud);
  * skeleton.setPointLabels (labels); // one per point
  * if (skeleton.compute ())
  * {
  *   const pcl::sdau::SemanticGraph& graph = skeleton.getSemanticGraph ();
  *   pcl::decomp::LineSet lines = skeleton.getSimplifiedSkeleton ().toLineSet ();
  * }
  * \endcode
  */
template <typename PointT>
class SDAUSkeletonExtraction : public pcl::PCLBase<PointT>
{
public:
  using Ptr = shared_ptr<SDAUSkeletonExtraction<PointT>>;
  using ConstPtr = shared_ptr<const SDAUSkeletonExtraction<PointT>>;
  using KdTreePtr = typename pcl::search::Search<PointT>::Ptr;
  using Normals = pcl::PointCloud<pcl::Normal>;
  using Skeleton = pcl::sdau::Skeleton;

  SDAUSkeletonExtraction () = default;

  /** \brief One part label per input point (< 0: unlabelled). Required. */
  void
  setPointLabels (const std::vector<int>& labels) { labels_ = labels; }

  const std::vector<int>&
  getPointLabels () const { return labels_; }

  /** \brief Outward normals, one per input point. When unset, a point type with normals
    * gives its own when all are finite and non-zero; otherwise they are estimated. */
  void
  setInputNormals (const Normals::ConstPtr& normals) { input_normals_ = normals; }

  Normals::ConstPtr
  getInputNormals () const { return input_normals_; }

  /** \brief Critical markers (input indices); when empty (the default), the extremities of
    * the average geodesic distance are used. */
  void
  setMarkers (const pcl::Indices& markers) { user_markers_ = markers; }

  /** \brief A kNN graph over the processed points with its mean spacing, reused instead of
    * a new search (an empty graph, the default, means: search). */
  void
  setKnnGraph (const pcl::decomp::CsrGraph& graph, double spacing)
  {
    input_graph_ = graph;
    input_spacing_ = spacing;
  }

  /** \brief Search method for the kNN graph. Without one (the default) the class searches its
    * work points itself (sdau::detail::nearestNeighbours: exact, ties by index). */
  void
  setSearchMethod (const KdTreePtr& search) { search_ = search; }

  KdTreePtr
  getSearchMethod () const { return search_; }

  // Each setter below sets one field of SDAUSkeletonParameters (named in its comment, where
  // its meaning, unit, range and default are); an inadmissible value (NaN, out of range) is
  // refused with PCL_ERROR and leaves the parameter unchanged.

  /** \brief Every parameter at once. \return false, after PCL_ERROR naming the first
    * inadmissible value, with the parameters unchanged. */
  bool
  setParameters (const SDAUSkeletonParameters& parameters);

  const SDAUSkeletonParameters&
  getParameters () const { return parameters_; }

  /** \brief graph.neighbours */
  void
  setNumberOfNeighbours (int k)
  {
    set ("setNumberOfNeighbours", "neighbours", [k] (SDAUSkeletonParameters& p) { p.graph.neighbours = k; });
  }

  int
  getNumberOfNeighbours () const { return parameters_.graph.neighbours; }

  /** \brief centrality.centrality_sources (0: all points, exact). Measured against the exact
    * f: docs/SKELETON.md. */
  void
  setCentralitySources (int n)
  {
    set ("setCentralitySources", "centrality_sources",
         [n] (SDAUSkeletonParameters& p) { p.centrality.centrality_sources = n; });
  }

  int
  getCentralitySources () const { return parameters_.centrality.centrality_sources; }

  /** \brief centrality.centrality_max_nodes (sdau/detail/centrality.h, coarsenGraph): one full
    * Dijkstra run plus the sources' runs on the coarse graph instead of one full run per
    * source. */
  void
  setCentralityMaxNodes (std::size_t n)
  {
    set ("setCentralityMaxNodes", "centrality_max_nodes",
         [n] (SDAUSkeletonParameters& p) { p.centrality.centrality_max_nodes = n; });
  }

  std::size_t
  getCentralityMaxNodes () const { return parameters_.centrality.centrality_max_nodes; }

  /** \brief centrality.centrality_seed */
  void
  setCentralitySeed (unsigned seed)
  {
    set ("setCentralitySeed", "centrality_seed",
         [seed] (SDAUSkeletonParameters& p) { p.centrality.centrality_seed = seed; });
  }

  unsigned
  getCentralitySeed () const { return parameters_.centrality.centrality_seed; }

  /** \brief contraction.step_factor, in spacings */
  void
  setStepFactor (double f)
  {
    set ("setStepFactor", "step_factor", [f] (SDAUSkeletonParameters& p) { p.contraction.step_factor = f; });
  }

  double
  getStepFactor () const { return parameters_.contraction.step_factor; }

  /** \brief contraction.push_factor, in spacings */
  void
  setPushFactor (double f)
  {
    set ("setPushFactor", "push_factor", [f] (SDAUSkeletonParameters& p) { p.contraction.push_factor = f; });
  }

  double
  getPushFactor () const { return parameters_.contraction.push_factor; }

  /** \brief contraction.force_neighbours */
  void
  setForceNeighbours (int k)
  {
    set ("setForceNeighbours", "force_neighbours",
         [k] (SDAUSkeletonParameters& p) { p.contraction.force_neighbours = k; });
  }

  int
  getForceNeighbours () const { return parameters_.contraction.force_neighbours; }

  /** \brief contraction.force_max_points. A query point on the medial axis is nearly
    * equidistant from a whole ring of the surface, which a k-d tree must search; a sparser
    * ring makes the contraction several times faster on dense clouds. */
  void
  setForceMaxPoints (std::size_t n)
  {
    set ("setForceMaxPoints", "force_max_points",
         [n] (SDAUSkeletonParameters& p) { p.contraction.force_max_points = n; });
  }

  std::size_t
  getForceMaxPoints () const { return parameters_.contraction.force_max_points; }

  /** \brief contraction.max_iterations */
  void
  setMaxIterations (int n)
  {
    set ("setMaxIterations", "max_iterations",
         [n] (SDAUSkeletonParameters& p) { p.contraction.max_iterations = n; });
  }

  int
  getMaxIterations () const { return parameters_.contraction.max_iterations; }

  /** \brief smoothing.smoothing_angle, in radians */
  void
  setSmoothingAngle (double a)
  {
    set ("setSmoothingAngle", "smoothing_angle",
         [a] (SDAUSkeletonParameters& p) { p.smoothing.smoothing_angle = a; });
  }

  double
  getSmoothingAngle () const { return parameters_.smoothing.smoothing_angle; }

  /** \brief smoothing.smoothing_passes */
  void
  setSmoothingPasses (int n)
  {
    set ("setSmoothingPasses", "smoothing_passes",
         [n] (SDAUSkeletonParameters& p) { p.smoothing.smoothing_passes = n; });
  }

  int
  getSmoothingPasses () const { return parameters_.smoothing.smoothing_passes; }

  /** \brief smoothing.min_label_run */
  void
  setMinLabelRun (int n)
  {
    set ("setMinLabelRun", "min_label_run", [n] (SDAUSkeletonParameters& p) { p.smoothing.min_label_run = n; });
  }

  int
  getMinLabelRun () const { return parameters_.smoothing.min_label_run; }

  /** \brief loops.find_loops */
  void
  setFindLoops (bool find)
  {
    set ("setFindLoops", "find_loops", [find] (SDAUSkeletonParameters& p) { p.loops.find_loops = find; });
  }

  bool
  getFindLoops () const { return parameters_.loops.find_loops; }

  /** \brief loops.loop_bin_factor, in spacings */
  void
  setLoopBinFactor (double f)
  {
    set ("setLoopBinFactor", "loop_bin_factor", [f] (SDAUSkeletonParameters& p) { p.loops.loop_bin_factor = f; });
  }

  double
  getLoopBinFactor () const { return parameters_.loops.loop_bin_factor; }

  /** \brief loops.min_loop_span, in bins */
  void
  setMinLoopSpan (int bins)
  {
    set ("setMinLoopSpan", "min_loop_span", [bins] (SDAUSkeletonParameters& p) { p.loops.min_loop_span = bins; });
  }

  int
  getMinLoopSpan () const { return parameters_.loops.min_loop_span; }

  /** \brief Run all stages.
    * \return false after PCL_ERROR, with all results empty, on bad input: no or empty cloud,
    * non-finite points, labels or normals of the wrong size, markers outside the processed
    * points, a given graph of the wrong size, invalid parameters, all points coincident. */
  bool
  compute ();

  /** \brief The core point O (input index; -1 before a successful compute). */
  pcl::index_t
  getCorePoint () const { return core_point_; }

  /** \brief The centrality estimate f, per processed point. */
  const std::vector<double>&
  getCentrality () const { return res_.centrality; }

  /** \brief The sources of the centrality estimate (input indices). */
  const pcl::Indices&
  getCentralitySourcePoints () const { return centrality_sources_; }

  /** \brief Geodesic distance from O, per processed point (infinity off O's component). */
  const std::vector<double>&
  getCoreDistance () const { return res_.core_distance; }

  /** \brief The markers used (input indices). */
  const pcl::Indices&
  getMarkers () const { return markers_; }

  const Skeleton&
  getInitialSkeleton () const { return res_.initial; }

  const Skeleton&
  getContractedSkeleton () const { return res_.contracted; }

  const Skeleton&
  getSmoothedSkeleton () const { return res_.smoothed; }

  const Skeleton&
  getSimplifiedSkeleton () const { return res_.simplified; }

  /** \brief Loops found on the level sets (points and closing points are input indices,
    * points increasing). */
  const std::vector<pcl::sdau::ReebLoop>&
  getLoops () const { return res_.loops; }

  const pcl::sdau::SemanticGraph&
  getSemanticGraph () const { return res_.graph; }

  /** \brief The oriented normals used, per processed point. */
  const Normals&
  getNormals () const { return res_.normals; }

  /** \brief The kNN graph over the processed points. */
  const pcl::decomp::CsrGraph&
  getKnnGraph () const { return graph_; }

  double
  getSpacing () const { return spacing_; }

  const pcl::Indices&
  getProcessedIndices () const { return processed_; }

  /** \brief Wall-clock time of each stage of the last compute (). */
  const SDAUSkeletonTimings&
  getTimings () const { return res_.timings; }

  /** \brief Processor time of each stage of the last compute () (the honest figure on a
    * loaded machine; the pipeline is single-threaded). */
  const SDAUSkeletonTimings&
  getCpuTimings () const { return res_.cpu_timings; }

protected:
  using pcl::PCLBase<PointT>::input_;
  using pcl::PCLBase<PointT>::indices_;
  using pcl::PCLBase<PointT>::initCompute;
  using pcl::PCLBase<PointT>::deinitCompute;

  void
  clearResults ();

  /** \brief The input's checks: points, indices, labels, normals, enough points for k
    * neighbours; PCL_ERROR and false on failure. */
  bool
  checkInput () const;

  /** \brief The given kNN graph, or one from the search method (without one:
    * sdau::detail::nearestNeighbours of the work points), and its spacing. */
  bool
  makeGraph (const sdau::detail::WorkPoints& work, const pcl::PointCloud<pcl::PointXYZ>& points);

  /** \brief The k nearest processed neighbours of every work point by the search method. */
  void
  searchNeighbours (const sdau::detail::WorkPoints& work, int k,
                    sdau::detail::NeighbourLists& knn);

  /** \brief The labels, spacing and given normals of the work points. */
  void
  gatherInput (const sdau::detail::WorkPoints& work, sdau::detail::SkeletonInput& in) const;

  /** \brief Point references of the results back to the input cloud. */
  void
  mapToInput ();

private:
  /** \brief Set one parameter through pcl::decomp::assignChecked: a refused value (NaN, out
    * of range) is reported by PCL_ERROR and leaves the parameter unchanged. */
  template <typename Assign>
  void
  set (const char* setter, const char* name, Assign&& assign)
  {
    const std::string error = pcl::decomp::assignChecked (parameters_, name, assign);
    if (!error.empty ())
      PCL_ERROR ("[pcl::SDAUSkeletonExtraction::%s] %s; the value is unchanged\n", setter, error.c_str ());
  }

  std::vector<int> labels_;
  Normals::ConstPtr input_normals_;
  pcl::Indices user_markers_;
  pcl::decomp::CsrGraph input_graph_;
  double input_spacing_ = 0.0;
  KdTreePtr search_;
  SDAUSkeletonParameters parameters_;

  pcl::sdau::detail::SkeletonResults res_;
  pcl::decomp::CsrGraph graph_;
  double spacing_ = 0.0;
  pcl::Indices processed_, markers_, centrality_sources_;
  pcl::index_t core_point_ = -1;
};
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/segmentation/impl/sdau_skeleton.hpp>
#endif
