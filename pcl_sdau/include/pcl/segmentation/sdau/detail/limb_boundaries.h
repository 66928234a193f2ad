/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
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

/** \brief What refineLimbBoundaries did. */
struct LimbBoundaryStats
{
  std::size_t limbs = 0;   ///< parts taken for limbs (one main neighbour)
  std::size_t moved = 0;   ///< limbs whose boundary moved
  std::size_t changed = 0; ///< points whose label changed
};

/** \brief What the heavy-noise steps know of the parts (indexed by label) and of the shape,
  * passed from one step to the next. */
struct LimbContext
{
  std::vector<int> body_of;       ///< the body a limb widens into, -1: none (refineLimbBoundaries)
  pcl::Indices extremities;       ///< the shape's extremities (geodesic tips)
  bool extremities_known = false; ///< false: every part is taken to hold one beyond its walk
};

/** \brief Move the boundary of every limb to where its cross-section widens into the body.
  *
  * Heavy noise blurs the concave crease where a limb meets the body, so the minima rule stops
  * the limb's growth short of it or lets it run over. The cross-section does not blur:
  * walking from the limb's tip (its point farthest from the body) through the limb and its
  * body, the radius of every geodesic ring (noise.ring_width wide; the mean distance of its
  * points from their centroid) stays at the limb's along a tube and grows where the rings
  * spread over the body. The new boundary is the first of two rings wider than (1 +
  * noise.limb_widening) times the limb's median ring radius, searched from
  * noise.search_start of the limb's length to noise.limb_window spacings beyond its old end.
  * That cut is square to the walk; where a tube meets its body obliquely (an arm on a sloping
  * shoulder) the limb also keeps, up to noise.oblique_rings rings beyond the cut, the points
  * its straight extension holds (distance from the axis of the last rings, averaged over the
  * neighbours, within noise.tube_hold times the tube's). A part that is no tube (a ball on a
  * neck) gets its boundary at the narrowest ring after its widest one, when that ring is
  * narrower than noise.waist_ratio times the widest; if the part is not smaller than its body
  * (a head that grew into the upper torso), only when the rings then grow wider than its
  * widest one within the walk.
  *
  * A limb is a part sharing at least noise.body_share of its boundary arcs with one
  * neighbour, its body. A tube's rings' point counts vary within noise.count_variation (no
  * cone, no ball seen from its pole) and it is, up to where it widens, at least
  * noise.tube_aspect ring radii long (its radius is taken past the tip's cap, over
  * noise.measured_rings rings at least). A move may give at most noise.max_limb_loss of the
  * part to the body, and none that leaves part of the limb beyond the walk while giving the
  * body an extremity (that is another limb fused to this one). Both parts are kept
  * connected.
  * O(sum over limbs of (limb + window area) (log n + k)): two Dijkstra searches per limb.
  * \param[in] points the points of the graph's nodes
  * \param[in] graph the kNN graph (weights: distances)
  * \param[in] spacing the mean point spacing (ring width and window unit)
  * \param[in] parameters the noise group (limb_window > 0, or nothing is done)
  * \param[in,out] labels one label per point, >= 0
  * \param[in,out] context reads the extremities; body_of becomes, per
  *                label, the body of a limb whose cross-section was found to widen into it
  *                (moved or not), -1 for the other labels
  */
LimbBoundaryStats
refineLimbBoundaries (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, double spacing,
                      const SDAUParameters::Noise& parameters, std::vector<int>& labels,
                      LimbContext& context);

} // namespace detail
} // namespace sdau
} // namespace pcl
