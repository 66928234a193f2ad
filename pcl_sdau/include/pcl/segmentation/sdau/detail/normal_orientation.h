/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau_parameters.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Orient normals consistently and outward (SDAU step 2; convexity depends on the sign).
  *
  * Per connected component of the graph, the orientation is propagated along a minimum
  * spanning tree (Hoppe et al., SIGGRAPH 1992) with one change: n_u is compared with n_v after
  * mirroring it in the plane that bisects the arc (n_u - 2 (n_u . d) d, d the unit arc
  * direction), which is the normal a circle through u and v tangent at u has at v. Arc weight
  * 1 - |mirrored n_u . n_v|, flip when negative. Unlike n_u . n_v this also decides sharp
  * creases, facing sheets across a gap and the two sides of a thin plate correctly. The
  * component is then flipped as a whole when most of its normals point towards its
  * centroid. Non-finite normals are replaced by the direction from the component centroid.
  * O(m log n).
  *
  * \param[in] points the point positions
  * \param[in] graph neighbourhood graph over the points (e.g. buildKnnGraph)
  * \param[in,out] normals one normal per point
  * \param[in] threads threads for the arc weights (0 = automatic); same result
  */
void
orientNormalsOutward (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, pcl::PointCloud<pcl::Normal>& normals,
                      unsigned int threads = 1);

/** \brief orientNormalsOutward with two more steps that make it robust to a wrong arc, which
  * flips everything the tree reaches through it (a leg of a table below a corner of the top,
  * a head at its neck).
  *
  * (1) A node takes the sign most of its oriented neighbours give it (the parent's on a tie).
  * (2) The points are grouped in patches (joined through confident arcs that agree, |cos| >=
  * repair.patch_cosine, at most repair.patch_hops arcs from the patch's first point); two
  * patches agree or not by the sum of the mirrored cosines over the arcs between them, and a
  * patch holding vertices of the cloud's convex hull (convexHullVertices3D) is outward by their
  * majority (there the outward normal points away from the centroid; vertices whose normal
  * is within repair.hull_cosine of the hull's tangent do not vote). The patches' signs follow
  * a maximum spanning forest of that evidence (Kruskal, hull anchors first), and only
  * components without hull vertices take the centroid vote. O(m log m) more, and the hull.
  *
  * Under heavy noise most arcs rise by noise as much as they run, and the mirrored normal is
  * noise too: an arc that rises by less than noise_rise compares n_u itself (the plain rule
  * of Hoppe et al.). docs/BENCHMARKS.md has the figures. The skeleton keeps the tree alone.
  * \param[in] points the point positions
  * \param[in] graph neighbourhood graph over the points
  * \param[in,out] normals one normal per point
  * \param[in] repair the patch and hull thresholds (SDAUParameters::Normals)
  * \param[in] noise_rise an arc that rises along n_u by less than this length compares n_u
  *            itself with n_v (noise.rise_threshold times the noise layer's thickness; 0:
  *            clean)
  * \param[in] threads threads for the arc weights (0 = automatic); same result
  */
void
orientNormalsOutward (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, pcl::PointCloud<pcl::Normal>& normals,
                      const SDAUParameters::Normals& repair, double noise_rise,
                      unsigned int threads = 1);

} // namespace detail
} // namespace sdau
} // namespace pcl
