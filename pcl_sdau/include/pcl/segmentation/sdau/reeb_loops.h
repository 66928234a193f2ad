/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/types.h>

#include <vector>

namespace pcl
{
namespace sdau
{

/** \brief One loop of the shape (a handle): the points of the level-set pieces it runs
  * through. */
struct ReebLoop
{
  /** Graph nodes on the loop, increasing. */
  pcl::Indices points;
  /** Lowest and highest bin of the field the loop spans. */
  int first_bin = 0, last_bin = 0;
  /** A node where the loop closes (one end of the arc that closes the cycle). */
  pcl::index_t closing_point = -1;
};

} // namespace sdau
} // namespace pcl
