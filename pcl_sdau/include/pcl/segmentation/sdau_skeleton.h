/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau/skeleton_pipeline.h>
#include <pcl/pcl_base.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <vector>

namespace pcl
{
/** \brief Curve skeleton and semantic graph of a labelled point cloud (SDAU section 5).
  *
  * Works on any labelled cloud: the labels can come from pcl::SDAUSegmentation, another
  * segmentation or ground truth. The stages, each a function in pcl/segmentation/sdau/:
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
  * distance when absent, sdau/geodesic_extremities.h), optionally a precomputed kNN graph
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

  /** \brief Outward normals, one per input point; estimated when unset. */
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

  /** \brief Search method for the kNN graph (default: pcl::search::KdTree). */
  void
  setSearchMethod (const KdTreePtr& search) { search_ = search; }

  KdTreePtr
  getSearchMethod () const { return search_; }

  /** \brief Neighbours per point in the kNN graph (default 10; >= 4). Geodesics need only a
    * connected graph, and fewer arcs make every Dijkstra run cheaper. */
  void
  setNumberOfNeighbours (int k) { k_ = k; }

  int
  getNumberOfNeighbours () const { return k_; }

  /** \brief Sources of the centrality estimate (default 8; <= 0: all points, exact and
    * O(n^2 log n)). Each costs one Dijkstra run (on the coarse graph above
    * getCentralityMaxNodes () points). Measured on a 1500-point star against the exact f
    * (test CentralitySamplingErrorIsSmall): mean relative error of f 11 % (8 sources), 5 %
    * (16), 0.5 % (64), the exact f of the estimated O within 1 % of the minimum; on a coarse
    * graph of 188 or 94 cells (one per 8 or 16 points), 8 sources: 17 % and 13 %, O within
    * 3 % and 1.2 % of the minimum, on the central ball in every case. */
  void
  setCentralitySources (int n) { par_.centrality_sources = n; }

  int
  getCentralitySources () const { return par_.centrality_sources; }

  /** \brief Clouds of more points than this get their centrality on a coarse graph of about
    * this many geodesic Voronoi cells (sdau/centrality.h, coarsenGraph): one full Dijkstra run
    * plus the sources' runs on the coarse graph instead of one full run per source (default
    * 20000; 0: never coarsen). */
  void
  setCentralityMaxNodes (std::size_t n) { par_.centrality_max_nodes = n; }

  std::size_t
  getCentralityMaxNodes () const { return par_.centrality_max_nodes; }

  /** \brief Seed of the centrality source sample (default 0). */
  void
  setCentralitySeed (unsigned seed) { par_.centrality_seed = seed; }

  unsigned
  getCentralitySeed () const { return par_.centrality_seed; }

  /** \brief Contraction step e in spacings (default 0.5; > 0). */
  void
  setStepFactor (double f) { par_.step_factor = f; }

  double
  getStepFactor () const { return par_.step_factor; }

  /** \brief Initial push along the reverse normal in spacings (default 1; >= 0). */
  void
  setPushFactor (double f) { par_.push_factor = f; }

  double
  getPushFactor () const { return par_.push_factor; }

  /** \brief Neighbours q in the repulsive force W_F (default 24; >= 3). */
  void
  setForceNeighbours (int k) { par_.force_neighbours = k; }

  int
  getForceNeighbours () const { return par_.force_neighbours; }

  /** \brief Force sources at most: above this many points, every ceil(n / max)-th point
    * pushes in W_F (default 20000; 0: all points). A query point on the medial axis is
    * nearly equidistant from a whole ring of the surface, which a k-d tree must search;
    * a sparser ring makes the contraction several times faster on dense clouds. */
  void
  setForceMaxPoints (std::size_t n) { par_.force_max_points = n; }

  std::size_t
  getForceMaxPoints () const { return par_.force_max_points; }

  /** \brief Contraction iterations per node at most (default 100; >= 1). */
  void
  setMaxIterations (int n) { par_.max_iterations = n; }

  int
  getMaxIterations () const { return par_.max_iterations; }

  /** \brief Smoothing angle epsilon in radians (default pi/6; in [0, pi]). */
  void
  setSmoothingAngle (double a) { par_.smoothing_angle = a; }

  double
  getSmoothingAngle () const { return par_.smoothing_angle; }

  /** \brief Smoothing passes at most (default 20; >= 1). */
  void
  setSmoothingPasses (int n) { par_.smoothing_passes = n; }

  int
  getSmoothingPasses () const { return par_.smoothing_passes; }

  /** \brief Shortest run of a label along a path that makes a joint (default 3; >= 1). */
  void
  setMinLabelRun (int n) { par_.min_label_run = n; }

  int
  getMinLabelRun () const { return par_.min_label_run; }

  /** \brief Look for loops (handles) and represent them in the graph (default true). */
  void
  setFindLoops (bool find) { par_.find_loops = find; }

  bool
  getFindLoops () const { return par_.find_loops; }

  /** \brief Width of a level-set bin for the loops, in spacings (default 6; > 0). Narrower
    * bins break the bands of a random sample into pieces, wider ones join the two faces of
    * thin walls; both make false loops. */
  void
  setLoopBinFactor (double f) { par_.loop_bin_factor = f; }

  double
  getLoopBinFactor () const { return par_.loop_bin_factor; }

  /** \brief Shortest loop kept, in bins (default 5; >= 2). */
  void
  setMinLoopSpan (int bins) { par_.min_loop_span = bins; }

  int
  getMinLoopSpan () const { return par_.min_loop_span; }

  /** \brief Thresholds of the semantic graph (contact zones, loop parts). */
  void
  setSemanticGraphParameters (const pcl::sdau::SemanticGraphParameters& p) { par_.graph = p; }

  const pcl::sdau::SemanticGraphParameters&
  getSemanticGraphParameters () const { return par_.graph; }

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

  bool
  validate () const;

private:
  std::vector<int> labels_;
  Normals::ConstPtr input_normals_;
  pcl::Indices user_markers_;
  pcl::decomp::CsrGraph input_graph_;
  double input_spacing_ = 0.0;
  KdTreePtr search_;
  int k_ = 10;
  pcl::sdau::SkeletonParameters par_;

  pcl::sdau::SkeletonResults res_;
  pcl::decomp::CsrGraph graph_;
  double spacing_ = 0.0;
  pcl::Indices processed_, markers_, centrality_sources_;
  pcl::index_t core_point_ = -1;
};
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/segmentation/impl/sdau_skeleton.hpp>
#endif
