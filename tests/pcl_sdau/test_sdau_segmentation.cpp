/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cloud_fixtures.h"

#include <pcl/decomp/label_io.h>
#include <pcl/decomp/part_colors.h>
#include <pcl/segmentation/sdau_segmentation.h>

#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <string>

namespace
{
struct Result
{
  std::vector<int> labels;
  std::size_t parts = 0;
};

// adaptive: the noise-adaptive fit scale (the default); false: the fixed fits that widen
// behind the heavy-noise gate.
Result
segment (const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, bool adaptive = true)
{
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  sdau.setAdaptiveNoiseScale (adaptive);
  sdau.setInputCloud (cloud);
  std::vector<pcl::PointIndices> parts;
  sdau.segment (parts);
  return {sdau.getPointLabels (), parts.size ()};
}

// Parts holding at least 1 % of the points (the benchmark's count of sensible parts).
std::size_t
bigParts (const std::vector<int>& labels)
{
  std::map<int, std::size_t> size;
  for (const int l : labels)
    ++size[l];
  std::size_t count = 0;
  for (const auto& s : size)
    count += s.second * 100 >= labels.size ();
  return count;
}

// Points per (found part, true part): which parts were split or fused, for failure messages.
std::string
confusion (const std::vector<int>& found, const std::vector<int>& truth)
{
  std::map<int, std::map<int, std::size_t>> table;
  for (std::size_t i = 0; i < found.size () && i < truth.size (); ++i)
    ++table[found[i]][truth[i]];
  std::string text;
  for (const auto& row : table)
  {
    text += "\n  part " + std::to_string (row.first) + ":";
    for (const auto& cell : row.second)
      text += " true " + std::to_string (cell.first) + " x " + std::to_string (cell.second);
  }
  return text;
}

// The same parts: every true part overlaps one found part, its own, with an intersection over
// union of at least 0.8. The Rand Index alone let a table keep a leg whose upper half went to
// the top (IoU 0.48, 1-RI 0.044: the top holds 83 % of the points).
void
expectSameParts (const std::vector<int>& found, const std::vector<int>& truth, const char* name)
{
  std::map<int, std::map<int, std::size_t>> overlap;
  std::map<int, std::size_t> found_size, true_size;
  for (std::size_t i = 0; i < found.size () && i < truth.size (); ++i)
  {
    ++overlap[truth[i]][found[i]];
    ++found_size[found[i]];
    ++true_size[truth[i]];
  }
  std::map<int, int> owner; // found part -> the true part it matched
  for (const auto& [t, row] : overlap)
  {
    int best = -1;
    double iou = 0.0;
    for (const auto& [f, common] : row)
    {
      const double u = static_cast<double> (true_size[t] + found_size[f] - common);
      if (static_cast<double> (common) / u > iou)
      {
        iou = static_cast<double> (common) / u;
        best = f;
      }
    }
    EXPECT_GE (iou, 0.8) << name << ": true part " << t;
    EXPECT_TRUE (owner.emplace (best, t).second)
        << name << ": true parts " << owner[best] << " and " << t << " in one part";
  }
}

void
expectParts (const sdau_test::LabelledCloud& shape, std::size_t expected, const char* name)
{
  const Result r = segment (shape.cloud);
  ASSERT_EQ (r.labels.size (), shape.cloud->size ()) << name;
  const std::string table = confusion (r.labels, shape.labels);
  EXPECT_EQ (r.parts, expected) << name << table;
  EXPECT_EQ (bigParts (r.labels), expected) << name;
  expectSameParts (r.labels, shape.labels, name);
}
} // namespace

// The hand-built unions have sharp creases; the table top is a thin plate with sharp convex
// rims. Before the fold rule (setFoldAngle) the head leaked into the torso through arcs
// across the neck's wedge (5 parts), and with a merge threshold of 0.5 the table top stayed
// in two halves along its rim (6 parts, 1-RI 0.27).
TEST (SDAUSegmentation, TableHasFiveParts)
{
  expectParts (sdau_test::sampleUnion (sdau_test::tableParts (), 8000), 5, "table");
}

TEST (SDAUSegmentation, StarHasFiveParts)
{
  expectParts (sdau_test::sampleUnion (sdau_test::starParts (), 8000), 5, "star");
}

TEST (SDAUSegmentation, HumanoidHasSixParts)
{
  expectParts (sdau_test::sampleUnion (sdau_test::humanoidParts (), 8000), 6, "humanoid");
}

