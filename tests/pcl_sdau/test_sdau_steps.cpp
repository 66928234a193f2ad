/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cloud_fixtures.h"
#include "sample_clouds.h"

#include <pcl/segmentation/sdau/detail/contour_points.h>
#include <pcl/segmentation/sdau/detail/crease_folds.h>
#include <pcl/segmentation/sdau/detail/critical_markers.h>
#include <pcl/segmentation/sdau/detail/geodesic_extremities.h>
#include <pcl/segmentation/sdau/detail/heavy_noise.h>
#include <pcl/segmentation/sdau/impl/knn_graph.h>
#include <pcl/segmentation/sdau/detail/limb_boundaries.h>
#include <pcl/segmentation/sdau/detail/minima_rule_growing.h>
#include <pcl/segmentation/sdau/detail/normal_orientation.h>
#include <pcl/segmentation/sdau/detail/normal_variation.h>
#include <pcl/segmentation/sdau/detail/region_merging.h>
#include <pcl/segmentation/sdau_segmentation.h>

#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

using namespace pcl::sdau;
using namespace pcl::sdau::detail;

namespace
{
// refineLimbBoundaries with the noise group's defaults but the limb window and, when given,
// the shape's extremities.
LimbBoundaryStats
refine (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::decomp::CsrGraph& graph,
        double spacing, double window, std::vector<int>& labels,
        const pcl::Indices* extremities = nullptr)
{
  pcl::SDAUParameters::Noise noise;
  noise.limb_window = window;
  LimbContext context;
  if (extremities)
  {
    context.extremities = *extremities;
    context.extremities_known = true;
  }
  return refineLimbBoundaries (points, graph, spacing, noise, labels, context);
}

// mergeNonConcaveRegions with the bodies of limbs given.
int
mergeNonConcave (const pcl::decomp::CsrGraph& graph, const std::vector<char>& concave,
                 double max_fraction, std::size_t min_arcs, std::vector<int>& labels,
                 const std::vector<int>& body_of = {})
{
  ConcaveMergeCriteria criteria;
  criteria.max_concave_fraction = max_fraction;
  criteria.min_arcs = min_arcs;
  LimbContext context;
  context.body_of = body_of;
  return mergeNonConcaveRegions (graph, concave, criteria, context, labels);
}

struct Knn
{
  std::vector<pcl::Indices> nn;
  std::vector<std::vector<float>> d2;
};

Knn
knn (const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, int k)
{
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud (cloud);
  Knn out;
  out.nn.resize (cloud->size ());
  out.d2.resize (cloud->size ());
  for (std::size_t i = 0; i < cloud->size (); ++i)
    tree.nearestKSearch ((*cloud)[i], k + 1, out.nn[i], out.d2[i]);
  return out;
}

// A disc of radius 1 on a jittered grid of the given spacing.
pcl::PointCloud<pcl::PointXYZ>::Ptr
disc (double spacing)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  std::mt19937 rng (3);
  std::uniform_real_distribution<double> jitter (-0.2 * spacing, 0.2 * spacing);
  for (double x = -1.0; x <= 1.0; x += spacing)
    for (double y = -1.0; y <= 1.0; y += spacing)
    {
      const double px = x + jitter (rng), py = y + jitter (rng);
      if (px * px + py * py <= 1.0)
        cloud->push_back (pcl::PointXYZ (float (px), float (py), 0.0f));
    }
  return cloud;
}
} // namespace

TEST (SDAUSteps, KnnGraphIsSymmetricAndBounded)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 2000);
  const Knn k = knn (shape.cloud, 10);
  const auto graph = buildKnnGraph (k.nn, k.d2, 0.1);
  ASSERT_EQ (graph.numNodes (), shape.cloud->size ());
  for (std::size_t u = 0; u < graph.numNodes (); ++u)
    for (pcl::index_t a = graph.begin (u); a < graph.end (u); ++a)
    {
      const pcl::index_t v = graph.target (a);
      EXPECT_NE (v, static_cast<pcl::index_t> (u));
      EXPECT_LE (graph.weight (a), 0.1);
      EXPECT_GE (graph.findArc (v, static_cast<pcl::index_t> (u)), 0);
    }
  EXPECT_GT (meanSpacing (k.nn, k.d2), 0.0);
}

// The lists are the k smallest (squared distance, index) pairs: checked against a brute-force
// search on a grid, where most distances tie, and on a jittered cloud with duplicate points.
TEST (SDAUSteps, NearestNeighboursAreTheSmallestPairsTiesByIndex)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int x = 0; x < 9; ++x)
    for (int y = 0; y < 7; ++y)
      for (int z = 0; z < 3; ++z)
        cloud.push_back (pcl::PointXYZ (float (x), float (y), float (z)));
  std::mt19937 rng (3);
  std::uniform_real_distribution<float> u (0.0f, 4.0f);
  for (int i = 0; i < 300; ++i)
    cloud.push_back (pcl::PointXYZ (u (rng) + 10.0f, u (rng), u (rng)));
  for (int i = 0; i < 20; ++i)
    cloud.push_back (cloud[cloud.size () - 1 - 2 * i]); // duplicates
  const int k = 13;
  NeighbourLists one, two;
  nearestNeighbours (cloud, k, 1, one);
  nearestNeighbours (cloud, k, 2, two);
  ASSERT_EQ (one.indices.size (), cloud.size ());
  EXPECT_EQ (one.indices, two.indices);
  EXPECT_EQ (one.sqr_distances, two.sqr_distances);
  for (std::size_t q = 0; q < cloud.size (); ++q)
  {
    std::vector<std::pair<float, pcl::index_t>> all;
    for (std::size_t i = 0; i < cloud.size (); ++i)
    {
      const Eigen::Vector3f d = cloud[q].getVector3fMap () - cloud[i].getVector3fMap ();
      all.emplace_back (d[0] * d[0] + d[1] * d[1] + d[2] * d[2], static_cast<pcl::index_t> (i));
    }
    std::sort (all.begin (), all.end ());
    ASSERT_EQ (one.indices[q].size (), static_cast<std::size_t> (k));
    for (int j = 0; j < k; ++j)
    {
      EXPECT_EQ (one.indices[q][j], all[j].second) << "query " << q << " rank " << j;
      EXPECT_EQ (one.sqr_distances[q][j], all[j].first);
    }
  }
  NeighbourLists few; // k above the number of points: every point, once
  pcl::PointCloud<pcl::PointXYZ> three;
  three.push_back (pcl::PointXYZ (0, 0, 0));
  three.push_back (pcl::PointXYZ (1, 0, 0));
  three.push_back (pcl::PointXYZ (0, 2, 0));
  nearestNeighbours (three, 5, 1, few);
  EXPECT_EQ (few.indices[2], (pcl::Indices{2, 0, 1}));
}

