/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/decomp/progress.h>
#include <pcl/segmentation/sdau_parameters.h>
#include <pcl/segmentation/sdau/impl/sdau_pipeline.h>
#include <pcl/segmentation/sdau/impl/work_points.h>
#include <pcl/segmentation/sdau/knn_graph.h>
#include <pcl/segmentation/sdau/noise_estimation.h>
#include <pcl/segmentation/sdau/timings.h>
#include <pcl/pcl_base.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>
#include <pcl/PointIndices.h>

#include <string>
#include <vector>

namespace pcl
{
/** \brief Perception-based decomposition of point cloud objects (SDAU).
  *
  * Implements "Shape Decomposition and Understanding of Point Cloud Objects Based On
  * Perceptual Information" directly on the points, with no mesh:
  *  1. kNN graph (its own kd-tree, or setSearchMethod) with a distance bound;
  *  2. normals by pcl::NormalEstimation (or setInputNormals), oriented outward along a
  *     minimum spanning tree of the kNN graph (sdau/detail/normal_orientation.h);
  *  3. principal curvatures by cubic surface fitting (pcl::CubicCurvatureEstimation);
  *  4. normal variation k_p and its variance V_kp (sdau/detail/normal_variation.h);
  *  5. contour points of the projection onto the representative plane
  *     (sdau/detail/contour_points.h);
  *  6. hull points H_p from the convex hull (Qhull) of the contour (sdau/detail/critical_markers.h);
  *  7. critical markers: hull points clustered with D_th, small clusters dropped, one
  *     point per cluster; or given by setMarkers ();
  *  8. region growing from the markers by the minima rule and the normal-variation
  *     constraint, restarted from the unlabelled point of maximum curvature
  *     (sdau/detail/minima_rule_growing.h);
  *  9. per-stage timings (getStageTimings ()).
  *
  * Beyond the paper (documented in docs/BENCHMARKS.md with figures):
  *  - markers from several views (setNumberOfViews) or from the 3D extremities of a
  *    geodesic field on the kNN graph (setMarkerSource, sdau/detail/geodesic_extremities.h): one
  *    projection hides protrusions that point towards the viewer;
  *  - all seeds grow at once with one priority queue, O((n + m) log n), instead of the
  *    paper's seed-by-seed O(n^2 log n);
  *  - sharp concave folds of the normals count as concave points (setFoldAngle,
  *    sdau/detail/crease_folds.h): arcs across a sharp crease otherwise leave holes in the concave
  *    band of the cubic fit;
  *  - under heavy noise a limb's boundary moves to where its cross-section widens into
  *    the body (setLimbWindowFactor, sdau/detail/limb_boundaries.h): noise blurs the crease;
  *    such a limb is not merged into its body, the orientation's rise test and the tips'
  *    persistence work at the measured noise thickness and trapped markers are reseeded
  *    (sdau/detail/heavy_noise.h);
  *  - the noise sigma and the noise-free spacing are estimated apart (getNoiseEstimate,
  *    sdau/detail/noise_estimation.h); denoising by projection (setProjectionRadius) and a
  *    noise-adaptive fit scale (setAdaptiveNoiseScale, on by default: the normals and cubic
  *    fits grow until the curvature noise the estimated sigma leaves is at the concavity
  *    threshold) build on it; the projection is off by default;
  *  - adjacent regions whose shared boundary is not concave are merged, and regions
  *    below a minimum size are folded into their neighbours (sdau/detail/region_merging.h).
  *
  * The published algorithm is a preset, SDAUParameters::paper () (setPaperDefaults (),
  * `--paper` in pcl_sdau_segment): contour markers only, the orientation tree without repair,
  * no kNN distance bound, the curvature in the spacing at every density, a fixed concavity
  * threshold, the normal-variation constraint in effect, seed-by-seed growth with the hard
  * stop and restarts, none of the steps above. docs/PAPERS.md lists every difference with
  * its measured effect and the choices where the paper is open.
  *
  * Scale parameters are multiples of the mean point spacing s (the mean distance to the
  * nearest distinct neighbour), so the defaults do not depend on the unit or the density.
  *
  * Per-point intermediate results (getNormals (), getCurvatures (), getNormalVariation (),
  * getKnnGraph ()) are indexed by position in the processed index list: entry i belongs to
  * input point getProcessedIndices ()[i] (the identity when no indices are set). Marker,
  * contour and hull indices, parts and getPointLabels () refer to the input cloud.
  *
  * Clouds too big for one run (SDAUParameters::Resolution, off by default): with more
  * processed points than resolution.max_points, an even sample of them is segmented (every
  * stride-th point of their Morton order) and every point takes the label most of its
  * resolution.transfer_neighbours nearest sampled points carry. The per-point results and
  * getProcessedIndices () then describe the sample; a search method set by setSearchMethod
  * is not used for the sample's neighbours (it indexes all the points).
  *
  * \code
  * pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  * sdau.setInputCloud (cloud);
  * std::vector<pcl::PointIndices> parts;
  * sdau.segment (parts);
  * const std::vector<int>& labels = sdau.getPointLabels (); // one per input point
  * \endcode
  *
  * Precompiled for every PCL_XYZ_POINT_TYPES (PointXYZ to PointDEM); other types with x, y
  * and z need PCL_NO_PRECOMPILE. extract () and getColoredCloud () are the
  * pcl::RegionGrowing spellings.
  */
template <typename PointT>
class SDAUSegmentation : public pcl::PCLBase<PointT>
{
public:
  using Ptr = shared_ptr<SDAUSegmentation<PointT>>;
  using ConstPtr = shared_ptr<const SDAUSegmentation<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using KdTreePtr = typename pcl::search::Search<PointT>::Ptr;
  using Normals = pcl::PointCloud<pcl::Normal>;
  using Curvatures = pcl::PointCloud<pcl::PrincipalCurvatures>;

