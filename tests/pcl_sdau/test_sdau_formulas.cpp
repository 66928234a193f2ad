/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
// SDAU's formulas against values computed by hand on inputs of a handful of points (issue
// 20): the normal variation k_p and its variance V_kp, the cubic-fit curvatures k1 >= k2, the
// contour circle test, the repulsive force W_F and one contraction step. Every expectation
// carries its hand computation: the input, the formula, the arithmetic.
#include <pcl/features/cubic_curvature_estimation.h>
#include <pcl/segmentation/sdau/detail/contour_points.h>
#include <pcl/segmentation/sdau/detail/normal_variation.h>
#include <pcl/segmentation/sdau/detail/skeleton_contraction.h>
#include <pcl/segmentation/sdau_parameters.h>
#include <pcl/segmentation/sdau_skeleton_parameters.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

using namespace pcl::sdau;
using namespace pcl::sdau::detail;

namespace
{
pcl::PointCloud<pcl::PointXYZ>
cloudOf (const std::vector<Eigen::Vector3f>& positions)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const auto& p : positions)
    cloud.push_back (pcl::PointXYZ (p.x (), p.y (), p.z ()));
  return cloud;
}

// The six points (+-a, 0, 0), (0, +-b, 0), (0, 0, +-c) around centre: mean = centre and
// covariance diag (2a^2, 2b^2, 2c^2) / 6 = diag (a^2, b^2, c^2) / 3 (divided by N; divided by
// N - 1 the ratios below are the same).
void
addOctahedron (std::vector<Eigen::Vector3f>& positions, const Eigen::Vector3f& centre, float a,
               float b, float c)
{
  for (const float s : {1.0f, -1.0f})
  {
    positions.push_back (centre + Eigen::Vector3f (s * a, 0.0f, 0.0f));
    positions.push_back (centre + Eigen::Vector3f (0.0f, s * b, 0.0f));
    positions.push_back (centre + Eigen::Vector3f (0.0f, 0.0f, s * c));
  }
}

pcl::Indices
range (pcl::index_t first, pcl::index_t count)
{
  pcl::Indices r (count);
  std::iota (r.begin (), r.end (), first);
  return r;
}

// Each point of the block first .. first + count - 1 lists the whole block (itself included).
void
listBlock (std::vector<pcl::Indices>& neighbours, pcl::index_t first, pcl::index_t count)
{
  for (pcl::index_t i = first; i < first + count; ++i)
    neighbours[i] = range (first, count);
}

// Grid of side x side points with the given spacing, index = row * side + column.
pcl::PointCloud<pcl::PointXYZ>
grid (int side, float spacing)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      cloud.push_back (pcl::PointXYZ (spacing * x, spacing * y, 0.0f));
  return cloud;
}

pcl::Indices
gridBorder (int side)
{
  pcl::Indices border;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      if (x == 0 || y == 0 || x == side - 1 || y == side - 1)
        border.push_back (y * side + x);
  return border;
}

// Point 0 at the origin, points 1 to 6 on the circle of radius ring at 0, 60, ..., 300 degrees.
pcl::PointCloud<pcl::PointXYZ>
hexagonAroundCentre (double ring)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back (pcl::PointXYZ (0.0f, 0.0f, 0.0f));
  for (int k = 0; k < 6; ++k)
  {
    const double phi = k * M_PI / 3.0;
    cloud.push_back (pcl::PointXYZ (static_cast<float> (ring * std::cos (phi)),
                                    static_cast<float> (ring * std::sin (phi)), 0.0f));
  }
  return cloud;
}

// Exact k nearest neighbours, nearest first (what contractSkeleton expects of a k-d tree).
NeighbourQuery
bruteForce (const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  return [&cloud] (const Eigen::Vector3f& x, int k, pcl::Indices& indices,
                   std::vector<float>& sqr_distances) {
    pcl::Indices all = range (0, static_cast<pcl::index_t> (cloud.size ()));
    std::vector<float> d2 (cloud.size ());
    for (std::size_t i = 0; i < cloud.size (); ++i)
      d2[i] = (cloud[i].getVector3fMap () - x).squaredNorm ();
    std::stable_sort (all.begin (), all.end (), [&] (pcl::index_t a, pcl::index_t b) { return d2[a] < d2[b]; });
    all.resize (std::min<std::size_t> (static_cast<std::size_t> (k), all.size ()));
    indices = all;
    sqr_distances.clear ();
    for (const auto i : indices)
      sqr_distances.push_back (d2[i]);
  };
}

// One skeleton node whose source is cloud point s.
Skeleton
nodeAt (const pcl::PointCloud<pcl::PointXYZ>& cloud, pcl::index_t s)
{
  Skeleton skeleton;
  skeleton.addNode (cloud[s].getVector3fMap (), -1, s, 0, Skeleton::CORE);
  return skeleton;
}

