/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * The parameter structs of SDAUSegmentation and SDAUSkeletonExtraction: one name per
 * parameter, every value range-checked, printouts that read back, setters that forward.
 */
#include "cloud_fixtures.h"

#include <pcl/segmentation/sdau_parameters.h>
#include <pcl/segmentation/sdau_segmentation.h>
#include <pcl/segmentation/sdau_skeleton.h>
#include <pcl/segmentation/sdau_skeleton_parameters.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>
#include <string>

namespace
{
using Table = pcl::decomp::ParameterTable;

template <typename Params>
std::string
printed (Params p, bool docs = false)
{
  std::ostringstream out;
  p.table ().print (out, docs);
  return out.str ();
}

bool
snakeCase (const std::string& s)
{
  if (s.empty () || !std::islower (static_cast<unsigned char> (s[0])))
    return false;
  for (const char c : s)
    if (!(std::islower (static_cast<unsigned char> (c)) || std::isdigit (static_cast<unsigned char> (c)) ||
          c == '_'))
      return false;
  return true;
}

// Every entry: "group.field" in snake case, a unique leaf, a doc, a range; the defaults are
// admissible.
template <typename Params>
void
expectWellFormed ()
{
  Params p;
  const Table t = p.table ();
  EXPECT_EQ (t.validate (), "");
  std::set<std::string> leaves;
  for (const auto& e : t.entries ())
  {
    const auto dot = e.name.find ('.');
    ASSERT_NE (dot, std::string::npos) << e.name;
    EXPECT_TRUE (snakeCase (e.name.substr (0, dot))) << e.name;
    EXPECT_TRUE (snakeCase (e.leaf ())) << e.name;
    EXPECT_TRUE (leaves.insert (e.leaf ()).second) << "leaf " << e.leaf () << " twice";
    EXPECT_EQ (t.find (e.leaf ()), &e) << e.name;
    EXPECT_GT (e.doc.size (), 10u) << e.name;
    EXPECT_FALSE (e.range.empty ()) << e.name;
  }
}

// Ends of a printed numeric range "[a, b]", "(a, b)" and so on (infinite ends: no value).
bool
rangeEnds (const std::string& range, double& lo, double& hi)
{
  if (range.empty () || (range[0] != '[' && range[0] != '('))
    return false;
  const auto comma = range.find (", ");
  const auto close = range.find_first_of ("])");
  if (comma == std::string::npos || close == std::string::npos)
    return false;
  const std::string a = range.substr (1, comma - 1), b = range.substr (comma + 2, close - comma - 2);
  lo = a == "-inf" ? -INFINITY : std::stod (a);
  hi = b == "inf" ? INFINITY : std::stod (b);
  return true;
}

// Every numeric entry refuses NaN and the values beyond its ends, and keeps its value.
template <typename Params>
void
expectRangeChecked ()
{
  Params p;
  const Table t = p.table ();
  const std::string before = printed (p);
  for (const auto& e : t.entries ())
  {
    if (e.kind != Table::Kind::REAL && e.kind != Table::Kind::INTEGER)
      continue;
    EXPECT_NE (t.set (e.name, "nan"), "") << e.name;
    double lo = 0.0, hi = 0.0;
    ASSERT_TRUE (rangeEnds (e.range, lo, hi)) << e.name << ": " << e.range;
    // Integers as integers: "5.000000" would be refused for its form, not its value.
    const auto text = [&] (double v) {
      return e.kind == Table::Kind::INTEGER ? std::to_string (static_cast<long long> (v))
                                            : pcl::decomp::parameter_text::formatReal (v);
    };
    // A value admitted beside the range ("[1, 100] or 0 (automatic)") is no test.
    const auto outside = [&] (double v) {
      return e.range.find (" or " + text (v)) == std::string::npos;
    };
    if (std::isfinite (lo) && outside (lo - 1.0))
      EXPECT_NE (t.set (e.name, text (lo - 1.0)), "") << e.name;
    if (std::isfinite (hi) && outside (hi + 1.0))
      EXPECT_NE (t.set (e.name, text (hi + 1.0)), "") << e.name;
    EXPECT_EQ (t.set (e.name, e.get ()), "") << e.name; // its own value reads back
    if (e.range[0] == '(')
      EXPECT_NE (t.set (e.name, text (lo)), "") << e.name;
  }
  EXPECT_EQ (printed (p), before);
}
} // namespace