  /** \brief Where the critical markers come from. */
  using MarkerSource = SDAUParameters::MarkerSource;

  SDAUSegmentation () = default;

  /** \brief Every parameter at once (see SDAUParameters for their meanings, units, ranges and
    * defaults). \return false, after PCL_ERROR naming the first inadmissible value, with the
    * parameters unchanged. */
  bool
  setParameters (const SDAUParameters& parameters);

  const SDAUParameters&
  getParameters () const { return parameters_; }

  /** \brief The published algorithm as printed (SDAUParameters::paper ()); the run settings
    * (threads, resolution) are kept. */
  void
  setPaperDefaults ()
  {
    SDAUParameters paper = SDAUParameters::paper ();
    paper.run = parameters_.run;
    paper.resolution = parameters_.resolution;
    parameters_ = paper;
  }

  /** \brief Search method for the kNN graph. Without one (the default, or after a null
    * pointer) the class searches its work points itself (sdau::detail::nearestNeighbours:
    * exact, ties by index, several times faster than a pcl::search::KdTree, whose ties may be
    * ordered otherwise). */
  void
  setSearchMethod (const KdTreePtr& search) { search_ = search; }

  KdTreePtr
  getSearchMethod () const { return search_; }

  /** \brief Normals of the input cloud, one per input point (they need not be oriented when
    * setOrientNormals (true), the default). When unset, a point type with normals
    * (PointNormal, PointXYZRGBNormal, ...) gives its own when all are finite and non-zero;
    * otherwise they are estimated. */
  void
  setInputNormals (const Normals::ConstPtr& normals) { input_normals_ = normals; }

  Normals::ConstPtr
  getInputNormals () const { return input_normals_; }

  // Each setter below sets one field of SDAUParameters (named in its comment, where its
  // meaning, unit, range and default are); an inadmissible value (NaN, out of range) is
  // refused with PCL_ERROR and leaves the parameter unchanged.

  /** \brief normals.orient_normals */
  void
  setOrientNormals (bool orient)
  {
    set ("setOrientNormals", "orient_normals", [orient] (SDAUParameters& p) { p.normals.orient_normals = orient; });
  }

  bool
  getOrientNormals () const { return parameters_.normals.orient_normals; }

  /** \brief normals.repair_orientation (false: the orientation tree alone, the paper) */
  void
  setRepairOrientation (bool repair)
  {
    set ("setRepairOrientation", "repair_orientation", [repair] (SDAUParameters& p) { p.normals.repair_orientation = repair; });
  }