void
expectNear (const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance)
{
  EXPECT_NEAR (actual.x (), expected.x (), tolerance);
  EXPECT_NEAR (actual.y (), expected.y (), tolerance);
  EXPECT_NEAR (actual.z (), expected.z (), tolerance);
}
} // namespace

// ---------------------------------------------------------------------------------------------
// k_p = lambda0 / (lambda0 + lambda1 + lambda2) of the covariance of the listed neighbours.

TEST (SDAUFormulas, NormalVariationOfPlanarSetsIsZero)
{
  // Square (0,0,0) (1,0,0) (0,1,0) (1,1,0): all z = 0, so lambda0 = 0 and k_p = 0 / sum = 0.
  // Tilted plane x + y + z = 0: (1,-1,0) (0,1,-1) (-1,0,1) (1,1,-2), again lambda0 = 0.
  // Collinear (0,0,0) (1,1,1) (3,3,3): lambda0 = lambda1 = 0, k_p = 0.
  const auto cloud = cloudOf ({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                               {1, -1, 0}, {0, 1, -1}, {-1, 0, 1}, {1, 1, -2},
                               {0, 0, 0}, {1, 1, 1}, {3, 3, 3}});
  std::vector<pcl::Indices> neighbours (cloud.size ());
  listBlock (neighbours, 0, 4);
  listBlock (neighbours, 4, 4);
  listBlock (neighbours, 8, 3);
  std::vector<float> variation, variance;
  computeNormalVariation (cloud, neighbours, variation, variance);
  ASSERT_EQ (variation.size (), cloud.size ());
  for (std::size_t i = 0; i < cloud.size (); ++i)
    EXPECT_NEAR (variation[i], 0.0f, 1e-6f) << "point " << i;
}

TEST (SDAUFormulas, NormalVariationOfKnownEigenvalues)
{
  // Octahedron a, b, c = 3, 2, 1: covariance diag (9, 4, 1) / 3, lambda = 1/3, 4/3, 3, so
  // k_p = (1/3) / (14/3) = 1/14 = 0.0714286.
  // Octahedron a = b = c = 1 (isotropic): lambda = 1/3 three times, k_p = 1/3, the maximum.
  // Cube corners (+-1, +-1, +-1): covariance = identity, k_p = 1/3.
  std::vector<Eigen::Vector3f> positions;
  addOctahedron (positions, {0, 0, 0}, 3, 2, 1);       // 0 .. 5
  addOctahedron (positions, {10, 0, 0}, 1, 1, 1);      // 6 .. 11
  for (const float x : {-1.0f, 1.0f})                  // 12 .. 19
    for (const float y : {-1.0f, 1.0f})
      for (const float z : {-1.0f, 1.0f})
        positions.emplace_back (20 + x, y, z);
  // Point 20 lies far off the z axis of the first octahedron and lists only 0 .. 5 as its
  // neighbours: its k_p must be theirs, 1/14. Were the point itself counted, z (the smallest
  // axis) would spread further and k_p would move away from 1/14 (to about 0.16).
  positions.emplace_back (0, 0, 5);
  const auto cloud = cloudOf (positions);
  std::vector<pcl::Indices> neighbours (cloud.size ());
  listBlock (neighbours, 0, 6);
  listBlock (neighbours, 6, 6);
  listBlock (neighbours, 12, 8);
  neighbours[20] = range (0, 6);
  // The documented threads parameter: 1 (the default) and 2 give the same values.
  for (const unsigned int threads : {1u, 2u})
  {
    std::vector<float> variation, variance;
    computeNormalVariation (cloud, neighbours, variation, variance, threads);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR (variation[i], 1.0f / 14.0f, 1e-6f) << "point " << i;
    // A triple eigenvalue is the worst case of the float covariance and pcl::eigen33 (the
    // roots of a cubic with a triple root move like the cube root of the rounding): k_p comes
    // out 1e-4 below 1/3 (0.33324), hence the wider tolerance. A wrong ratio is far off:
    // lambda0 / lambda2 = 1, lambda0 / (lambda1 + lambda2) = 0.5.
    for (int i = 6; i < 20; ++i)
      EXPECT_NEAR (variation[i], 1.0f / 3.0f, 2e-4f) << "point " << i;
    EXPECT_NEAR (variation[20], 1.0f / 14.0f, 1e-6f);
  }
}

