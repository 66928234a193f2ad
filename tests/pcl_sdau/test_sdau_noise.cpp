/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * SDAU under noise: the noise estimate against known sigmas, the noise-adaptive scale's
 * formula by hand, and the invariants of a run with the adaptive scale (every point labelled
 * once, the same labels for any thread count, the true parts of built shapes found).
 */
#include "cloud_fixtures.h"

#include <pcl/segmentation/sdau/detail/noise_estimation.h>
#include <pcl/segmentation/sdau/detail/noise_scale.h>
#include <pcl/segmentation/sdau_segmentation.h>
#include <pcl/segmentation/sdau_parameters.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <algorithm>
#include <map>

namespace
{

// n points uniform on a sphere of the given radius, with Gaussian noise of sigma per
// coordinate (the noise level of the docs: sigma as a fraction of the bbox diagonal).
pcl::PointCloud<pcl::PointXYZ>::Ptr
noisySphere (std::size_t n, double radius, double sigma, unsigned seed)
{
  std::mt19937 rng (seed);
  std::normal_distribution<double> g (0.0, 1.0);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  for (std::size_t i = 0; i < n; ++i)
  {
    Eigen::Vector3d d (g (rng), g (rng), g (rng));
    d = radius * d.normalized ();
    d += sigma * Eigen::Vector3d (g (rng), g (rng), g (rng));
    cloud->push_back (pcl::PointXYZ (float (d.x ()), float (d.y ()), float (d.z ())));
  }
  return cloud;
}

} // namespace

// The estimate of sigma on a smooth closed surface is within 30 % of the truth from 0.1 %
// to 1.5 % of the diagonal (the range of the noise benchmark), and it reports the level
// in the docs' unit.
TEST (SDAUNoiseEstimate, SphereSigmaWithinThirtyPercent)
{
  const double radius = 1.0;
  for (const double level : {0.001, 0.0025, 0.005, 0.01, 0.015})
    for (const unsigned seed : {1u, 2u})
    {
      // The diagonal of the clean sphere's box is 2 sqrt (3) r; noise widens it a little.
      const double sigma = level * 2.0 * std::sqrt (3.0) * radius;
      const auto cloud = noisySphere (10000, radius, sigma, seed);
      const pcl::sdau::SurfaceNoise e = pcl::sdau::detail::estimateSurfaceNoise (*cloud);
      EXPECT_NEAR (e.sigma / sigma, 1.0, 0.3) << level << " seed " << seed;
      EXPECT_NEAR (e.level (), e.sigma / e.diagonal, 1e-12);
      // The noise-free spacing of n uniform points on area A is about 1 / (2 sqrt (n / A)).
      const double spacing = 0.5 / std::sqrt (10000.0 / (4.0 * M_PI * radius * radius));
      EXPECT_NEAR (e.spacing / spacing, 1.0, 0.3) << level << " seed " << seed;
    }
}

// Noise-free samples read far below the lightest benchmark level.
TEST (SDAUNoiseEstimate, CleanCloudReadsNearZero)
{
  const auto cloud = noisySphere (10000, 1.0, 0.0, 3);
  const pcl::sdau::SurfaceNoise e = pcl::sdau::detail::estimateSurfaceNoise (*cloud);
  EXPECT_LT (e.level (), 0.0002);
  EXPECT_GT (e.spacing, 0.0);
}

// Part-built shapes with creases and thin parts: within 30 % at light and medium noise
// (the lower quantile of the fits keeps the creases out).
TEST (SDAUNoiseEstimate, BuiltShapesLightAndMediumNoise)
{
  for (const auto& parts : {sdau_test::tableParts (), sdau_test::starParts (),
                            sdau_test::humanoidParts ()})
    for (const double level : {0.001, 0.0025, 0.005})
    {
      const auto shape = sdau_test::sampleUnion (parts, 10000, 1, level);
      const pcl::sdau::SurfaceNoise e = pcl::sdau::detail::estimateSurfaceNoise (*shape.cloud);
      // sampleUnion's sigma is the level times the clean diagonal; the estimate divides by the
      // noisy one, a little larger: compare sigmas in the clean diagonal's unit.
      EXPECT_NEAR (e.level () / level, 1.0, 0.3) << level;
    }
}