  bool
  getRepairOrientation () const { return parameters_.normals.repair_orientation; }

  /** \brief graph.neighbours (0: automatic). A given k above n - 1 (what n points can give)
    * or above sdau::kMaxNeighbours (a neighbourhood that is still local; the graph costs about
    * 30 bytes x n x k) is clamped with a warning. */
  void
  setNumberOfNeighbours (int k)
  {
    set ("setNumberOfNeighbours", "neighbours", [k] (SDAUParameters& p) { p.graph.neighbours = k; });
  }

  int
  getNumberOfNeighbours () const { return parameters_.graph.neighbours; }

  /** \brief graph.max_neighbour_distance, in spacings (0: automatic) */
  void
  setMaxNeighbourDistanceFactor (double f)
  {
    set ("setMaxNeighbourDistanceFactor", "max_neighbour_distance",
         [f] (SDAUParameters& p) { p.graph.max_neighbour_distance = f; });
  }

  double
  getMaxNeighbourDistanceFactor () const { return parameters_.graph.max_neighbour_distance; }

  /** \brief markers.marker_source */
  void
  setMarkerSource (MarkerSource source)
  {
    set ("setMarkerSource", "marker_source", [source] (SDAUParameters& p) { p.markers.marker_source = source; });
  }

  MarkerSource
  getMarkerSource () const { return parameters_.markers.marker_source; }

  /** \brief markers.views */
  void
  setNumberOfViews (int views)
  {
    set ("setNumberOfViews", "views", [views] (SDAUParameters& p) { p.markers.views = views; });
  }

  int
  getNumberOfViews () const { return parameters_.markers.views; }

  /** \brief markers.contour_radius, in spacings */
  void
  setContourRadiusFactor (double f)
  {
    set ("setContourRadiusFactor", "contour_radius", [f] (SDAUParameters& p) { p.markers.contour_radius = f; });
  }

  double
  getContourRadiusFactor () const { return parameters_.markers.contour_radius; }

  /** \brief markers.hull_tolerance, in spacings */
  void
  setHullToleranceFactor (double f)
  {
    set ("setHullToleranceFactor", "hull_tolerance", [f] (SDAUParameters& p) { p.markers.hull_tolerance = f; });
  }

  double
  getHullToleranceFactor () const { return parameters_.markers.hull_tolerance; }

  /** \brief markers.marker_distance (D_th), in spacings. The paper uses the minimum spacing;
    * the mean is used here because duplicates make the minimum 0. */
  void
  setMarkerDistanceFactor (double f)
  {
    set ("setMarkerDistanceFactor", "marker_distance", [f] (SDAUParameters& p) { p.markers.marker_distance = f; });
  }

  double
  getMarkerDistanceFactor () const { return parameters_.markers.marker_distance; }

  /** \brief markers.min_marker_cluster */
  void
  setMinMarkerClusterSize (int n)
  {
    set ("setMinMarkerClusterSize", "min_marker_cluster", [n] (SDAUParameters& p) { p.markers.min_marker_cluster = n; });
  }

  int
  getMinMarkerClusterSize () const { return parameters_.markers.min_marker_cluster; }

  /** \brief markers.geodesic_sources */
  void
  setGeodesicSources (int n)
  {
    set ("setGeodesicSources", "geodesic_sources", [n] (SDAUParameters& p) { p.markers.geodesic_sources = n; });
  }

  int
  getGeodesicSources () const { return parameters_.markers.geodesic_sources; }

  /** \brief markers.geodesic_persistence */
  void
  setGeodesicPersistence (double f)
  {
    set ("setGeodesicPersistence", "geodesic_persistence",
         [f] (SDAUParameters& p) { p.markers.geodesic_persistence = f; });
  }

  double
  getGeodesicPersistence () const { return parameters_.markers.geodesic_persistence; }

  /** \brief markers.core_marker */
  void
  setCoreMarker (bool core)
  {
    set ("setCoreMarker", "core_marker", [core] (SDAUParameters& p) { p.markers.core_marker = core; });
  }

  bool
  getCoreMarker () const { return parameters_.markers.core_marker; }

