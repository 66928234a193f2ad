/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/segmentation/sdau/skeleton.h>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief Smoothing (SDAU section 5, step 4): from O outwards, where the angle between the
  * two segments meeting at a node exceeds max_angle, the node is replaced by the mean of its
  * two neighbours.
  *
  * Only nodes with one parent and one child are moved; the root, the markers (leaves) and
  * branch nodes keep their positions, so the branches stay attached. A pass visits the nodes
  * in order from O outwards and uses the positions already updated in the pass
  * (Gauss-Seidel), which damps a zig-zag in one pass instead of flipping it; passes repeat
  * until no node moves or max_passes is reached. O(size * passes).
  * \param[in] max_angle the angle epsilon in radians, in [0, pi]
  * \param[in] max_passes passes at most (>= 1)
  * \param[in,out] skeleton the tree to smooth in place
  * \return the number of passes that moved a node
  */
int
smoothSkeleton (double max_angle, int max_passes, Skeleton& skeleton);

/** \brief The largest turning angle (radians) at any node with one parent and one child. */
double
maxTurningAngle (const Skeleton& skeleton);

} // namespace detail
} // namespace sdau
} // namespace pcl