TEST (SDAUSegmentation, WithoutFoldsTheHeadLeaks)
{
  // The fold rule is what keeps the head: switched off, the head's region runs down the torso.
  const auto shape = sdau_test::sampleUnion (sdau_test::humanoidParts (), 8000);
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  sdau.setInputCloud (shape.cloud);
  sdau.setFoldAngle (0.0);
  std::vector<pcl::PointIndices> parts;
  sdau.segment (parts);
  EXPECT_LT (parts.size (), 6u);
  EXPECT_GT (sdau_test::randIndexError (sdau.getPointLabels (), shape.labels), 0.05);
}

void
expectPartsWithNoise (double noise)
{
  expectParts (sdau_test::sampleUnion (sdau_test::tableParts (), 8000, 2, noise), 5, "table");
  expectParts (sdau_test::sampleUnion (sdau_test::starParts (), 8000, 2, noise), 5, "star");
  expectParts (sdau_test::sampleUnion (sdau_test::humanoidParts (), 8000, 2, noise), 6,
               "humanoid");
}

TEST (SDAUSegmentation, LightNoiseKeepsTheParts)
{
  // The paper's robustness claim at 0.1 % of the bounding-box diagonal.
  expectPartsWithNoise (0.001);
}

TEST (SDAUSegmentation, HeavyNoiseTableAndStarKeepTheirParts)
{
  // 1 % of the diagonal, sigma about one spacing (now 0.015 and 0.038). Before the limb
  // boundaries (heavy-noise markers already in): table 1-RI 0.100 (the legs' tops went to the top), star 0.072 (the
  // arms' roots went to the body); before the heavy-noise markers the star had 7 parts.
  expectParts (sdau_test::sampleUnion (sdau_test::tableParts (), 8000, 2, 0.01), 5, "table");
  expectParts (sdau_test::sampleUnion (sdau_test::starParts (), 8000, 2, 0.01), 5, "star");
}

// 1 % noise: head, arms and legs each a part of their own (seeds 1 to 8:
// HeavyNoiseHumanoidHasSixPartsOnMostClouds).
TEST (SDAUSegmentation, HeavyNoiseHumanoidKeepsItsParts)
{
  expectParts (sdau_test::sampleUnion (sdau_test::humanoidParts (), 8000, 2, 0.01), 6,
               "humanoid");
}

namespace
{
// The generated samples NAME_cloud[SUFFIX].pcd with NAME_cloud.labels; false when absent.
bool
checkGeneratedSamples (const std::vector<std::string>& suffixes,
                       const std::vector<std::string>& names = {"table", "star", "humanoid"})
{
  const std::filesystem::path dir (SHAPE_DECOMP_SAMPLES_DIR);
  const std::vector<std::pair<std::string, std::size_t>> shapes{
      {"table", 5}, {"star", 5}, {"humanoid", 6}};
  int found = 0;
  for (const auto& [name, expected] : shapes)
    for (const std::string& suffix : suffixes)
    {
      if (std::find (names.begin (), names.end (), name) == names.end ())
        continue;
      const auto pcd = dir / (name + "_cloud" + suffix + ".pcd");
      const auto truth = dir / (name + "_cloud.labels");
      if (!std::filesystem::exists (pcd) || !std::filesystem::exists (truth))
        continue;
      ++found;
      sdau_test::LabelledCloud shape;
      EXPECT_EQ (pcl::io::loadPCDFile (pcd.string (), *shape.cloud), 0) << pcd;
      std::string error;
      EXPECT_TRUE (pcl::decomp::readLabels (truth.string (), shape.labels, error,
                                            static_cast<long> (shape.cloud->size ())))
          << error;
      if (shape.labels.size () == shape.cloud->size ())
        expectParts (shape, expected, pcd.c_str ());
    }
  return found > 0;
}
} // namespace

TEST (SDAUSegmentation, GeneratedSamples)
{
  // Clean and with 0.1 % noise.
  if (!checkGeneratedSamples ({"", "_noise0.1"}))
    GTEST_SKIP () << "no generated samples in " << SHAPE_DECOMP_SAMPLES_DIR;
}

TEST (SDAUSegmentation, GeneratedSamplesOnePercentNoise)
{
  // With 1 % noise (sigma about one spacing): table 1-RI 0.016, star 0.041, humanoid 0.046.
  // The star's arms took 86 to 224 points of the ball each (0.057) while the limb boundaries
  // went by the rings' point counts, which widen gradually where an arm joins the ball; the
  // rings' radius holds the crease to about a ring. The humanoid's arms meet the shoulders
  // obliquely: with the ring cut alone the torso kept about 100 and 150 of their points
  // (0.059); the tube's extension beyond the cut gives them back.
  if (!checkGeneratedSamples ({"_noise1"}))
    GTEST_SKIP () << "no generated samples in " << SHAPE_DECOMP_SAMPLES_DIR;
}