TEST (SDAUFormulas, NormalVariationVarianceIsThePopulationVarianceOverTheList)
{
  // Three blocks with known k_p (listing themselves as neighbours), distinct eigenvalues so
  // that k_p is exact in float:
  //   0 .. 5   octahedron sqrt(3), sqrt(2), 1   lambda = 1, 2/3, 1/3, k_p = (1/3) / 2 = 1/6
  //   6 .. 11  octahedron 3, 2, 1 at x = 10     k_p = 1/14
  //   12 .. 15 square in z = 0 at x = 20        k_p = 0
  std::vector<Eigen::Vector3f> positions;
  addOctahedron (positions, {0, 0, 0}, std::sqrt (3.0f), std::sqrt (2.0f), 1);
  addOctahedron (positions, {10, 0, 0}, 3, 2, 1);
  for (const Eigen::Vector3f d : {Eigen::Vector3f (0, 0, 0), Eigen::Vector3f (1, 0, 0),
                                  Eigen::Vector3f (0, 1, 0), Eigen::Vector3f (1, 1, 0)})
    positions.push_back (Eigen::Vector3f (20, 0, 0) + d);
  positions.emplace_back (30, 0, 0); // 16
  positions.emplace_back (31, 0, 0); // 17
  positions.emplace_back (40, 0, 0); // 18
  const auto cloud = cloudOf (positions);
  std::vector<pcl::Indices> neighbours (cloud.size ());
  listBlock (neighbours, 0, 6);
  listBlock (neighbours, 6, 6);
  listBlock (neighbours, 12, 4);
  // 16: neighbours 0 (sqrt(3),0,0), 6 (13,0,0), 12 (20,0,0), collinear: own k_p = 0.
  neighbours[16] = {0, 6, 12};
  // 17: two neighbours, so its own k_p = 0 (fewer than 3) but V_kp still averages them.
  neighbours[17] = {0, 12};
  // 18: lists itself as well: 18 (40,0,0), 0, 6, 12, collinear, own k_p = 0.
  neighbours[18] = {18, 0, 6, 12};
  std::vector<float> variation, variance;
  computeNormalVariation (cloud, neighbours, variation, variance);
  ASSERT_EQ (variance.size (), cloud.size ());
  EXPECT_NEAR (variation[16], 0.0f, 1e-6f);
  EXPECT_NEAR (variation[17], 0.0f, 1e-6f);
  EXPECT_NEAR (variation[18], 0.0f, 1e-6f);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR (variation[i], 1.0f / 6.0f, 1e-6f) << "point " << i;
  for (int i = 6; i < 12; ++i)
    EXPECT_NEAR (variation[i], 1.0f / 14.0f, 1e-6f) << "point " << i;
  // Blocks: every listed value equal, variance 0.
  for (int i = 0; i < 16; ++i)
    EXPECT_NEAR (variance[i], 0.0f, 1e-7f) << "point " << i;
  // 16: values 1/6, 1/14, 0. Mean = (7/42 + 3/42) / 3 = 5/63; mean of squares =
  // (1/36 + 1/196) / 3 = 29/2646; V = 29/2646 - 25/3969 = (87 - 50)/7938 = 37/7938
  // = 0.0046611 (the sample variance, x 3/2, would be 0.0069917; with point 16's own 0 added,
  // 0.0046769).
  EXPECT_NEAR (variance[16], 37.0 / 7938.0, 1e-7);
  // 17: values 1/6, 0: mean 1/12, V = (1/6 - 1/12)^2 = 1/144 = 0.0069444.
  EXPECT_NEAR (variance[17], 1.0 / 144.0, 1e-7);
  // 18: values 0, 1/6, 1/14, 0: mean = (10/42) / 4 = 5/84; mean of squares = 29/3528;
  // V = 29/3528 - 25/7056 = (58 - 25)/7056 = 33/7056 = 0.0046769.
  EXPECT_NEAR (variance[18], 33.0 / 7056.0, 1e-7);
}

TEST (SDAUFormulas, NormalVariationHasOneValuePerPoint)
{
  // Three points, one neighbour list (empty): k_p and V_kp hold one value per point, in point
  // order; no neighbours (and no list at all) give k_p = 0 (documented: 0 for fewer than 3
  // neighbours) and V_kp = 0 (nothing to average).
  const auto cloud = cloudOf ({{0, 0, 0}, {1, 2, 3}, {4, 0, 1}});
  std::vector<float> variation, variance;
  computeNormalVariation (cloud, std::vector<pcl::Indices> (1), variation, variance);
  EXPECT_EQ (variation, std::vector<float> (3, 0.0f));
  EXPECT_EQ (variance, std::vector<float> (3, 0.0f));
}

// ---------------------------------------------------------------------------------------------
// Cubic fit: w = A/2 u^2 + B uv + C/2 v^2 + cubic terms, curvatures = eigenvalues of
// -[[A, B], [B, C]], k1 >= k2 (positive where the surface bends away from its normal).

namespace
{
struct Height
{
  double a, b, c1, c2, c3; // z = a x^2 + b y^2 + c1 x^3 + c2 x^2 y + c3 y^3

  double
  z (double x, double y) const
  {
    return a * x * x + b * y * y + c1 * x * x * x + c2 * x * x * y + c3 * y * y * y;
  }