  /** \brief growing.concavity_threshold. Above growing.unit_points points the spacing s is
    * replaced by s sqrt (n / unit_points), the spacing of that many points on the same
    * surface, so that a crease stays concave as the density grows. */
  void
  setConcavityThreshold (double t)
  {
    set ("setConcavityThreshold", "concavity_threshold",
         [t] (SDAUParameters& p) { p.growing.concavity_threshold = t; });
  }

  double
  getConcavityThreshold () const { return parameters_.growing.concavity_threshold; }

  /** \brief growing.noise_factor: with the adaptive scale (the default) the concavity
    * threshold used is max (threshold, factor times the curvature noise left where the fits
    * stop growing); without it max (threshold, factor * 0.5 * sqrt (median k_p)), since noise
    * of amplitude sigma gives k_p ~ (sigma / h)^2 and fitted curvatures ~ sigma / h^2 (h ~ 2
    * s). */
  void
  setNoiseFactor (double f)
  {
    set ("setNoiseFactor", "noise_factor", [f] (SDAUParameters& p) { p.growing.noise_factor = f; });
  }

  double
  getNoiseFactor () const { return parameters_.growing.noise_factor; }

  /** \brief noise.noise_neighbours: under heavy noise (median k_p above
    * noise.heavy_noise_level) normals and the cubic fit use factor * (k + 1) neighbours
    * instead of k + 1. */
  void
  setNoiseNeighbourFactor (int factor)
  {
    set ("setNoiseNeighbourFactor", "noise_neighbours",
         [factor] (SDAUParameters& p) { p.noise.noise_neighbours = factor; });
  }

  int
  getNoiseNeighbourFactor () const { return parameters_.noise.noise_neighbours; }

  /** \brief noise.heavy_noise_level: the heavy-noise rules act when the median normal
    * variation k_p exceeds this. */
  void
  setHeavyNoiseLevel (double level)
  {
    set ("setHeavyNoiseLevel", "heavy_noise_level",
         [level] (SDAUParameters& p) { p.noise.heavy_noise_level = level; });
  }

  double
  getHeavyNoiseLevel () const { return parameters_.noise.heavy_noise_level; }

  /** \brief noise.projection_radius, in estimated sigmas (sdau/detail/surface_projection.h): each
    * point moves onto the quadric fitted to its neighbours within this radius (moving least
    * squares) and every step works on the moved points; the labels stay those of the input
    * points. Where the radius holds fewer than noise.projection_min_points points (light
    * noise) nothing moves. 0: off. */
  void
  setProjectionRadius (double sigmas)
  {
    set ("setProjectionRadius", "projection_radius",
         [sigmas] (SDAUParameters& p) { p.noise.projection_radius = sigmas; });
  }

  double
  getProjectionRadius () const { return parameters_.noise.projection_radius; }

  /** \brief noise.adaptive_scale (sdau/detail/noise_scale.h; on by default): the normals and
    * cubic fits grow with the estimated sigma until their curvature noise is at the
    * concavity threshold (at most noise.fit_growth_limit times k + 1 points), and the
    * threshold is at least growing.noise_factor times the curvature noise left; replaces the
    * heavy-noise wide fits and the k_p threshold. False: the fits keep k + 1 points below the
    * heavy-noise gate and widen to noise_neighbours (k + 1) above it. */
  void
  setAdaptiveNoiseScale (bool adaptive)
  {
    set ("setAdaptiveNoiseScale", "adaptive_scale",
         [adaptive] (SDAUParameters& p) { p.noise.adaptive_scale = adaptive; });
  }

  bool
  getAdaptiveNoiseScale () const { return parameters_.noise.adaptive_scale; }

  /** \brief noise.fit_growth_limit: with the adaptive scale the fits hold at most this many
    * times k + 1 points. */
  void
  setFitGrowthLimit (double limit)
  {
    set ("setFitGrowthLimit", "fit_growth_limit",
         [limit] (SDAUParameters& p) { p.noise.fit_growth_limit = limit; });
  }

  double
  getFitGrowthLimit () const { return parameters_.noise.fit_growth_limit; }