TEST (SDAUSegmentation, HeavyNoiseWidensTheFits)
{
  // With the adaptive scale off, the fits widen to noise_neighbours (k + 1) behind the
  // heavy-noise gate: 1 % of the diagonal on 8000 points (about one spacing) opens it, 0.1 %
  // not. (With the adaptive scale: SDAUAdaptiveNoiseScale.FitsGrowWithNoise.)
  for (const double noise : {0.0, 0.001, 0.01})
  {
    const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 8000, 2, noise);
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setAdaptiveNoiseScale (false);
    sdau.setInputCloud (shape.cloud);
    std::vector<pcl::PointIndices> parts;
    sdau.segment (parts);
    ASSERT_FALSE (parts.empty ());
    // The automatic k, plus the point itself.
    const int k1 =
        static_cast<int> (std::lround (4.0 * std::log10 (double (shape.cloud->size ())))) + 1;
    if (noise < 0.005)
    {
      EXPECT_LT (sdau.getNoiseLevel (), 0.05) << noise;
      EXPECT_EQ (sdau.getFitNeighbours (), k1) << noise;
    }
    else
    {
      EXPECT_GT (sdau.getNoiseLevel (), 0.05);
      EXPECT_EQ (sdau.getFitNeighbours (), 8 * k1);
    }
    sdau.setNoiseNeighbourFactor (1);
    sdau.segment (parts);
    EXPECT_EQ (sdau.getFitNeighbours (), k1) << "factor 1 turns it off";
  }
}

TEST (SDAUSegmentation, OnePercentNoiseTableKeepsItsParts)
{
  const std::filesystem::path dir (SHAPE_DECOMP_SAMPLES_DIR);
  const auto pcd = dir / "table_cloud_noise1.pcd", truth = dir / "table_cloud.labels";
  if (!std::filesystem::exists (pcd) || !std::filesystem::exists (truth))
    GTEST_SKIP () << "no generated samples in " << dir;
  sdau_test::LabelledCloud shape;
  ASSERT_EQ (pcl::io::loadPCDFile (pcd.string (), *shape.cloud), 0);
  std::string error;
  ASSERT_TRUE (pcl::decomp::readLabels (truth.string (), shape.labels, error,
                                        static_cast<long> (shape.cloud->size ())));
  const Result r = segment (shape.cloud);
  EXPECT_EQ (r.parts, 5u);
  EXPECT_EQ (bigParts (r.labels), 5u);
  expectSameParts (r.labels, shape.labels, "table_cloud_noise1");
}

TEST (SDAUSegmentation, OnePercentNoiseLegsReachTheTop)
{
  // Noise blurs the crease where a leg meets the top and the minima rule stops the legs
  // short of it: a quarter to a third of each leg went to the top. The limb boundaries
  // move to where the cross-section widens.
  const auto shape = sdau_test::sampleUnion (sdau_test::tableParts (), 8000, 2, 0.01);
  for (const double window : {0.0, 30.0})
  {
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setInputCloud (shape.cloud);
    sdau.setLimbWindowFactor (window);
    std::vector<pcl::PointIndices> parts;
    sdau.segment (parts);
    const double error = sdau_test::randIndexError (sdau.getPointLabels (), shape.labels);
    if (window > 0.0)
    {
      EXPECT_EQ (parts.size (), 5u);
      EXPECT_LT (error, 0.05) << confusion (sdau.getPointLabels (), shape.labels);
    }
    else
      EXPECT_GT (error, 0.08);
  }
}

namespace
{
// The found part a true part has as its own: its largest found part, when that part holds
// more of it than of any other true part (not fused into another, not split in halves);
// -1 when there is none.
int
ownPart (const std::vector<int>& found, const std::vector<int>& truth, int true_part)
{
  std::map<int, std::size_t> of_truth;
  for (std::size_t i = 0; i < found.size () && i < truth.size (); ++i)
    of_truth[found[i]] += truth[i] == true_part;
  auto largest = [] (const std::map<int, std::size_t>& m) {
    return std::max_element (m.begin (), m.end (), [] (const auto& x, const auto& y) {
             return x.second < y.second;
           })->first;
  };
  const int part = largest (of_truth);
  std::map<int, std::size_t> in_part;
  for (std::size_t i = 0; i < found.size () && i < truth.size (); ++i)
    in_part[truth[i]] += found[i] == part;
  return largest (in_part) == true_part ? part : -1;
}

// True parts found as parts of their own.
int
partsFound (const std::vector<int>& found, const std::vector<int>& truth)
{
  std::map<int, int> parts;
  for (const int t : truth)
    parts[t] = 0;
  int n = 0;
  for (const auto& t : parts)
    n += ownPart (found, truth, t.first) >= 0;
  return n;
}

} // namespace