// A search method set by the caller is still used, and on a cloud without ties it finds the
// same neighbours, so the same parts.
TEST (SDAUSteps, GivenSearchMethodGivesTheSameParts)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 3000);
  pcl::SDAUSegmentation<pcl::PointXYZ> own, given;
  own.setInputCloud (shape.cloud);
  given.setInputCloud (shape.cloud);
  given.setSearchMethod (pcl::search::KdTree<pcl::PointXYZ>::Ptr (new pcl::search::KdTree<pcl::PointXYZ>));
  std::vector<pcl::PointIndices> a, b;
  ASSERT_TRUE (own.segment (a));
  ASSERT_TRUE (given.segment (b));
  EXPECT_FALSE (own.getSearchMethod ());
  EXPECT_TRUE (given.getSearchMethod ());
  EXPECT_EQ (own.getPointLabels (), given.getPointLabels ());
}

TEST (SDAUSteps, VoteLabelsTakesTheMajorityThenTheNearest)
{
  // Sample on a line at x = 0, 1, 2, 3, 10 with labels 0 0 1 -1 1.
  pcl::PointCloud<pcl::PointXYZ> sample, points;
  for (const float x : {0.0f, 1.0f, 2.0f, 3.0f, 10.0f})
    sample.push_back (pcl::PointXYZ (x, 0.0f, 0.0f));
  const std::vector<int> labels = {0, 0, 1, -1, 1};
  for (const float x : {0.4f, 2.1f, 2.9f, 100.0f})
    points.push_back (pcl::PointXYZ (x, 0.0f, 0.0f));
  // k = 3: 0.4 -> voters 0, 1, 2 (0 0 1): 0. 2.1 -> 2, 3, 1 (1, -, 0): a tie, the nearest (1).
  // 2.9 -> 3, 2, 1 (-, 1, 0): a tie, the nearest labelled (1). 100 -> 10, 3, 2 (1, -, 1): 1.
  EXPECT_EQ (voteLabels (sample, labels, points, 3, 1), (std::vector<int>{0, 1, 1, 1}));
  // k = 1: the nearest sample point's label, -1 when it has none.
  EXPECT_EQ (voteLabels (sample, labels, points, 1, 1), (std::vector<int>{0, 1, -1, 1}));
  // k above the sample size is clamped; threads do not change the labels.
  EXPECT_EQ (voteLabels (sample, labels, points, 64, 2), voteLabels (sample, labels, points, 5, 1));
}

TEST (SDAUSteps, MultiResolutionLabelsEveryPointAndFindsTheParts)
{
  // A star of 5 arms, 12000 points segmented on a sample of 4000: every point is labelled,
  // the per-point results describe the sample, each arm and the body is found (IoU >= 0.8
  // with a part), and the labels do not depend on the threads.
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 12000);
  pcl::SDAUParameters p;
  p.resolution.max_points = 4000;
  std::vector<std::vector<int>> runs;
  for (const unsigned threads : {1u, 2u})
  {
    p.run.threads = threads;
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setInputCloud (shape.cloud);
    ASSERT_TRUE (sdau.setParameters (p));
    std::vector<pcl::PointIndices> parts;
    ASSERT_TRUE (sdau.segment (parts));
    EXPECT_EQ (sdau.getProcessedIndices ().size (), 4000u);
    EXPECT_EQ (sdau.getNormals ().size (), 4000u);
    const std::vector<int>& labels = sdau.getPointLabels ();
    ASSERT_EQ (labels.size (), shape.cloud->size ());
    EXPECT_EQ (std::count (labels.begin (), labels.end (), -1), 0);
    std::size_t covered = 0;
    for (const auto& part : parts)
      covered += part.indices.size ();
    EXPECT_EQ (covered, shape.cloud->size ());
    runs.push_back (labels);
  }
  EXPECT_EQ (runs[0], runs[1]);
  const int truth_parts = *std::max_element (shape.labels.begin (), shape.labels.end ()) + 1;
  const int found_parts = *std::max_element (runs[0].begin (), runs[0].end ()) + 1;
  for (int t = 0; t < truth_parts; ++t)
  {
    double best = 0.0;
    for (int f = 0; f < found_parts; ++f)
    {
      std::size_t both = 0, either = 0;
      for (std::size_t i = 0; i < runs[0].size (); ++i)
      {
        both += shape.labels[i] == t && runs[0][i] == f;
        either += shape.labels[i] == t || runs[0][i] == f;
      }
      best = std::max (best, double (both) / double (either));
    }
    EXPECT_GE (best, 0.8) << "true part " << t;
  }
}

TEST (SDAUSteps, ContourPointsOfADiscLieOnItsRim)
{
  const double spacing = 0.02;
  const auto cloud = disc (spacing);
  const float r = static_cast<float> (2.5 * spacing);
  const pcl::Indices contour = findContourPoints (*cloud, r);
  ASSERT_FALSE (contour.empty ());
  std::set<int> sectors;
  for (const auto i : contour)
  {
    const float d = (*cloud)[i].getVector3fMap ().norm ();
    // On the rim: within the jitter plus one spacing of radius 1.
    EXPECT_GT (d, 1.0f - 1.5f * static_cast<float> (spacing)) << "point " << i;
    sectors.insert (static_cast<int> (std::floor ((std::atan2 ((*cloud)[i].y, (*cloud)[i].x) + M_PI) / (2.0 * M_PI) * 36.0)));
  }
  // ... and all around it.
  EXPECT_EQ (sectors.size (), 36u);
  // A ring of about 2 pi / spacing points, not the whole disc.
  EXPECT_LT (contour.size (), 3.0 * 2.0 * M_PI / spacing);
}

TEST (SDAUSteps, HullPointsAndMarkerClustersOfAPlus)
{
  // A plus sign: four arms; the hull touches the four arm ends only.
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  const double s = 0.02;
  for (double x = -1.0; x <= 1.0 + 1e-9; x += s)
    for (double y = -1.0; y <= 1.0 + 1e-9; y += s)
      if (std::abs (x) <= 0.1 + 1e-9 || std::abs (y) <= 0.1 + 1e-9)
        cloud->push_back (pcl::PointXYZ (float (x), float (y), 0.0f));
  const pcl::Indices contour = findContourPoints (*cloud, float (2.5 * s));
  const pcl::Indices hull = findHullPoints (*cloud, contour, float (1.5 * s));
  ASSERT_FALSE (hull.empty ());
  for (const auto i : hull)
    EXPECT_GT (std::max (std::abs ((*cloud)[i].x), std::abs ((*cloud)[i].y)), 0.9f);
  const auto clusters = clusterByDistance (*cloud, hull, float (6 * s), 3);
  ASSERT_EQ (clusters.size (), 4u);
  const pcl::Indices markers = clusterRepresentatives (*cloud, clusters, Eigen::Vector3f::Zero ());
  ASSERT_EQ (markers.size (), 4u);
  std::set<std::pair<int, int>> ends;
  for (const auto m : markers)
    ends.emplace (int (std::lround ((*cloud)[m].x)), int (std::lround ((*cloud)[m].y)));
  EXPECT_EQ (ends, (std::set<std::pair<int, int>>{{-1, 0}, {1, 0}, {0, -1}, {0, 1}}));
}

