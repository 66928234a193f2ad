/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/decomp/csr_graph.h>
#include <pcl/segmentation/sdau/detail/noise_scale.h>
#include <pcl/segmentation/sdau_parameters.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief The noise estimate the steps adapt to. */
struct NoiseEstimate
{
  double level = 0.0;     ///< the median normal variation k_p
  double thickness = 0.0; ///< thickness of the point layer (layerThickness); heavy noise only
  bool heavy = false;     ///< level above noise.heavy_noise_level
  /// noise.adaptive_scale only: the fits' size and their curvature noise for the estimated
  /// sigma (noiseScale; fit_neighbours 0 otherwise)
  NoiseScale scale;
};

/** \brief The noise estimate from the normal variation: its median (noise of sigma gives k_p
  * ~ (sigma / h)^2 at neighbourhood radius h) and, under heavy noise, the layer thickness.
  * \param[in] points the cloud
  * \param[in] neighbours the kNN lists
  * \param[in] variation k_p per point (computeNormalVariation)
  * \param[in] parameters the noise group (heavy_noise_level)
  * \param[in] threads OpenMP threads */
NoiseEstimate
estimateNoise (const pcl::PointCloud<pcl::PointXYZ>& points,
               const std::vector<pcl::Indices>& neighbours, const std::vector<float>& variation,
               const SDAUParameters::Noise& parameters, unsigned int threads);

/** \brief The neighbourhoods of the normals and the cubic fit. */
struct FitNeighbourhoods
{
  std::vector<pcl::Indices> wide; ///< the wider lists under heavy noise; empty: the kNN lists
  double radius = 0.0;            ///< the median radius of the wide lists (0 without them)
  int neighbours = 0;             ///< neighbours per point of the fits

  /** \brief The lists the fits use. */
  const std::vector<pcl::Indices>&
  lists (const std::vector<pcl::Indices>& knn) const { return wide.empty () ? knn : wide; }
};

/** \brief Heavy noise (sigma near the spacing) drowns the shape in k-neighbourhoods: the
  * normals and the cubic fit then use noise.noise_neighbours times as many neighbours, which
  * divides the curvature noise by about the cube of the radius ratio (the graph, the contour
  * and the growth keep the k neighbours). With noise.adaptive_scale the fits instead hold
  * noise.scale.fit_neighbours points, whatever the heavy-noise gate says. O(n k' log n) for k'
  * wide neighbours.
  * \param[in] points the cloud
  * \param[in] neighbours the kNN lists
  * \param[in] noise the noise estimate
  * \param[in] parameters the noise group (noise_neighbours, adaptive_scale)
  * \param[in] threads OpenMP threads */
FitNeighbourhoods
fitNeighbourhoods (const pcl::PointCloud<pcl::PointXYZ>& points,
                   const std::vector<pcl::Indices>& neighbours, const NoiseEstimate& noise,
                   const SDAUParameters::Noise& parameters, unsigned int threads);

/** \brief Thickness of the point layer: the root of the median smallest eigenvalue of the kNN
  * covariances (k_p times the covariance trace), i.e. the spread of the points across the
  * surface they sample, an estimate of the noise sigma (it reads low when sigma exceeds the
  * neighbourhood radius). O(n k).
  * \param[in] points the cloud
  * \param[in] neighbours the kNN lists
  * \param[in] variation k_p per point (computeNormalVariation)
  * \param[in] threads OpenMP threads
  */
double
layerThickness (const pcl::PointCloud<pcl::PointXYZ>& points,
                const std::vector<pcl::Indices>& neighbours, const std::vector<float>& variation,
                unsigned int threads);

/** \brief The noise caps of geodesic tips: the points connected to a tip through points whose
  * field value is within depth of the tip's (at that noise floor the extremity cannot be told
  * from the tip). Each cap is walked on its own, so caps may overlap. O(sum of cap sizes).
  * \return 1 for points in some cap, 0 elsewhere
  */
std::vector<char>
noiseCaps (const pcl::decomp::CsrGraph& graph, const std::vector<double>& field,
           const pcl::Indices& tips, double depth);

/** \brief Heavy noise: a marker whose region came out smaller than min_size points was
  * trapped by noise in the curvature around it (tips are often outliers off the surface). The
  * fits see the surface at their radius, so the marker stands for the points within that graph
  * distance: their growth cost becomes 0 (the growth enters them at no cost).
  * \param[in] graph the kNN graph
  * \param[in] markers the seeds of the growth
  * \param[in] labels the regions grown from them
  * \param[in] min_size smallest region a marker may keep
  * \param[in] radius graph distance the marker stands for (the wide fits' median radius)
  * \param[in,out] cost per-point growth cost
  * \return whether a marker was reseeded (the caller grows again)
  */
bool
reseedTrappedMarkers (const pcl::decomp::CsrGraph& graph, const pcl::Indices& markers,
                      const std::vector<int>& labels, std::size_t min_size, double radius,
                      std::vector<float>& cost);

} // namespace detail
} // namespace sdau
} // namespace pcl