// Shapes built from parts, at the noise levels the heavy-noise path is for (sigma 0.5 % and
// 1 % of the diagonal, about half to one point spacing), on eight samplings each: every true
// part is found as a part of its own (IoU >= 0.8), whatever the sampling. The star holds it
// on the default (the adaptive scale) and on the fixed scale; the table's thin top splits at
// 0.5 % under the default (docs/BENCHMARKS.md, "The adaptive scale as the default").
void
expectEveryPartUnderHeavyNoise (const char* name, const std::vector<sdau_test::Part>& parts,
                                bool adaptive)
{
  for (const double noise : {0.005, 0.01})
    for (int seed = 1; seed <= 8; ++seed)
    {
      const auto shape = sdau_test::sampleUnion (parts, 8000, seed, noise);
      const Result r = segment (shape.cloud, adaptive);
      const std::string cloud = std::string (name) + " noise " + std::to_string (noise) +
                                " seed " + std::to_string (seed);
      EXPECT_EQ (bigParts (r.labels), parts.size ()) << cloud << confusion (r.labels, shape.labels);
      expectSameParts (r.labels, shape.labels, cloud.c_str ());
    }
}

TEST (SDAUSegmentation, HeavyNoiseStarKeepsEveryPart)
{
  expectEveryPartUnderHeavyNoise ("star", sdau_test::starParts (), true);
}

TEST (SDAUSegmentation, FixedScaleHeavyNoiseStarKeepsEveryPart)
{
  expectEveryPartUnderHeavyNoise ("star", sdau_test::starParts (), false);
}

TEST (SDAUSegmentation, HeavyNoiseHumanoidFindsEveryLimb)
{
  // A marker trapped in a ring of noise-concave points is reseeded: the arm it stands for
  // is not left to the torso.
  const auto shape = sdau_test::sampleUnion (sdau_test::humanoidParts (), 8000, 2, 0.01);
  const Result r = segment (shape.cloud);
  const std::string table = confusion (r.labels, shape.labels);
  EXPECT_EQ (r.parts, 6u) << table;
  EXPECT_EQ (partsFound (r.labels, shape.labels), 6) << table;
  expectSameParts (r.labels, shape.labels, "humanoid seed 2");
}

TEST (SDAUSegmentation, OnePercentNoiseSamplesKeepTheirPartCounts)
{
  // Before the heavy-noise marker rules: star 10 parts, humanoid 5 (its legs merged).
  const std::filesystem::path dir (SHAPE_DECOMP_SAMPLES_DIR);
  const std::vector<std::pair<std::string, std::size_t>> shapes{
      {"table", 5}, {"star", 5}, {"humanoid", 6}};
  for (const auto& [name, expected] : shapes)
  {
    const auto pcd = dir / (name + "_cloud_noise1.pcd"), truth = dir / (name + "_cloud.labels");
    if (!std::filesystem::exists (pcd) || !std::filesystem::exists (truth))
      GTEST_SKIP () << "no generated samples in " << dir;
    sdau_test::LabelledCloud shape;
    ASSERT_EQ (pcl::io::loadPCDFile (pcd.string (), *shape.cloud), 0);
    std::string error;
    ASSERT_TRUE (pcl::decomp::readLabels (truth.string (), shape.labels, error,
                                          static_cast<long> (shape.cloud->size ())));
    const Result r = segment (shape.cloud);
    const std::string table = confusion (r.labels, shape.labels);
    EXPECT_EQ (r.parts, expected) << name << table;
    EXPECT_EQ (bigParts (r.labels), expected) << name;
    EXPECT_EQ (partsFound (r.labels, shape.labels), static_cast<int> (expected)) << name << table;
    EXPECT_LT (sdau_test::randIndexError (r.labels, shape.labels), 0.12) << name << table;
  }
}

