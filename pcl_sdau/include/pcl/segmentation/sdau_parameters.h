/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/parameter_table.h>

#include <cstddef>
#include <string>

namespace pcl
{
/** \brief Every parameter of pcl::SDAUSegmentation, grouped by step: the one place their
  * defaults live.
  *
  * The class's setters forward to these fields; setParameters () takes the whole struct.
  * table () describes every field (name `group.field`, range, unit, meaning): the tools print
  * and read it (`--print-parameters`, `--parameters FILE`), so a run is reproducible from its
  * printout. Lengths are in mean point spacings s (the mean distance to the nearest distinct
  * neighbour), so the defaults do not depend on the unit or the density. "Heavy noise" is a
  * median normal variation k_p above noise.heavy_noise_level; the heavy-noise rules of the
  * noise group act only then. The noise estimate (sigma and the noise-free spacing,
  * sdau/detail/noise_estimation.h) is made on every run; the projection and the adaptive
  * scale that use it are off by default.
  *
  * \code
  * pcl::SDAUParameters p;
  * p.markers.contour_radius = 3.0;
  * const std::string error = p.table ().set ("concave_penalty", "0"); // "" on success
  * pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  * sdau.setParameters (p); // false (and PCL_ERROR) when a value is out of range
  * \endcode
  */
struct SDAUParameters
{
  /** \brief Where the critical markers come from. */
  enum class MarkerSource
  {
    CONTOUR,  ///< the paper: clustered hull points of the contour in the projection(s)
    GEODESIC, ///< 3D extremities of the average geodesic distance on the kNN graph
    BOTH      ///< the union of both (markers closer than D_th are fused)
  };

  /** \brief Step 1: the kNN graph. */
  struct Graph
  {
    /// Neighbours per point k; 0: automatic, round (4 log10 n) clamped to [10, 30].
    int neighbours = 0;
    /// kNN arcs longer than this are dropped (spacings); 0: automatic (neighbour_radius_factor).
    double max_neighbour_distance = 0.0;
    /// Automatic bound: arcs longer than this many times the median kNN radius are dropped;
    /// 0: no bound (the paper).
    double neighbour_radius_factor = 3.0;
  } graph;

  /** \brief Step 2: normal orientation (the repair of flipped patches). */
  struct Normals
  {
    /// Orient the normals outward; false only for supplied normals already outward.
    bool orient_normals = true;
    /// Repair the patches a wrong arc of the orientation tree flips (neighbour majority, then
    /// patches signed by the convex hull; sdau/detail/normal_orientation.h); false: the tree
    /// alone (Hoppe et al.), as the paper.
    bool repair_orientation = true;
    /// Points join a patch through arcs whose mirrored |cos| reaches this.
    double patch_cosine = 0.9;
    /// A patch holds the points within this many arcs of its first point.
    int patch_hops = 3;
    /// A convex-hull vertex votes for its patch's sign when |cos| of its normal with the
    /// outward direction exceeds this.
    double hull_cosine = 0.3;
  } normals;

  /** \brief Steps 5 to 7: contour, hull and geodesic markers. */
  struct Markers
  {
    MarkerSource marker_source = MarkerSource::BOTH;
    /// Projections for the contour markers: 1 (the paper's representative plane) to 3.
    int views = 1;
    /// Contour circle radius r (spacings).
    double contour_radius = 2.5;
    /// Hull points: contour points within this distance of the hull (spacings).
    double hull_tolerance = 1.5;
    /// D_th, the marker clustering and fusion distance (spacings).
    double marker_distance = 6.0;
    /// Smallest hull-point cluster that gives a marker (points).
    int min_marker_cluster = 3;
    /// Sources of the average geodesic field.
    int geodesic_sources = 4;
    /// Persistence a geodesic extremity needs, as a fraction of the field's range.
    double geodesic_persistence = 0.05;
    /// With geodesic markers, also seed the core at the minimum of the field.
    bool core_marker = true;
    /// Graph components smaller than this (and than merging.min_part_fraction) get no
    /// geodesic marker (points).
    int min_marker_component = 10;
  } markers;

