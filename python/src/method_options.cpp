/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "method_options.h"

#include <limits>

namespace pcl_shape_decomp
{
namespace
{
constexpr double inf = std::numeric_limits<double>::infinity ();
constexpr long long many = 1000000000LL;
} // namespace

SdauOptions::SdauOptions (const Sdau& d)
  : k (d.getNumberOfNeighbours ()), max_dist (d.getMaxNeighbourDistanceFactor ()),
    markers (d.getMarkerSource ()), views (d.getNumberOfViews ()),
    contour_radius (d.getContourRadiusFactor ()), hull_tolerance (d.getHullToleranceFactor ()),
    marker_distance (d.getMarkerDistanceFactor ()), min_marker_cluster (d.getMinMarkerClusterSize ()),
    geodesic_sources (d.getGeodesicSources ()), persistence (d.getGeodesicPersistence ()),
    concavity (d.getConcavityThreshold ()), concave_penalty (d.getConcavePenalty ()),
    noise_factor (d.getNoiseFactor ()), core (d.getCoreMarker ()),
    variation (d.getVariationThreshold ()), merge_concave (d.getMergeConcaveFraction ()),
    fold_angle (d.getFoldAngle ()), limb_window (d.getLimbWindowFactor ()),
    min_part (d.getMinPartFraction ()), orient (d.getOrientNormals ()),
    noise_neighbours (d.getNoiseNeighbourFactor ()), adaptive_scale (d.getAdaptiveNoiseScale ()),
    threads (static_cast<int> (d.getNumberOfThreads ()))
{
}

pcl::decomp::ParameterTable
SdauOptions::table ()
{
  pcl::decomp::ParameterTable t;
  t.addInteger ("graph.k", k, 6, 100000, "", "neighbours of the kNN graph").allow (0, "automatic");
  t.addReal ("graph.max_dist", max_dist, 0, inf, "spacings", "kNN arcs longer than this are dropped; 0 automatic");
  t.addChoice ("markers.markers", markers,
               {{"contour", Sdau::MarkerSource::CONTOUR}, {"geodesic", Sdau::MarkerSource::GEODESIC},
                {"both", Sdau::MarkerSource::BOTH}},
               "where the markers come from");
  t.addInteger ("markers.views", views, 1, 3, "", "contour projections");
  t.addReal ("markers.contour_radius", contour_radius, 0, inf, "spacings", "contour circle radius (> 0)");
  t.addReal ("markers.hull_tolerance", hull_tolerance, 0, inf, "spacings", "hull points lie this close to the hull");
  t.addReal ("markers.marker_distance", marker_distance, 0, inf, "spacings", "marker clustering distance D_th (> 0)");
  t.addInteger ("markers.min_marker_cluster", min_marker_cluster, 1, many, "points", "smallest hull-point cluster");
  t.addInteger ("markers.geodesic_sources", geodesic_sources, 1, many, "", "sources of the geodesic field");
  t.addReal ("markers.persistence", persistence, 0, 1, "", "geodesic extremity persistence, a fraction");
  t.addBoolean ("markers.core", core, "a core marker at the geodesic centre");
  t.addReal ("growing.concavity", concavity, 0, inf, "", "concave where k2 * s < -concavity (> 0)");
  t.addReal ("growing.concave_penalty", concave_penalty, 0, inf, "", "soft minima rule cost; 0 hard stop");
  t.addReal ("growing.noise_factor", noise_factor, 0, inf, "", "concavity threshold >= this * the fits' curvature noise");
  t.addReal ("growing.variation", variation, 0, inf, "", "growth stops where k_p exceeds this (> 0)");
  t.addReal ("merging.merge_concave", merge_concave, 0, 1, "", "merge parts with less concave boundary than this fraction");
  t.addReal ("merging.fold_angle", fold_angle, 0, 180, "degrees", "sharp concave folds are concave; 0 off (< 180)");
  t.addReal ("merging.limb_window", limb_window, 0, inf, "spacings", "heavy noise: limb boundaries where the cross-section widens; 0 off");
  t.addReal ("merging.min_part", min_part, 0, 1, "", "parts below this fraction of the points are merged (< 1)");
  t.addBoolean ("normals.orient", orient, "orient the normals; false trusts the given normals as outward");
  t.addInteger ("noise.noise_neighbours", noise_neighbours, 0, 1000, "", "with adaptive_scale false, under heavy noise: fits use this * (k + 1) neighbours; <= 1 off");
  t.addBoolean ("noise.adaptive_scale", adaptive_scale, "the fits grow with the estimated noise sigma (false: fixed fits, wide under heavy noise)");
  t.addInteger ("run.threads", threads, 0, 4096, "", "threads of the per-point steps; 0 automatic");
  return t;
}

void
SdauOptions::applyTo (Sdau& d) const
{
  d.setNumberOfNeighbours (k);
  d.setMaxNeighbourDistanceFactor (max_dist);
  d.setMarkerSource (markers);
  d.setNumberOfViews (views);
  d.setContourRadiusFactor (contour_radius);
  d.setHullToleranceFactor (hull_tolerance);
  d.setMarkerDistanceFactor (marker_distance);
  d.setMinMarkerClusterSize (min_marker_cluster);
  d.setGeodesicSources (geodesic_sources);
  d.setGeodesicPersistence (persistence);
  d.setCoreMarker (core);
  d.setConcavityThreshold (concavity);
  d.setConcavePenalty (concave_penalty);
  d.setNoiseFactor (noise_factor);
  d.setVariationThreshold (variation);
  d.setMergeConcaveFraction (merge_concave);
  d.setFoldAngle (fold_angle);
  d.setLimbWindowFactor (limb_window);
  d.setMinPartFraction (min_part);
  d.setOrientNormals (orient);
  d.setNoiseNeighbourFactor (noise_neighbours);
  d.setAdaptiveNoiseScale (adaptive_scale);
  d.setNumberOfThreads (static_cast<unsigned int> (threads));
}

} // namespace pcl_shape_decomp