TEST (SDAUNoiseEstimate, TooFewPointsGiveZero)
{
  const auto cloud = noisySphere (20, 1.0, 0.01, 1);
  const pcl::sdau::SurfaceNoise e = pcl::sdau::detail::estimateSurfaceNoise (*cloud);
  EXPECT_EQ (e.sigma, 0.0);
  EXPECT_EQ (e.spacing, 0.0);
}

// noiseScale by hand: floor (m) = gain (sigma / s) (17 / m)^1.5, m the smallest fit with the
// floor at the threshold, clamped to [k + 1, growth_limit (k + 1)].
TEST (SDAUNoiseScale, HandComputedValues)
{
  pcl::sdau::SurfaceNoise e;
  e.spacing = 1.0;
  e.sigma = 1.0;
  // gain 0.18, threshold 0.02: m = 17 (0.18 / 0.02)^(2/3) = 17 * 9^(2/3) = 73.55 -> 74.
  pcl::sdau::detail::NoiseScale s = pcl::sdau::detail::noiseScale (e, 17, 0.02, 0.18, 8.0, 10000);
  EXPECT_EQ (s.fit_neighbours, 74);
  EXPECT_NEAR (s.curvature_floor, 0.18 * std::pow (17.0 / 74.0, 1.5), 1e-12);
  EXPECT_LE (s.curvature_floor, 0.02);
  // Growth limit 2: at most 34 points, the floor left is 0.18 (1/2)^1.5 = 0.0636.
  s = pcl::sdau::detail::noiseScale (e, 17, 0.02, 0.18, 2.0, 10000);
  EXPECT_EQ (s.fit_neighbours, 34);
  EXPECT_NEAR (s.curvature_floor, 0.18 * std::pow (0.5, 1.5), 1e-12);
  // A fit never holds more than the cloud.
  s = pcl::sdau::detail::noiseScale (e, 17, 0.02, 0.18, 8.0, 50);
  EXPECT_EQ (s.fit_neighbours, 50);
  // Light noise: the smallest fit already has its floor below the threshold.
  e.sigma = 0.05; // floor at 17: 0.009
  s = pcl::sdau::detail::noiseScale (e, 17, 0.02, 0.18, 8.0, 10000);
  EXPECT_EQ (s.fit_neighbours, 17);
  EXPECT_NEAR (s.curvature_floor, 0.18 * 0.05, 1e-12);
  // No noise: the kNN fits and no floor.
  e.sigma = 0.0;
  s = pcl::sdau::detail::noiseScale (e, 17, 0.02, 0.18, 8.0, 10000);
  EXPECT_EQ (s.fit_neighbours, 17);
  EXPECT_EQ (s.curvature_floor, 0.0);
}

// The fits grow monotonically with the noise and the floor never rises above the threshold
// while the growth limit is not reached.
TEST (SDAUNoiseScale, MonotoneInNoise)
{
  pcl::sdau::SurfaceNoise e;
  e.spacing = 1.0;
  int last = 0;
  for (double sigma = 0.0; sigma <= 3.0; sigma += 0.05)
  {
    e.sigma = sigma;
    const pcl::sdau::detail::NoiseScale s = pcl::sdau::detail::noiseScale (e, 17, 0.02, 0.18, 8.0, 100000);
    EXPECT_GE (s.fit_neighbours, last) << sigma;
    if (s.fit_neighbours < 8 * 17)
      EXPECT_LE (s.curvature_floor, 0.02 + 1e-12) << sigma;
    last = s.fit_neighbours;
  }
  EXPECT_EQ (last, 8 * 17);
}

namespace
{

pcl::SDAUSegmentation<pcl::PointXYZ>
adaptiveRun (const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, unsigned int threads,
             std::vector<pcl::PointIndices>& parts)
{
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  sdau.setAdaptiveNoiseScale (true);
  sdau.setNumberOfThreads (threads);
  sdau.setInputCloud (cloud);
  sdau.segment (parts);
  return sdau;
}

} // namespace