  // Unit normal (-z_x, -z_y, 1) / norm, on the +z side.
  Eigen::Vector3d
  normal (double x, double y) const
  {
    const double zx = 2 * a * x + 3 * c1 * x * x + 2 * c2 * x * y;
    const double zy = 2 * b * y + c2 * x * x + 3 * c3 * y * y;
    return Eigen::Vector3d (-zx, -zy, 1.0).normalized ();
  }
};

// A 5 x 5 grid of spacing 0.1 around the origin lifted onto the height field, moved by the
// rigid motion (rotation, offset); point 12 is the origin.
void
sampleHeight (const Height& f, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& offset,
              pcl::PointCloud<pcl::PointXYZ>& cloud, pcl::PointCloud<pcl::Normal>& normals)
{
  for (int j = -2; j <= 2; ++j)
    for (int i = -2; i <= 2; ++i)
    {
      const double x = 0.1 * i, y = 0.1 * j;
      const Eigen::Vector3d p = rotation * Eigen::Vector3d (x, y, f.z (x, y)) + offset;
      const Eigen::Vector3d n = rotation * f.normal (x, y);
      cloud.push_back (pcl::PointXYZ (float (p.x ()), float (p.y ()), float (p.z ())));
      normals.push_back (pcl::Normal (float (n.x ()), float (n.y ()), float (n.z ())));
    }
}

struct Curvatures
{
  float k1, k2;
  Eigen::Vector3f direction;
};

Curvatures
fitAtOrigin (const Height& f, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& offset,
             double normal_sign, bool use_neighbour_normals)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::PointCloud<pcl::Normal> normals;
  sampleHeight (f, rotation, offset, cloud, normals);
  pcl::CubicCurvatureEstimation<pcl::PointXYZ, pcl::Normal> ce;
  ce.setUseNeighbourNormals (use_neighbour_normals);
  Curvatures c;
  const Eigen::Vector3f n = (normal_sign * rotation.col (2)).cast<float> ();
  EXPECT_TRUE (ce.computePointCurvatures (cloud[12].getVector3fMap (), n, cloud, normals,
                                          range (0, 25), c.k1, c.k2, c.direction));
  return c;
}
} // namespace

TEST (SDAUFormulas, CubicFitOfAQuadricAtTheOrigin)
{
  // z = 0.5 x^2 + 0.25 y^2, sampled exactly, so the fit is exact: A = z_xx = 2a = 1,
  // C = z_yy = 2b = 0.5, B = z_xy = 0.
  // Normal -z: w = -z, the surface bends away from the normal, curvatures +2a and +2b:
  //   k1 = 2a = 1 along x, k2 = 2b = 0.5.
  // Normal +z: the surface bends towards the normal, curvatures -2a = -1 and -2b = -0.5:
  //   k1 = -2b = -0.5 along y (k1 >= k2 is the larger, not the larger in magnitude), k2 = -1.
  // A missing factor 1/2 on A would give 0.5 and 0.25; a sign error swaps the two cases.
  const Height f{0.5, 0.25, 0.0, 0.0, 0.0};
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity ();
  // The documented switch: neighbour normals used (default, true) or not; both exact here.
  for (const bool use_normals : {true, false})
  {
    SCOPED_TRACE (use_normals ? "neighbour normals" : "positions only");
    const Curvatures down = fitAtOrigin (f, identity, Eigen::Vector3d::Zero (), -1.0, use_normals);
    EXPECT_NEAR (down.k1, 1.0f, 1e-4f);
    EXPECT_NEAR (down.k2, 0.5f, 1e-4f);
    EXPECT_NEAR (std::abs (down.direction.x ()), 1.0f, 1e-4f);
    const Curvatures up = fitAtOrigin (f, identity, Eigen::Vector3d::Zero (), 1.0, use_normals);
    EXPECT_NEAR (up.k1, -0.5f, 1e-4f);
    EXPECT_NEAR (up.k2, -1.0f, 1e-4f);
    EXPECT_NEAR (std::abs (up.direction.y ()), 1.0f, 1e-4f);
  }
}

TEST (SDAUFormulas, CubicTermsDoNotChangeTheCurvatureAtTheOrigin)
{
  // z = 0.5 x^2 + 0.25 y^2 + 0.3 x^3 - 0.2 x^2 y + 0.1 y^3: the cubic terms have zero second
  // derivatives at the origin (z_xx = 2a + 6 c1 x + 2 c2 y = 2a there), and the cubic model
  // holds them exactly (D = 0.3, E = -0.2, G = 0.1), so k is that of the quadric: normal -z
  // gives k1 = 1 (along x), k2 = 0.5. A quadratic-only fit would be biased by them.
  const Height f{0.5, 0.25, 0.3, -0.2, 0.1};
  for (const bool use_normals : {true, false})
  {
    SCOPED_TRACE (use_normals ? "neighbour normals" : "positions only");
    const Curvatures c = fitAtOrigin (f, Eigen::Matrix3d::Identity (), Eigen::Vector3d::Zero (), -1.0, use_normals);
    EXPECT_NEAR (c.k1, 1.0f, 1e-4f);
    EXPECT_NEAR (c.k2, 0.5f, 1e-4f);
    EXPECT_NEAR (std::abs (c.direction.x ()), 1.0f, 1e-4f);
  }
  // A saddle z = 0.5 x^2 - 0.75 y^2 (+ the cubic terms), normal +z: curvatures -2a = -1 and
  // -2b = +1.5, so k1 = 1.5 along y, k2 = -1.
  const Height saddle{0.5, -0.75, 0.3, -0.2, 0.1};
  const Curvatures s = fitAtOrigin (saddle, Eigen::Matrix3d::Identity (), Eigen::Vector3d::Zero (), 1.0, true);
  EXPECT_NEAR (s.k1, 1.5f, 1e-4f);
  EXPECT_NEAR (s.k2, -1.0f, 1e-4f);
  EXPECT_NEAR (std::abs (s.direction.y ()), 1.0f, 1e-4f);
}