TEST (SDAUParameters, TablesAreWellFormed)
{
  expectWellFormed<pcl::SDAUParameters> ();
  expectWellFormed<pcl::SDAUSkeletonParameters> ();
}

TEST (SDAUParameters, EveryNumberIsRangeChecked)
{
  expectRangeChecked<pcl::SDAUParameters> ();
  expectRangeChecked<pcl::SDAUSkeletonParameters> ();
}

TEST (SDAUParameters, PrintoutReadsBackExactly)
{
  pcl::SDAUParameters a;
  a.markers.contour_radius = 0.1 + 0.2;
  a.markers.marker_source = pcl::SDAUParameters::MarkerSource::CONTOUR;
  a.markers.core_marker = false;
  a.noise.measured_rings = 7;
  a.run.threads = 0;
  std::stringstream text (printed (a, true));
  pcl::SDAUParameters b;
  EXPECT_EQ (b.table ().read (text), "");
  EXPECT_EQ (printed (b), printed (a));
  EXPECT_EQ (b.markers.contour_radius, a.markers.contour_radius);

  pcl::SDAUSkeletonParameters c;
  c.smoothing.smoothing_angle = 0.7;
  c.loops.find_loops = false;
  std::stringstream skeleton_text (printed (c, true));
  pcl::SDAUSkeletonParameters d;
  EXPECT_EQ (d.table ().read (skeleton_text), "");
  EXPECT_EQ (printed (d), printed (c));
}

TEST (SDAUParameters, AutomaticNeighbours)
{
  // round (4 log10 n), clamped to [10, 30].
  pcl::SDAUParameters p;
  EXPECT_EQ (p.neighboursFor (100), 10);
  EXPECT_EQ (p.neighboursFor (400), 10);
  EXPECT_EQ (p.neighboursFor (1000), 12);
  EXPECT_EQ (p.neighboursFor (2000), 13);
  EXPECT_EQ (p.neighboursFor (10000), 16);
  EXPECT_EQ (p.neighboursFor (1000000), 24);
  EXPECT_EQ (p.neighboursFor (100000000), 30);
  p.graph.neighbours = 7;
  EXPECT_EQ (p.neighboursFor (1000000), 7);
}

TEST (SDAUParameters, SettersForwardToTheStruct)
{
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  EXPECT_EQ (printed (sdau.getParameters ()), printed (pcl::SDAUParameters ()));
  sdau.setContourRadiusFactor (3.0);
  sdau.setMarkerSource (pcl::SDAUParameters::MarkerSource::GEODESIC);
  sdau.setLimbWindowFactor (12.0);
  sdau.setNumberOfThreads (2);
  EXPECT_EQ (sdau.getParameters ().markers.contour_radius, 3.0);
  EXPECT_EQ (sdau.getParameters ().markers.marker_source, pcl::SDAUParameters::MarkerSource::GEODESIC);
  EXPECT_EQ (sdau.getParameters ().noise.limb_window, 12.0);
  EXPECT_EQ (sdau.getParameters ().run.threads, 2u);
  sdau.setContourRadiusFactor (std::nan (""));
  EXPECT_EQ (sdau.getContourRadiusFactor (), 3.0);

  pcl::SDAUSkeletonExtraction<pcl::PointXYZ> skeleton;
  EXPECT_EQ (printed (skeleton.getParameters ()), printed (pcl::SDAUSkeletonParameters ()));
  skeleton.setStepFactor (0.25);
  skeleton.setFindLoops (false);
  EXPECT_EQ (skeleton.getParameters ().contraction.step_factor, 0.25);
  EXPECT_FALSE (skeleton.getParameters ().loops.find_loops);
  skeleton.setStepFactor (-1.0);
  EXPECT_EQ (skeleton.getStepFactor (), 0.25);
}

