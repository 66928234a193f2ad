/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
// Internal: used by the SDAU class templates, no stability promise (namespace pcl::sdau::detail).
#pragma once

#include <pcl/segmentation/sdau/impl/spatial_order.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/type_traits.h>

#include <vector>

namespace pcl
{
namespace sdau
{
namespace detail
{

/** \brief How the processed points of a PCLBase input are laid out as the dense work points
  * the steps run on. */
struct WorkPoints
{
  pcl::Indices input;                 ///< input index of each work point
  std::vector<pcl::index_t> position; ///< position in the processed indices of each work point
  std::vector<int> to_work;           ///< per input point: its work point, -1 when not processed
};

/** \brief Every work point, kept aside while a sample of them is segmented
  * (SDAUParameters::Resolution): sample point s is work point s x stride. */
struct SampledWork
{
  WorkPoints all;                              ///< every work point
  pcl::PointCloud<pcl::PointXYZ> all_points;   ///< their positions
  std::size_t stride = 1;
};

/** \brief Whether the indices lie in the cloud and their points are finite; PCL_ERROR
  * (prefixed with where) and false otherwise. */
template <typename PointT>
bool
checkIndices (const pcl::PointCloud<PointT>& cloud, const pcl::Indices& indices, const char* where)
{
  for (const auto i : indices)
    if (i < 0 || static_cast<std::size_t> (i) >= cloud.size ())
    {
      PCL_ERROR ("%s index %d is outside the cloud of %zu points\n", where, static_cast<int> (i),
                 cloud.size ());
      return false;
    }
    else if (!pcl::isXYZFinite (cloud[i]))
    {
      PCL_ERROR ("%s point %d is not finite; remove NaN points first "
                 "(pcl::removeNaNFromPointCloud)\n",
                 where, static_cast<int> (i));
      return false;
    }
  return true;
}

/** \brief The processed points as work points: in Morton order (spatialOrder) when morton is
  * true, so that the steps walk memory in step with space, else in the order of the indices.
  * \param[in] cloud the input cloud
  * \param[in] indices the processed points (checkIndices); an index given twice is an error
  * \param[in] morton the order of the work points
  * \param[in] where prefix of the error message
  * \param[out] work the layout
  * \param[out] points the work points' positions
  * \return false (after PCL_ERROR) for an index given twice or points spanning more than
  * kMaxCoordinateExtent */
/** \brief The largest extent of a cloud along an axis, in its units: squared distances and
  * the cubic fits' products are computed in float (largest about 3.4e38), so a larger span
  * overflows to inf and NaN. Clouds of real scenes are many orders of magnitude smaller. */
constexpr double kMaxCoordinateExtent = 1e15;

template <typename PointT>
bool
makeWorkPoints (const pcl::PointCloud<PointT>& cloud, const pcl::Indices& indices, bool morton,
                const char* where, WorkPoints& work, pcl::PointCloud<pcl::PointXYZ>& points)
{
  const std::size_t n = indices.size ();
  if (n > 0)
  {
    Eigen::Array3d lo = cloud[indices[0]].getVector3fMap ().template cast<double> ().array (), hi = lo;
    for (const auto i : indices)
    {
      lo = lo.min (cloud[i].getVector3fMap ().template cast<double> ().array ());
      hi = hi.max (cloud[i].getVector3fMap ().template cast<double> ().array ());
    }
    const double extent = (hi - lo).maxCoeff ();
    if (!(extent <= kMaxCoordinateExtent))
    {
      PCL_ERROR ("%s the points span %g units; at most %g can be processed (distances and fits "
                 "are computed in float): translate or scale the cloud\n", where, extent,
                 kMaxCoordinateExtent);
      return false;
    }
  }
  work.to_work.assign (cloud.size (), -1);
  for (const auto i : indices)
  {
    if (work.to_work[i] >= 0)
    {
      PCL_ERROR ("%s index %d appears twice in the indices\n", where, static_cast<int> (i));
      return false;
    }
    work.to_work[i] = 0;
  }
  if (morton)
    work.position = spatialOrder (cloud, &indices);
  else
  {
    work.position.resize (n);
    for (std::size_t w = 0; w < n; ++w)
      work.position[w] = static_cast<pcl::index_t> (w);
  }
  work.input.resize (n);
  points.resize (n);
  for (std::size_t w = 0; w < n; ++w)
  {
    work.input[w] = indices[work.position[w]];
    const PointT& p = cloud[work.input[w]];
    points[w].x = p.x;
    points[w].y = p.y;
    points[w].z = p.z;
    work.to_work[work.input[w]] = static_cast<int> (w);
  }
  return true;
}

/** \brief Input indices (markers) as work points; PCL_ERROR and false for one that is not a
  * processed point. */
inline bool
toWork (const WorkPoints& work, const pcl::Indices& input, const char* where, pcl::Indices& out)
{
  out.clear ();
  for (const auto m : input)
  {
    if (m < 0 || static_cast<std::size_t> (m) >= work.to_work.size () || work.to_work[m] < 0)
    {
      PCL_ERROR ("%s marker %d is not a processed point\n", where, static_cast<int> (m));
      return false;
    }
    out.push_back (work.to_work[m]);
  }
  return true;
}

/** \brief The entries of the work points from one entry per input point. */
template <typename T>
void
gatherWork (const WorkPoints& work, const pcl::PointCloud<T>& per_input, pcl::PointCloud<T>& out)
{
  out.resize (work.input.size ());
  for (std::size_t w = 0; w < work.input.size (); ++w)
    out[w] = per_input[work.input[w]];
}

/** \brief The points' own normals at the work points, for a point type with normal_x/y/z
  * (PointNormal, PointXYZRGBNormal, PointSurfel, ...).
  * \return true with out filled when every one is finite and non-zero; false with out empty
  *         otherwise, or for a type without normals */
template <typename PointT>
bool
gatherPointNormals (const WorkPoints& work, const pcl::PointCloud<PointT>& cloud, pcl::PointCloud<pcl::Normal>& out)
{
  out.clear ();
  if constexpr (pcl::traits::has_normal_v<PointT>)
  {
    for (const auto i : work.input)
    {
      const PointT& p = cloud[i];
      if (!pcl::isNormalFinite (p) ||
          !(p.normal_x * p.normal_x + p.normal_y * p.normal_y + p.normal_z * p.normal_z > 0.0f))
        return false;
    }
    out.resize (work.input.size ());
    for (std::size_t w = 0; w < work.input.size (); ++w)
    {
      const PointT& p = cloud[work.input[w]];
      out[w].normal_x = p.normal_x;
      out[w].normal_y = p.normal_y;
      out[w].normal_z = p.normal_z;
      out[w].curvature = 0.0f;
    }
    return true;
  }
  return false;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
