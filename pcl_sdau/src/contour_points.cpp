/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/contour_points.h>
#include <pcl/segmentation/sdau/impl/thread_count.h>

#include <pcl/common/centroid.h>
#include <pcl/common/eigen.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pcl
{
namespace sdau
{
namespace detail
{

namespace
{
constexpr int num_bins = 64;

// atan2 within 1e-7 rad (Abramowitz and Stegun 4.4.49 on [0, 1] by octant); the libm call
// dominated the contour test.
inline double
fastAtan2 (double y, double x)
{
  const double ax = std::abs (x), ay = std::abs (y);
  const double big = std::max (ax, ay);
  if (big == 0.0)
    return 0.0;
  const double t = std::min (ax, ay) / big, t2 = t * t;
  double a = t * (1.0 + t2 * (-0.3333314528 + t2 * (0.1999355085 + t2 * (-0.1420889944 +
             t2 * (0.1065626393 + t2 * (-0.0752896400 + t2 * (0.0429096138 +
             t2 * (-0.0161657367 + t2 * 0.0028662257))))))));
  if (ay > ax)
    a = 1.5707963267948966 - a;
  if (x < 0.0)
    a = 3.141592653589793 - a;
  return y < 0.0 ? -a : a;
}

// Whether the arcs of circle centres excluded by the neighbours of p cover all num_bins
// angular bins whole. Conservative: true only when no circle of radius r through p is
// empty of the neighbours (closer than sqrt (inside2) to its centre).
bool
coveredAround (const Eigen::Vector2f& p, const pcl::PointCloud<pcl::PointXYZ>& projected,
               const std::vector<pcl::index_t>& order, const std::vector<pcl::index_t>& start,
               int nx, int x0, int x1, int y0, int y1, float r, float inside2, float eps)
{
  constexpr double two_pi = 6.283185307179586;
  constexpr double bin = two_pi / num_bins;
  constexpr double margin = 1e-3; // radians, far above the rounding of the angles
  const double rr = double (r) * r - inside2;
  std::uint64_t mask = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
    {
      const std::size_t c = static_cast<std::size_t> (y) * nx + x;
      for (pcl::index_t j = start[c]; j < start[c + 1]; ++j)
      {
        const double dx = projected[order[j]].x - p.x (), dy = projected[order[j]].y - p.y ();
        const double d2 = dx * dx + dy * dy;
        if (!(d2 > double (eps) * eps) || d2 > 4.0 * r * r)
          continue;
        const double d = std::sqrt (d2);
        // |p + r u - q|^2 < inside2  <=>  cos (angle (u, q - p)) > (r^2 - inside2 + d^2) / 2rd
        const double cos_half = (rr + d2) / (2.0 * r * d);
        if (cos_half >= 1.0)
          continue;
        const double half =
            fastAtan2 (std::sqrt (std::max (0.0, 1.0 - cos_half * cos_half)), cos_half) - margin;
        if (half <= 0.0)
          continue;
        const double phi = fastAtan2 (dy, dx);
        // Bins k with k bin > phi - half and (k + 1) bin < phi + half lie inside the arc.
        const long first = static_cast<long> (std::floor ((phi - half) / bin)) + 1;
        const long last = static_cast<long> (std::ceil ((phi + half) / bin)) - 2;
        const long count = last - first + 1;
        if (count <= 0)
          continue;
        if (count >= num_bins)
          return true;
        const std::uint64_t run = (std::uint64_t (1) << count) - 1;
        const int shift = static_cast<int> (((first % num_bins) + num_bins) % num_bins);
        mask |= shift == 0 ? run : ((run << shift) | (run >> (num_bins - shift)));
        if (mask == ~std::uint64_t (0))
          return true;
      }
    }
  return false;
}
} // namespace

ProjectionPlane
principalPlane (const pcl::PointCloud<pcl::PointXYZ>& points, int view)
{
  ProjectionPlane plane;
  if (points.empty ())
    return plane;
  EIGEN_ALIGN16 Eigen::Matrix3f covariance;
  Eigen::Vector4f centroid = Eigen::Vector4f::Zero ();
  pcl::computeMeanAndCovarianceMatrix (points, covariance, centroid);
  Eigen::Matrix3f vectors;
  Eigen::Vector3f values;
  pcl::eigen33 (covariance, vectors, values); // increasing eigenvalues
  plane.origin = centroid.head<3> ();
  // Columns 2, 1, 0 are the major, middle and minor axes; the plane drops one of them.
  const int dropped = view == 1 ? 1 : (view == 2 ? 2 : 0);
  int keep[2], k = 0;
  for (int c = 2; c >= 0; --c)
    if (c != dropped)
      keep[k++] = c;
  plane.axis_u = vectors.col (keep[0]).normalized ();
  plane.normal = vectors.col (dropped).normalized ();
  plane.axis_v = plane.normal.cross (plane.axis_u).normalized ();
  return plane;
}

void
projectToPlane (const pcl::PointCloud<pcl::PointXYZ>& points, const ProjectionPlane& plane,
                pcl::PointCloud<pcl::PointXYZ>& projected)
{
  projected.resize (points.size ());
  for (std::size_t i = 0; i < points.size (); ++i)
  {
    const Eigen::Vector3f d = points[i].getVector3fMap () - plane.origin;
    projected[i].x = d.dot (plane.axis_u);
    projected[i].y = d.dot (plane.axis_v);
    projected[i].z = 0.0f;
  }
  projected.width = static_cast<std::uint32_t> (projected.size ());
  projected.height = 1;
}

pcl::Indices
findContourPoints (const pcl::PointCloud<pcl::PointXYZ>& projected, float radius,
                   unsigned int threads)
{
  pcl::Indices contour;
  const std::size_t n = projected.size ();
  if (n == 0 || !(radius > 0.0f))
    return contour;
  float min_x = projected[0].x, max_x = min_x, min_y = projected[0].y, max_y = min_y;
  for (const auto& p : projected)
  {
    min_x = std::min (min_x, p.x);
    max_x = std::max (max_x, p.x);
    min_y = std::min (min_y, p.y);
    max_y = std::max (max_y, p.y);
  }
  // Cells no smaller than 2r (the test looks at the 3 x 3 cells around a point); enlarged
  // when the grid would have more than about 4n cells in all or along one side (a projection
  // onto a line has no area but a long side). In double: the extent of float coordinates can
  // overflow a float. The cell size does not change the result, only the work.
  const double wx = double (max_x) - double (min_x), wy = double (max_y) - double (min_y);
  const double cells = 4.0 * static_cast<double> (n);
  const double cell = std::max ({2.0 * double (radius), std::sqrt (wx * wy / cells), wx / cells, wy / cells});
  const int nx = static_cast<int> (wx / cell) + 1;
  const int ny = static_cast<int> (wy / cell) + 1;
  auto cellOf = [&] (const pcl::PointXYZ& p, int& cx, int& cy) {
    cx = std::min (nx - 1, static_cast<int> ((double (p.x) - min_x) / cell));
    cy = std::min (ny - 1, static_cast<int> ((double (p.y) - min_y) / cell));
  };
  std::vector<pcl::index_t> start (static_cast<std::size_t> (nx) * ny + 1, 0), order (n);
  for (const auto& p : projected)
  {
    int cx, cy;
    cellOf (p, cx, cy);
    ++start[static_cast<std::size_t> (cy) * nx + cx + 1];
  }
  for (std::size_t c = 0; c + 1 < start.size (); ++c)
    start[c + 1] += start[c];
  {
    std::vector<pcl::index_t> fill (start.begin (), start.end () - 1);
    for (std::size_t i = 0; i < n; ++i)
    {
      int cx, cy;
      cellOf (projected[i], cx, cy);
      order[fill[static_cast<std::size_t> (cy) * nx + cx]++] = static_cast<pcl::index_t> (i);
    }
  }

  const float r = radius, r2 = r * r, four_r2 = 4.0f * r2;
  const float eps = 1e-4f * r, inside2 = (r - eps) * (r - eps);
  std::vector<char> on_contour (n, 0);
  threads = threadCount (threads);
#pragma omp parallel num_threads (threads)
  {
    std::vector<std::pair<float, Eigen::Vector2f>> near;
    // Cell by cell: the points of neighbouring cells stay in cache.
#pragma omp for schedule (static)
    for (std::ptrdiff_t t = 0; t < static_cast<std::ptrdiff_t> (n); ++t)
    {
      const pcl::index_t i = order[t];
      const Eigen::Vector2f p (projected[i].x, projected[i].y);
      int cx, cy;
      cellOf (projected[i], cx, cy);
      const int y0 = std::max (0, cy - 1), y1 = std::min (ny - 1, cy + 1);
      const int x0 = std::max (0, cx - 1), x1 = std::min (nx - 1, cx + 1);
      // Quick exact rejection of interior points: the centres of the circles of radius r
      // through p form a circle; a neighbour q excludes the centres closer than r to it, an
      // arc around the direction of q. When the arcs cover every one of 64 angular bins
      // whole (with a margin for rounding), no empty circle exists and the full test below,
      // O(m^2) in the m points within 2r, is not needed.
      if (coveredAround (p, projected, order, start, nx, x0, x1, y0, y1, r, inside2, eps))
        continue;
      near.clear ();
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
        {
          const std::size_t c = static_cast<std::size_t> (y) * nx + x;
          for (pcl::index_t j = start[c]; j < start[c + 1]; ++j)
          {
            const Eigen::Vector2f q (projected[order[j]].x, projected[order[j]].y);
            const float d2 = (q - p).squaredNorm ();
            if (d2 <= four_r2 && d2 > eps * eps)
              near.emplace_back (d2, q);
          }
        }
      if (near.empty ())
      {
        on_contour[i] = 1; // an isolated point bounds itself
        continue;
      }
      // Nearby points are the likeliest to fall inside a circle: test them first.
      std::sort (near.begin (), near.end (),
                 [] (const auto& a, const auto& b) { return a.first < b.first; });
      bool found = false;
      for (std::size_t a = 0; a < near.size () && !found; ++a)
      {
        const Eigen::Vector2f& q = near[a].second;
        const Eigen::Vector2f mid = 0.5f * (p + q);
        const Eigen::Vector2f pq = q - p;
        const float h = std::sqrt (std::max (0.0f, r2 - 0.25f * near[a].first));
        const Eigen::Vector2f t = Eigen::Vector2f (-pq.y (), pq.x ()).normalized ();
        for (const float side : {1.0f, -1.0f})
        {
          const Eigen::Vector2f centre = mid + side * h * t;
          bool empty = true;
          for (std::size_t b = 0; b < near.size () && empty; ++b)
            if (b != a && (near[b].second - centre).squaredNorm () < inside2)
              empty = false;
          if (empty)
          {
            found = true;
            break;
          }
        }
      }
      on_contour[i] = found ? 1 : 0;
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (on_contour[i])
      contour.push_back (static_cast<pcl::index_t> (i));
  return contour;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
