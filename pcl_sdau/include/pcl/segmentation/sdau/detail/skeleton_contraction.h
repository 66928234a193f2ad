/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/segmentation/sdau/skeleton.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief The k nearest cloud points of a query position: fills indices and squared
  * distances (e.g. a pcl::KdTreeFLANN behind a lambda, which keeps this header light). */
using NeighbourQuery = std::function<void (const Eigen::Vector3f& query, int k,
                                           pcl::Indices& indices, std::vector<float>& sqr_distances)>;

/** \brief Parameters of contractSkeleton (lengths in the cloud's unit). */
struct ContractionParameters
{
  /** Step e of the iteration, the finest step (> 0). */
  double step = 0.0;
  /** Initial push along the reverse normal (>= 0). */
  double push = 0.0;
  /** Neighbours q in the force W_F (>= 3). */
  int neighbours = 24;
  /** Iterations per node at most (>= 1). */
  int max_iterations = 100;
};

/** \brief The repulsive force W_F(x) = sum over the k nearest q of |x - q|^-2 (x - q).
  *
  * Each surface point pushes x away from itself with strength 1 / |x - q|; on the medial
  * axis the pushes from opposite sides cancel, so |W_F| is smallest there. A point at x
  * itself gives no direction and is skipped (x on the surface). The sign pushes x away from
  * the surface, into the shape (docs/SKELETON.md).
  */
Eigen::Vector3d
repulsiveForce (const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::Vector3f& x,
                const pcl::Indices& neighbours);

/** \brief Contraction by repulsive force (SDAU section 5, step 3).
  *
  * Every node that came from a cloud point is first pushed inward by parameters.push along
  * its reverse normal (outward normals expected; a node whose normal is not finite is not
  * pushed), then moved by p <- p + e * normalize(W_F(p)). The paper stops when |W_F| grows;
  * but just below a sampled surface |W_F| first grows with the depth h (the normal parts of
  * the pushes scale like h / (h^2 + r^2)) and is noisy on a random sample, so here the
  * iteration stops when |W_F| grows after it has fallen below half its peak (near the
  * balance), or when W_F turns around (the medial axis was crossed), or after
  * max_iterations; the last position before the stop is kept. A step that would leave the
  * shape (beyond the tangent plane of the nearest point, by its outward normal) counts as
  * a crossing too: outside, |W_F| only falls and nothing else would stop the walk. The step e is the finest
  * one: a step starts at half the distance to the nearest point (at least e, which cannot
  * leave the shape) and is halved down to e when it passes the balance, so thick parts do
  * not need R / e iterations. Nodes are independent,
  * so the result does not depend on their order. O(nodes * iterations * query).
  * \param[in] points the cloud (positions of the force sources)
  * \param[in] normals outward unit normals, one per point (may be empty: no push)
  * \param[in] query k-nearest-neighbour search over points
  * \param[in] parameters step, push, k, iteration bound
  * \param[in,out] skeleton positions are replaced by the contracted ones
  * \return false (after PCL_ERROR, skeleton unchanged) when the parameters are invalid
  */
bool
contractSkeleton (const pcl::PointCloud<pcl::PointXYZ>& points,
                  const pcl::PointCloud<pcl::Normal>& normals, const NeighbourQuery& query,
                  const ContractionParameters& parameters, Skeleton& skeleton);

} // namespace detail
} // namespace sdau
} // namespace pcl