TEST (SDAUFormulas, CubicFitOfARotatedQuadric)
{
  // The same surface (with its cubic terms) turned by 0.7 rad about (1, 2, 3) and moved to
  // (1, -2, 0.5), normal = the turned -z: the curvatures are invariant, k1 = 1, k2 = 0.5, and
  // the k1 direction is the turned x axis (up to sign).
  const Height f{0.5, 0.25, 0.3, -0.2, 0.1};
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd (0.7, Eigen::Vector3d (1, 2, 3).normalized ()).toRotationMatrix ();
  for (const bool use_normals : {true, false})
  {
    SCOPED_TRACE (use_normals ? "neighbour normals" : "positions only");
    const Curvatures c = fitAtOrigin (f, rotation, Eigen::Vector3d (1, -2, 0.5), -1.0, use_normals);
    EXPECT_NEAR (c.k1, 1.0f, 1e-3f);
    EXPECT_NEAR (c.k2, 0.5f, 1e-3f);
    EXPECT_NEAR (std::abs (c.direction.dot (rotation.col (0).cast<float> ())), 1.0f, 1e-3f);
  }
}

// ---------------------------------------------------------------------------------------------
// Contour test: p is a contour point when a circle of radius r through p and a neighbour q
// (|pq| <= 2r) holds no other point closer than r - eps to its centre, eps = 1e-4 r.

TEST (SDAUFormulas, ContourOfAGridIsItsBorder)
{
  // 5 x 5 grid, spacing 1. An inner point p has its 4 axial neighbours at distance 1. A circle
  // of radius r through p has its centre c at distance r from p, within 45 degrees of one of
  // them, q: |c - q|^2 = r^2 + 1 - 2 r cos (angle) <= r^2 + 1 - sqrt(2) r < (r - eps)^2 as
  // soon as r (sqrt(2) - 2 eps) > 1 + eps^2, i.e. r > 0.70716: no empty circle, not contour.
  // A border point, e.g. p = (0,2) with q = (0,1): the outer centre (-sqrt(r^2 - 1/4), 1.5) is
  // sqrt(r^2 - 1/4 + 9/4) = sqrt(r^2 + 2) > r from (0,3) and (0,0), farther from the rest: empty.
  // Radii: 2.5 (the default contour_radius, 2.5 spacings), 1 and 0.72 (just above 0.70716).
  const auto cloud = grid (5, 1.0f);
  EXPECT_DOUBLE_EQ (pcl::SDAUParameters ().markers.contour_radius, 2.5);
  for (const float r : {2.5f, 1.0f, 0.72f})
    for (const unsigned int threads : {1u, 2u})
    {
      SCOPED_TRACE ("r = " + std::to_string (r) + ", threads " + std::to_string (threads));
      EXPECT_EQ (findContourPoints (cloud, r, threads), gridBorder (5));
    }
}

TEST (SDAUFormulas, ContourBelowHalfTheGridDiagonalIsEverything)
{
  // r = 0.70 < sqrt(2)/2: for the centre p = (2,2) and q = (3,2) (|pq| = 1 <= 1.4), the circle
  // centre is (2.5, 2 + h), h = sqrt(0.49 - 0.25) = 0.4899; its nearest other points (2,3) and
  // (3,3) are at sqrt(0.25 + 0.5101^2) = sqrt(0.5102) = 0.7143 > r: empty, so every point of
  // the grid, inner ones too, is a contour point.
  EXPECT_EQ (findContourPoints (grid (5, 1.0f), 0.70f), range (0, 25));
}

TEST (SDAUFormulas, ContourAtTheCentreOfAHexagon)
{
  // Centre 0 and six points at distance R, r = 1. A circle of radius r through the centre and
  // ring point q0 = (R, 0) has its centre at (R/2, sqrt(1 - R^2/4)), angle acos (R/2) from q0;
  // the next ring point q1 (60 degrees) is inside it exactly when that angle exceeds 30
  // degrees, i.e. R < 2 cos 30 = sqrt(3) = 1.732. So:
  //   R = 1.5: the centre is not a contour point; the ring points are (the outer side is free).
  //   R = 1.9: 1.9 > 1.732, the centre is a contour point (and 1.9 <= 2r, so it has neighbours).
  //   R = 2.5: nothing within 2r = 2: an isolated point, a contour point.
  EXPECT_EQ (findContourPoints (hexagonAroundCentre (1.5), 1.0f), range (1, 6));
  EXPECT_EQ (findContourPoints (hexagonAroundCentre (1.9), 1.0f), range (0, 7));
  EXPECT_EQ (findContourPoints (hexagonAroundCentre (2.5), 1.0f), range (0, 7));
}

