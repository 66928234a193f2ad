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

/** \brief Label-driven simplification (SDAU section 5, step 5): along each path the change of
  * part label gives a joint; the simplified skeleton joins the critical points, the joints
  * and O.
  *
  * Labels flicker where a path runs along a part boundary, so a change counts only when the
  * new label holds for at least min_run consecutive nodes towards the markers; shorter runs
  * and unlabelled nodes (label < 0) take the label of the node before them (from O
  * outwards). A joint lies at the midpoint of the two nodes whose cleaned labels differ;
  * its labels are (marker side, O side). Branch nodes inside one part are dropped: in the
  * result every node is O, a marker or a joint, and each branch is a chain
  * marker, joints..., O. O(size).
  * \param[in] skeleton a tree from any earlier stage (smoothed positions are expected)
  * \param[in] min_run the shortest run of a label that makes a joint (>= 1)
  * \param[out] cleaned_labels the cleaned label per input node (may be nullptr)
  * \return the simplified tree (empty for an empty input)
  */
Skeleton
simplifySkeleton (const Skeleton& skeleton, int min_run, std::vector<int>* cleaned_labels = nullptr);

} // namespace detail
} // namespace sdau
} // namespace pcl