// With the adaptive scale on noisy clouds: every point in exactly one part, the labels the
// parts give, and the same result with 1, 2 and automatic threads.
TEST (SDAUAdaptiveNoiseScale, EveryPointOnceAndThreadIndependent)
{
  for (const double level : {0.0, 0.005, 0.01})
  {
    const auto shape = sdau_test::sampleUnion (sdau_test::humanoidParts (), 8000, 4, level);
    std::vector<pcl::PointIndices> parts0;
    const auto run0 = adaptiveRun (shape.cloud, 1, parts0);
    ASSERT_FALSE (parts0.empty ()) << level;
    const std::vector<int>& labels = run0.getPointLabels ();
    ASSERT_EQ (labels.size (), shape.cloud->size ());
    std::vector<int> seen (shape.cloud->size (), 0);
    for (std::size_t p = 0; p < parts0.size (); ++p)
      for (const auto i : parts0[p].indices)
      {
        ++seen[i];
        EXPECT_EQ (labels[i], static_cast<int> (p));
      }
    for (std::size_t i = 0; i < seen.size (); ++i)
      ASSERT_EQ (seen[i], 1) << "point " << i << " at " << level;
    if (level > 0.0)
    {
      EXPECT_GT (run0.getNoiseEstimate ().sigma, 0.0);
      EXPECT_GE (run0.getFitNeighbours (), 1);
    }
    for (const unsigned int threads : {2u, 0u})
    {
      std::vector<pcl::PointIndices> parts;
      const auto run = adaptiveRun (shape.cloud, threads, parts);
      EXPECT_EQ (run.getPointLabels (), labels) << level << " threads " << threads;
      EXPECT_EQ (run.getFitNeighbours (), run0.getFitNeighbours ());
      EXPECT_EQ (run.getNoiseEstimate ().sigma, run0.getNoiseEstimate ().sigma);
    }
  }
}

// The fits grow with the estimated noise (the mechanism, not a figure): more neighbours at
// 1 % than at 0.1 %, the kNN size on a clean cloud.
TEST (SDAUAdaptiveNoiseScale, FitsGrowWithNoise)
{
  std::vector<int> sizes;
  for (const double level : {0.0, 0.001, 0.005, 0.01})
  {
    const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 8000, 2, level);
    std::vector<pcl::PointIndices> parts;
    const auto run = adaptiveRun (shape.cloud, 1, parts);
    sizes.push_back (run.getFitNeighbours ());
  }
  for (std::size_t i = 1; i < sizes.size (); ++i)
    EXPECT_GE (sizes[i], sizes[i - 1]) << i;
  EXPECT_GT (sizes.back (), sizes.front ());
}

// Known answer on a shape built of parts: a dumbbell (two balls and a bar) keeps its three
// parts, each found with IoU >= 0.8, through 0.5 % noise on several sampling seeds.
TEST (SDAUAdaptiveNoiseScale, DumbbellPartsFoundUnderNoise)
{
  const std::vector<sdau_test::Part> dumbbell = {
      sdau_test::Part::capsule ({-1.0, 0, 0}, {-1.0, 0, 0}, 0.5),
      sdau_test::Part::capsule ({1.0, 0, 0}, {1.0, 0, 0}, 0.5),
      sdau_test::Part::capsule ({-0.6, 0, 0}, {0.6, 0, 0}, 0.15)};
  for (const double level : {0.0, 0.001, 0.005})
    for (const unsigned seed : {1u, 2u, 3u})
    {
      const auto shape = sdau_test::sampleUnion (dumbbell, 8000, seed, level);
      std::vector<pcl::PointIndices> parts;
      const auto run = adaptiveRun (shape.cloud, 1, parts);
      const std::vector<int>& labels = run.getPointLabels ();
      for (int truth = 0; truth < 3; ++truth)
      {
        // best IoU of the true part with a found part
        std::map<int, std::size_t> overlap;
        std::size_t truth_size = 0;
        for (std::size_t i = 0; i < labels.size (); ++i)
          if (shape.labels[i] == truth)
          {
            ++truth_size;
            ++overlap[labels[i]];
          }
        double best = 0.0;
        for (const auto& [label, both] : overlap)
        {
          const std::size_t found =
              std::count (labels.begin (), labels.end (), label);
          best = std::max (best, double (both) / double (truth_size + found - both));
        }
        EXPECT_GE (best, 0.8) << "part " << truth << " at " << level << " seed " << seed;
      }
    }
}