TEST (SDAUFormulas, ContourToleranceIsATenThousandthOfTheRadius)
{
  // Hexagon around a centre as above, ring radius R chosen so that q1 lies at exactly
  // D = r (1 - k 1e-4) from the centre of the circle through the centre and q0. With r = 1 and
  // s = R/2: D = sqrt(3) s - sqrt(1 - s^2) (q1 = (s, sqrt(3) s), circle centre
  // (s, sqrt(1 - s^2))). Solving, 4 s^2 - 2 sqrt(3) D s + D^2 - 1 = 0, so
  // R = 2 s = (sqrt(3) D + sqrt(4 - D^2)) / 2 (D = 1: R = sqrt(3)); for other r, scale by r.
  // The code counts a point inside when |c - q|^2 < (r - eps)^2, eps = 1e-4 r, so the centre
  // stays a contour point for k = 0 (on the circle) and k = 0.5 (inside by half of eps), and
  // is not one for k = 1.5 and k = 3.
  for (const double r : {1.0, 2.5})
    for (const double k : {0.0, 0.5, 1.5, 3.0})
    {
      SCOPED_TRACE ("r = " + std::to_string (r) + ", k = " + std::to_string (k));
      const double d = 1.0 - k * 1e-4;
      const double ring = r * 0.5 * (std::sqrt (3.0) * d + std::sqrt (4.0 - d * d));
      const pcl::Indices contour = findContourPoints (hexagonAroundCentre (ring), float (r));
      EXPECT_EQ (contour, k < 1.0 ? range (0, 7) : range (1, 6));
    }
}

TEST (SDAUFormulas, ContourIgnoresCoincidentPointsAndKeepsIsolatedOnes)
{
  // A lone point bounds itself.
  EXPECT_EQ (findContourPoints (cloudOf ({{3, 4, 0}}), 1.0f), pcl::Indices{0});
  // 3 x 3 grid with a copy of the centre (point 9), r = 1: the copy is ignored by the centre
  // (and the centre by the copy); each still has its 4 axial neighbours at distance 1, so
  // neither is a contour point (as in ContourOfAGridIsItsBorder); the 8 border points are.
  auto cloud = grid (3, 1.0f);
  cloud.push_back (cloud[4]);
  EXPECT_EQ (findContourPoints (cloud, 1.0f), gridBorder (3));
  // A point within eps (1e-4 r) of p is ignored too, so it adds no circle through p. Hexagon
  // of ContourToleranceIsATenThousandthOfTheRadius with k = 1.5 and r = 1: every circle through
  // the centre and a ring point holds the next ring point 1.5 eps inside, not a contour point.
  // The circle through the centre whose own centre c lies at 30 degrees, halfway between q0 and
  // q1, has |c - q0|^2 = |c - q1|^2 = 1 + R^2 - sqrt(3) R = 0.99985 (R = 1.7319642), i.e. at
  // 0.999925 = r - 0.75 eps: not inside. A point q' at 0.1 eps = 1e-5 from the centre towards
  // 120 degrees would, if it counted, add the circles through the centre and q' (own centres at
  // 30 and 210 degrees, the first of them empty) and make the centre a contour point. It is
  // ignored: the centre (0) and q' (7, within 1e-5 of the same geometry) stay inner points.
  {
    const double d = 1.0 - 1.5e-4;
    auto hexagon = hexagonAroundCentre (0.5 * (std::sqrt (3.0) * d + std::sqrt (4.0 - d * d)));
    hexagon.push_back (pcl::PointXYZ (float (1e-5 * std::cos (2.0 * M_PI / 3.0)),
                                      float (1e-5 * std::sin (2.0 * M_PI / 3.0)), 0.0f));
    EXPECT_EQ (findContourPoints (hexagon, 1.0f), range (1, 6));
  }
  // r <= 0: no contour (r > 0 is required).
  EXPECT_TRUE (findContourPoints (cloud, 0.0f).empty ());
}

// ---------------------------------------------------------------------------------------------
// Repulsive force. The code computes W_F(x) = sum over q of (x - q) / |x - q|^2: each source
// pushes x away from itself with strength 1 / |x - q|, so a point just inside a surface is
// pushed further in, away from the surface. The issue reports that SDAU's eq. 7 is printed with
// the opposite sign, sum of (q - x) / |x - q|^2, which would pull x back to the surface; the
// code (and docs/SKELETON.md) use x - q. Every expectation below fails for the printed sign.

