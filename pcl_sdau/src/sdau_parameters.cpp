/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau_parameters.h>
#include <pcl/segmentation/sdau_skeleton_parameters.h>
#include <pcl/segmentation/sdau/impl/knn_graph.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl
{
namespace
{
constexpr double inf = std::numeric_limits<double>::infinity ();
constexpr long long most = std::numeric_limits<int>::max ();
} // namespace

int
SDAUParameters::neighboursFor (std::size_t n) const
{
  if (graph.neighbours > 0)
    return sdau::detail::clampedNeighbours (graph.neighbours, n, 7);
  return std::clamp (static_cast<int> (std::lround (4.0 * std::log10 (static_cast<double> (n)))),
                     10, 30);
}

std::size_t
SDAUParameters::minPartPoints (std::size_t n) const
{
  return static_cast<std::size_t> (
      std::max (1.0, std::round (merging.min_part_fraction * static_cast<double> (n))));
}

pcl::decomp::ParameterTable
SDAUParameters::table ()
{
  pcl::decomp::ParameterTable t;
  t.addInteger ("graph.neighbours", graph.neighbours, 6, most, "",
                "neighbours per point k (automatic: round (4 log10 n) clamped to [10, 30], "
                "10 up to 400 points, 12 at 1000, 16 at 10 000, 24 at a million)")
      .allow (0, "automatic");
  t.addReal ("graph.max_neighbour_distance", graph.max_neighbour_distance, 0.0, inf, "spacings",
             "kNN arcs longer than this are dropped; 0: automatic (neighbour_radius_factor)");
  t.addReal ("graph.neighbour_radius_factor", graph.neighbour_radius_factor, 0.0, inf, "",
             "automatic bound: arcs longer than this many times the median kNN radius are "
             "dropped, which keeps parts that touch only through sparse points apart; 0: no bound");

  t.addBoolean ("normals.orient_normals", normals.orient_normals,
                "orient the normals outward (false only for supplied normals already outward)");
  t.addBoolean ("normals.repair_orientation", normals.repair_orientation,
                "repair the patches a wrong arc of the orientation tree flips (false: the tree "
                "alone, the paper)");
  t.addReal ("normals.patch_cosine", normals.patch_cosine, 0.0, 1.0, "",
             "orientation repair: points join a patch through arcs whose mirrored |cos| "
             "reaches this");
  t.addInteger ("normals.patch_hops", normals.patch_hops, 0, 1000, "arcs",
                "orientation repair: a patch holds the points within this many arcs of its "
                "first point");
  t.addReal ("normals.hull_cosine", normals.hull_cosine, 0.0, 1.0, "",
             "orientation repair: a convex-hull vertex votes for its patch's sign when |cos| "
             "of its normal with the outward direction exceeds this")
      .exclusive (false, true);

  t.addChoice<MarkerSource> ("markers.marker_source", markers.marker_source,
                             {{"contour", MarkerSource::CONTOUR},
                              {"geodesic", MarkerSource::GEODESIC},
                              {"both", MarkerSource::BOTH}},
                             "where the critical markers come from: the contour's hull points "
                             "(the paper), the geodesic extremities, or both");
  t.addInteger ("markers.views", markers.views, 1, 3, "",
                "projections for the contour markers: 1 (the paper's representative plane) to 3 "
                "(all three principal planes)");
  t.addReal ("markers.contour_radius", markers.contour_radius, 0.0, inf, "spacings",
             "contour circle radius r").exclusive (true);
  t.addReal ("markers.hull_tolerance", markers.hull_tolerance, 0.0, inf, "spacings",
             "hull points: contour points within this distance of the convex hull");
  t.addReal ("markers.marker_distance", markers.marker_distance, 0.0, inf, "spacings",
             "D_th, the distance within which hull points cluster and markers fuse")
      .exclusive (true);
  t.addInteger ("markers.min_marker_cluster", markers.min_marker_cluster, 1, most, "points",
                "smallest hull-point cluster that gives a marker");
  t.addInteger ("markers.geodesic_sources", markers.geodesic_sources, 1, most, "",
                "sources of the average geodesic field of the geodesic markers");
  t.addReal ("markers.geodesic_persistence", markers.geodesic_persistence, 0.0, 1.0, "",
             "persistence a geodesic extremity needs, as a fraction of the field's range");
  t.addBoolean ("markers.core_marker", markers.core_marker,
                "with geodesic markers, also seed the core at the minimum of the field");
  t.addInteger ("markers.min_marker_component", markers.min_marker_component, 0, most, "points",
                "graph components smaller than this (and than min_part_fraction of the points) "
                "get no geodesic marker");

  t.addReal ("growing.concavity_threshold", growing.concavity_threshold, 0.0, inf, "",
             "minima rule: a point is concave when k2 s < -threshold").exclusive (true);
  t.addReal ("growing.noise_factor", growing.noise_factor, 0.0, inf, "",
             "the threshold used is at least this times the curvature noise the fits leave "
             "at their size (without noise.adaptive_scale: 0.5 sqrt (median k_p)); 0: fixed "
             "threshold");
  t.addReal ("growing.concave_penalty", growing.concave_penalty, 0.0, inf, "",
             "soft minima rule: entering a concave point costs 1 + penalty times its concave "
             "depth times the arc length; 0: the paper's hard stop with restarts");
  t.addReal ("growing.max_concave_depth", growing.max_concave_depth, 0.0, inf, "thresholds",
             "the concave depth -k2 s / threshold is capped here, and sharp folds get it")
      .exclusive (true);
  t.addReal ("growing.unit_points", growing.unit_points, 1.0, inf, "points",
             "above this many points curvature is measured in the spacing the surface would "
             "have at this count, so a crease stays concave as the density grows")
      .allow (0.0, "always the spacing (the paper)");
  t.addReal ("growing.variation_threshold", growing.variation_threshold, 0.0, inf, "",
             "normal-variation constraint k_th: growth stops where k_p exceeds it (k_p is at "
             "most 1/3, so the default 0.34 is off)")
      .exclusive (true);
  t.addReal ("growing.fold_angle", growing.fold_angle, 0.0, 180.0, "degrees",
             "an arc whose normals turn towards each other by more than this makes its ends the "
             "deepest concave points (off under heavy noise with noise.drop_folds); 0: off")
      .exclusive (false, true);
  t.addBoolean ("growing.seed_by_seed", growing.seed_by_seed,
                "the paper's growth: one seed at a time, from the point of highest curvature "
                "within D_th of each marker whose V_kp is below k_th, hard stop and restarts "
                "(concave_penalty unused); false: all seeds at once");

  t.addReal ("merging.merge_concave_fraction", merging.merge_concave_fraction, 0.0, 1.0, "",
             "adjacent parts merge while the concave share of their boundary arcs is below "
             "this; 0: no merging");
  t.addInteger ("merging.min_boundary_arcs", merging.min_boundary_arcs, 1, most, "arcs",
                "parts sharing fewer boundary arcs only touch and are not merged");
  t.addReal ("merging.min_part_fraction", merging.min_part_fraction, 0.0, 1.0, "",
             "parts below this fraction of the points are merged into the neighbour they share "
             "most arcs with")
      .exclusive (false, true);

  t.addReal ("noise.estimate_reach", noise.estimate_reach, 1.0, inf, "sigmas",
             "the noise estimate's neighbourhoods reach this many sigmas (it reports sigma and "
             "the noise-free spacing apart)")
      .exclusive (true);
  t.addReal ("noise.estimate_quantile", noise.estimate_quantile, 0.0, 0.5, "",
             "the noise estimate takes this lower quantile of its fits' residuals (fits across "
             "creases or both sides of a thin part read high)")
      .exclusive (true);
  t.addReal ("noise.projection_radius", noise.projection_radius, 0.0, inf, "sigmas",
             "denoising before the features: each point moves onto the quadric fitted to its "
             "neighbours within this many estimated sigmas; 0: off");
  t.addInteger ("noise.projection_min_points", noise.projection_min_points, 10, most, "points",
                "a projection fit needs this many points; where the radius holds fewer (light "
                "noise) the point stays");
  t.addBoolean ("noise.adaptive_scale", noise.adaptive_scale,
                "noise-adaptive scale: the fits grow with the estimated sigma until their "
                "curvature noise is at the concavity threshold, and the threshold is at least "
                "noise_factor times the noise left; replaces the heavy-noise wide fits and the "
                "k_p threshold; false: fixed fits below the heavy-noise gate");
  t.addReal ("noise.curvature_gain", noise.curvature_gain, 0.0, inf, "",
             "adaptive scale: curvature noise of the cubic fits on m points is gain (sigma / s) "
             "(17 / m)^1.5 in units of 1 / s (bench_curvature_noise)")
      .exclusive (true);
  t.addReal ("noise.fit_growth_limit", noise.fit_growth_limit, 1.0, inf, "",
             "adaptive scale: the fits hold at most this many times (k + 1) points");
  t.addReal ("noise.heavy_noise_level", noise.heavy_noise_level, 0.0, 1.0, "",
             "median normal variation k_p above which the cloud is heavily noisy and the noise "
             "group acts (noise sigma near the spacing); k_p is at most 1/3, so 1 is never");
  t.addInteger ("noise.noise_neighbours", noise.noise_neighbours, 0, 100, "",
                "without noise.adaptive_scale, under heavy noise: normals and the cubic fit use "
                "this many times (k + 1) neighbours; <= 1: off");
  t.addBoolean ("noise.drop_folds", noise.drop_folds,
                "heavy noise: the sharp concave folds are not used (noise folds normals "
                "everywhere)");
  t.addBoolean ("noise.reseed_trapped", noise.reseed_trapped,
                "heavy noise: a marker trapped by noise-concave points in a region below the "
                "smallest part stands for the points within the wide fits' radius, and the "
                "growth runs again");
  t.addReal ("noise.rise_threshold", noise.rise_threshold, 0.0, inf, "thicknesses",
             "orientation: an arc rising along n_u by less than this compares n_u unmirrored");
  t.addReal ("noise.tip_floor", noise.tip_floor, 0.0, inf, "thicknesses",
             "geodesic tips need this persistence, and contour markers within it of a tip are "
             "that tip");
  t.addReal ("noise.limb_window", noise.limb_window, 0.0, inf, "spacings",
             "limb boundaries by cross-section: the new boundary is searched up to this far "
             "beyond the old one; 0: off");
  t.addReal ("noise.ring_width", noise.ring_width, 0.0, inf, "spacings",
             "width of the geodesic rings the cross-section is measured on").exclusive (true);
  t.addReal ("noise.body_share", noise.body_share, 0.0, 1.0, "",
             "a part is a limb when one neighbour, its body, holds at least this share of its "
             "boundary arcs");
  t.addReal ("noise.cap_growth", noise.cap_growth, 1.0, inf, "",
             "the tip's cap ends at the first ring whose next two rings are at most this many "
             "times wider");
  t.addReal ("noise.tip_skip", noise.tip_skip, 0.0, 1.0, "",
             "the limb is measured beyond this fraction of its length from its tip (and beyond "
             "its cap)")
      .exclusive (false, true);
  t.addInteger ("noise.measured_rings", noise.measured_rings, 1, 1000, "rings",
                "the limb is measured over at least this many rings (a short piece on the limb "
                "beyond its end)");
  t.addInteger ("noise.min_measured_rings", noise.min_measured_rings, 1, 1000, "rings",
                "a limb with fewer measured rings is left alone");
  t.addReal ("noise.count_quantile", noise.count_quantile, 0.0, 0.5, "",
             "a tube's ring point counts: their 1 - q quantile is at most count_variation times "
             "their q quantile");
  t.addReal ("noise.count_variation", noise.count_variation, 1.0, inf, "",
             "see count_quantile");
  t.addReal ("noise.limb_widening", noise.limb_widening, 0.0, inf, "",
             "a ring is wider than the limb when its radius exceeds (1 + this) times the "
             "limb's median ring radius");
  t.addReal ("noise.search_start", noise.search_start, 0.0, 1.0, "",
             "the boundary is searched from this fraction of the limb's length on (or a window "
             "before its end, whichever is later)");
  t.addReal ("noise.tube_aspect", noise.tube_aspect, 0.0, inf, "",
             "a limb is a tube when it is this many times its ring radius long up to where it "
             "widens");
  t.addReal ("noise.waist_ratio", noise.waist_ratio, 0.0, 1.0, "",
             "a part that is no tube is cut at a ring narrower than this fraction of the widest "
             "ring before it");
  t.addInteger ("noise.oblique_rings", noise.oblique_rings, 0, 1000, "rings",
                "beyond a tube's cut, the points its straight extension holds stay in the limb "
                "up to this many rings");
  t.addInteger ("noise.axis_rings", noise.axis_rings, 1, 1000, "rings",
                "the tube's axis is fitted to the centroids of this many rings before the cut");
  t.addInteger ("noise.min_axis_rings", noise.min_axis_rings, 1, 1000, "rings",
                "the axis needs at least this many rings");
  t.addInteger ("noise.min_axis_points", noise.min_axis_points, 1, most, "points",
                "the axis needs at least this many points in its rings");
  t.addInteger ("noise.axis_smoothing", noise.axis_smoothing, 0, 100, "passes",
                "passes of neighbour averaging of the distance from the axis");
  t.addReal ("noise.tube_hold", noise.tube_hold, 0.0, inf, "",
             "a point is held by the tube when its averaged distance from the axis is at most "
             "this many times the tube's median");
  t.addReal ("noise.max_limb_loss", noise.max_limb_loss, 0.0, 1.0, "",
             "a move is refused when it gives the body more than this share of the limb (a "
             "ball grown into its body excepted)");

  t.addInteger ("resolution.max_points", resolution.max_points, 1000, 2000000000, "points",
                "most points segmented: a larger cloud is segmented on an even sample of this "
                "many and every point takes the label its nearest sampled points vote for")
      .allow (0, "every point");
  t.addInteger ("resolution.transfer_neighbours", resolution.transfer_neighbours, 1, 64, "",
                "sampled points voting for each point's label (multi-resolution only)");

  t.addInteger ("run.threads", run.threads, 0, 1024, "",
                "threads for the per-point steps (the result does not depend on them); 0: "
                "automatic");
  return t;
}

SDAUParameters
SDAUParameters::paper ()
{
  SDAUParameters p;
  p.graph.neighbour_radius_factor = 0.0;
  p.normals.repair_orientation = false;
  p.markers.marker_source = MarkerSource::CONTOUR;
  p.growing.noise_factor = 0.0;
  p.growing.concave_penalty = 0.0;
  p.growing.unit_points = 0.0;
  p.growing.variation_threshold = kPaperVariationThreshold;
  p.growing.fold_angle = 0.0;
  p.growing.seed_by_seed = true;
  p.merging.merge_concave_fraction = 0.0;
  p.merging.min_part_fraction = 0.0;
  p.noise.heavy_noise_level = 1.0;
  p.noise.adaptive_scale = false;
  return p;
}

std::string
SDAUParameters::validate () const
{
  SDAUParameters copy (*this);
  return copy.table ().validate ();
}

pcl::decomp::ParameterTable
SDAUSkeletonParameters::table ()
{
  pcl::decomp::ParameterTable t;
  t.addInteger ("graph.neighbours", graph.neighbours, 4, most, "",
                "neighbours per point k of the kNN graph (geodesics need only a connected "
                "graph, and fewer arcs make every Dijkstra run cheaper)");
  t.addReal ("graph.neighbour_radius_factor", graph.neighbour_radius_factor, 0.0, inf, "",
             "arcs longer than this many times the median kNN radius are dropped")
      .exclusive (true);

  t.addInteger ("markers.extremity_sources", markers.extremity_sources, 1, most, "",
                "markers when none are given: sources of the average geodesic field");
  t.addReal ("markers.extremity_persistence", markers.extremity_persistence, 0.0, 1.0, "",
             "persistence an extremity needs, as a fraction of the field's range");
  t.addReal ("markers.min_extremity_fraction", markers.min_extremity_fraction, 0.0, 1.0, "",
             "components smaller than this fraction of the points get no extremity");
  t.addInteger ("markers.min_extremity_component", markers.min_extremity_component, 0, most,
                "points", "components smaller than this get no extremity");

  t.addInteger ("centrality.centrality_sources", centrality.centrality_sources, 1, most, "",
                "sources of the centrality estimate (one Dijkstra run each)")
      .allow (0, "every point, exact and O(n^2 log n)");
  t.addInteger ("centrality.centrality_seed", centrality.centrality_seed, 0,
                std::numeric_limits<unsigned int>::max (), "", "seed of the source sample");
  t.addInteger ("centrality.centrality_max_nodes", centrality.centrality_max_nodes, 0, most,
                "points",
                "clouds of more points get their centrality on a coarse graph of about this "
                "many geodesic Voronoi cells; 0: never coarsen");

  t.addReal ("contraction.step_factor", contraction.step_factor, 0.0, inf, "spacings",
             "contraction step e").exclusive (true);
  t.addReal ("contraction.push_factor", contraction.push_factor, 0.0, inf, "spacings",
             "initial push along the reverse normal");
  t.addInteger ("contraction.force_neighbours", contraction.force_neighbours, 3, most, "",
                "neighbours q in the repulsive force W_F");
  t.addInteger ("contraction.force_max_points", contraction.force_max_points, 0, most, "points",
                "above this many points every ceil (n / max)-th point pushes in W_F; 0: all "
                "points");
  t.addInteger ("contraction.max_iterations", contraction.max_iterations, 1, most, "",
                "contraction iterations per node at most");

  t.addReal ("smoothing.smoothing_angle", smoothing.smoothing_angle, 0.0, M_PI, "radians",
             "smoothing angle epsilon: sharper turns are smoothed");
  t.addInteger ("smoothing.smoothing_passes", smoothing.smoothing_passes, 1, most, "",
                "smoothing passes at most");
  t.addInteger ("smoothing.min_label_run", smoothing.min_label_run, 1, most, "nodes",
                "shortest run of a label along a path that makes a joint");

  t.addBoolean ("loops.find_loops", loops.find_loops,
                "look for loops (handles) and represent them in the graph");
  t.addReal ("loops.loop_bin_factor", loops.loop_bin_factor, 0.0, inf, "spacings",
             "width of a level-set bin: narrower bins break the bands of a random sample into "
             "pieces, wider ones join the two faces of thin walls")
      .exclusive (true);
  t.addInteger ("loops.min_loop_piece", loops.min_loop_piece, 1, most, "points",
                "level-set pieces with fewer points are dropped");
  t.addInteger ("loops.min_loop_span", loops.min_loop_span, 2, most, "bins",
                "shortest loop kept");

  t.addInteger ("semantic_graph.min_contact_points", semantic_graph.min_contact_points, 1, most,
                "points", "contact zones with fewer points are noise");
  t.addReal ("semantic_graph.min_contact_fraction", semantic_graph.min_contact_fraction, 0.0, 1.0,
             "", "contact zones smaller than this fraction of a pair's largest zone are noise");
  t.addReal ("semantic_graph.min_loop_part_fraction", semantic_graph.min_loop_part_fraction, 0.0,
             1.0, "", "a part belongs to a loop when the loop holds at least this fraction of its "
             "points")
      .exclusive (true);
  return t;
}

std::string
SDAUSkeletonParameters::validate () const
{
  SDAUSkeletonParameters copy (*this);
  return copy.table ().validate ();
}

} // namespace pcl
