/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl
{
namespace sdau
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
  * With neighbour_vote, every node reached takes the sign of the majority of its already
  * oriented neighbours' mirrored normals: on the generated samples with 0.1 % noise, 0 to 3
  * normals point the wrong way (against the mesh's) instead of 2 to 629 (the table lost a
  * leg's upper half to its top). The segmentation turns it off under heavy noise, where the
  * neighbours vote as noisily as the normals (the 1 % table had 5 parts on 4 of 8 clouds
  * instead of 8); the skeleton keeps it off (its contraction then pushed the 40k-point
  * humanoid's neck branch out of the shape). Neither rule keeps a whole limb from flipping:
  * over 12 neighbours (no distance bound) with 0.1 % noise each flipped a limb of the
  * humanoid (about 800 points) on 1 or 2 of 4 clouds, not the same ones.
  * \param[in] points the point positions
  * \param[in] graph neighbourhood graph over the points (e.g. buildKnnGraph)
  * \param[in,out] normals one normal per point
  * \param[in] threads threads for the arc weights (0 = automatic); same result
  * \param[in] neighbour_vote a node the tree reaches takes the sign most of its oriented
  *            neighbours give it (a tie keeps its own), not its parent's alone
  */
void
orientNormalsOutward (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, pcl::PointCloud<pcl::Normal>& normals,
                      unsigned int threads = 1, bool neighbour_vote = false);

} // namespace sdau
} // namespace pcl