  /** \brief The noise estimate of the last run (sdau/noise_estimation.h): sigma and the
    * noise-free spacing in cloud units; level () is sigma as a fraction of the bounding-box
    * diagonal, the noise level of the tools and docs. */
  const pcl::sdau::SurfaceNoise&
  getNoiseEstimate () const { return surface_noise_; }

  /** \brief Whether the last run worked on projected points (setProjectionRadius). */
  bool
  getProjected () const { return projected_; }

  /** \brief The median normal variation k_p of the last run (the heavy-noise gate's measure). */
  double
  getNoiseLevel () const { return noise_level_; }

  /** \brief Neighbours per point used by the normals and the cubic fit in the last run. */
  int
  getFitNeighbours () const { return fit_neighbours_; }

  /** \brief The concavity threshold of the last run, after the noise adaptation. */
  double
  getUsedConcavityThreshold () const { return used_concavity_threshold_; }

  /** \brief growing.concave_penalty: entering a point with k2 < 0 costs 1 + penalty * min
    * (max_concave_depth, -k2 s / threshold) times the arc length, so regions meet along
    * concave creases instead of stopping at them (0: the paper's hard stop with restarts). */
  void
  setConcavePenalty (double p)
  {
    set ("setConcavePenalty", "concave_penalty", [p] (SDAUParameters& q) { q.growing.concave_penalty = p; });
  }

  double
  getConcavePenalty () const { return parameters_.growing.concave_penalty; }

  /** \brief growing.variation_threshold (k_th; above 1/3, the largest k_p, it is off) */
  void
  setVariationThreshold (double t)
  {
    set ("setVariationThreshold", "variation_threshold",
         [t] (SDAUParameters& p) { p.growing.variation_threshold = t; });
  }

  double
  getVariationThreshold () const { return parameters_.growing.variation_threshold; }

  /** \brief growing.seed_by_seed: the paper's growth, one seed at a time from the point of
    * highest curvature within D_th of each marker (V_kp below k_th), hard stop and restarts */
  void
  setSeedBySeed (bool sequential)
  {
    set ("setSeedBySeed", "seed_by_seed", [sequential] (SDAUParameters& p) { p.growing.seed_by_seed = sequential; });
  }

  bool
  getSeedBySeed () const { return parameters_.growing.seed_by_seed; }

  /** \brief merging.merge_concave_fraction */
  void
  setMergeConcaveFraction (double f)
  {
    set ("setMergeConcaveFraction", "merge_concave_fraction",
         [f] (SDAUParameters& p) { p.merging.merge_concave_fraction = f; });
  }

  double
  getMergeConcaveFraction () const { return parameters_.merging.merge_concave_fraction; }

  /** \brief growing.fold_angle, in degrees (sdau/detail/crease_folds.h): the two ends of a kNN arc
    * whose normals turn towards each other by more than this angle, each end on the outer
    * side of the other's tangent plane, count as the deepest concave points. They close the
    * holes that arcs across a sharp crease leave in the concave band of the cubic fit. Not
    * applied under heavy noise, where noise folds the normals everywhere. */
  void
  setFoldAngle (double degrees)
  {
    set ("setFoldAngle", "fold_angle", [degrees] (SDAUParameters& p) { p.growing.fold_angle = degrees; });
  }

  double
  getFoldAngle () const { return parameters_.growing.fold_angle; }

  /** \brief noise.limb_window, in spacings (sdau/detail/limb_boundaries.h): under heavy noise the
    * crease where a limb meets the body blurs; walking rings of geodesic distance from the
    * limb's tip, its boundary moves to where its cross-section widens into the body, searched
    * within this many spacings beyond the old boundary (0: off). */
  void
  setLimbWindowFactor (double spacings)
  {
    set ("setLimbWindowFactor", "limb_window", [spacings] (SDAUParameters& p) { p.noise.limb_window = spacings; });
  }

  double
  getLimbWindowFactor () const { return parameters_.noise.limb_window; }

  /** \brief merging.min_part_fraction */
  void
  setMinPartFraction (double f)
  {
    set ("setMinPartFraction", "min_part_fraction", [f] (SDAUParameters& p) { p.merging.min_part_fraction = f; });
  }

  double
  getMinPartFraction () const { return parameters_.merging.min_part_fraction; }