TEST (SDAUParameters, ARunIsReproducibleFromItsPrintout)
{
  const auto shape = sdau_test::sampleUnion (sdau_test::starParts (), 2000);
  pcl::SDAUParameters p;
  p.markers.views = 2;
  p.growing.concave_penalty = 10.0;
  p.merging.min_part_fraction = 0.02;
  pcl::SDAUSegmentation<pcl::PointXYZ> first;
  ASSERT_TRUE (first.setParameters (p));
  first.setInputCloud (shape.cloud);
  std::vector<pcl::PointIndices> parts;
  first.segment (parts);
  ASSERT_FALSE (parts.empty ());

  std::stringstream text (printed (first.getParameters (), true));
  pcl::SDAUParameters q;
  ASSERT_EQ (q.table ().read (text), "");
  pcl::SDAUSegmentation<pcl::PointXYZ> second;
  ASSERT_TRUE (second.setParameters (q));
  second.setInputCloud (shape.cloud);
  second.segment (parts);
  EXPECT_EQ (second.getPointLabels (), first.getPointLabels ());
}

namespace
{
/** The names of the parameters whose printed values differ between two tables. */
std::set<std::string>
differences (const Table& a, const Table& b)
{
  const std::vector<std::string> names = a.differences (b);
  return {names.begin (), names.end ()};
}
} // namespace

TEST (SDAUParameters, PaperPresetDiffersInTheListedFields)
{
  pcl::SDAUParameters defaults, paper = pcl::SDAUParameters::paper ();
  // docs/PAPERS.md, SDAU, "The preset".
  const std::set<std::string> listed = {
      "graph.neighbour_radius_factor", "normals.repair_orientation", "markers.marker_source",
      "growing.noise_factor",          "growing.concave_penalty",    "growing.unit_points",
      "growing.variation_threshold",   "growing.fold_angle",         "growing.seed_by_seed",
      "merging.merge_concave_fraction", "merging.min_part_fraction", "noise.heavy_noise_level",
      "noise.adaptive_scale"};
  EXPECT_EQ (differences (defaults.table (), paper.table ()), listed);
  EXPECT_EQ (paper.table ().validate (), "");
  // The normal-variation constraint is in effect: k_p reaches 1/3 at most.
  EXPECT_LT (paper.growing.variation_threshold, 1.0 / 3.0);
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
  sdau.setNumberOfThreads (2);
  sdau.setPaperDefaults ();
  pcl::SDAUParameters set = sdau.getParameters ();
  EXPECT_EQ (differences (set.table (), paper.table ()), std::set<std::string>{"run.threads"});
}

TEST (SDAUParameters, PaperPresetLabelsEveryPointOnceAndDiffersFromTheDefault)
{
  // A star and a table built from parts: the paper's growth labels every point once, is
  // deterministic and the same on 1 and 2 threads, and (no merging, one seed per smooth
  // piece) does not give the default's labels.
  for (const auto& parts : {sdau_test::starParts (), sdau_test::tableParts ()})
  {
    const auto shape = sdau_test::sampleUnion (parts, 3000);
    std::vector<int> labels[2];
    for (const unsigned threads : {1u, 2u})
    {
      pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
      sdau.setPaperDefaults ();
      sdau.setNumberOfThreads (threads);
      sdau.setInputCloud (shape.cloud);
      std::vector<pcl::PointIndices> found;
      sdau.segment (found);
      ASSERT_FALSE (found.empty ());
      std::vector<int> seen (shape.cloud->size (), 0);
      for (const auto& p : found)
        for (const auto i : p.indices)
          ++seen[i];
      EXPECT_EQ (std::count (seen.begin (), seen.end (), 1), static_cast<long> (seen.size ()));
      labels[threads - 1] = sdau.getPointLabels ();
    }
    EXPECT_EQ (labels[0], labels[1]);
    pcl::SDAUSegmentation<pcl::PointXYZ> improved;
    improved.setInputCloud (shape.cloud);
    std::vector<pcl::PointIndices> found;
    improved.segment (found);
    EXPECT_NE (improved.getPointLabels (), labels[0]);
  }
}