TEST (SDAUSteps, ClusteringDropsSmallClusters)
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 5; ++i)
    cloud.push_back (pcl::PointXYZ (0.1f * i, 0.0f, 0.0f)); // chain of 5
  cloud.push_back (pcl::PointXYZ (5.0f, 0.0f, 0.0f));       // a lone point
  for (int i = 0; i < 3; ++i)
    cloud.push_back (pcl::PointXYZ (10.0f, 0.1f * i, 0.0f)); // 3 points
  const pcl::Indices all{0, 1, 2, 3, 4, 5, 6, 7, 8};
  const auto clusters = clusterByDistance (cloud, all, 0.15f, 2);
  ASSERT_EQ (clusters.size (), 2u);
  EXPECT_EQ (clusters[0], (pcl::Indices{0, 1, 2, 3, 4}));
  EXPECT_EQ (clusters[1], (pcl::Indices{6, 7, 8}));
  EXPECT_EQ (clusterByDistance (cloud, all, 0.15f, 1).size (), 3u);
  EXPECT_TRUE (findHullPoints (cloud, {0, 1, 2, 3, 4}, 0.1f).empty ()); // collinear
}

namespace
{
// Normals of a cloud of capsules pointing inward (towards the axis of the part a point was
// sampled from) after estimation over normal_k neighbours and orientNormalsOutward over a
// 12-neighbour graph; with measure_noise the noise layer's thickness is passed.
std::size_t
inwardNormals (const sdau_test::LabelledCloud& shape, bool repair,
               const std::vector<sdau_test::Part>& parts = sdau_test::humanoidParts (),
               int normal_k = 12, bool measure_noise = false)
{
  const Knn k = knn (shape.cloud, 12), wide = knn (shape.cloud, normal_k);
  const auto graph = buildKnnGraph (k.nn, k.d2, 0.0);
  pcl::PointCloud<pcl::Normal> normals (shape.cloud->size (), 1);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  for (std::size_t i = 0; i < shape.cloud->size (); ++i)
    ne.computePointNormal (*shape.cloud, wide.nn[i], normals[i].normal_x, normals[i].normal_y,
                           normals[i].normal_z, normals[i].curvature);
  double thickness = 0.0;
  if (measure_noise)
  {
    std::vector<float> variation, variance;
    computeNormalVariation (*shape.cloud, k.nn, variation, variance, 1);
    thickness = layerThickness (*shape.cloud, k.nn, variation, 1);
  }
  const pcl::SDAUParameters defaults;
  if (repair)
    orientNormalsOutward (*shape.cloud, graph, normals, defaults.normals,
                          defaults.noise.rise_threshold * thickness);
  else
    orientNormalsOutward (*shape.cloud, graph, normals);
  std::size_t inward = 0;
  for (std::size_t i = 0; i < shape.cloud->size (); ++i)
  {
    const auto& part = parts[shape.labels[i]];
    const Eigen::Vector3d p = (*shape.cloud)[i].getVector3fMap ().cast<double> ();
    const Eigen::Vector3d ab = part.b - part.a;
    const double t = std::clamp ((p - part.a).dot (ab) / std::max (1e-12, ab.squaredNorm ()), 0.0, 1.0);
    if ((p - (part.a + t * ab)).dot (normals[i].getNormalVector3fMap ().cast<double> ()) <= 0.0)
      ++inward;
  }
  return inward;
}
} // namespace

TEST (SDAUSteps, NormalsPointOutward)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::humanoidParts (), 4000);
  EXPECT_LT (inwardNormals (shape, false), shape.cloud->size () * 3 / 100);
  EXPECT_LT (inwardNormals (shape, true), shape.cloud->size () * 3 / 100);
}

TEST (SDAUSteps, RepairedOrientationKeepsTheHeadOutward)
{
  // With 0.1 % noise one wrong arc at the neck flips the whole head (about 800 normals) on
  // some clouds when the tree alone decides (seeds 1, 3 and 4 here, checked); the repair
  // (neighbours' vote, patches anchored on the convex hull) keeps every cloud outward.
  std::size_t worst_tree = 0;
  for (unsigned seed = 1; seed <= 4; ++seed)
  {
    const auto shape = sdau_test::sampleUnion (sdau_test::humanoidParts (), 8000, seed, 0.001);
    EXPECT_LT (inwardNormals (shape, true), shape.cloud->size () / 100) << "seed " << seed;
    worst_tree = std::max (worst_tree, inwardNormals (shape, false));
  }
  EXPECT_GT (worst_tree, 500u); // the failure the repair is for still happens without it
}

TEST (SDAUSteps, HeavyNoiseNormalsPointOutward)
{
  // 1 % noise (sigma about one spacing), normals over 36 neighbours: an arc rises by noise as
  // much as it runs, so the mirrored rule leaves about half the normals inward; comparing
  // n_u itself on arcs that rise less than 4 noise thicknesses orients them.
  const auto parts = sdau_test::starParts ();
  const auto shape = sdau_test::sampleUnion (parts, 8000, 1, 0.01);
  const std::size_t n = shape.cloud->size ();
  EXPECT_LT (inwardNormals (shape, true, parts, 36, true), n / 50);
  EXPECT_GT (inwardNormals (shape, true, parts, 36, false), n / 4);
}

TEST (SDAUSteps, GeodesicExtremitiesOfAStarAreItsArmTips)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 4000);
  const Knn k = knn (shape.cloud, 12);
  const auto graph = buildKnnGraph (k.nn, k.d2, 0.0);
  std::vector<double> field;
  const pcl::Indices tips = findGeodesicExtremities (graph, 4, 0.1, 10, field);
  ASSERT_EQ (tips.size (), 4u);
  std::set<int> arms;
  for (const auto t : tips)
  {
    EXPECT_GT ((*shape.cloud)[t].getVector3fMap ().norm (), 1.2f);
    arms.insert (shape.labels[t]);
  }
  EXPECT_EQ (arms, (std::set<int>{1, 2, 3, 4}));
}

