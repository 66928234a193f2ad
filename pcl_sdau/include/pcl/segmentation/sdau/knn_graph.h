/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

namespace pcl
{
namespace sdau
{

/** \brief The largest neighbour count a kNN graph is built with: a neighbourhood that is
  * still local, and a graph of at most about 30 bytes x n x 256 (k = 9999 on 10k points ran
  * out of time at 3.6 GB). A given k above it, or above the n - 1 neighbours a cloud of n
  * points has, is clamped with a warning (SDAUSegmentation, SDAUSkeletonExtraction). */
constexpr int kMaxNeighbours = 256;

} // namespace sdau
} // namespace pcl
