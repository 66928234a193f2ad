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
  * component is then flipped as a whole when most of its normals point towards its centroid. Non-finite normals are
  * replaced by the direction from the component centroid. O(m log n).
  * \param[in] points the point positions
  * \param[in] graph neighbourhood graph over the points (e.g. buildKnnGraph)
  * \param[in,out] normals one normal per point
  * \param[in] threads threads for the arc weights (0 = automatic); same result
  */
void
orientNormalsOutward (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, pcl::PointCloud<pcl::Normal>& normals,
                      unsigned int threads = 1);

} // namespace sdau
} // namespace pcl