TEST (SDAUSteps, GrowingStopsAtConcavePointsAndRestarts)
{
  // A path 0-1-...-9 with a stop point at 5: seed 0 grows to 5, a restart covers 6..9.
  std::vector<pcl::decomp::WeightedArc> arcs;
  for (int i = 0; i + 1 < 10; ++i)
    arcs.push_back ({i, i + 1, 1.0});
  const pcl::decomp::CsrGraph graph (10, arcs, true);
  std::vector<char> stop (10, 0);
  stop[5] = 1;
  std::vector<float> curvature (10, 0.0f);
  curvature[9] = 1.0f;
  std::vector<int> labels;
  EXPECT_EQ (growRegions (graph, curvature, stop, {0}, labels), 2);
  EXPECT_EQ (labels, (std::vector<int>{0, 0, 0, 0, 0, 0, 1, 1, 1, 1}));

  // Merging: the boundary 5|6 touches a concave point, so it stays; without it, it goes.
  std::vector<char> concave (10, 0);
  concave[5] = 1;
  std::vector<int> kept = labels;
  EXPECT_EQ (mergeNonConcave (graph, concave, 0.5, 1, kept), 2);
  std::vector<int> merged = labels;
  EXPECT_EQ (mergeNonConcave (graph, std::vector<char> (10, 0), 0.5, 1, merged), 1);
  std::vector<int> small = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1};
  EXPECT_EQ (mergeSmallRegions (graph, 3, small), 1);
}

TEST (SDAUSteps, SeedBySeedGrowthIsThePapers)
{
  // Points 0..11 on a line, 1 apart, a path graph (the arc 6-7 weighs 1.5); a stop point at 6.
  pcl::PointCloud<pcl::PointXYZ> points;
  std::vector<pcl::decomp::WeightedArc> arcs;
  for (int i = 0; i < 12; ++i)
  {
    points.push_back (pcl::PointXYZ (float (i), 0.0f, 0.0f));
    if (i + 1 < 12)
      arcs.push_back ({i, i + 1, i == 6 ? 1.5 : 1.0});
  }
  const pcl::decomp::CsrGraph graph (12, arcs, true);
  std::vector<char> stop (12, 0);
  stop[6] = 1;
  std::vector<float> curvature (12, 0.0f), vkp (12, 0.0f);
  curvature[2] = 3.0f;  // within 2 of marker 0: its seed
  curvature[10] = 2.0f; // the restart beyond the stop point
  std::vector<int> labels;
  // Two markers on one smooth piece give one region (all at once would give two); the
  // stop point joins no region and takes its nearest labelled neighbour's label (5's).
  EXPECT_EQ (growRegionsSeedBySeed (points, graph, curvature, stop, vkp, 0.1, 2.0, {0, 4}, labels), 2);
  EXPECT_EQ (labels, (std::vector<int>{0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1}));
  std::vector<int> at_once;
  EXPECT_EQ (growRegions (graph, curvature, stop, {0, 4}, at_once), 3);

  // The seed is the highest-curvature neighbour: marker 5's ball of radius 2 reaches 7
  // across the stop point 6 (it is walked through the graph, stops included), so with 7 the
  // highest the marker grows the right piece first (label 0) and the left comes from a
  // restart (label 1).
  curvature.assign (12, 0.0f);
  curvature[7] = 3.0f;
  EXPECT_EQ (growRegionsSeedBySeed (points, graph, curvature, stop, vkp, 0.1, 2.0, {5}, labels), 2);
  EXPECT_EQ (labels[11], 0);
  EXPECT_EQ (labels[0], 1);
  // ... with a radius of 0.5 the ball holds marker 5 alone, which seeds the left piece.
  EXPECT_EQ (growRegionsSeedBySeed (points, graph, curvature, stop, vkp, 0.1, 0.5, {5}, labels), 2);
  EXPECT_EQ (labels[0], 0);
  EXPECT_EQ (labels[11], 1);
  // A neighbour seeds only where V_kp is below k_th: with V_kp high on 7 the seed is on the
  // left of the stop point again.
  vkp[7] = 0.5f;
  EXPECT_EQ (growRegionsSeedBySeed (points, graph, curvature, stop, vkp, 0.1, 2.0, {5}, labels), 2);
  EXPECT_EQ (labels[0], 0);
  EXPECT_EQ (labels[11], 1);
  // Markers 0 and 9, one per piece, number the regions in their order; with V_kp high on
  // all of marker 0's ball (0, 1, 2) it seeds nothing and the left piece is a restart.
  curvature.assign (12, 0.0f);
  vkp.assign (12, 0.0f);
  EXPECT_EQ (growRegionsSeedBySeed (points, graph, curvature, stop, vkp, 0.1, 2.0, {0, 9}, labels), 2);
  EXPECT_EQ (labels[0], 0);
  EXPECT_EQ (labels[11], 1);
  for (const int v : {0, 1, 2})
    vkp[v] = 0.5f;
  EXPECT_EQ (growRegionsSeedBySeed (points, graph, curvature, stop, vkp, 0.1, 2.0, {0, 9}, labels), 2);
  EXPECT_EQ (labels[0], 1);
  EXPECT_EQ (labels[11], 0);

  // Stop points that no region reaches from either side form their own region.
  std::vector<char> all_stop (12, 1);
  EXPECT_EQ (growRegionsSeedBySeed (points, graph, curvature, all_stop, {}, 0.1, 2.0, {0}, labels), 1);
  EXPECT_EQ (labels, std::vector<int> (12, 0));
}

namespace
{
// Two sheets z = slope * |x| (a valley, normals up: a concave crease along x = 0) or
// z = -slope * |x| (a ridge, convex), each sheet with its exact upward normal.
void
foldedSheets (double slope, pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud,
              pcl::PointCloud<pcl::Normal>& normals)
{
  cloud.reset (new pcl::PointCloud<pcl::PointXYZ>);
  normals.clear ();
  for (int i = -20; i <= 20; ++i)
    for (int j = -10; j <= 10; ++j)
    {
      const double x = 0.05 * i + 0.025, y = 0.05 * j; // no point on the crease itself
      cloud->push_back (pcl::PointXYZ (float (x), float (y), float (slope * std::abs (x))));
      Eigen::Vector3f n (float (x < 0.0 ? slope : -slope), 0.0f, 1.0f);
      n.normalize ();
      normals.push_back (pcl::Normal (n.x (), n.y (), n.z ()));
    }
}
} // namespace

