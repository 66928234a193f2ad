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
  * With repair, two more steps make it robust to a wrong arc, which flips everything the
  * tree reaches through it (a leg of the 0.1 % table with the corner of the top above it,
  * the head of a humanoid at its neck). (1) A node takes the sign most of its oriented
  * neighbours give it (the parent's on a tie). (2) The points are grouped in patches
  * (joined through confident arcs that agree, |cos| >= 0.9, at most 3 arcs from the patch's
  * first point); two patches agree or not by the sum of the mirrored cosines over the arcs
  * between them, and a patch holding vertices of the cloud's convex hull (pcl::ConvexHull)
  * is outward by their majority (there the outward normal points away from the centroid).
  * The patches' signs follow a maximum spanning forest of that evidence (Kruskal, hull
  * anchors first), and only components without hull vertices take the centroid vote.
  * Normals against the mesh's on the generated samples: 0 to 3 per sample with 0.1 % noise
  * (2 to 629 with the tree alone); on hand-built humanoids with 0.1 % noise the head is no
  * longer flipped (about 800 normals, 3 of 6 clouds). O(m log m) more, and the hull.
  * Under heavy noise most arcs rise by noise as much as they run, and the mirrored normal is
  * noise: with noise_thickness given, an arc that rises by less than 4 thicknesses compares
  * n_u itself (the plain rule of Hoppe et al.). With 0.5 % and 1 % noise the mirrored rule
  * left about half the normals of the test shapes inward (1 500 to 4 500 of 8 000, with or
  * without repair); with the threshold and repair the star has 0 to 42 left, the humanoid 25
  * to 924 (most clouds under 100), the table 800 to 1 100 at 0.5 % and about 3 400 at 1 %
  * (its top is a plate 4 noise sigmas thick: its sides' layers overlap). The skeleton keeps
  * the tree alone (its contraction was tuned on it and lost the cup's handle loop with the
  * repair).
  * \param[in] points the point positions
  * \param[in] graph neighbourhood graph over the points (e.g. buildKnnGraph)
  * \param[in,out] normals one normal per point
  * \param[in] threads threads for the arc weights (0 = automatic); same result
  * \param[in] repair take the neighbours' vote and repair flipped patches (see above)
  * \param[in] noise_thickness the noise layer's thickness (layerThickness; 0: clean). An arc
  *            that rises along n_u by less than 4 thicknesses compares n_u itself with n_v
  */
void
orientNormalsOutward (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, pcl::PointCloud<pcl::Normal>& normals,
                      unsigned int threads = 1, bool repair = false,
                      double noise_thickness = 0.0);

} // namespace sdau
} // namespace pcl
