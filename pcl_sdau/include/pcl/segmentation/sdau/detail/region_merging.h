/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau/detail/heavy_noise.h>
#include <pcl/segmentation/sdau/detail/limb_boundaries.h>
#include <pcl/segmentation/sdau_parameters.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief When two adjacent regions merge for a boundary that is not concave. */
struct ConcaveMergeCriteria
{
  double max_concave_fraction = 0.0; ///< merge while the concave share is below this; 0: never
  std::size_t min_arcs = 0;          ///< pairs sharing fewer arcs only touch
};

/** \brief Merge regions whose shared boundary is not concave (beyond the paper).
  *
  * Restarts of the region growing and spurious markers split parts along lines that are not
  * negative curvature minima; the minima rule says such lines are no part boundaries. For
  * every pair of adjacent regions the fraction of their graph arcs that touch a concave
  * point is computed; pairs are merged greedily, the least concave boundary first, while that
  * fraction is below criteria.max_concave_fraction (statistics of merged pairs add up;
  * pcl::decomp::greedyMerge over pcl::decomp::RegionAdjacency). Pairs sharing fewer than
  * criteria.min_arcs arcs are left alone: they touch at a point, not along a boundary.
  * A limb is never merged with its body (limbs.body_of); a merged region keeps the body of
  * either of its two.
  * \param[in] graph neighbourhood graph
  * \param[in] concave per node, 1 for concave points (minimaRuleBoundary)
  * \param[in] criteria the thresholds
  * \param[in] limbs the bodies of limbs, per region (labels after
  *            pcl::decomp::compactLabels); empty: none
  * \param[in,out] labels region per node (>= 0); renumbered 0..k-1 by first appearance
  * \return the number of regions after merging
  */
int
mergeNonConcaveRegions (const pcl::decomp::CsrGraph& graph, const std::vector<char>& concave,
                        const ConcaveMergeCriteria& criteria, const LimbContext& limbs,
                        std::vector<int>& labels);

/** \brief Merge every region smaller than min_size points into the adjacent region with
  * which it shares most arcs, smallest regions first (pcl::decomp::mergeLightRegions).
  * Regions with no neighbour (separate components) are kept.
  * \param[in] graph neighbourhood graph
  * \param[in] min_size smallest region kept (points)
  * \param[in,out] labels region per node (>= 0); renumbered 0..k-1 by first appearance
  * \return the number of regions after merging
  */
int
mergeSmallRegions (const pcl::decomp::CsrGraph& graph, std::size_t min_size,
                   std::vector<int>& labels);

/** \brief The merging of SDAUSegmentation after the growth: small regions first; under heavy
  * noise, the limb boundaries (limb_boundaries.h; the geodesic tips tell it which moves
  * would give another limb away); the non-concave boundaries (a limb whose cross-section
  * widens into its body is never merged into it: under noise the concave fraction of their
  * boundary cannot tell it from boundaries that must merge);
  * small regions again; and under heavy noise the boundaries of the limbs that merging made
  * (pieces of one limb), then small regions once more.
  * \param[in] points the cloud
  * \param[in] graph its kNN graph
  * \param[in] spacing the mean point spacing
  * \param[in] concave per point, 1 when concave (Growth::concave)
  * \param[in] noise the noise estimate
  * \param[in] tips the shape's extremities (MarkerSet::tips)
  * \param[in] parameters the settings (merging, noise)
  * \param[in,out] labels the grown regions; the parts on return, 0..k-1 */
void
mergeParts (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::decomp::CsrGraph& graph,
            double spacing, const std::vector<char>& concave, const NoiseEstimate& noise,
            const pcl::Indices& tips, const SDAUParameters& parameters, std::vector<int>& labels);

} // namespace detail
} // namespace sdau
} // namespace pcl