TEST (SDAUFormulas, RepulsiveForceOfOneSource)
{
  // q = (0,0,0), x = (2,0,0): (x - q) / |x - q|^2 = (2,0,0) / 4 = (0.5, 0, 0): away from q,
  // magnitude 1/2 = 1 / |x - q|.
  const auto cloud = cloudOf ({{0, 0, 0}});
  const Eigen::Vector3d f = repulsiveForce (cloud, Eigen::Vector3f (2, 0, 0), {0});
  expectNear (f, {0.5, 0.0, 0.0}, 1e-12);
  EXPECT_NEAR (f.norm (), 0.5, 1e-12);
}

TEST (SDAUFormulas, RepulsiveForceOfTwoSourcesBalancesBetweenThem)
{
  // q1 = (-1,0,0), q2 = (1,0,0).
  // x = (0,0,0): (1,0,0)/1 + (-1,0,0)/1 = 0 (the medial point).
  // x = (0.5,0,0): (1.5,0,0)/2.25 + (-0.5,0,0)/0.25 = (0.6667 - 2, 0, 0) = (-4/3, 0, 0): back
  // towards the middle, away from the nearer source.
  const auto cloud = cloudOf ({{-1, 0, 0}, {1, 0, 0}});
  expectNear (repulsiveForce (cloud, Eigen::Vector3f (0, 0, 0), {0, 1}), {0, 0, 0}, 1e-12);
  expectNear (repulsiveForce (cloud, Eigen::Vector3f (0.5f, 0, 0), {0, 1}), {-4.0 / 3.0, 0, 0}, 1e-9);
}

TEST (SDAUFormulas, RepulsiveForceOfThreeSources)
{
  // q1 = (1,0,0), q2 = (0,2,0), q3 = (0,0,-1), x = (0,0,0):
  //   (-1,0,0)/1 + (0,-2,0)/4 + (0,0,1)/1 = (-1, -0.5, 1), |W_F| = sqrt(1 + 0.25 + 1) = 1.5.
  // Only the listed sources count: {q1, q2} give (-1, -0.5, 0).
  // x = q1 = (1,0,0) (x on the surface): q1 is skipped; (1,-2,0)/5 + (1,0,1)/2 = (0.7, -0.4, 0.5).
  const auto cloud = cloudOf ({{1, 0, 0}, {0, 2, 0}, {0, 0, -1}});
  const Eigen::Vector3d f = repulsiveForce (cloud, Eigen::Vector3f (0, 0, 0), {0, 1, 2});
  expectNear (f, {-1.0, -0.5, 1.0}, 1e-12);
  EXPECT_NEAR (f.norm (), 1.5, 1e-12);
  expectNear (repulsiveForce (cloud, Eigen::Vector3f (0, 0, 0), {0, 1}), {-1.0, -0.5, 0.0}, 1e-12);
  expectNear (repulsiveForce (cloud, Eigen::Vector3f (1, 0, 0), {0, 1, 2}), {0.7, -0.4, 0.5}, 1e-7);
}

// ---------------------------------------------------------------------------------------------
// One contraction step: x <- x + step * W_F(x) / |W_F(x)|, step = max (e, half the distance
// from x to its nearest point), after the push x = p - push * n.

TEST (SDAUFormulas, OneContractionStepMovesByEAlongTheForce)
{
  // Sources q0 = (0,0,0) (the node's own point), q1 = (4,0,0), q2 = (0,3,0), no normals, so
  // no push: x = q0. Nearest distance 0 (q0 itself), so step = max (e, 0) = e.
  // W_F(q0) = q0 skipped + (-4,0,0)/16 + (0,-3,0)/9 = (-1/4, -1/3, 0) = (-3/12, -4/12, 0),
  // |W_F| = 5/12, direction (-0.6, -0.8, 0). One step: x = e (-0.6, -0.8, 0).
  // e: the default step_factor 0.5 (spacing 1) and 0.2.
  EXPECT_DOUBLE_EQ (pcl::SDAUSkeletonParameters ().contraction.step_factor, 0.5);
  const auto cloud = cloudOf ({{0, 0, 0}, {4, 0, 0}, {0, 3, 0}});
  for (const double e : {0.5, 0.2})
  {
    SCOPED_TRACE ("e = " + std::to_string (e));
    ContractionParameters par;
    par.step = e;
    par.max_iterations = 1;
    Skeleton skeleton = nodeAt (cloud, 0);
    ASSERT_TRUE (contractSkeleton (cloud, pcl::PointCloud<pcl::Normal> (), bruteForce (cloud), par, skeleton));
    expectNear (skeleton.points[0].cast<double> (), {-0.6 * e, -0.8 * e, 0.0}, 1e-6);
    EXPECT_NEAR (skeleton.points[0].norm (), e, 1e-6);
  }
}