// The noise setters are fields of SDAUParameters' noise group: they forward to the struct,
// the table knows them by leaf name, and an inadmissible value leaves the field unchanged.
TEST (SDAUNoiseParameters, SettersForwardAndRefuse)
{
  const pcl::SDAUParameters defaults;
  EXPECT_TRUE (defaults.noise.adaptive_scale);
  EXPECT_EQ (defaults.noise.projection_radius, 0.0);

  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  sdau.setProjectionRadius (3.0);
  sdau.setAdaptiveNoiseScale (true);
  sdau.setFitGrowthLimit (4.0);
  sdau.setHeavyNoiseLevel (0.2);
  EXPECT_EQ (sdau.getParameters ().noise.projection_radius, 3.0);
  EXPECT_TRUE (sdau.getParameters ().noise.adaptive_scale);
  EXPECT_EQ (sdau.getParameters ().noise.fit_growth_limit, 4.0);
  EXPECT_EQ (sdau.getParameters ().noise.heavy_noise_level, 0.2);

  sdau.setProjectionRadius (-1.0);
  sdau.setFitGrowthLimit (0.5);
  sdau.setHeavyNoiseLevel (std::nan (""));
  EXPECT_EQ (sdau.getProjectionRadius (), 3.0);
  EXPECT_EQ (sdau.getFitGrowthLimit (), 4.0);
  EXPECT_EQ (sdau.getHeavyNoiseLevel (), 0.2);

  pcl::SDAUParameters p;
  pcl::decomp::ParameterTable table = p.table ();
  for (const char* leaf : {"estimate_reach", "estimate_quantile", "projection_radius",
                           "projection_min_points", "adaptive_scale", "curvature_gain",
                           "fit_growth_limit", "heavy_noise_level"})
  {
    const auto* entry = table.find (leaf);
    ASSERT_NE (entry, nullptr) << leaf;
    EXPECT_EQ (entry->name, std::string ("noise.") + leaf);
  }
  EXPECT_NE (table.set ("estimate_quantile", "0"), std::string ()) << "0 is outside (0, 0.5]";
  EXPECT_NE (table.set ("estimate_quantile", "0.6"), std::string ());
  EXPECT_NE (table.set ("estimate_reach", "1"), std::string ());
  EXPECT_NE (table.set ("projection_min_points", "9"), std::string ());
  EXPECT_EQ (table.set ("adaptive_scale", "yes"), std::string ());
  EXPECT_TRUE (p.noise.adaptive_scale);
}

// The projection step: on a noisy cloud with a radius that holds enough points the steps
// work on moved points, every input point still gets one label, and the result does not
// depend on the thread count; a run without it reports its estimate and no projection.
TEST (SDAUNoiseStep, ProjectionKeepsEveryPointAndThreadIndependent)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 6000, 1, 0.01);
  pcl::SDAUSegmentation<pcl::PointXYZ> plain;
  plain.setInputCloud (shape.cloud);
  std::vector<pcl::PointIndices> parts;
  plain.segment (parts);
  EXPECT_FALSE (plain.getProjected ());
  EXPECT_GT (plain.getNoiseEstimate ().sigma, 0.0);

  std::vector<int> first;
  for (const unsigned int threads : {1u, 2u})
  {
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setProjectionRadius (4.0);
    sdau.setNumberOfThreads (threads);
    sdau.setInputCloud (shape.cloud);
    sdau.segment (parts);
    ASSERT_FALSE (parts.empty ());
    EXPECT_TRUE (sdau.getProjected ());
    std::vector<int> seen (shape.cloud->size (), 0);
    for (const auto& part : parts)
      for (const auto i : part.indices)
        ++seen[i];
    EXPECT_EQ (std::count (seen.begin (), seen.end (), 1), static_cast<long> (seen.size ()));
    if (first.empty ())
      first = sdau.getPointLabels ();
    else
      EXPECT_EQ (sdau.getPointLabels (), first);
  }
}
