/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * The paper presets of the two mesh classes: they differ from the defaults in exactly the
 * fields docs/PAPERS.md lists, and where the docs say a switch changes a result it does.
 */
#include "sample_loading.h"

#include <pcl/mesh_decomp/detail/dual_graph.h>
#include <pcl/mesh_decomp/detail/dual_graph_distance.h>
#include <pcl/mesh_decomp/detail/representatives.h>
#include <pcl/mesh_decomp/mesh_topology.h>
#include <pcl/segmentation/critical_point_decomposition.h>
#include <pcl/segmentation/fuzzy_cut_decomposition.h>

#include <pcl/console/print.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

using pcl::mesh_decomp::TriangleMesh;

namespace
{
/** The names of the parameters whose printed values differ between two tables. */
std::set<std::string>
differences (const pcl::decomp::ParameterTable& a, const pcl::decomp::ParameterTable& b)
{
  const std::vector<std::string> names = a.differences (b);
  return {names.begin (), names.end ()};
}

std::shared_ptr<const TriangleMesh>
sample (const std::string& name, std::vector<int>& truth)
{
  auto mesh = std::make_shared<TriangleMesh> ();
  return test_meshes::loadSample (name, *mesh, truth) ? mesh : nullptr;
}
} // namespace

TEST (PaperPresets, FuzzyDiffersInTheListedFields)
{
  pcl::FuzzyCutParameters defaults, paper = pcl::FuzzyCutParameters::paper ();
  // docs/PAPERS.md, Katz and Tal, "The preset".
  const std::set<std::string> listed = {
      "distances.component_distances", "clustering.gap_exponent",  "clustering.iterations",
      "clustering.hard_update",        "clustering.area_weighted", "clustering.farthest_pair",
      "clustering.average_samples",    "clustering.crumb_retries", "cuts.min_patch_area",
      "cuts.min_boundary_concavity",   "hierarchy.dihedral_spread", "hierarchy.min_patch_faces",
      "hierarchy.split_components",    "merging.leaf_merge_concavity", "merging.leaf_merge_thickness_step"};
  EXPECT_EQ (differences (defaults.table (), paper.table ()), listed);
  EXPECT_EQ (paper.table ().validate (), "");
  pcl::FuzzyCutDecomposition d;
  d.setPaperDefaults ();
  pcl::FuzzyCutParameters copy = d.getParameters ();
  EXPECT_TRUE (differences (copy.table (), paper.table ()).empty ());
}

TEST (PaperPresets, CriticalDiffersInTheListedFields)
{
  pcl::CriticalPointParameters defaults, paper = pcl::CriticalPointParameters::paper ();
  // docs/PAPERS.md, Zhou and Huang, "The preset".
  const std::set<std::string> listed = {"root.root_flood", "subdivision.subdivision_factor", "field.simplification",
                                        "flooding.highest_maximum_last", "flooding.flood_order"};
  EXPECT_EQ (differences (defaults.table (), paper.table ()), listed);
  EXPECT_EQ (paper.table ().validate (), "");
  pcl::CriticalPointDecomposition d;
  d.setPaperDefaults ();
  pcl::CriticalPointParameters copy = d.getParameters ();
  EXPECT_TRUE (differences (copy.table (), paper.table ()).empty ());
}

TEST (PaperPresets, BinarySplitStartsFromTheFarthestPair)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  std::vector<int> truth;
  const auto mesh = sample ("dumbbell", truth);
  ASSERT_TRUE (mesh);
  // The diameter of the dual graph's distances (exact: the bounds close).
  const pcl::mesh_decomp::MeshTopology topology (*mesh);
  const auto geometry = pcl::mesh_decomp::computeFaceGeometry (*mesh);
  const pcl::mesh_decomp::detail::DualGraph dual (*mesh, topology, geometry);
  const pcl::FuzzyCutParameters paper = pcl::FuzzyCutParameters::paper ();
  const pcl::mesh_decomp::detail::DualGraphDistance distance (dual, paper.distances.delta, paper.distances.convex_eta);
  pcl::mesh_decomp::detail::DistanceCache cache (distance.graph ());
  pcl::index_t a = -1, b = -1;
  ASSERT_TRUE (pcl::mesh_decomp::detail::farthestPair (cache, 0, 1000, a, b));
  // Two parts, no iteration: the root's representatives are where the split started.
  for (const bool farthest : {true, false})
  {
    pcl::FuzzyCutDecomposition d;
    d.setPaperDefaults ();
    d.setFarthestPair (farthest);
    d.setNumberOfParts (2);
    d.setMaxIterations (0);
    d.setInputMesh (mesh);
    std::vector<pcl::PointIndices> parts;
    ASSERT_TRUE (d.segment (parts));
    const auto& reps = d.getHierarchy ().node (0).representatives;
    ASSERT_EQ (reps.size (), 2u);
    const std::set<pcl::index_t> got (reps.begin (), reps.end ()), pair = {a, b};
    EXPECT_EQ (got == pair, farthest);
    // Either way the two balls end up apart: the far ends lie in different balls.
    EXPECT_NE (d.getFaceLabels ()[a], d.getFaceLabels ()[b]);
  }
}