TEST (SDAUFormulas, ContractionForceUsesTheKNearestSources)
{
  // As above with a fourth source q3 = (12,0,0), x = q0.
  // neighbours 24 (the default; k = min (24, 4) = 4): W_F = (-1/4 - 1/12, -1/3, 0)
  //   = (-4/12, -4/12, 0), direction (-1, -1, 0)/sqrt(2); x = 0.5 (-0.70711, -0.70711, 0).
  // neighbours 3: q0, q2 (3), q1 (4) are the nearest, q3 (12) is left out: direction
  //   (-0.6, -0.8, 0) as in OneContractionStepMovesByEAlongTheForce; x = (-0.3, -0.4, 0).
  EXPECT_EQ (pcl::SDAUSkeletonParameters ().contraction.force_neighbours, 24);
  const auto cloud = cloudOf ({{0, 0, 0}, {4, 0, 0}, {0, 3, 0}, {12, 0, 0}});
  ContractionParameters par;
  par.step = 0.5;
  par.max_iterations = 1;
  Skeleton all = nodeAt (cloud, 0);
  ASSERT_TRUE (contractSkeleton (cloud, pcl::PointCloud<pcl::Normal> (), bruteForce (cloud), par, all));
  const double h = 0.5 / std::sqrt (2.0);
  expectNear (all.points[0].cast<double> (), {-h, -h, 0.0}, 1e-6);
  par.neighbours = 3;
  Skeleton three = nodeAt (cloud, 0);
  ASSERT_TRUE (contractSkeleton (cloud, pcl::PointCloud<pcl::Normal> (), bruteForce (cloud), par, three));
  expectNear (three.points[0].cast<double> (), {-0.3, -0.4, 0.0}, 1e-6);
}

TEST (SDAUFormulas, ContractionPushesAlongTheReverseNormalThenSteps)
{
  // A flat cross q0 = (0,0,0), q1,2 = (+-1,0,0), q3,4 = (0,+-1,0), outward normals +z: the
  // inside is z < 0. Node at q0, e = 0.5, one iteration.
  // push 1 (the default push_factor, spacing 1): x = q0 - 1 (0,0,1) = (0,0,-1).
  //   W_F = (0,0,-1)/1 + 4 x (-+1 or 0, ..., -1)/2 = (0, 0, -1 - 4 x 0.5) = (0,0,-3): inward
  //   (the printed sign would point back up to the surface). Nearest distance 1, so
  //   step = max (0.5, 1/2) = 0.5: x = (0,0,-1.5). There W_F = (0,0,-1/1.5 - 4 x 1.5/3.25)
  //   = (0,0,-2.513): same direction, not outside, so the step is kept.
  // push 2: x = (0,0,-2), W_F = (0,0,-2/4 - 4 x 2/5) = (0,0,-2.1), nearest distance 2 so
  //   step = max (0.5, 1) = 1: x = (0,0,-3) (W_F there (0,0,-1/3 - 4 x 3/10) = (0,0,-1.533)).
  // push 0: x = q0 = (0,0,0), W_F = 0 + (-1,0,0) + (1,0,0) + (0,-1,0) + (0,1,0) = 0: no
  //   direction, the node stays at q0.
  EXPECT_DOUBLE_EQ (pcl::SDAUSkeletonParameters ().contraction.push_factor, 1.0);
  const auto cloud = cloudOf ({{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}});
  pcl::PointCloud<pcl::Normal> normals;
  for (std::size_t i = 0; i < cloud.size (); ++i)
    normals.push_back (pcl::Normal (0.0f, 0.0f, 1.0f));
  const std::vector<std::pair<double, double>> push_and_z = {{1.0, -1.5}, {2.0, -3.0}, {0.0, 0.0}};
  for (const auto& [push, z] : push_and_z)
  {
    SCOPED_TRACE ("push = " + std::to_string (push));
    ContractionParameters par;
    par.step = 0.5;
    par.push = push;
    par.max_iterations = 1;
    Skeleton skeleton = nodeAt (cloud, 0);
    ASSERT_TRUE (contractSkeleton (cloud, normals, bruteForce (cloud), par, skeleton));
    expectNear (skeleton.points[0].cast<double> (), {0.0, 0.0, z}, 1e-6);
  }
  // A node whose normal is not finite is not pushed: it stays at q0 (W_F = 0 there).
  normals[0].normal_z = std::numeric_limits<float>::quiet_NaN ();
  ContractionParameters par;
  par.step = 0.5;
  par.push = 1.0;
  Skeleton skeleton = nodeAt (cloud, 0);
  ASSERT_TRUE (contractSkeleton (cloud, normals, bruteForce (cloud), par, skeleton));
  expectNear (skeleton.points[0].cast<double> (), {0.0, 0.0, 0.0}, 1e-6);
}

TEST (SDAUFormulas, ContractionRejectsAZeroStep)
{
  // step must be > 0: ContractionParameters' own default (0) is rejected, the node unchanged.
  const auto cloud = cloudOf ({{0, 0, 0}, {4, 0, 0}, {0, 3, 0}});
  Skeleton skeleton = nodeAt (cloud, 0);
  EXPECT_FALSE (contractSkeleton (cloud, pcl::PointCloud<pcl::Normal> (), bruteForce (cloud),
                                  ContractionParameters (), skeleton));
  EXPECT_TRUE (skeleton.points[0].isZero ());
}