  /** \brief Step 8: region growing by the minima rule. */
  struct Growing
  {
    /// A point is concave when k2 s < -threshold.
    double concavity_threshold = 0.01;
    /// The threshold used is at least this times the curvature noise the fits leave (with
    /// noise.adaptive_scale; without it 0.5 sqrt (median k_p)); 0: fixed threshold.
    double noise_factor = 0.5;
    /// Soft minima rule: entering a concave point costs 1 + penalty * depth times the arc
    /// length; 0: the paper's hard stop with restarts.
    double concave_penalty = 20.0;
    /// Concave depth -k2 s / threshold is capped here (also the depth given to folds).
    double max_concave_depth = 10.0;
    /// Above this many points the curvature unit is the spacing the surface would have at
    /// this count, so a crease stays concave as the density grows (points); 0: always the
    /// spacing (the paper).
    double unit_points = 1e5;
    /// Normal-variation constraint k_th: growth stops where k_p exceeds it; above 1/3 (the
    /// largest k_p) it is off.
    double variation_threshold = 0.34;
    /// Sharp concave folds: an arc whose normals turn towards each other by more than this
    /// makes its ends the deepest concave points (degrees); 0: off; off under heavy noise
    /// (noise.drop_folds).
    double fold_angle = 40.0;
    /// The paper's growth, one seed at a time from the point of highest curvature within
    /// D_th of each marker whose V_kp is below k_th, with the hard stop and restarts
    /// (concave_penalty is then not used); false: all seeds at once.
    bool seed_by_seed = false;
  } growing;

  /** \brief Merging of the grown regions. */
  struct Merging
  {
    /// Adjacent parts merge while the concave share of their boundary arcs is below this;
    /// 0: no merging.
    double merge_concave_fraction = 0.55;
    /// Parts sharing fewer boundary arcs only touch and are not merged.
    int min_boundary_arcs = 3;
    /// Parts below this fraction of the points are merged into a neighbour.
    double min_part_fraction = 0.01;
  } merging;

  /** \brief Noise: the estimate of sigma and the spacing apart, denoising by projection, the
    * noise-adaptive fit scale (all runs); and under heavy noise (median k_p above
    * heavy_noise_level) the orientation's rise test, tips at the noise floor, limb boundaries by
    * cross-section. */
  struct Noise
  {
    /// The noise estimate's neighbourhoods reach this many sigmas (sdau/detail/noise_estimation.h).
    double estimate_reach = 4.0;
    /// The noise estimate takes this lower quantile of its fits' residuals (fits across
    /// creases or both sides of a thin part read high).
    double estimate_quantile = 0.25;
    /// Denoising before the features: each point moves onto the quadric fitted to its
    /// neighbours within this many estimated sigmas (sdau/detail/surface_projection.h); 0: off.
    double projection_radius = 0.0;
    /// A projection fit needs this many points; where the radius holds fewer (light noise),
    /// the point stays.
    int projection_min_points = 10;
    /// Noise-adaptive scale (sdau/detail/noise_scale.h): the fits grow with the estimated sigma until
    /// their curvature noise is at the concavity threshold, and the threshold is at least
    /// growing.noise_factor times the noise left; replaces the heavy-noise wide fits and the
    /// k_p threshold; false: the fits keep k + 1 points below the heavy-noise gate and
    /// widen to noise_neighbours (k + 1) above it.
    bool adaptive_scale = true;
    /// Adaptive scale: curvature noise gain of the cubic fits (bench_curvature_noise).
    double curvature_gain = 0.18;
    /// Adaptive scale: the fits hold at most this many times (k + 1) points.
    double fit_growth_limit = 8.0;
    /// Median normal variation k_p above which the cloud is heavily noisy.
    double heavy_noise_level = 0.05;
    /// Without adaptive_scale, under heavy noise: normals and cubic fit use this many times
    /// (k + 1) neighbours; <= 1: off.
    int noise_neighbours = 8;
    /// Heavy noise: the sharp concave folds (growing.fold_angle) are not used, since noise
    /// folds normals everywhere.
    bool drop_folds = true;
    /// Heavy noise: a marker whose region stays below the smallest part, trapped by
    /// noise-concave points around it, stands for the points within the wide fits' radius
    /// and the growth runs again.
    bool reseed_trapped = true;
    /// An arc rising along n_u by less than this compares n_u unmirrored (noise thicknesses).
    double rise_threshold = 4.0;
    /// Geodesic tips need this persistence, and a contour marker in a tip's cap within it is
    /// that tip (noise thicknesses).
    double tip_floor = 4.0;
    /// Limb boundaries: the new boundary is searched up to this far beyond the old one
    /// (spacings); 0: off.
    double limb_window = 40.0;
    /// Width of the geodesic rings the cross-section is measured on (spacings).
    double ring_width = 2.0;
    /// A part is a limb when one neighbour, its body, holds at least this share of its
    /// boundary arcs.
    double body_share = 0.9;
    /// The tip's cap ends at the first ring whose next two rings are at most this many times
    /// wider.
    double cap_growth = 1.1;
    /// The limb is measured beyond this fraction of its length from its tip (and its cap).
    double tip_skip = 0.3;
    /// The limb is measured over at least this many rings (a short piece on the limb beyond
    /// its end).
    int measured_rings = 4;
    /// A limb with fewer measured rings than this is left alone.
    int min_measured_rings = 3;
    /// Quantile q of the ring point counts: a tube's (1 - q) quantile is at most
    /// count_variation times its q quantile.
    double count_quantile = 0.2;
    /// See count_quantile.
    double count_variation = 2.0;
    /// A ring is wider than the limb when its radius exceeds (1 + this) times the limb's
    /// median ring radius.
    double limb_widening = 0.15;
    /// The boundary is searched from this fraction of the limb's length on (or a window
    /// before its end, whichever is later).
    double search_start = 0.5;
    /// A limb is a tube when it is this many times its ring radius long up to its widening.
    double tube_aspect = 4.0;
    /// A part that is no tube is cut at a ring narrower than this fraction of the widest
    /// ring before it.
    double waist_ratio = 0.85;
    /// Beyond a tube's cut, the points its straight extension holds stay in the limb up to
    /// this many rings.
    int oblique_rings = 2;
    /// The tube's axis is fitted to the centroids of this many rings before the cut.
    int axis_rings = 10;
    /// The axis needs at least this many rings.
    int min_axis_rings = 3;
    /// The axis needs at least this many points in its rings.
    int min_axis_points = 10;
    /// Passes of neighbour averaging of the distance from the axis.
    int axis_smoothing = 2;
    /// A point is held by the tube when its averaged distance from the axis is at most this
    /// many times the tube's median.
    double tube_hold = 1.1;
    /// A move is refused when it gives the body more than this share of the limb (a ball
    /// grown into its body excepted).
    double max_limb_loss = 0.5;
  } noise;