TEST (SDAUSegmentation, EveryPointLabelledOnceAndPartsConsistent)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::humanoidParts (), 5000);
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  sdau.setInputCloud (shape.cloud);
  std::vector<pcl::PointIndices> parts;
  sdau.segment (parts);
  ASSERT_FALSE (parts.empty ());
  std::vector<int> seen (shape.cloud->size (), 0);
  for (std::size_t p = 0; p < parts.size (); ++p)
    for (const auto i : parts[p].indices)
    {
      ++seen[i];
      EXPECT_EQ (sdau.getPointLabels ()[i], static_cast<int> (p));
    }
  for (const int s : seen)
    ASSERT_EQ (s, 1);
  const auto labelled = sdau.getLabeledCloud ();
  ASSERT_EQ (labelled->size (), shape.cloud->size ());
  EXPECT_EQ (static_cast<int> ((*labelled)[10].label), sdau.getPointLabels ()[10]);
  // Intermediate results are kept for later stages (skeletons).
  EXPECT_EQ (sdau.getNormals ().size (), shape.cloud->size ());
  EXPECT_EQ (sdau.getCurvatures ().size (), shape.cloud->size ());
  EXPECT_EQ (sdau.getNormalVariation ().size (), shape.cloud->size ());
  EXPECT_EQ (sdau.getKnnGraph ().numNodes (), shape.cloud->size ());
  EXPECT_FALSE (sdau.getMarkers ().empty ());
  EXPECT_FALSE (sdau.getContourPoints ().empty ());
  EXPECT_GT (sdau.getStageTimings ().total, 0.0);
}

TEST (SDAUSegmentation, Deterministic)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::tableParts (), 4000, 5, 0.005);
  const Result a = segment (shape.cloud);
  const Result b = segment (shape.cloud);
  EXPECT_EQ (a.labels, b.labels);
}

TEST (SDAUSegmentation, SameResultWithOneAndTwoThreads)
{
  // Noise makes many points borderline, so any dependence on the thread count would show.
  const auto shape = sdau_test::sampleUnion (sdau_test::humanoidParts (), 12000, 3, 0.005);
  std::vector<pcl::SDAUSegmentation<pcl::PointXYZ>> runs (3);
  const unsigned int threads[] = {1, 2, 0};
  std::vector<std::vector<pcl::PointIndices>> parts (3);
  for (int r = 0; r < 3; ++r)
  {
    runs[r].setNumberOfThreads (threads[r]);
    EXPECT_EQ (runs[r].getNumberOfThreads (), threads[r]);
    runs[r].setInputCloud (shape.cloud);
    runs[r].segment (parts[r]);
    ASSERT_FALSE (parts[r].empty ());
  }
  for (int r = 1; r < 3; ++r)
  {
    EXPECT_EQ (runs[r].getPointLabels (), runs[0].getPointLabels ()) << threads[r];
    EXPECT_EQ (parts[r].size (), parts[0].size ());
    EXPECT_EQ (runs[r].getMarkers (), runs[0].getMarkers ());
    EXPECT_EQ (runs[r].getContourPoints (), runs[0].getContourPoints ());
    EXPECT_EQ (runs[r].getNormalVariation (), runs[0].getNormalVariation ());
    EXPECT_EQ (runs[r].getKnnGraph ().targets (), runs[0].getKnnGraph ().targets ());
    EXPECT_EQ (runs[r].getKnnGraph ().weights (), runs[0].getKnnGraph ().weights ());
    // Bit for bit: the per-point steps must not depend on how the points are shared out.
    const auto& c0 = runs[0].getCurvatures ();
    const auto& c1 = runs[r].getCurvatures ();
    const auto& n0 = runs[0].getNormals ();
    const auto& n1 = runs[r].getNormals ();
    ASSERT_EQ (c0.size (), c1.size ());
    ASSERT_EQ (n0.size (), n1.size ());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < c0.size (); ++i)
      differing += std::memcmp (&c0[i].pc1, &c1[i].pc1, sizeof (float)) != 0 ||
                   std::memcmp (&c0[i].pc2, &c1[i].pc2, sizeof (float)) != 0 ||
                   std::memcmp (n0[i].normal, n1[i].normal, 3 * sizeof (float)) != 0;
    EXPECT_EQ (differing, 0u) << threads[r];
  }
}