TEST (SDAUSteps, ConcaveFoldsLieOnTheValleyCrease)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
  pcl::PointCloud<pcl::Normal> normals;
  const double slope = std::tan (35.0 * M_PI / 180.0); // the normals turn by 70 degrees
  foldedSheets (slope, cloud, normals);
  const Knn k = knn (cloud, 8);
  const auto graph = buildKnnGraph (k.nn, k.d2, 0.2);
  const std::vector<char> fold = findConcaveFolds (*cloud, normals, graph, 40.0);
  ASSERT_EQ (fold.size (), cloud->size ());
  std::size_t on_crease = 0, marked_on_crease = 0;
  for (std::size_t i = 0; i < cloud->size (); ++i)
  {
    const double x = std::abs ((*cloud)[i].x);
    if (x > 0.15)
      EXPECT_FALSE (fold[i]) << "far from the crease: " << (*cloud)[i];
    if (x < 0.03)
    {
      ++on_crease;
      marked_on_crease += fold[i] != 0;
    }
  }
  EXPECT_EQ (marked_on_crease, on_crease);
  // A turn below the angle marks nothing.
  const std::vector<char> gentle = findConcaveFolds (*cloud, normals, graph, 80.0);
  EXPECT_EQ (std::count (gentle.begin (), gentle.end (), 1), 0);
}

TEST (SDAUSteps, RidgesPlatesAndUnknownNormalsHaveNoConcaveFolds)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
  pcl::PointCloud<pcl::Normal> normals;
  // Convex ridge: the same turn of the normals, but each end below the other's tangent plane.
  foldedSheets (-std::tan (35.0 * M_PI / 180.0), cloud, normals);
  Knn k = knn (cloud, 8);
  auto graph = buildKnnGraph (k.nn, k.d2, 0.2);
  std::vector<char> fold = findConcaveFolds (*cloud, normals, graph, 40.0);
  EXPECT_EQ (std::count (fold.begin (), fold.end (), 1), 0);

  // A thin plate: two parallel sheets 0.03 apart with opposite outward normals.
  cloud.reset (new pcl::PointCloud<pcl::PointXYZ>);
  normals.clear ();
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j)
      {
        cloud->push_back (pcl::PointXYZ (0.05f * i, 0.05f * j, side ? 0.03f : 0.0f));
        normals.push_back (pcl::Normal (0.0f, 0.0f, side ? 1.0f : -1.0f));
      }
  k = knn (cloud, 8);
  graph = buildKnnGraph (k.nn, k.d2, 0.2);
  fold = findConcaveFolds (*cloud, normals, graph, 40.0);
  EXPECT_EQ (std::count (fold.begin (), fold.end (), 1), 0);

  // Unknown (NaN) normals and a size mismatch mark nothing.
  for (auto& n : normals)
    n.normal_x = n.normal_y = n.normal_z = std::numeric_limits<float>::quiet_NaN ();
  fold = findConcaveFolds (*cloud, normals, graph, 40.0);
  EXPECT_EQ (std::count (fold.begin (), fold.end (), 1), 0);
  fold = findConcaveFolds (*cloud, pcl::PointCloud<pcl::Normal> (), graph, 40.0);
  EXPECT_EQ (fold.size (), cloud->size ());
  EXPECT_EQ (std::count (fold.begin (), fold.end (), 1), 0);
}

TEST (SDAUSteps, RenumberedGraphEqualsTheGraphBuiltInTheNewNumbering)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 1500);
  const Knn k = knn (shape.cloud, 10);
  const std::size_t n = shape.cloud->size ();
  std::vector<pcl::index_t> new_id (n);
  for (std::size_t i = 0; i < n; ++i)
    new_id[i] = static_cast<pcl::index_t> (i);
  std::shuffle (new_id.begin (), new_id.end (), std::mt19937 (7));
  Knn moved;
  moved.nn.resize (n);
  moved.d2.resize (n);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (const auto q : k.nn[i])
      moved.nn[new_id[i]].push_back (new_id[q]);
    moved.d2[new_id[i]] = k.d2[i];
  }
  const auto direct = buildKnnGraph (moved.nn, moved.d2, 0.1);
  const auto renumbered = renumberGraph (buildKnnGraph (k.nn, k.d2, 0.1), new_id);
  EXPECT_EQ (renumbered.offsets (), direct.offsets ());
  EXPECT_EQ (renumbered.targets (), direct.targets ());
  EXPECT_EQ (renumbered.weights (), direct.weights ());
  EXPECT_EQ (renumberGraph (direct, {}).numNodes (), 0u); // wrong size: empty graph
}

TEST (SDAUSteps, GeodesicScanOrderUndoesARenumbering)
{
  // The extremities of a renumbered graph scanned in the original order are the original
  // ones, renumbered; the field too.
  const auto shape = sdau_test::sampleUnion (sdau_test::humanoidParts (), 3000);
  const Knn k = knn (shape.cloud, 12);
  const auto graph = buildKnnGraph (k.nn, k.d2, 0.0);
  const std::size_t n = graph.numNodes ();
  std::vector<pcl::index_t> new_id (n), scan (n);
  for (std::size_t i = 0; i < n; ++i)
    new_id[i] = static_cast<pcl::index_t> (i);
  std::shuffle (new_id.begin (), new_id.end (), std::mt19937 (11));
  for (std::size_t i = 0; i < n; ++i)
    scan[i] = new_id[i]; // original node i comes i-th
  std::vector<double> field, moved_field;
  const pcl::Indices tips = findGeodesicExtremities (graph, 4, 0.05, 10, field);
  const pcl::Indices moved_tips = findGeodesicExtremities (renumberGraph (graph, new_id), 4,
                                                           0.05, 10, moved_field, scan);
  ASSERT_FALSE (tips.empty ());
  ASSERT_EQ (moved_tips.size (), tips.size ());
  for (std::size_t t = 0; t < tips.size (); ++t)
    EXPECT_EQ (moved_tips[t], new_id[tips[t]]);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_NEAR (moved_field[new_id[i]], field[i], 1e-9);
}