  /** \brief run.threads: threads for the per-point steps (kNN queries, normals, cubic fit,
    * normal variation, contour test); 0 = automatic (OpenMP's choice). The result does not
    * depend on the number of threads. Without OpenMP the steps run on one thread. With more
    * than one thread the search method is queried concurrently, which PCL's search classes
    * allow (pcl::NormalEstimationOMP relies on it too). */
  void
  setNumberOfThreads (unsigned int threads)
  {
    set ("setNumberOfThreads", "threads", [threads] (SDAUParameters& p) { p.run.threads = threads; });
  }

  unsigned int
  getNumberOfThreads () const { return parameters_.run.threads; }

  /** \brief User markers (input cloud indices); when non-empty they replace the computed
    * ones, as the paper allows. */
  void
  setMarkers (const pcl::Indices& markers) { user_markers_ = markers; }

  /** \brief Decompose the cloud.
    * \param[out] parts point indices (into the input cloud) of each part, parts ordered by
    *             their first point
    * \return false with empty parts and results on bad input (no or empty cloud,
    * non-finite points, fewer points than k + 1, all points coincident, normals of the wrong
    * size, invalid parameters; PCL_ERROR says which), or, with no message and
    * getCancelled () true, when the progress callback stopped it. Progress stages:
    * "neighbours", "noise", "graph", "normals", "curvature", "markers", "growing", "merging",
    * "done". */
  bool
  segment (std::vector<pcl::PointIndices>& parts);

  /** \brief segment (), by the name pcl::RegionGrowing gives it. */
  bool
  extract (std::vector<pcl::PointIndices>& parts) { return segment (parts); }

  /** \brief Called as segment () goes (pcl::decomp::ProgressCallback); empty: none. */
  void
  setProgressCallback (pcl::decomp::ProgressCallback callback) { progress_.setCallback (std::move (callback)); }

  /** \brief Whether the last segment () was stopped by the progress callback. */
  bool
  getCancelled () const { return progress_.cancelled (); }

  /** \brief One label per input point (0..parts-1; -1 for points outside the indices). */
  const std::vector<int>&
  getPointLabels () const { return labels_; }

  /** \brief The input cloud's positions with their part labels. */
  pcl::PointCloud<pcl::PointXYZL>::Ptr
  getLabeledCloud () const;

  /** \brief The input cloud's positions, in input order, coloured by part with the tools'
    * colours (pcl::decomp::partColor; points outside the indices grey), as
    * pcl::RegionGrowing::getColoredCloud; null before a successful segment (). */
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr
  getColoredCloud () const;

  /** \brief The same with an alpha channel (255). */
  pcl::PointCloud<pcl::PointXYZRGBA>::Ptr
  getColoredCloudRGBA () const;

  /** \brief The markers the regions grew from (input indices; computed or user). */
  const pcl::Indices&
  getMarkers () const { return markers_; }

  /** \brief Contour points of the projection(s) (input indices). */
  const pcl::Indices&
  getContourPoints () const { return contour_; }

  /** \brief Hull points H_p (input indices). */
  const pcl::Indices&
  getHullPoints () const { return hull_; }

  /** \brief Oriented unit normals, per processed point. */
  const Normals&
  getNormals () const { return normals_; }

  /** \brief Principal curvatures (cubic fit), per processed point. */
  const Curvatures&
  getCurvatures () const { return curvatures_; }

  /** \brief Normal variation k_p, per processed point. */
  const std::vector<float>&
  getNormalVariation () const { return variation_; }

  /** \brief Variance V_kp of k_p over the neighbourhood, per processed point. */
  const std::vector<float>&
  getNormalVariationVariance () const { return variation_variance_; }

  /** \brief The kNN graph over the processed points (arc weight = length). Renumbered from
    * the work points' order at the first call after a run, O(m log d): few callers need it
    * (that first call changes the object: not from two threads at once). */
  const pcl::decomp::CsrGraph&
  getKnnGraph () const
  {
    if (work_graph_.numNodes () > 0)
    {
      graph_ = sdau::detail::renumberGraph (work_graph_, work_position_);
      work_graph_ = pcl::decomp::CsrGraph ();
      work_position_.clear ();
    }
    return graph_;
  }

