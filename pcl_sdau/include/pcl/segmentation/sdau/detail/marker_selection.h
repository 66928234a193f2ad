/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau/detail/heavy_noise.h>
#include <pcl/segmentation/sdau_parameters.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief The markers the regions grow from, with what found them. */
struct MarkerSet
{
  pcl::Indices markers; ///< the seeds: geodesic tips first, then the core, then contour markers
  pcl::Indices tips;    ///< the geodesic extremities (the shape's extremities)
  pcl::Indices contour; ///< contour points of the projections, increasing
  pcl::Indices hull;    ///< hull points, increasing
  /// Milliseconds spent on the contour points, the hull, the clustering and the geodesic
  /// extremities.
  double contour_ms = 0.0, hull_ms = 0.0, clustering_ms = 0.0, geodesic_ms = 0.0;
};

/** \brief SDAU steps 5 to 7, with the geodesic markers beyond the paper.
  *
  * Contour markers (markers.marker_source contour or both): per view, the contour points of
  * the projection onto a principal plane (contour_points.h), the hull points among them and
  * their clusters (critical_markers.h), one marker per cluster. Geodesic markers (geodesic or
  * both): the extremities of the average geodesic distance (geodesic_extremities.h), first
  * in the list because they are view-independent 3D extremities, and the field's minimum as
  * the core marker. Under heavy noise, maxima made by noise rise a few layer thicknesses
  * above their saddles, so the extremities need noise.tip_floor thicknesses of persistence;
  * and the hull of a projection is a band of outliers that breaks into several clusters at a
  * tip, each a marker that would split the limb: a contour marker in a tip's noise cap is
  * that tip and is dropped. Markers closer than D_th to an earlier one are fused.
  * \param[in] points the cloud
  * \param[in] graph its kNN graph
  * \param[in] spacing the mean point spacing
  * \param[in] noise the noise estimate
  * \param[in] parameters the settings (markers, noise and merging.min_part_fraction)
  * \param[in] scan_order the order in which the geodesic sampling scans the points (empty:
  *            index order; see findGeodesicExtremities)
  * \param[in] threads OpenMP threads; same result */
MarkerSet
findMarkers (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::decomp::CsrGraph& graph,
             double spacing, const NoiseEstimate& noise, const SDAUParameters& parameters,
             const std::vector<pcl::index_t>& scan_order, unsigned int threads);

} // namespace detail
} // namespace sdau
} // namespace pcl