TEST (SDAUSteps, PerPointResultsFollowTheProcessedIndices)
{
  // SDAUSegmentation works in a spatial order internally; its per-point results must come
  // back in the order of the processed indices (here every other point, backwards).
  const auto shape = sdau_test::sampleUnion (sdau_test::humanoidParts (), 6000);
  pcl::IndicesPtr indices (new pcl::Indices);
  for (int i = static_cast<int> (shape.cloud->size ()) - 1; i >= 0; i -= 2)
    indices->push_back (i);
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  sdau.setInputCloud (shape.cloud);
  sdau.setIndices (indices);
  std::vector<pcl::PointIndices> parts;
  sdau.segment (parts);
  ASSERT_FALSE (parts.empty ());
  const pcl::Indices& processed = sdau.getProcessedIndices ();
  ASSERT_EQ (processed, *indices);
  const auto& graph = sdau.getKnnGraph ();
  const auto& normals = sdau.getNormals ();
  ASSERT_EQ (graph.numNodes (), processed.size ());
  ASSERT_EQ (normals.size (), processed.size ());
  ASSERT_EQ (sdau.getCurvatures ().size (), processed.size ());
  ASSERT_EQ (sdau.getNormalVariation ().size (), processed.size ());
  double sum_cos = 0.0;
  std::size_t arcs = 0;
  for (std::size_t u = 0; u < graph.numNodes (); ++u)
  {
    const Eigen::Vector3f pu = (*shape.cloud)[processed[u]].getVector3fMap ();
    for (pcl::index_t a = graph.begin (u); a < graph.end (u); ++a)
    {
      const Eigen::Vector3f d = (*shape.cloud)[processed[graph.target (a)]].getVector3fMap () - pu;
      EXPECT_NEAR (graph.weight (a), d.norm (), 1e-5);
      if (a > graph.begin (u))
        EXPECT_LT (graph.target (a - 1), graph.target (a)); // rows sorted
      sum_cos += std::abs (d.normalized ().dot (normals[u].getNormalVector3fMap ()));
      ++arcs;
    }
  }
  // Normals of the right points are nearly perpendicular to the arcs; shuffled ones are not.
  EXPECT_LT (sum_cos / arcs, 0.25);
  const std::vector<int>& labels = sdau.getPointLabels ();
  for (const auto m : sdau.getMarkers ())
    EXPECT_GE (labels[m], 0);
  for (std::size_t i = 0; i < shape.cloud->size (); ++i)
    EXPECT_EQ (labels[i] >= 0, i % 2 == (shape.cloud->size () - 1) % 2) << i;
}

namespace
{
// Points per label.
std::vector<std::size_t>
partSizes (const std::vector<int>& labels, int parts)
{
  std::vector<std::size_t> size (parts, 0);
  for (const int l : labels)
    ++size[l];
  return size;
}
} // namespace

TEST (SDAUSteps, LimbBoundariesMoveToWhereTheCrossSectionWidens)
{
  // The table at 1 % noise, with each leg's upper 40 % given to the top (a limb that stopped
  // short of its blurred crease) or the top within 0.16 of each leg's axis given to the leg
  // (one that ran 3 to 4 spacings over it; the legs' radius is 0.07): the boundary returns
  // to the crease from either side.
  const auto shape = sdau_test::sampleUnion (sdau_test::tableParts (), 8000, 2, 0.01);
  const Knn k = knn (shape.cloud, 20);
  const auto graph = buildKnnGraph (k.nn, k.d2, 0.0);
  const double spacing = meanSpacing (k.nn, k.d2);
  const auto truth = partSizes (shape.labels, 5);
  for (const bool short_limbs : {true, false})
  {
    std::vector<int> labels = shape.labels;
    for (std::size_t i = 0; i < labels.size (); ++i)
    {
      const Eigen::Vector3f p = (*shape.cloud)[i].getVector3fMap ();
      const float dx = std::abs (p.x ()) - 0.8f, dy = std::abs (p.y ()) - 0.45f;
      const bool near_leg = dx * dx + dy * dy < 0.16f * 0.16f;
      if (short_limbs && shape.labels[i] > 0 && p.z () > -0.4f)
        labels[i] = 0;
      if (!short_limbs && shape.labels[i] == 0 && near_leg && p.z () < 0.0f)
        labels[i] = 1 + (p.x () > 0.0f ? 2 : 0) + (p.y () > 0.0f ? 1 : 0);
    }
    ASSERT_GT (sdau_test::randIndexError (labels, shape.labels), 0.05);
    const LimbBoundaryStats stats =
        refine (*shape.cloud, graph, spacing, 30.0, labels);
    EXPECT_EQ (stats.limbs, 4u) << short_limbs;
    EXPECT_EQ (stats.moved, 4u) << short_limbs;
    EXPECT_LT (sdau_test::randIndexError (labels, shape.labels), 0.03) << short_limbs;
    const auto found = partSizes (labels, 5);
    for (int leg = 1; leg < 5; ++leg)
      EXPECT_NEAR (double (found[leg]), double (truth[leg]), 0.1 * truth[leg]) << leg;
  }
}

TEST (SDAUSteps, LimbBoundariesKeepBallsAndInnerParts)
{
  // A ball on a box keeps its boundary to within about a ring (2 spacings): its rings narrow
  // from the equator to the box and widen on it; kNN arcs from the ball's lower cap to the
  // box top widen the rings a little early. The middle of three capsules in a row has two
  // neighbours, so it is no limb, and the fat ends narrow into it: nothing moves.
  const auto ball = sdau_test::sampleUnion (
      {sdau_test::Part::box ({0, 0, 0}, {1.0, 1.0, 0.2}),
       sdau_test::Part::capsule ({0, 0, 0.5}, {0, 0, 0.5}, 0.4)},
      6000, 3, 0.01);
  const auto chain = sdau_test::sampleUnion (
      {sdau_test::Part::capsule ({-1.5, 0, 0}, {-0.5, 0, 0}, 0.3),
       sdau_test::Part::capsule ({-0.5, 0, 0}, {0.5, 0, 0}, 0.1),
       sdau_test::Part::capsule ({0.5, 0, 0}, {1.5, 0, 0}, 0.3)},
      6000, 3, 0.01);
  for (const auto* shape : {&ball, &chain})
  {
    const Knn k = knn (shape->cloud, 20);
    std::vector<int> labels = shape->labels;
    const LimbBoundaryStats stats = refine (*shape->cloud, buildKnnGraph (k.nn, k.d2, 0.0), meanSpacing (k.nn, k.d2), 30.0, labels);
    if (shape == &ball)
    {
      const double found = double (partSizes (labels, 2)[1]);
      const double truth = double (partSizes (shape->labels, 2)[1]);
      EXPECT_NEAR (found, truth, 0.2 * truth);
    }
    else
    {
      EXPECT_EQ (stats.limbs, 2u);
      EXPECT_EQ (stats.moved, 0u);
      EXPECT_EQ (labels, shape->labels);
    }
  }
}