TEST (SDAUSegmentation, IndicesRestrictTheInput)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 4000);
  pcl::IndicesPtr indices (new pcl::Indices);
  for (std::size_t i = 0; i < shape.cloud->size (); i += 2)
    indices->push_back (static_cast<pcl::index_t> (i));
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  sdau.setInputCloud (shape.cloud);
  sdau.setIndices (indices);
  std::vector<pcl::PointIndices> parts;
  sdau.segment (parts);
  ASSERT_FALSE (parts.empty ());
  const auto& labels = sdau.getPointLabels ();
  ASSERT_EQ (labels.size (), shape.cloud->size ());
  for (std::size_t i = 0; i < labels.size (); ++i)
    EXPECT_EQ (labels[i] >= 0, i % 2 == 0);
}

TEST (SDAUSegmentation, UserMarkersReplaceComputedOnes)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 4000);
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  sdau.setInputCloud (shape.cloud);
  sdau.setMarkers ({0, 1});
  std::vector<pcl::PointIndices> parts;
  sdau.segment (parts);
  EXPECT_EQ (sdau.getMarkers (), (pcl::Indices{0, 1}));
  EXPECT_TRUE (sdau.getContourPoints ().empty ());
}

TEST (SDAUSegmentation, OtherPointTypesAndSuppliedNormals)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 4000);
  pcl::PointCloud<pcl::PointXYZRGBNormal>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZRGBNormal>);
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
  {
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setInputCloud (shape.cloud);
    std::vector<pcl::PointIndices> parts;
    sdau.segment (parts);
    *normals = sdau.getNormals ();
  }
  for (const auto& p : *shape.cloud)
  {
    pcl::PointXYZRGBNormal q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    cloud->push_back (q);
  }
  pcl::SDAUSegmentation<pcl::PointXYZRGBNormal> sdau;
  sdau.setInputCloud (cloud);
  sdau.setInputNormals (normals);
  sdau.setOrientNormals (false);
  std::vector<pcl::PointIndices> parts;
  sdau.segment (parts);
  EXPECT_EQ (parts.size (), 5u);
}

namespace
{
// The star's points as another XYZ point type (its other fields left at their defaults).
template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr
asPointType (const pcl::PointCloud<pcl::PointXYZ>& xyz)
{
  typename pcl::PointCloud<PointT>::Ptr cloud (new pcl::PointCloud<PointT>);
  for (const auto& p : xyz)
  {
    PointT q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    cloud->push_back (q);
  }
  return cloud;
}

template <typename PointT>
std::vector<int>
labelsOf (const typename pcl::PointCloud<PointT>::Ptr& cloud, const pcl::PointCloud<pcl::Normal>::Ptr& normals = nullptr,
          bool orient = true)
{
  pcl::SDAUSegmentation<PointT> sdau;
  sdau.setInputCloud (cloud);
  if (normals)
    sdau.setInputNormals (normals);
  sdau.setOrientNormals (orient);
  std::vector<pcl::PointIndices> parts;
  sdau.extract (parts);
  return sdau.getPointLabels ();
}
} // namespace

TEST (SDAUSegmentation, EveryXyzPointTypeGivesTheSameParts)
{
  // Types without normals, and with normals left at zero (estimated, as for PointXYZ).
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 3000);
  const std::vector<int> xyz = labelsOf<pcl::PointXYZ> (shape.cloud);
  ASSERT_EQ (xyz.size (), shape.cloud->size ());
  EXPECT_EQ (labelsOf<pcl::PointXYZI> (asPointType<pcl::PointXYZI> (*shape.cloud)), xyz);
  EXPECT_EQ (labelsOf<pcl::PointXYZRGBA> (asPointType<pcl::PointXYZRGBA> (*shape.cloud)), xyz);
  EXPECT_EQ (labelsOf<pcl::PointXYZL> (asPointType<pcl::PointXYZL> (*shape.cloud)), xyz);
  EXPECT_EQ (labelsOf<pcl::PointWithScale> (asPointType<pcl::PointWithScale> (*shape.cloud)), xyz);
  EXPECT_EQ (labelsOf<pcl::PointXYZINormal> (asPointType<pcl::PointXYZINormal> (*shape.cloud)), xyz);
  EXPECT_EQ (labelsOf<pcl::PointSurfel> (asPointType<pcl::PointSurfel> (*shape.cloud)), xyz);
}

