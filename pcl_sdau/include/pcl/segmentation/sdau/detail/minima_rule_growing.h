/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau/detail/heavy_noise.h>
#include <pcl/segmentation/sdau/impl/surface_estimate.h>
#include <pcl/segmentation/sdau_parameters.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Points where growth stops (SDAU step 8): the minima rule and the normal-variation
  * constraint.
  *
  * Following the minima rule (Hoffman and Richards), parts meet along loci of negative minima
  * of the principal curvature: a point is concave when k2 * spacing < -concavity_threshold.
  * A point also stops growth when its normal variation k_p exceeds variation_threshold.
  * \param[in] k2 minimum principal curvature per point (outward normals; NaN: not concave)
  * \param[in] variation normal variation k_p per point (may be empty: not used)
  * \param[in] spacing the mean point spacing, which makes curvature dimensionless
  * \param[in] concavity_threshold > 0, dimensionless
  * \param[in] variation_threshold in (0, 1/3]; >= 1/3 disables the constraint
  * \param[out] concave per point, 1 when concave by the minima rule
  * \return per point, 1 when growth stops there (concave or high variation)
  */
std::vector<char>
minimaRuleBoundary (const std::vector<float>& k2, const std::vector<float>& variation,
                    double spacing, double concavity_threshold, double variation_threshold,
                    std::vector<char>& concave);

/** \brief Region growing from markers with one priority queue (SDAU step 8).
  *
  * The paper grows one seed at a time, O(n^2 log n) in the worst case. Here all seeds grow at
  * once in order of geodesic path length over the graph (one binary heap, O((n + m) log n)),
  * so a part goes to its nearest marker and the result does not depend on the seed order
  * beyond ties. Seeds are numbered in order of decreasing curvature (ties: index). A stop
  * point is labelled when reached but does not pass the growth on. When the heap runs dry,
  * growth restarts from the unlabelled non-stop point of maximum curvature, as in the paper,
  * until only stop points are left; those are then given the label of the nearest labelled
  * point, and components made only of stop points grow from their own maximum.
  * \param[in] graph neighbourhood graph (arc weight = length)
  * \param[in] curvature per node, orders seeds and restarts (e.g. mean curvature; NaN lowest)
  * \param[in] stop per node, 1 where growth stops (minimaRuleBoundary)
  *
  * Soft variant (node_cost non-empty): instead of stopping, entering node v costs
  * node_cost[v] times the arc length, so fronts slow down on concave creases and two regions
  * meet along them (the minima rule as a metric); stop points then only block where
  * node_cost is infinite.
  * \param[in] seeds marker nodes (duplicates ignored)
  * \param[out] labels one region per node, 0..count-1; marker regions come first
  * \param[in] node_cost per node cost factor >= 1 (empty: arc lengths only)
  * \return the number of regions
  */
int
growRegions (const pcl::decomp::CsrGraph& graph, const std::vector<float>& curvature,
             const std::vector<char>& stop, const pcl::Indices& seeds, std::vector<int>& labels,
             const std::vector<float>& node_cost = {});

/** \brief The paper's region growing (SDAU step 8 as printed): one region at a time.
  *
  * Markers are taken in order of decreasing curvature (ties: index). A marker's seed is the
  * point of highest curvature among its neighbours, the points within seed_radius of it
  * (Euclidean) reached through the graph, that are unlabelled, do not stop growth and whose
  * neighbourhood varies little (V_kp below variation_threshold); a marker without such a
  * neighbour seeds nothing. A region takes every unlabelled point it reaches through points
  * that do not stop growth (a stop point does not join), before the next marker is taken,
  * so two markers on one smooth part give one region. Then growth restarts from the
  * unlabelled non-stop point of maximum curvature until only stop points are left; those
  * take the label of the nearest labelled point along the graph, as in growRegions.
  * O((n + m) log n) and the markers' balls.
  * \param[in] points the node positions
  * \param[in] graph neighbourhood graph (arc weight = length)
  * \param[in] curvature per node, orders markers, seeds and restarts (NaN lowest)
  * \param[in] stop per node, 1 where growth stops (minimaRuleBoundary)
  * \param[in] variation_variance V_kp per node (empty: no seed test)
  * \param[in] variation_threshold k_th, the bound on the seed's V_kp
  * \param[in] seed_radius the marker's neighbourhood (D_th, a length)
  * \param[in] markers marker nodes (duplicates ignored)
  * \param[out] labels one region per node, 0..count-1
  * \return the number of regions
  */
int
growRegionsSeedBySeed (const pcl::PointCloud<pcl::PointXYZ>& points,
                       const pcl::decomp::CsrGraph& graph, const std::vector<float>& curvature,
                       const std::vector<char>& stop, const std::vector<float>& variation_variance,
                       double variation_threshold, double seed_radius, const pcl::Indices& markers,
                       std::vector<int>& labels);

/** \brief The regions SDAU step 8 grows, and what the merging needs of it. */
struct Growth
{
  std::vector<int> labels;   ///< one region per point, 0..count-1
  std::vector<char> concave; ///< per point, 1 when concave by the minima rule
  double threshold = 0.0;    ///< the concavity threshold used, after the noise adaptation
};

/** \brief SDAU step 8 as SDAUSegmentation runs it.
  *
  * Noise raises the curvature everywhere: with noise sigma and neighbourhood radius h the
  * normal variation is ~ (sigma / h)^2 and the fitted curvature noise ~ sigma / h^2, i.e. ~
  * sqrt (k_p) / h in units of the spacing (h ~ 2 s), so the concavity threshold is at least
  * growing.noise_factor * 0.5 * sqrt (median k_p); with noise.adaptive_scale it is at least
  * noise_factor times the curvature noise left at the adaptive fits' size (noise.scale).
  * Curvature is compared in units of the
  * spacing, which shrinks as the density grows: above growing.unit_points points the unit
  * stays the spacing the surface would have at that count. Sharp concave folds
  * (crease_folds.h) close the holes that arcs across a crease's wedge leave in the concave
  * band: they count as the deepest concave points (off under heavy noise, which folds normals
  * everywhere). The soft minima rule (growing.concave_penalty > 0) makes crossing a concave
  * crease cost in proportion to its depth; under heavy noise, markers trapped by
  * noise-concave points around them are reseeded (reseedTrappedMarkers) and the growth runs
  * again. Without the penalty, the hard stop with restarts: all seeds at once (growRegions)
  * or, with growing.seed_by_seed, the paper's one seed at a time (growRegionsSeedBySeed,
  * seeds within markers.marker_distance of each marker).
  * \param[in] points the cloud
  * \param[in] graph its kNN graph
  * \param[in] spacing the mean point spacing
  * \param[in] surface normals, curvatures and normal variation per point
  * \param[in] noise the noise estimate
  * \param[in] fit_radius the median radius of the wide fits (heavy noise; 0: none)
  * \param[in] markers the seeds
  * \param[in] parameters the settings (growing, merging.min_part_fraction) */
Growth
growParts (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::decomp::CsrGraph& graph,
           double spacing, const SurfaceEstimate& surface, const NoiseEstimate& noise,
           double fit_radius, const pcl::Indices& markers, const SDAUParameters& parameters);

} // namespace detail
} // namespace sdau
} // namespace pcl
