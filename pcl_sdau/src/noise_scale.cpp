/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/noise_scale.h>

#include <algorithm>
#include <cmath>

namespace pcl
{
namespace sdau
{
namespace detail
{

NoiseScale
noiseScale (const SurfaceNoise& noise, int neighbours, double threshold, double gain,
            double growth_limit, std::size_t points)
{
  NoiseScale scale;
  scale.fit_neighbours = neighbours;
  scale.spacing = noise.spacing;
  if (!(noise.spacing > 0.0) || !(noise.sigma > 0.0) || neighbours < 1 || !(threshold > 0.0))
    return scale;
  const double ratio = noise.sigma / noise.spacing;
  auto floorAt = [&] (double m) { return gain * ratio * std::pow (17.0 / m, 1.5); };
  // floorAt (m) = threshold at m = 17 (gain ratio / threshold)^(2/3).
  const double wanted = 17.0 * std::pow (gain * ratio / threshold, 2.0 / 3.0);
  const double most = std::min (static_cast<double> (points), growth_limit * neighbours);
  const double m = std::clamp (std::ceil (wanted), static_cast<double> (neighbours),
                               std::max (static_cast<double> (neighbours), most));
  scale.fit_neighbours = static_cast<int> (m);
  scale.curvature_floor = floorAt (m);
  return scale;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