TEST (SDAUSegmentation, NormalsComeFromThePointTypeAndSetInputNormalsWins)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 3000);
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
  {
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setInputCloud (shape.cloud);
    std::vector<pcl::PointIndices> parts;
    sdau.segment (parts);
    *normals = sdau.getNormals (); // in input order: no indices were set
  }
  ASSERT_EQ (normals->size (), shape.cloud->size ());
  // The outward normals, as given normals and as the points' own, unoriented: one answer.
  const std::vector<int> given = labelsOf<pcl::PointXYZ> (shape.cloud, normals, false);
  auto with_normals = asPointType<pcl::PointNormal> (*shape.cloud);
  for (std::size_t i = 0; i < with_normals->size (); ++i)
  {
    (*with_normals)[i].normal_x = (*normals)[i].normal_x;
    (*with_normals)[i].normal_y = (*normals)[i].normal_y;
    (*with_normals)[i].normal_z = (*normals)[i].normal_z;
  }
  EXPECT_EQ (labelsOf<pcl::PointNormal> (with_normals, nullptr, false), given);
  // The points' normals flipped inwards: unoriented they give another answer, and
  // setInputNormals with the outward ones wins over them.
  auto flipped = with_normals;
  flipped.reset (new pcl::PointCloud<pcl::PointNormal> (*with_normals));
  for (auto& p : *flipped)
  {
    p.normal_x = -p.normal_x;
    p.normal_y = -p.normal_y;
    p.normal_z = -p.normal_z;
  }
  EXPECT_NE (labelsOf<pcl::PointNormal> (flipped, nullptr, false), given);
  EXPECT_EQ (labelsOf<pcl::PointNormal> (flipped, normals, false), given);
}

TEST (SDAUSegmentation, ColoredCloudsFollowTheLabels)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::tableParts (), 3000);
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  EXPECT_EQ (sdau.getColoredCloud (), nullptr);
  sdau.setInputCloud (shape.cloud);
  pcl::IndicesPtr indices (new pcl::Indices);
  for (std::size_t i = 0; i < shape.cloud->size (); ++i)
    if (i % 10 != 0) // every tenth point outside the indices: no part
      indices->push_back (static_cast<pcl::index_t> (i));
  sdau.setIndices (indices);
  std::vector<pcl::PointIndices> parts;
  sdau.extract (parts);
  ASSERT_GE (parts.size (), 2u);
  const auto rgb = sdau.getColoredCloud ();
  const auto rgba = sdau.getColoredCloudRGBA ();
  ASSERT_TRUE (rgb && rgba);
  ASSERT_EQ (rgb->size (), shape.cloud->size ());
  ASSERT_EQ (rgba->size (), shape.cloud->size ());
  const std::vector<int>& labels = sdau.getPointLabels ();
  for (std::size_t i = 0; i < shape.cloud->size (); ++i)
  {
    const auto c = pcl::decomp::partColor (labels[i]);
    EXPECT_EQ ((*rgb)[i].x, (*shape.cloud)[i].x);
    EXPECT_EQ ((*rgb)[i].z, (*shape.cloud)[i].z);
    EXPECT_EQ ((*rgb)[i].r, c[0]);
    EXPECT_EQ ((*rgb)[i].g, c[1]);
    EXPECT_EQ ((*rgb)[i].b, c[2]);
    EXPECT_EQ ((*rgba)[i].rgba & 0xffffffu, (*rgb)[i].rgba & 0xffffffu);
    EXPECT_EQ ((*rgba)[i].a, 255);
    EXPECT_EQ (labels[i] < 0, i % 10 == 0);
  }
  // Each part its own colour.
  std::set<std::uint32_t> colours;
  for (const auto& part : parts)
    colours.insert ((*rgb)[part.indices[0]].rgba & 0xffffffu);
  EXPECT_EQ (colours.size (), parts.size ());
}

