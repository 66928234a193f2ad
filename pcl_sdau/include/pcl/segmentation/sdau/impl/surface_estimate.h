/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Internal: used by the SDAU class templates, no stability promise (namespace pcl::sdau::detail).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief What SDAU steps 2 to 4 estimate, one entry per point. */
struct SurfaceEstimate
{
  pcl::PointCloud<pcl::Normal> normals;                 ///< oriented unit normals
  pcl::PointCloud<pcl::PrincipalCurvatures> curvatures; ///< principal curvatures (cubic fit)
  std::vector<float> variation;                         ///< normal variation k_p
  std::vector<float> variation_variance;                ///< V_kp
};

} // namespace detail
} // namespace sdau
} // namespace pcl
