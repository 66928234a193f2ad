/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <pcl/features/cubic_curvature_estimation.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>

template <typename PointInT, typename PointNT, typename PointOutT>
bool
pcl::CubicCurvatureEstimation<PointInT, PointNT, PointOutT>::computePointCurvatures (
    const Eigen::Vector3f& point, const Eigen::Vector3f& normal, const PointCloudIn& surface,
    const PointCloudN& normals, const pcl::Indices& neighbours, float& k1, float& k2,
    Eigen::Vector3f& direction) const
{
  constexpr float nan = std::numeric_limits<float>::quiet_NaN ();
  k1 = k2 = nan;
  direction.setConstant (nan);
  if (!normal.allFinite () || normal.squaredNorm () < 1e-12f)
    return false;
  const Eigen::Vector3f n = normal.normalized ();
  // Any tangent basis works: the Weingarten matrix is rotated, its eigenvalues are not.
  Eigen::Vector3f e1 = n.unitOrthogonal ();
  Eigen::Vector3f e2 = n.cross (e1);

  // The scale h keeps the normal equations well conditioned for any unit of length.
  double h2 = 0.0;
  int count = 0;
  for (const auto q : neighbours)
  {
    const Eigen::Vector3f d = surface[q].getVector3fMap () - point;
    const float s = d.squaredNorm ();
    if (std::isfinite (s) && s > 0.0f)
    {
      h2 += s;
      ++count;
    }
  }
  if (count < 4)
    return false;
  const double h = std::sqrt (h2 / count);

  using Row = Eigen::Matrix<double, 7, 1>;
  Eigen::Matrix<double, 7, 7> ata = Eigen::Matrix<double, 7, 7>::Zero ();
  Row atb = Row::Zero ();
  // Only the lower triangle is accumulated: the LDLT below reads no other.
  auto addRow = [&] (const Row& a, double b) {
    for (int c = 0; c < 7; ++c)
      for (int r = c; r < 7; ++r)
        ata (r, c) += a (r) * a (c);
    atb += a * b;
  };
  for (const auto q : neighbours)
  {
    const Eigen::Vector3f d = surface[q].getVector3fMap () - point;
    const float s = d.squaredNorm ();
    if (!std::isfinite (s) || s <= 0.0f)
      continue;
    const double u = e1.dot (d) / h, v = e2.dot (d) / h, w = n.dot (d) / h;
    Row a;
    a << 0.5 * u * u, u * v, 0.5 * v * v, u * u * u, u * u * v, u * v * v, v * v * v;
    addRow (a, w);
    if (!use_neighbour_normals_ || q >= static_cast<pcl::index_t> (normals.size ()))
      continue;
    Eigen::Vector3f nq = normals[q].getNormalVector3fMap ();
    if (!nq.allFinite ())
      continue;
    if (n.dot (nq) < 0.0f) // neighbour normals may be unoriented; the query normal fixes the sign
      nq = -nq;
    const double nw = n.dot (nq), nu = e1.dot (nq), nv = e2.dot (nq);
    if (nw < 0.3) // more than ~70 degrees off: the height-field model breaks down
      continue;
    // Slopes of the height function: dw/du = -nu / nw, dw/dv = -nv / nw.
    Row gu, gv;
    gu << u, v, 0.0, 3.0 * u * u, 2.0 * u * v, v * v, 0.0;
    gv << 0.0, u, v, 0.0, u * u, 2.0 * u * v, 3.0 * v * v;
    addRow (gu, -nu / nw);
    addRow (gv, -nv / nw);
  }
  // A small ridge term keeps under-sampled directions from producing huge cubic terms.
  for (int i = 0; i < 7; ++i)
    ata (i, i) += 1e-9 * (1.0 + ata.trace ());
  const Eigen::LDLT<Eigen::Matrix<double, 7, 7>> ldlt (ata);
  if (ldlt.info () != Eigen::Success)
    return false;
  const Row x = ldlt.solve (atb);
  if (!x.allFinite ())
    return false;

  // Second derivatives of w in the unscaled frame are x / h; curvature is their negative
  // so that a surface bending away from its normal is positive.
  Eigen::Matrix2d weingarten;
  weingarten << -x (0) / h, -x (1) / h, -x (1) / h, -x (2) / h;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig (weingarten);
  k1 = static_cast<float> (eig.eigenvalues () (1));
  k2 = static_cast<float> (eig.eigenvalues () (0));
  const Eigen::Vector2d t = eig.eigenvectors ().col (1);
  direction = (static_cast<float> (t (0)) * e1 + static_cast<float> (t (1)) * e2).normalized ();
  return true;
}

template <typename PointInT, typename PointNT, typename PointOutT>
void
pcl::CubicCurvatureEstimation<PointInT, PointNT, PointOutT>::computeFeature (
    PointCloudOut& output)
{
  pcl::Indices nn_indices (k_);
  std::vector<float> nn_dists (k_);
  output.is_dense = true;
  const bool same_surface = surface_ == input_;
  for (std::size_t idx = 0; idx < indices_->size (); ++idx)
  {
    PointOutT& out = output[idx];
    const PointInT& p = (*input_)[(*indices_)[idx]];
    float k1, k2;
    Eigen::Vector3f dir;
    bool ok = false;
    if (this->searchForNeighbors ((*indices_)[idx], search_parameter_, nn_indices, nn_dists) != 0)
    {
      pcl::index_t centre = (*indices_)[idx];
      if (!same_surface)
      {
        // The query normal is that of the nearest surface point.
        std::size_t best = 0;
        for (std::size_t j = 1; j < nn_dists.size (); ++j)
          if (nn_dists[j] < nn_dists[best])
            best = j;
        centre = nn_indices[best];
      }
      ok = computePointCurvatures (p.getVector3fMap (),
                                   (*normals_)[centre].getNormalVector3fMap (), *surface_,
                                   *normals_, nn_indices, k1, k2, dir);
    }
    if (!ok)
    {
      output.is_dense = false;
      k1 = k2 = std::numeric_limits<float>::quiet_NaN ();
      dir.setConstant (std::numeric_limits<float>::quiet_NaN ());
    }
    out.principal_curvature_x = dir.x ();
    out.principal_curvature_y = dir.y ();
    out.principal_curvature_z = dir.z ();
    out.pc1 = k1;
    out.pc2 = k2;
  }
}

#define PCL_INSTANTIATE_CubicCurvatureEstimation(T, NT, OutT)                                   \
  template class PCL_EXPORTS pcl::CubicCurvatureEstimation<T, NT, OutT>;