TEST (SDAUSegmentation, BadInputGivesEmptyResults)
{
  std::vector<pcl::PointIndices> parts;
  auto expectEmpty = [&] (pcl::SDAUSegmentation<pcl::PointXYZ>& sdau, const char* what) {
    parts.assign (3, pcl::PointIndices ());
    sdau.segment (parts);
    EXPECT_TRUE (parts.empty ()) << what;
    EXPECT_TRUE (sdau.getPointLabels ().empty ()) << what;
    EXPECT_TRUE (sdau.getMarkers ().empty ()) << what;
  };
  {
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    expectEmpty (sdau, "no input");
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr empty (new pcl::PointCloud<pcl::PointXYZ>);
  {
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setInputCloud (empty);
    expectEmpty (sdau, "empty");
  }
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 2000);
  {
    pcl::PointCloud<pcl::PointXYZ>::Ptr nan (new pcl::PointCloud<pcl::PointXYZ> (*shape.cloud));
    (*nan)[7].x = std::numeric_limits<float>::quiet_NaN ();
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setInputCloud (nan);
    expectEmpty (sdau, "NaN point");
  }
  {
    pcl::PointCloud<pcl::PointXYZ>::Ptr same (new pcl::PointCloud<pcl::PointXYZ>);
    for (int i = 0; i < 100; ++i)
      same->push_back (pcl::PointXYZ (1.0f, 2.0f, 3.0f));
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setInputCloud (same);
    expectEmpty (sdau, "all points coincident");
  }
  {
    // Fewer points than the smallest k + 1 (7); a larger given k is clamped to n - 1
    // (BadCloudInput.NeighboursBeyondTheCloudAreClamped).
    pcl::PointCloud<pcl::PointXYZ>::Ptr few (new pcl::PointCloud<pcl::PointXYZ>);
    for (int i = 0; i < 6; ++i)
      few->push_back ((*shape.cloud)[i]);
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setInputCloud (few);
    sdau.setNumberOfNeighbours (10);
    expectEmpty (sdau, "fewer points than k");
  }
  {
    pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal> (10, 1));
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setInputCloud (shape.cloud);
    sdau.setInputNormals (normals);
    expectEmpty (sdau, "mismatched normals");
  }
  {
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setConcavityThreshold (-1.0); // refused: the parameter keeps its value
    EXPECT_EQ (sdau.getConcavityThreshold (), pcl::SDAUParameters ().growing.concavity_threshold);
  }
}

TEST (SDAUSegmentation, DuplicatePointsAreHandled)
{
  // Every point twice: still a decomposition, and both copies share their part. (The part
  // count is not checked: the copies halve the effective neighbourhood.)
  auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 3000);
  const std::size_t n = shape.cloud->size ();
  for (std::size_t i = 0; i < n; ++i)
    shape.cloud->push_back ((*shape.cloud)[i]);
  const Result r = segment (shape.cloud);
  ASSERT_EQ (r.labels.size (), 2 * n);
  EXPECT_GE (r.parts, 1u);
  std::size_t same = 0;
  for (std::size_t i = 0; i < n; ++i)
    same += r.labels[i] == r.labels[i + n];
  EXPECT_GT (same, n * 99 / 100);
}

TEST (SDAUSegmentation, ProgressNeverGoesBackAndAStopSpoilsNothing)
{
  const auto table = sdau_test::sampleUnion (sdau_test::tableParts (), 3000, 7);
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  sdau.setInputCloud (table.cloud);
  std::vector<pcl::PointIndices> parts;
  ASSERT_TRUE (sdau.segment (parts));
  const std::vector<int> silent = sdau.getPointLabels ();

  std::vector<std::pair<std::string, double>> reports;
  std::size_t stop_at = 0; // 0: never
  sdau.setProgressCallback ([&] (const std::string& stage, double fraction) {
    reports.emplace_back (stage, fraction);
    return stop_at == 0 || reports.size () < stop_at;
  });
  ASSERT_TRUE (sdau.segment (parts));
  EXPECT_EQ (sdau.getPointLabels (), silent) << "the callback changed the result";
  ASSERT_GT (reports.size (), 3u);
  for (std::size_t i = 1; i < reports.size (); ++i)
    EXPECT_GE (reports[i].second, reports[i - 1].second) << reports[i].first;
  EXPECT_EQ (reports.front ().second, 0.0);
  EXPECT_EQ (reports.back (), (std::pair<std::string, double> ("done", 1.0)));

  const std::size_t calls = reports.size ();
  for (const std::size_t stop : {std::size_t (1), calls / 2, calls})
  {
    reports.clear ();
    stop_at = stop;
    EXPECT_FALSE (sdau.segment (parts)) << "stop " << stop;
    EXPECT_TRUE (sdau.getCancelled ());
    EXPECT_EQ (reports.size (), stop) << "reports after the stop";
    EXPECT_TRUE (parts.empty ());
    EXPECT_TRUE (sdau.getPointLabels ().empty ());
    EXPECT_EQ (sdau.getColoredCloud (), nullptr);
    stop_at = 0;
    ASSERT_TRUE (sdau.segment (parts));
    EXPECT_FALSE (sdau.getCancelled ());
    EXPECT_EQ (sdau.getPointLabels (), silent) << "after a stop at " << stop;
  }
  // Bad input is a false return too, not only empty parts.
  sdau.setInputCloud (pcl::PointCloud<pcl::PointXYZ>::Ptr (new pcl::PointCloud<pcl::PointXYZ>));
  EXPECT_FALSE (sdau.segment (parts));
  EXPECT_FALSE (sdau.getCancelled ());
}