TEST (SDAUSteps, GeodesicNoiseFloorDropsShallowTips)
{
  // A centre with three arms of 30 unit arcs and one of 3: the short arm's tip rises 1.5
  // above the centre in the average geodesic distance (a tenth of the field's range).
  std::vector<pcl::decomp::WeightedArc> arcs;
  int next = 1;
  for (const int length : {30, 30, 30, 3})
  {
    int previous = 0;
    for (int i = 0; i < length; ++i, ++next)
    {
      arcs.push_back ({previous, next, 1.0});
      previous = next;
    }
  }
  const pcl::decomp::CsrGraph graph (next, arcs, true);
  std::vector<double> field;
  const pcl::Indices all = pcl::sdau::detail::findGeodesicExtremities (graph, 4, 0.05, 10, field);
  EXPECT_EQ (all.size (), 4u);
  const pcl::Indices deep =
      pcl::sdau::detail::findGeodesicExtremities (graph, 4, 0.05, 10, field, {}, 2.0);
  ASSERT_EQ (deep.size (), 3u);
  for (const auto t : deep)
    EXPECT_TRUE (t == 30 || t == 60 || t == 90) << t;
}

namespace
{
// Nodes 0..n-1 in regions of ten consecutive nodes.
std::vector<int>
tenPerRegion (int n)
{
  std::vector<int> labels (n);
  for (int i = 0; i < n; ++i)
    labels[i] = i / 10;
  return labels;
}
} // namespace

TEST (SDAUSteps, MergingSkipsPairsThatOnlyTouch)
{
  // Regions 0..9, 10..19, 20..29 on a chain with wide, concave boundaries between neighbours
  // and one non-concave arc from region 0 to region 2: a touch, below 2 arcs.
  std::vector<pcl::decomp::WeightedArc> arcs;
  for (int i = 0; i + 1 < 30; ++i)
    arcs.push_back ({i, i + 1, 1.0});
  for (const int b : {10, 20})
    for (int d = 1; d <= 2; ++d)
      arcs.push_back ({b - 1 - d, b + d, 1.0});
  arcs.push_back ({0, 29, 1.0});
  const pcl::decomp::CsrGraph graph (30, arcs, true);
  std::vector<char> concave (30, 0);
  for (const int b : {10, 20})
    for (int d = -3; d <= 2; ++d)
      concave[b + d] = 1;
  const std::vector<int> labels = tenPerRegion (30);
  std::vector<int> touching = labels;
  EXPECT_EQ (mergeNonConcave (graph, concave, 0.55, 1, touching), 2);
  EXPECT_EQ (touching[0], touching[29]);
  std::vector<int> kept = labels;
  EXPECT_EQ (mergeNonConcave (graph, concave, 0.55, 2, kept), 3);
}

TEST (SDAUSteps, LayerThicknessMeasuresTheNoise)
{
  // A plane sampled on a jittered grid of spacing 0.01 with Gaussian noise across it: the
  // layer is sigma thick while sigma stays below the neighbourhood radius (about 2.5 spacings).
  for (const double sigma : {0.001, 0.004})
  {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
    std::mt19937 rng (5);
    std::normal_distribution<double> across (0.0, sigma);
    std::uniform_real_distribution<double> jitter (-0.003, 0.003);
    for (int x = 0; x < 80; ++x)
      for (int y = 0; y < 80; ++y)
        cloud->push_back (pcl::PointXYZ (float (0.01 * x + jitter (rng)),
                                         float (0.01 * y + jitter (rng)), float (across (rng))));
    const Knn k = knn (cloud, 20);
    std::vector<float> variation, variance;
    computeNormalVariation (*cloud, k.nn, variation, variance, 1);
    EXPECT_NEAR (layerThickness (*cloud, k.nn, variation, 1), sigma, 0.3 * sigma) << sigma;
  }
}

TEST (SDAUSteps, ConfirmedLimbsAreNotMergedIntoTheirBody)
{
  // A body (nodes 0..9) and two limbs (10..19, 20..29), each a chain joined to the body by a
  // concave boundary of 3 arcs (a part boundary), the limbs joined to each other by a flat
  // boundary of 3 arcs: the limbs merge. A flat body-limb boundary merges, unless the limb
  // was confirmed on that body (refineLimbBoundaries' body_of).
  std::vector<pcl::decomp::WeightedArc> arcs;
  for (int i = 0; i < 30; ++i)
    if (i % 10 != 9)
      arcs.push_back ({i, i + 1, 1.0});
  for (int d = 0; d < 3; ++d)
  {
    arcs.push_back ({9 - d, 10 + d, 1.0});  // body - limb 1, concave
    arcs.push_back ({9 - d, 20 + d, 1.0});  // body - limb 2, concave
    arcs.push_back ({19 - d, 29 - d, 1.0}); // limb 1 - limb 2, flat
  }
  const pcl::decomp::CsrGraph graph (30, arcs, true);
  std::vector<char> concave (30, 0);
  for (int d = 0; d < 3; ++d)
    concave[9 - d] = 1;
  const std::vector<int> labels = tenPerRegion (30);
  std::vector<int> merged = labels;
  EXPECT_EQ (mergeNonConcave (graph, concave, 0.55, 1, merged), 2);
  EXPECT_EQ (merged[10], merged[20]);

  std::vector<char> flat (30, 0);
  std::vector<int> all = labels;
  EXPECT_EQ (mergeNonConcave (graph, flat, 0.55, 1, all), 1);
  const std::vector<int> body_of{-1, 0, -1};
  std::vector<int> confirmed = labels;
  EXPECT_EQ (mergeNonConcave (graph, flat, 0.55, 1, confirmed, body_of), 2);
  EXPECT_NE (confirmed[0], confirmed[10]);
  EXPECT_EQ (confirmed[0], confirmed[20]);
}

namespace
{
// The humanoid's torso with its head and legs (parts 0, 1, 2, 3), 1 % noise.
sdau_test::LabelledCloud
torsoHeadLegs ()
{
  const auto all = sdau_test::humanoidParts ();
  return sdau_test::sampleUnion ({all[0], all[1], all[4], all[5]}, 6000, 2, 0.01);
}

struct Graph
{
  pcl::decomp::CsrGraph graph;
  double spacing;
};

Graph
graphOf (const sdau_test::LabelledCloud& shape)
{
  const Knn k = knn (shape.cloud, 20);
  return {buildKnnGraph (k.nn, k.d2, 0.0), meanSpacing (k.nn, k.d2)};
}
} // namespace

// The humanoid's feet: the lowest point of each leg (parts 2 and 3).
pcl::Indices
feetOf (const sdau_test::LabelledCloud& shape)
{
  pcl::Indices feet;
  for (int leg = 2; leg < 4; ++leg)
  {
    pcl::index_t lowest = -1;
    for (std::size_t i = 0; i < shape.labels.size (); ++i)
      if (shape.labels[i] == leg &&
          (lowest < 0 || (*shape.cloud)[i].z < (*shape.cloud)[lowest].z))
        lowest = static_cast<pcl::index_t> (i);
    feet.push_back (lowest);
  }
  return feet;
}

