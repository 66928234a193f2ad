/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/local_surface_fit.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace pcl
{
namespace sdau
{
namespace detail
{

Eigen::Vector3d
LocalQuadric::project (const Eigen::Vector3d& p) const
{
  const Eigen::Vector3d d = p - origin;
  const double a = d.dot (u), b = d.dot (v);
  const auto& c = coefficients;
  const double h = c[0] + c[1] * a + c[2] * b + c[3] * a * a + c[4] * a * b + c[5] * b * b;
  return origin + a * u + b * v + h * normal;
}

LocalQuadric
fitLocalQuadric (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::Indices& neighbours,
                 const std::vector<double>& weights)
{
  LocalQuadric q;
  const std::size_t m = neighbours.size ();
  if (m < 10 || (!weights.empty () && weights.size () != m))
    return q;
  auto weight = [&] (std::size_t j) { return weights.empty () ? 1.0 : weights[j]; };
  double total = 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero ();
  for (std::size_t j = 0; j < m; ++j)
  {
    centre += weight (j) * points[neighbours[j]].getVector3fMap ().cast<double> ();
    total += weight (j);
  }
  if (!(total > 0.0))
    return q;
  centre /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero ();
  for (std::size_t j = 0; j < m; ++j)
  {
    const Eigen::Vector3d d = points[neighbours[j]].getVector3fMap ().cast<double> () - centre;
    covariance += weight (j) * d * d.transpose ();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> frame (covariance);
  if (frame.info () != Eigen::Success)
    return q;
  q.origin = centre;
  q.normal = frame.eigenvectors ().col (0);
  q.u = frame.eigenvectors ().col (2);
  q.v = q.normal.cross (q.u);
  // Normal equations of the weighted fit, in units of the neighbourhood's spread so that
  // the system is well scaled.
  const double scale = std::sqrt (std::max (frame.eigenvalues ()[2], 1e-300));
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero ();
  Eigen::Matrix<double, 6, 1> atb = Eigen::Matrix<double, 6, 1>::Zero ();
  for (std::size_t j = 0; j < m; ++j)
  {
    const Eigen::Vector3d d = points[neighbours[j]].getVector3fMap ().cast<double> () - centre;
    const double a = d.dot (q.u) / scale, b = d.dot (q.v) / scale, h = d.dot (q.normal);
    Eigen::Matrix<double, 6, 1> row;
    row << 1.0, a, b, a * a, a * b, b * b;
    ata += weight (j) * row * row.transpose ();
    atb += weight (j) * h * row;
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver (ata);
  if (solver.info () != Eigen::Success || !(solver.rcond () > 1e-12))
    return q;
  Eigen::Matrix<double, 6, 1> c = solver.solve (atb);
  double sum = 0.0;
  for (std::size_t j = 0; j < m; ++j)
  {
    const Eigen::Vector3d d = points[neighbours[j]].getVector3fMap ().cast<double> () - centre;
    const double a = d.dot (q.u) / scale, b = d.dot (q.v) / scale, h = d.dot (q.normal);
    const double r = h - (c[0] + c[1] * a + c[2] * b + c[3] * a * a + c[4] * a * b + c[5] * b * b);
    sum += weight (j) * r * r;
  }
  q.rms = std::sqrt (sum / total * static_cast<double> (m) / static_cast<double> (m - 6));
  // Back to unscaled tangent coordinates.
  c[1] /= scale;
  c[2] /= scale;
  c[3] /= scale * scale;
  c[4] /= scale * scale;
  c[5] /= scale * scale;
  q.coefficients = c;
  q.valid = c.allFinite ();
  return q;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
