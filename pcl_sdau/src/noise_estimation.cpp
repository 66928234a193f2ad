/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/noise_estimation.h>

#include <pcl/segmentation/sdau/detail/local_surface_fit.h>
#include <pcl/segmentation/sdau/impl/thread_count.h>

#include <pcl/common/common.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>

namespace pcl
{
namespace sdau
{
namespace detail
{

namespace
{
double
quantile (std::vector<double> values, double q)
{
  if (values.empty ())
    return 0.0;
  const auto at = static_cast<std::size_t> (q * static_cast<double> (values.size () - 1));
  std::nth_element (values.begin (), values.begin () + at, values.end ());
  return values[at];
}

// Quantile of the standard normal distribution (Acklam's rational approximation, relative
// error below 1.2e-9), for q in (0, 1).
double
normalQuantile (double q)
{
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  if (q < 0.02425)
  {
    const double t = std::sqrt (-2.0 * std::log (q));
    return (((((c[0] * t + c[1]) * t + c[2]) * t + c[3]) * t + c[4]) * t + c[5]) /
           ((((d[0] * t + d[1]) * t + d[2]) * t + d[3]) * t + 1.0);
  }
  if (q > 1.0 - 0.02425)
    return -normalQuantile (1.0 - q);
  const double t = q - 0.5, r = t * t;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * t /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

double
median (std::vector<double> values)
{
  return quantile (std::move (values), 0.5);
}
} // namespace

SurfaceNoise
estimateSurfaceNoise (const pcl::PointCloud<pcl::PointXYZ>& points, double reach, double lower_quantile,
               std::size_t max_samples, unsigned int threads)
{
  SurfaceNoise e;
  const std::size_t n = points.size ();
  if (n < 25 || !(reach > 1.0) || !(lower_quantile > 0.0 && lower_quantile <= 0.5) ||
      max_samples == 0)
    return e;
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D (points, lo, hi);
  e.diagonal = (hi - lo).head<3> ().cast<double> ().norm ();
  const std::size_t m = std::min (n, max_samples);
  std::vector<pcl::index_t> sample (m);
  for (std::size_t j = 0; j < m; ++j)
    sample[j] = static_cast<pcl::index_t> (j * n / m);

  pcl::PointCloud<pcl::PointXYZ>::Ptr shared (new pcl::PointCloud<pcl::PointXYZ> (points));
  pcl::search::KdTree<pcl::PointXYZ> tree (false);
  tree.setInputCloud (shared);
  threads = threadCount (threads);
  const int max_k = static_cast<int> (std::min<std::size_t> (512, n - 1));
  int k = std::min (24, max_k);
  std::vector<double> rms (m), radius2 (m);
  for (int round = 0; round < 5; ++round)
  {
#pragma omp parallel num_threads (threads)
    {
      pcl::Indices nb;
      std::vector<float> d2;
#pragma omp for schedule (static)
      for (std::ptrdiff_t j = 0; j < static_cast<std::ptrdiff_t> (m); ++j)
      {
        tree.nearestKSearch ((*shared)[sample[j]], k + 1, nb, d2);
        const detail::LocalQuadric q = detail::fitLocalQuadric (points, nb, {});
        rms[j] = q.valid ? q.rms : std::numeric_limits<double>::quiet_NaN ();
        radius2[j] = d2.empty () ? 0.0 : d2.back ();
      }
    }
    std::vector<double> finite;
    for (const double r : rms)
      if (std::isfinite (r))
        finite.push_back (r);
    // The lower quartile of the fits: neighbourhoods across creases or holding both sides of
    // a thin part read high, and they can be most of a thin shape's. For pure noise the RMS
    // of m points about 6 fitted coefficients is sigma sqrt (chi^2_nu / nu), nu = m - 6,
    // whose lower quartile is (Wilson-Hilferty) sqrt ((1 - 2 / (9 nu) - 0.674 sqrt (2 / (9 nu)))^3).
    const double nu = static_cast<double> (k + 1 - 6);
    const double z = normalQuantile (lower_quantile);
    const double expected = std::sqrt (std::pow (
        std::max (0.05, 1.0 - 2.0 / (9.0 * nu) + z * std::sqrt (2.0 / (9.0 * nu))), 3.0));
    const double residual = quantile (finite, lower_quantile) / expected;
    e.neighbours = k;
    e.radius = std::sqrt (median (radius2));
    // A neighbourhood of radius R cuts the noise layer: fitted to a noisy plane, the residual
    // reads sigma (1 - 1.6 (sigma / R)^2) (simulated, R from 3 to 6 sigma: 0.82 at 3, 0.90
    // at 4, 0.94 at 5). Solved for sigma by fixed-point steps.
    e.sigma = residual;
    for (int step = 0; step < 20 && e.radius > 0.0; ++step)
    {
      const double shrink = 1.0 - 1.6 * (e.sigma / e.radius) * (e.sigma / e.radius);
      e.sigma = residual / std::max (0.5, shrink);
    }
    const double want = reach * e.sigma;
    if (round == 4 || !(e.radius > 0.0) || e.radius >= want || k >= max_k)
      break;
    k = std::min (max_k, static_cast<int> (std::ceil (k * (want / e.radius) * (want / e.radius))));
  }
  // Density at the final scale, from each sample's k-th neighbour distance.
  std::vector<double> density;
  for (std::size_t j = 0; j < m; ++j)
  {
    const double area = M_PI * (radius2[j] - 2.0 * e.sigma * e.sigma);
    if (area > 0.0)
      density.push_back (static_cast<double> (k) / area);
  }
  const double rho = median (density);
  e.spacing = rho > 0.0 ? 0.5 / std::sqrt (rho) : 0.0;
  return e;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