  /** \brief Input index of each processed point; with resolution.max_points below their
    * number, of each sampled point (the per-point results then describe the sample, the
    * labels and parts every processed point). */
  const pcl::Indices&
  getProcessedIndices () const { return processed_; }

  /** \brief The mean point spacing s of the last run. */
  double
  getSpacing () const { return spacing_; }

  const SDAUStageTimings&
  getStageTimings () const { return timings_; }

protected:
  using pcl::PCLBase<PointT>::input_;
  using pcl::PCLBase<PointT>::indices_;
  using pcl::PCLBase<PointT>::initCompute;
  using pcl::PCLBase<PointT>::deinitCompute;

  /** \brief Empty every result. */
  void
  clearResults ();

  /** \brief The input's checks: points, indices, normals, enough points for k neighbours;
    * PCL_ERROR and false on failure. */
  bool
  segmentInput (std::vector<pcl::PointIndices>& parts);

  bool
  checkInput () const;

  /** \brief The input's positions with the part colours of labels_, or null without them. */
  template <typename ColoredPoint>
  typename pcl::PointCloud<ColoredPoint>::Ptr
  coloredCloud () const;

  /** \brief With more work points than resolution.max_points, the work points become an
    * even sample of them (every stride-th in Morton order) and whole keeps them all.
    * \return whether the points were sampled */
  bool
  sampleWork (sdau::detail::WorkPoints& work, pcl::PointCloud<pcl::PointXYZ>& points,
              sdau::detail::SampledWork& whole) const;

  /** \brief The k nearest processed neighbours of every work point (points: their
    * positions), by the search method or, without one or on a sample of the processed points,
    * sdau::detail::nearestNeighbours. */
  void
  findNeighbours (const sdau::detail::WorkPoints& work,
                  const pcl::PointCloud<pcl::PointXYZ>& points,
                  sdau::detail::NeighbourLists& knn);

  /** \brief The caller's markers and normals (given, or the points' own) in work order, and
    * the caller's order of the work points; false (after PCL_ERROR) for a bad marker. */
  bool
  gatherInput (const sdau::detail::WorkPoints& work, sdau::detail::PipelineInput& in) const;

  /** \brief The pipeline's results, mapped back from the work points (res is emptied). */
  void
  storeResults (const sdau::detail::WorkPoints& work, sdau::detail::PipelineResults& res);

  /** \brief The labels per input point and the parts, numbered by their first point. */
  void
  assembleParts (const sdau::detail::WorkPoints& work, const std::vector<int>& work_labels,
                 std::vector<pcl::PointIndices>& parts);

private:
  /** \brief Set one parameter through pcl::decomp::assignChecked: a refused value (NaN, out
    * of range) is reported by PCL_ERROR and leaves the parameter unchanged. */
  template <typename Assign>
  void
  set (const char* setter, const char* name, Assign&& assign)
  {
    const std::string error = pcl::decomp::assignChecked (parameters_, name, assign);
    if (!error.empty ())
      PCL_ERROR ("[pcl::SDAUSegmentation::%s] %s; the value is unchanged\n", setter, error.c_str ());
  }

  KdTreePtr search_;
  Normals::ConstPtr input_normals_;
  SDAUParameters parameters_;
  pcl::Indices user_markers_;

  std::vector<int> labels_;
  pcl::Indices markers_, contour_, hull_, processed_;
  Normals normals_;
  Curvatures curvatures_;
  std::vector<float> variation_, variation_variance_;
  /// the graph over the processed points once getKnnGraph () made it, else in the numbering
  /// of the work points (work_position_: each work point's position in the processed points)
  mutable pcl::decomp::CsrGraph graph_, work_graph_;
  mutable std::vector<pcl::index_t> work_position_;
  double spacing_ = 0.0;
  double used_concavity_threshold_ = 0.0;
  double noise_level_ = 0.0;
  int fit_neighbours_ = 0;
  pcl::sdau::SurfaceNoise surface_noise_;
  bool projected_ = false;
  SDAUStageTimings timings_;
  pcl::decomp::detail::ProgressReporter progress_;
};
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/segmentation/impl/sdau_segmentation.hpp>
#endif