TEST (PaperPresets, FuzzyPaperRunsAndPartitions)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  for (const char* name : {"humanoid", "table", "star"})
  {
    std::vector<int> truth;
    const auto mesh = sample (name, truth);
    ASSERT_TRUE (mesh);
    pcl::FuzzyCutDecomposition d;
    d.setPaperDefaults ();
    d.setInputMesh (mesh);
    std::vector<pcl::PointIndices> parts;
    ASSERT_TRUE (d.segment (parts)) << name;
    std::vector<int> seen (mesh->numFaces (), 0);
    for (const auto& p : parts)
      for (const auto f : p.indices)
        ++seen[f];
    EXPECT_TRUE (std::all_of (seen.begin (), seen.end (), [] (int c) { return c == 1; })) << name;
    EXPECT_GE (parts.size (), 2u) << name;
    // Deterministic.
    const auto first = d.getFaceLabels ();
    ASSERT_TRUE (d.segment (parts));
    EXPECT_EQ (first, d.getFaceLabels ()) << name;
  }
}

TEST (PaperPresets, CriticalRootDoesNotFloodInThePaper)
{
  // The star: the automatic root is the tip of an arm. With root_flood (the default) that
  // arm gets a part of its own; in the paper the root is the minimum of mu, floods nothing,
  // and its arm stays with the body: one part fewer, and the root arm's faces share the
  // body's label.
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  std::vector<int> truth;
  const auto mesh = sample ("star", truth);
  ASSERT_TRUE (mesh);
  std::map<bool, std::size_t> parts_of;
  std::map<bool, std::vector<int>> labels_of;
  for (const bool root_flood : {true, false})
  {
    pcl::CriticalPointDecomposition d;
    d.setPaperDefaults ();
    d.setRootFlood (root_flood);
    d.setInputMesh (mesh);
    std::vector<pcl::PointIndices> parts;
    ASSERT_TRUE (d.segment (parts));
    parts_of[root_flood] = parts.size ();
    labels_of[root_flood] = d.getFaceLabels ();
    const auto seeds = d.getSeeds ();
    EXPECT_EQ (std::find (seeds.begin (), seeds.end (), d.getRootVertex ()) != seeds.end (), root_flood);
  }
  EXPECT_EQ (parts_of[true], parts_of[false] + 1);
}

TEST (PaperPresets, CriticalFloodOrderChangesThePaperResult)
{
  // The two flood orders are different rules: on the humanoid the geodesic discs from the
  // tips and the superlevel regions down mu differ in at least some faces.
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  std::vector<int> truth;
  const auto mesh = sample ("humanoid", truth);
  ASSERT_TRUE (mesh);
  std::map<int, std::vector<int>> labels;
  for (const auto order : {pcl::CriticalPointParameters::Flooding::FloodOrder::DECREASING_MU,
                           pcl::CriticalPointParameters::Flooding::FloodOrder::SEED_DISTANCE})
  {
    pcl::CriticalPointDecomposition d;
    d.setPaperDefaults ();
    d.setFloodOrder (order);
    d.setInputMesh (mesh);
    std::vector<pcl::PointIndices> parts;
    ASSERT_TRUE (d.segment (parts));
    labels[static_cast<int> (order)] = d.getFaceLabels ();
  }
  EXPECT_NE (labels[0], labels[1]);
  // With the simplification the order has no effect (the bounds measure radii from the seed).
  std::map<int, std::vector<int>> simplified;
  for (const auto order : {pcl::CriticalPointParameters::Flooding::FloodOrder::DECREASING_MU,
                           pcl::CriticalPointParameters::Flooding::FloodOrder::SEED_DISTANCE})
  {
    pcl::CriticalPointDecomposition d;
    d.setFloodOrder (order);
    d.setInputMesh (mesh);
    std::vector<pcl::PointIndices> parts;
    ASSERT_TRUE (d.segment (parts));
    simplified[static_cast<int> (order)] = d.getFaceLabels ();
  }
  EXPECT_EQ (simplified[0], simplified[1]);
}

TEST (PaperPresets, OneTableMattersBelowTheRootOnly)
{
  // At the root the patch is its component: both distance sources are the same graph, and
  // one level of splits comes out the same. Below it they differ: a patch's faces reach each
  // other around its neighbours in the component's table.
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  std::vector<int> truth;
  const auto mesh = sample ("humanoid", truth);
  ASSERT_TRUE (mesh);
  std::map<int, std::map<bool, std::vector<int>>> labels; // depth -> component -> labels
  for (const int depth : {1, 3})
    for (const bool component : {true, false})
    {
      pcl::FuzzyCutDecomposition d;
      d.setPaperDefaults ();
      d.setMaxDepth (depth);
      d.setComponentDistances (component);
      d.setInputMesh (mesh);
      std::vector<pcl::PointIndices> parts;
      ASSERT_TRUE (d.segment (parts));
      labels[depth][component] = d.getFaceLabels ();
    }
  EXPECT_EQ (labels[1][true], labels[1][false]);
  EXPECT_NE (labels[3][true], labels[3][false]);
}