  /** \brief Multi-resolution: clouds of more points are segmented on an even sample of them
    * and every point takes the labels its nearest sampled points vote for (for clouds whose
    * full run would not fit in memory or time; the per-point results of the class then
    * describe the sample). */
  struct Resolution
  {
    /// Most points segmented; 0: every point. A cloud of n points above it is sampled at every
    /// ceil (n / max_points)-th point of its Morton order (an even spread over space).
    std::size_t max_points = 0;
    /// Sampled points that vote for the label of each point (the most votes win); 1: the
    /// nearest sampled point's label.
    int transfer_neighbours = 1;
  } resolution;

  /** \brief How the steps run (no effect on the result). */
  struct Run
  {
    /// Threads for the per-point steps; 0: automatic (OpenMP's choice).
    unsigned int threads = 1;
  } run;

  /** \brief Neighbours per point for n points: graph.neighbours, or the automatic choice. */
  int
  neighboursFor (std::size_t n) const;

  /** \brief The smallest part kept of n points: merging.min_part_fraction of them, at least 1. */
  std::size_t
  minPartPoints (std::size_t n) const;

  /** \brief The published algorithm (Ning et al., every step as printed): contour markers
    * from the representative plane only, the orientation tree without repair, a kNN graph
    * without a distance bound, the curvature in the spacing at every density, a fixed
    * concavity threshold, the normal-variation constraint in effect (k_th = kPaperVariationThreshold),
    * seed-by-seed growth with the hard stop and restarts, no folds, no merging, no
    * heavy-noise rules. What the paper leaves open keeps its default; docs/PAPERS.md lists
    * every choice and every difference with its measured effect. */
  static SDAUParameters
  paper ();

  /** \brief k_th of the paper preset. The paper gives no value; k_p is 0 on a plane and
    * 1/3 at most, and this bound lets growth through smooth bends and stops it on creases
    * and corners (docs/PAPERS.md: how it was chosen, and the range tried). */
  static constexpr double kPaperVariationThreshold = 0.2;

  /** \brief A table bound to this struct (it must not outlive it). */
  pcl::decomp::ParameterTable
  table ();

  /** \brief "" when every value is admissible, else the first error (naming the parameter). */
  std::string
  validate () const;

};

} // namespace pcl