TEST (SDAUSteps, LimbBoundariesFindTheNeckOfABall)
{
  // The head stopped above its equator (441 of its 740 points): it is no tube, but its
  // rings narrow from the equator to the neck and widen on the torso; the boundary moves to
  // the narrowest ring.
  const auto shape = torsoHeadLegs ();
  const Graph g = graphOf (shape);
  std::vector<int> labels = shape.labels;
  for (std::size_t i = 0; i < labels.size (); ++i)
    if (labels[i] == 1 && (*shape.cloud)[i].z < 1.12f)
      labels[i] = 0;
  ASSERT_LT (double (partSizes (labels, 4)[1]), 0.7 * double (partSizes (shape.labels, 4)[1]));
  refine (*shape.cloud, g.graph, g.spacing, 30.0, labels);
  const double truth = double (partSizes (shape.labels, 4)[1]);
  EXPECT_NEAR (double (partSizes (labels, 4)[1]), truth, 0.12 * truth);
  EXPECT_LT (sdau_test::randIndexError (labels, shape.labels), 0.05);
}

TEST (SDAUSteps, LimbBoundariesCutAHeadThatGrewIntoTheTorso)
{
  // The head's part took the torso's top (z > 0.75) and the legs' parts its bottom
  // (z < 0.3), so the head's part is larger than the rest of the torso, its body. Walking
  // from the head's top, the rings narrow at the neck and then widen on the torso beyond the
  // head's equator: the head is cut at its neck and gives the torso back, more than half of
  // the part.
  const auto shape = torsoHeadLegs ();
  const Graph g = graphOf (shape);
  std::vector<int> labels = shape.labels;
  for (std::size_t i = 0; i < labels.size (); ++i)
  {
    const Eigen::Vector3f p = (*shape.cloud)[i].getVector3fMap ();
    if (labels[i] == 0 && p.z () > 0.75f)
      labels[i] = 1;
    else if (labels[i] == 0 && p.z () < 0.3f)
      labels[i] = p.x () < 0.0f ? 2 : 3;
  }
  const auto before = partSizes (labels, 4);
  ASSERT_GT (before[1], before[0]);
  refine (*shape.cloud, g.graph, g.spacing, 40.0, labels);
  const double truth = double (partSizes (shape.labels, 4)[1]);
  EXPECT_NEAR (double (partSizes (labels, 4)[1]), truth, 0.12 * truth);
}

TEST (SDAUSteps, LimbBoundariesGiveBackTheBodyButNoOtherLimb)
{
  // A leg that took the lower half of the torso's right side (740 points, reaching half a
  // leg beyond the crotch) gives it back when the shape's extremities show that no other
  // limb is in it. Two legs in one part keep it: the move would give the body the other
  // foot while part of the fused limb lies beyond the walk.
  const auto shape = torsoHeadLegs ();
  const Graph g = graphOf (shape);
  const pcl::Indices feet = feetOf (shape);
  const double truth = double (partSizes (shape.labels, 4)[3]);
  std::vector<int> labels = shape.labels;
  for (std::size_t i = 0; i < labels.size (); ++i)
    if (labels[i] == 0 && (*shape.cloud)[i].z < 0.4f && (*shape.cloud)[i].x > 0.0f)
      labels[i] = 3;
  ASSERT_GT (double (partSizes (labels, 4)[3]), 1.5 * truth);
  refine (*shape.cloud, g.graph, g.spacing, 30.0, labels, &feet);
  EXPECT_NEAR (double (partSizes (labels, 4)[3]), truth, 0.05 * truth);
  std::vector<int> fused = shape.labels;
  for (auto& l : fused)
    if (l == 3)
      l = 2;
  const auto legs = partSizes (fused, 4)[2];
  refine (*shape.cloud, g.graph, g.spacing, 30.0, fused, &feet);
  EXPECT_EQ (partSizes (fused, 4)[2], legs);
}

TEST (SDAUSteps, LimbBoundariesFollowAnObliqueJunction)
{
  // The generated humanoid with 1 % noise (samples/): its arms meet the shoulders' slope at
  // about 30 degrees through a fillet. From the true parts, a ring cut square to the walk
  // from the hand leaves the top of each arm's root in the torso; the tube's straight
  // extension gives most of it back (ring cut alone: 148 and 158 points wrong, 14 %; with
  // the extension 102 and 106).
  const auto shape = sdau_test::loadSample ("humanoid", "_noise1");
  if (shape.cloud->empty ())
    GTEST_SKIP () << "no generated humanoid in " << SHAPE_DECOMP_SAMPLES_DIR;
  const Graph g = graphOf (shape);
  std::vector<int> labels = shape.labels;
  refine (*shape.cloud, g.graph, g.spacing, 30.0, labels);
  const auto truth = partSizes (shape.labels, 6);
  for (int arm = 2; arm < 4; ++arm)
  {
    std::size_t missed = 0, taken = 0;
    for (std::size_t i = 0; i < labels.size (); ++i)
    {
      missed += shape.labels[i] == arm && labels[i] != arm;
      taken += shape.labels[i] != arm && labels[i] == arm;
    }
    EXPECT_LT (double (missed + taken), 0.11 * double (truth[arm])) << "arm " << arm;
  }
}

TEST (SDAUSteps, LimbBoundariesGrowAShortPieceOfAnArm)
{
  // One arm of the 1 % star with only its tip (x > 1.05) as its part, the rest of it in the
  // ball's: the piece is 8 rings long, shorter than 3 of its radii, and its rings' radius
  // over its own length mixes in its cap; the radius past the cap and over the arm's rings
  // beyond the piece gives the tube, and the boundary moves to where the arm meets the ball.
  // (A piece of 6 rings stays: the arm meets the ball 23 rings from its tip, beyond the
  // window of 40 spacings past the piece's end.)
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 8000, 2, 0.01);
  const Graph g = graphOf (shape);
  std::vector<int> labels = shape.labels;
  for (std::size_t i = 0; i < labels.size (); ++i)
    if (labels[i] == 1 && (*shape.cloud)[i].x < 1.05f)
      labels[i] = 0;
  const double truth = double (partSizes (shape.labels, 5)[1]);
  ASSERT_LT (double (partSizes (labels, 5)[1]), 0.4 * truth);
  refine (*shape.cloud, g.graph, g.spacing, 40.0, labels);
  EXPECT_NEAR (double (partSizes (labels, 5)[1]), truth, 0.1 * truth);
}
