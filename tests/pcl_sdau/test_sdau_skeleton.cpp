/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * Skeletons and semantic graphs of labelled clouds: the committed sample shapes with their
 * ground-truth labels, and shapes built from capsules with exact oracles.
 */
#include "cloud_fixtures.h"
#include "sample_clouds.h"

#include <pcl/decomp/dijkstra.h>
#include <pcl/segmentation/sdau/detail/centrality.h>
#include <pcl/segmentation/sdau/impl/knn_graph.h>
#include <pcl/segmentation/sdau/detail/skeleton_simplification.h>
#include <pcl/segmentation/sdau/detail/skeleton_smoothing.h>
#include <pcl/segmentation/sdau_skeleton.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace
{
using Extraction = pcl::SDAUSkeletonExtraction<pcl::PointXYZ>;
using pcl::sdau::SemanticEdge;
using pcl::sdau::SemanticGraph;
using pcl::sdau::Skeleton;

using sdau_test::loadSample;

/** The sample when present, otherwise the shape built from capsules (same part layout). */
sdau_test::LabelledCloud
sampleOrFixture (const std::string& name, const std::vector<sdau_test::Part>& parts)
{
  sdau_test::LabelledCloud c = loadSample (name);
  if (c.cloud->empty ())
    c = sdau_test::sampleUnion (parts, 8000, 7);
  return c;
}

bool
run (const sdau_test::LabelledCloud& c, Extraction& x)
{
  x.setInputCloud (c.cloud);
  x.setPointLabels (c.labels);
  return x.compute ();
}

int
edgeKindCount (const SemanticGraph& g, int kind)
{
  int count = 0;
  for (const auto& e : g.edges)
    count += e.kind == kind ? 1 : 0;
  return count;
}

/** A star: one hub of degree leaves, every other node a leaf joined to the hub only. */
void
expectStar (const SemanticGraph& g, int hub_label, int leaves)
{
  ASSERT_EQ (static_cast<int> (g.nodes.size ()), leaves + 1);
  const int hub = g.nodeOfLabel (hub_label);
  ASSERT_GE (hub, 0);
  EXPECT_EQ (g.core, hub);
  EXPECT_EQ (g.degree (hub), leaves);
  EXPECT_EQ (static_cast<int> (g.edges.size ()), leaves);
  for (const auto& e : g.edges)
  {
    EXPECT_NE (e.source, e.target);
    EXPECT_TRUE (e.source == hub || e.target == hub)
        << "edge " << g.nodes[e.source].label << "-" << g.nodes[e.target].label;
  }
  EXPECT_EQ (g.cycleRank (), 0);
  EXPECT_TRUE (g.loops.empty ());
}

} // namespace

TEST (SDAUSkeleton, HumanoidIsAStarAroundTheTorso)
{
  const auto c = sampleOrFixture ("humanoid", sdau_test::humanoidParts ());
  Extraction x;
  ASSERT_TRUE (run (c, x));
  const SemanticGraph& g = x.getSemanticGraph ();
  expectStar (g, 0, 5);
  EXPECT_EQ (edgeKindCount (g, SemanticEdge::SKELETON), 5);
  // Every limb's marker reaches O through exactly one joint.
  const Skeleton& s = x.getSimplifiedSkeleton ();
  EXPECT_GE (s.branches.size (), 5u);
  EXPECT_EQ (c.labels[x.getCorePoint ()], 0); // O on the torso
}

TEST (SDAUSkeleton, TableIsTheTopWithFourLegs)
{
  const auto c = sampleOrFixture ("table", sdau_test::tableParts ());
  Extraction x;
  ASSERT_TRUE (run (c, x));
  expectStar (x.getSemanticGraph (), 0, 4);
}

TEST (SDAUSkeleton, StarIsTheBodyWithFourArms)
{
  const auto c = sampleOrFixture ("star", sdau_test::starParts ());
  Extraction x;
  ASSERT_TRUE (run (c, x));
  expectStar (x.getSemanticGraph (), 0, 4);
}

TEST (SDAUSkeleton, CupHandleIsALoop)
{
  const auto c = loadSample ("cup");
  if (c.cloud->empty ())
    GTEST_SKIP () << "samples/cup_cloud.pcd not present";
  Extraction x;
  ASSERT_TRUE (run (c, x));
  const SemanticGraph& g = x.getSemanticGraph ();
  ASSERT_EQ (g.nodes.size (), 2u);
  EXPECT_EQ (g.loops.size (), 1u);
  ASSERT_FALSE (g.loops.empty ());
  EXPECT_EQ (g.loops[0].nodes.size (), 2u); // through the body and the handle
  // The handle is attached at two places: two edges body-handle, one cycle.
  EXPECT_EQ (g.edges.size (), 2u);
  EXPECT_EQ (g.cycleRank (), 1);
  for (const auto& e : g.edges)
  {
    EXPECT_NE (e.source, e.target);
    EXPECT_EQ (e.contact_components, 2);
  }
  EXPECT_EQ (g.core, g.nodeOfLabel (0)); // the body
}

TEST (SDAUSkeleton, TorusIsASelfLoop)
{
  auto c = loadSample ("torus");
  if (c.cloud->empty ())
  {
    // A ring of 16 capsules, one label.
    std::vector<sdau_test::Part> ring;
    for (int i = 0; i < 16; ++i)
    {
      const double a = 2.0 * M_PI * i / 16, b = 2.0 * M_PI * (i + 1) / 16;
      ring.push_back (sdau_test::Part::capsule ({0.7 * std::cos (a), 0.7 * std::sin (a), 0},
                                                {0.7 * std::cos (b), 0.7 * std::sin (b), 0}, 0.25));
    }
    c = sdau_test::sampleUnion (ring, 8000, 3);
    std::fill (c.labels.begin (), c.labels.end (), 0);
  }
  Extraction x;
  ASSERT_TRUE (run (c, x));
  const SemanticGraph& g = x.getSemanticGraph ();
  ASSERT_EQ (g.nodes.size (), 1u);
  ASSERT_EQ (g.loops.size (), 1u);
  ASSERT_EQ (g.edges.size (), 1u);
  EXPECT_EQ (g.edges[0].source, 0);
  EXPECT_EQ (g.edges[0].target, 0);
  EXPECT_EQ (g.edges[0].kind, SemanticEdge::LOOP);
  EXPECT_EQ (g.cycleRank (), 1);
}

TEST (SDAUSkeleton, NoisySamplesKeepTheirGraphs)
{
  // Gaussian noise of 0.1 % of the diagonal on the points, the ground-truth labels unchanged.
  // (At 1 % the path of one leg of the humanoid can run through the other, which it then
  // touches; the cup and the torus keep their loop at 1 %.)
  const struct
  {
    const char* name;
    int leaves;
  } shapes[] = {{"humanoid", 5}, {"table", 4}, {"star", 4}};
  for (const auto& shape : shapes)
  {
    const auto c = loadSample (shape.name, "_noise0.1");
    if (c.cloud->empty ())
      continue;
    SCOPED_TRACE (shape.name);
    Extraction x;
    ASSERT_TRUE (run (c, x));
    expectStar (x.getSemanticGraph (), 0, shape.leaves);
  }
  const auto cup = loadSample ("cup", "_noise1");
  const auto torus = loadSample ("torus", "_noise1");
  if (cup.cloud->empty () || torus.cloud->empty ())
    return;
  Extraction x, y;
  ASSERT_TRUE (run (cup, x));
  ASSERT_TRUE (run (torus, y));
  EXPECT_EQ (x.getSemanticGraph ().cycleRank (), 1);
  EXPECT_EQ (y.getSemanticGraph ().cycleRank (), 1);
}

TEST (SDAUSkeleton, GenusZeroShapesHaveNoLoops)
{
  for (const std::string name : {"humanoid", "table", "star", "dumbbell"})
  {
    const auto c = loadSample (name);
    if (c.cloud->empty ())
      continue;
    Extraction x;
    ASSERT_TRUE (run (c, x)) << name;
    EXPECT_TRUE (x.getLoops ().empty ()) << name << ": " << x.getLoops ().size () << " loops";
  }
}

TEST (SDAUSkeleton, ContractedPointsLieInsideTheCapsules)
{
  // Capsules with exact axes: the humanoid built from parts.
  const auto parts = sdau_test::humanoidParts ();
  const auto c = sdau_test::sampleUnion (parts, 12000, 11);
  Extraction x;
  ASSERT_TRUE (run (c, x));
  const Skeleton& initial = x.getInitialSkeleton ();
  const Skeleton& s = x.getContractedSkeleton ();
  ASSERT_GT (s.size (), 50u);
  std::size_t inside = 0, initial_inside = 0;
  double initial_depth = 0.0, depth = 0.0;
  for (std::size_t i = 0; i < s.size (); ++i)
  {
    // Depth below the surface of the union: the largest (r - distance to axis) of the parts.
    auto depthOf = [&] (const Eigen::Vector3f& pf) {
      const Eigen::Vector3d p = pf.cast<double> ();
      double best = -1e9;
      for (const auto& part : parts)
      {
        const Eigen::Vector3d ab = part.b - part.a;
        const double t =
            std::clamp ((p - part.a).dot (ab) / std::max (1e-12, ab.squaredNorm ()), 0.0, 1.0);
        best = std::max (best, part.r - (part.a + t * ab - p).norm ());
      }
      return best;
    };
    const double d = depthOf (s.points[i]), d0 = depthOf (initial.points[i]);
    inside += d > 0.0 ? 1 : 0;
    initial_inside += d0 > 1e-3 ? 1 : 0;
    depth += d;
    initial_depth += d0;
  }
  EXPECT_EQ (inside, s.size ()) << "contracted points outside the capsules";
  EXPECT_LT (initial_inside, s.size () / 10); // the initial skeleton is on the surface
  EXPECT_GT (depth / s.size (), 0.05);         // and the contracted one well inside
  EXPECT_LT (initial_depth / s.size (), 0.005);
}

TEST (SDAUSkeleton, ContractedPointsNearTheAxisOfACapsule)
{
  // One long capsule: contracted points within half the radius of the axis.
  const double r = 0.2;
  const sdau_test::Part capsule = sdau_test::Part::capsule ({-1, 0, 0}, {1, 0, 0}, r);
  auto c = sdau_test::sampleUnion ({capsule}, 8000, 5);
  Extraction x;
  ASSERT_TRUE (run (c, x));
  const Skeleton& s = x.getContractedSkeleton ();
  ASSERT_GT (s.size (), 20u);
  for (std::size_t i = 0; i < s.size (); ++i)
  {
    const Eigen::Vector3d p = s.points[i].cast<double> ();
    const double t = std::clamp (p.x (), -1.0, 1.0);
    EXPECT_LT ((p - Eigen::Vector3d (t, 0, 0)).norm (), 0.5 * r) << "node " << i;
  }
}

TEST (SDAUSkeleton, SmoothingRemovesAPlantedZigZag)
{
  Skeleton s;
  int previous = s.addNode ({0, 0, 0}, -1, 0, 0, Skeleton::CORE);
  for (int i = 1; i <= 40; ++i)
  {
    const float offset = (i % 2 ? 0.05f : -0.05f) * (i < 40 ? 1.0f : 0.0f);
    previous = s.addNode ({0.1f * i, offset, 0}, previous, i, 0, i < 40 ? Skeleton::PATH : Skeleton::MARKER);
  }
  ASSERT_GT (pcl::sdau::detail::maxTurningAngle (s), 1.5);
  const int passes = pcl::sdau::detail::smoothSkeleton (M_PI / 6, 20, s);
  EXPECT_GT (passes, 0);
  EXPECT_LE (pcl::sdau::detail::maxTurningAngle (s), M_PI / 6 + 1e-6);
  double deviation = 0.0;
  for (const auto& p : s.points)
    deviation = std::max (deviation, static_cast<double> (std::abs (p.y ())));
  EXPECT_LT (deviation, 0.02); // from 0.05
  EXPECT_FLOAT_EQ (s.points.back ().x (), 4.0f); // the marker stays
  EXPECT_FLOAT_EQ (s.points.front ().x (), 0.0f); // and so does O
}

TEST (SDAUSkeleton, SimplificationIgnoresLabelFlicker)
{
  // O (label 0) ... flicker 1 for one node ... label 0 ... then label 1 for five nodes.
  Skeleton s;
  const int labels[] = {0, 0, 0, 1, 0, 0, 1, 1, 1, 1, 1};
  int previous = -1;
  for (int i = 0; i < 11; ++i)
    previous = s.addNode ({float (i), 0, 0}, previous, i, labels[i],
                          i == 0 ? Skeleton::CORE : (i == 10 ? Skeleton::MARKER : Skeleton::PATH));
  std::vector<int> branch;
  for (int v = previous; v >= 0; v = s.parent[v])
    branch.push_back (v);
  s.branches.push_back (branch);
  const Skeleton simple = pcl::sdau::detail::simplifySkeleton (s, 3);
  ASSERT_EQ (simple.size (), 3u); // O, one joint, the marker
  EXPECT_EQ (simple.kinds[0], Skeleton::CORE);
  EXPECT_EQ (simple.kinds[1], Skeleton::JOINT);
  EXPECT_FLOAT_EQ (simple.points[1].x (), 5.5f);
  EXPECT_EQ (simple.labels[1], 1);
  EXPECT_EQ (simple.other_labels[1], 0);
  EXPECT_EQ (simple.kinds[2], Skeleton::MARKER);
  ASSERT_EQ (simple.branches.size (), 1u);
  EXPECT_EQ (simple.branches[0], (std::vector<int>{2, 1, 0}));
}

TEST (SDAUSkeleton, CentralitySamplingErrorIsSmall)
{
  // A small star: exact f (all sources) against farthest-point quadratures of 8 (the
  // default), 16 and 64 sources.
  const auto c = sdau_test::sampleUnion (sdau_test::starParts (), 1500, 2);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (c.cloud);
  std::vector<pcl::Indices> nn (c.cloud->size ());
  std::vector<std::vector<float>> d2 (c.cloud->size ());
  for (std::size_t i = 0; i < c.cloud->size (); ++i)
    tree.nearestKSearch ((*c.cloud)[i], 11, nn[i], d2[i]);
  const auto graph = pcl::sdau::detail::buildKnnGraph (nn, d2, 0.0);
  const auto exact = pcl::sdau::detail::estimateCentrality (graph, 0, 0);
  const auto exact_core = pcl::sdau::detail::findCorePoint (graph, exact);
  double worst = 0.0, mean = 0.0;
  for (const int sources : {8, 16, 64})
  {
    const auto f = pcl::sdau::detail::estimateCentrality (graph, sources, 0);
    worst = mean = 0.0;
    for (std::size_t i = 0; i < f.size (); ++i)
    {
      const double e = std::abs (f[i] - exact[i]) / exact[i];
      worst = std::max (worst, e);
      mean += e / f.size ();
    }
    const auto core = pcl::sdau::detail::findCorePoint (graph, f);
    const double core_offset = ((*c.cloud)[core].getVector3fMap () -
                                (*c.cloud)[exact_core].getVector3fMap ()).norm ();
    std::printf ("centrality, %d of %zu sources: mean relative error %.4f, max %.4f, O moved "
                 "by %.4f (exact f(O) %.4g, estimate's O has exact f %.4g)\n",
                 sources, f.size (), mean, worst, core_offset, exact[exact_core], exact[core]);
    // O is a minimum of a flat field: what matters is that the estimate's O is nearly as
    // central as the exact one.
    EXPECT_LT (exact[core], 1.02 * exact[exact_core]) << sources << " sources";
    EXPECT_LT (mean, sources == 8 ? 0.15 : (sources == 16 ? 0.08 : 0.02)) << sources << " sources";
  }
  // The exact core lies in the ball at the centre (radius 0.4).
  EXPECT_LT ((*c.cloud)[exact_core].getVector3fMap ().norm (), 0.45f);

  // Large clouds: the same quadrature on a coarse graph of Voronoi cells (one cell per 8 and
  // per 16 points here, as for 160k and 320k points with the default of 20000 cells), with
  // straight seed-to-seed arcs (positions given) and with arcs through the cells.
  for (const bool straight : {true, false})
    for (const std::size_t max_nodes : {188, 94})
    {
      pcl::Indices sources;
      const auto f = pcl::sdau::detail::estimateCentrality (graph, 8, 0, &sources, max_nodes,
                                                            straight ? c.cloud.get () : nullptr);
      ASSERT_EQ (f.size (), exact.size ());
      EXPECT_EQ (sources.size (), 8u);
      mean = 0.0;
      for (std::size_t i = 0; i < f.size (); ++i)
        mean += std::abs (f[i] - exact[i]) / exact[i] / f.size ();
      const auto core = pcl::sdau::detail::findCorePoint (graph, f);
      std::printf ("centrality on %zu cells (%s arcs), 8 sources: mean relative error %.4f, "
                   "estimate's O has exact f %.4g (exact minimum %.4g), |O| %.3f\n",
                   max_nodes, straight ? "straight" : "through-cell", mean, exact[core],
                   exact[exact_core], (*c.cloud)[core].getVector3fMap ().norm ());
      EXPECT_LT ((*c.cloud)[core].getVector3fMap ().norm (), 0.45f) << max_nodes << " cells";
      if (straight)
      {
        EXPECT_LT (exact[core], 1.05 * exact[exact_core]) << max_nodes << " cells";
        EXPECT_LT (mean, 0.2) << max_nodes << " cells";
      }
    }
}

TEST (SDAUSkeleton, CoarseGraphCellsPartitionTheGraph)
{
  const auto c = sdau_test::sampleUnion (sdau_test::starParts (), 1500, 2);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (c.cloud);
  std::vector<pcl::Indices> nn (c.cloud->size ());
  std::vector<std::vector<float>> d2 (c.cloud->size ());
  for (std::size_t i = 0; i < c.cloud->size (); ++i)
    tree.nearestKSearch ((*c.cloud)[i], 11, nn[i], d2[i]);
  const auto graph = pcl::sdau::detail::buildKnnGraph (nn, d2, 0.0);
  const auto coarse = pcl::sdau::detail::coarsenGraph (graph, 10); // arcs through the cells
  ASSERT_EQ (coarse.seeds.size (), 150u);
  ASSERT_EQ (coarse.graph.numNodes (), 150u);
  double mass = 0.0;
  for (const double m : coarse.mass)
    mass += m;
  EXPECT_EQ (mass, 1500.0);
  for (std::size_t c_id = 0; c_id < coarse.seeds.size (); ++c_id)
  {
    EXPECT_EQ (coarse.cell[coarse.seeds[c_id]], static_cast<pcl::index_t> (c_id));
    EXPECT_EQ (coarse.seed_distance[coarse.seeds[c_id]], 0.0);
  }
  // Coarse distances bound the fine ones from above (paths through seeds).
  pcl::decomp::DijkstraSearch fine (graph), rough (coarse.graph);
  fine.run ({coarse.seeds[0]});
  rough.run ({0});
  std::vector<pcl::index_t> components;
  EXPECT_EQ (pcl::decomp::connectedComponents (coarse.graph, components), 1u);
  double ratio = 0.0;
  for (std::size_t c_id = 1; c_id < coarse.seeds.size (); ++c_id)
  {
    const double d = fine.distance (coarse.seeds[c_id]);
    EXPECT_GE (rough.distance (c_id), d - 1e-9);
    ratio = std::max (ratio, rough.distance (c_id) / d);
  }
  EXPECT_LT (ratio, 2.0);
}

TEST (SDAUSkeleton, SparseForceSourcesKeepTheSkeletonInside)
{
  // A dense cloud: with the defaults (20000), the force comes from every other point and the
  // centrality from a graph of one Voronoi cell per two points.
  const auto parts = sdau_test::humanoidParts ();
  const auto c = sdau_test::sampleUnion (parts, 40000, 11);
  Extraction x;
  ASSERT_EQ (x.getForceMaxPoints (), 20000u);
  ASSERT_EQ (x.getCentralityMaxNodes (), 20000u);
  ASSERT_TRUE (run (c, x));
  const Skeleton& s = x.getContractedSkeleton ();
  ASSERT_GT (s.size (), 50u);
  double depth = 0.0;
  for (std::size_t i = 0; i < s.size (); ++i)
  {
    const Eigen::Vector3d p = s.points[i].cast<double> ();
    double best = -1e9;
    for (const auto& part : parts)
    {
      const Eigen::Vector3d ab = part.b - part.a;
      const double t =
          std::clamp ((p - part.a).dot (ab) / std::max (1e-12, ab.squaredNorm ()), 0.0, 1.0);
      best = std::max (best, part.r - (part.a + t * ab - p).norm ());
    }
    EXPECT_GT (best, 0.0) << "node " << i << " at " << s.points[i].transpose () << " (from "
                          << x.getInitialSkeleton ().points[i].transpose () << ", normal "
                          << x.getNormals ()[s.source[i]].getNormalVector3fMap ().transpose ()
                          << ") outside";
    depth += best / s.size ();
  }
  EXPECT_GT (depth, 0.05);
  expectStar (x.getSemanticGraph (), 0, 5);
  EXPECT_EQ (c.labels[x.getCorePoint ()], 0);
}

TEST (SDAUSkeleton, Deterministic)
{
  const auto c = sampleOrFixture ("humanoid", sdau_test::humanoidParts ());
  Extraction a, b;
  ASSERT_TRUE (run (c, a));
  ASSERT_TRUE (run (c, b));
  EXPECT_EQ (a.getCorePoint (), b.getCorePoint ());
  EXPECT_EQ (a.getMarkers (), b.getMarkers ());
  ASSERT_EQ (a.getSmoothedSkeleton ().size (), b.getSmoothedSkeleton ().size ());
  for (std::size_t i = 0; i < a.getSmoothedSkeleton ().size (); ++i)
    EXPECT_EQ (a.getSmoothedSkeleton ().points[i], b.getSmoothedSkeleton ().points[i]);
  EXPECT_EQ (a.getSimplifiedSkeleton ().parent, b.getSimplifiedSkeleton ().parent);
  EXPECT_EQ (a.getSemanticGraph ().edges.size (), b.getSemanticGraph ().edges.size ());
  EXPECT_EQ (a.getCentrality (), b.getCentrality ());
  EXPECT_EQ (a.getCentralitySourcePoints (), b.getCentralitySourcePoints ());
  const auto& ea = a.getSemanticGraph ().edges;
  const auto& eb = b.getSemanticGraph ().edges;
  for (std::size_t i = 0; i < std::min (ea.size (), eb.size ()); ++i)
  {
    EXPECT_EQ (ea[i].source, eb[i].source);
    EXPECT_EQ (ea[i].target, eb[i].target);
    EXPECT_EQ (ea[i].kind, eb[i].kind);
  }
  // A second compute () on the same object starts from a clean state.
  ASSERT_TRUE (run (c, a));
  EXPECT_EQ (a.getCorePoint (), b.getCorePoint ());
  ASSERT_EQ (a.getContractedSkeleton ().size (), b.getContractedSkeleton ().size ());
  for (std::size_t i = 0; i < a.getContractedSkeleton ().size (); ++i)
    EXPECT_EQ (a.getContractedSkeleton ().points[i], b.getContractedSkeleton ().points[i]);
  // And so does the coarse centrality of large clouds.
  Extraction p, q;
  p.setCentralityMaxNodes (1000);
  q.setCentralityMaxNodes (1000);
  ASSERT_TRUE (run (c, p));
  ASSERT_TRUE (run (c, q));
  EXPECT_EQ (p.getCentrality (), q.getCentrality ());
  EXPECT_EQ (p.getCorePoint (), q.getCorePoint ());
}

TEST (SDAUSkeleton, GivenMarkersGraphAndNormalsAreUsed)
{
  const auto c = sdau_test::sampleUnion (sdau_test::starParts (), 4000, 9);
  Extraction first;
  ASSERT_TRUE (run (c, first));
  Extraction x;
  x.setKnnGraph (first.getKnnGraph (), first.getSpacing ());
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal> (first.getNormals ()));
  x.setInputNormals (normals);
  const pcl::Indices markers (first.getMarkers ().begin (), first.getMarkers ().begin () + 2);
  x.setMarkers (markers);
  ASSERT_TRUE (run (c, x));
  EXPECT_EQ (x.getMarkers (), markers);
  EXPECT_EQ (x.getInitialSkeleton ().branches.size (), 2u);
  EXPECT_EQ (x.getTimings ().normals, 0.0);
  EXPECT_EQ (x.getCorePoint (), first.getCorePoint ());
  // The two arms the skeleton misses are attached by their contact with the body.
  EXPECT_EQ (x.getSemanticGraph ().edges.size (), 4u);
  EXPECT_EQ (edgeKindCount (x.getSemanticGraph (), SemanticEdge::ADJACENCY), 2);
}

TEST (SDAUSkeleton, NormalsComeFromThePointType)
{
  // A PointNormal cloud carrying the normals an earlier run estimated gives the skeleton
  // that those normals give through setInputNormals, with no normal estimation.
  const auto c = sdau_test::sampleUnion (sdau_test::starParts (), 4000, 9);
  Extraction first;
  ASSERT_TRUE (run (c, first));
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal> (first.getNormals ()));
  ASSERT_EQ (normals->size (), c.cloud->size ());
  Extraction given;
  given.setInputNormals (normals);
  ASSERT_TRUE (run (c, given));
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud (new pcl::PointCloud<pcl::PointNormal>);
  for (std::size_t i = 0; i < c.cloud->size (); ++i)
  {
    pcl::PointNormal p;
    p.x = (*c.cloud)[i].x;
    p.y = (*c.cloud)[i].y;
    p.z = (*c.cloud)[i].z;
    p.normal_x = (*normals)[i].normal_x;
    p.normal_y = (*normals)[i].normal_y;
    p.normal_z = (*normals)[i].normal_z;
    cloud->push_back (p);
  }
  pcl::SDAUSkeletonExtraction<pcl::PointNormal> own;
  own.setInputCloud (cloud);
  own.setPointLabels (c.labels);
  ASSERT_TRUE (own.compute ());
  EXPECT_EQ (own.getTimings ().normals, 0.0);
  EXPECT_EQ (own.getCorePoint (), given.getCorePoint ());
  ASSERT_EQ (own.getContractedSkeleton ().size (), given.getContractedSkeleton ().size ());
  for (std::size_t i = 0; i < own.getContractedSkeleton ().size (); ++i)
    EXPECT_EQ (own.getContractedSkeleton ().points[i], given.getContractedSkeleton ().points[i]);
}

TEST (SDAUSkeleton, IndicesAndNaNPointsMapToTheInputCloud)
{
  // The cup (two parts and a loop) with a NaN point before every 50th point, processed
  // through setIndices as pcl_sdau_segment does: every index the results report must be
  // the compact run's index moved to the larger cloud, loops included.
  auto c = loadSample ("cup");
  if (c.cloud->empty ())
    GTEST_SKIP () << "samples/cup_cloud.pcd not present";
  sdau_test::LabelledCloud holes;
  pcl::IndicesPtr finite (new pcl::Indices);
  std::vector<pcl::index_t> moved (c.cloud->size ());
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  for (std::size_t i = 0; i < c.cloud->size (); ++i)
  {
    if (i % 50 == 0)
    {
      holes.cloud->push_back (pcl::PointXYZ (nan, nan, nan));
      holes.labels.push_back (-1);
    }
    moved[i] = static_cast<pcl::index_t> (holes.cloud->size ());
    finite->push_back (moved[i]);
    holes.cloud->push_back ((*c.cloud)[i]);
    holes.labels.push_back (c.labels[i]);
  }
  Extraction compact, x;
  ASSERT_TRUE (run (c, compact));
  x.setIndices (finite);
  ASSERT_TRUE (run (holes, x));
  auto move = [&] (pcl::Indices v) {
    for (auto& i : v)
      i = i >= 0 ? moved[i] : i;
    return v;
  };
  EXPECT_EQ (x.getProcessedIndices (), *finite);
  EXPECT_EQ (x.getCorePoint (), moved[compact.getCorePoint ()]);
  EXPECT_EQ (x.getMarkers (), move (compact.getMarkers ()));
  EXPECT_EQ (x.getCentralitySourcePoints (), move (compact.getCentralitySourcePoints ()));
  EXPECT_EQ (x.getInitialSkeleton ().source, move (compact.getInitialSkeleton ().source));
  EXPECT_EQ (x.getSimplifiedSkeleton ().source, move (compact.getSimplifiedSkeleton ().source));
  const SemanticGraph &g = x.getSemanticGraph (), &h = compact.getSemanticGraph ();
  EXPECT_EQ (g.core_point, moved[h.core_point]);
  ASSERT_EQ (g.nodes.size (), h.nodes.size ());
  for (std::size_t i = 0; i < g.nodes.size (); ++i)
    EXPECT_EQ (g.nodes[i].markers, move (h.nodes[i].markers));
  ASSERT_EQ (x.getLoops ().size (), 1u);
  ASSERT_EQ (compact.getLoops ().size (), 1u);
  EXPECT_EQ (x.getLoops ()[0].points, move (compact.getLoops ()[0].points));
  EXPECT_EQ (x.getLoops ()[0].closing_point, moved[compact.getLoops ()[0].closing_point]);

  // The same points listed backwards: another order, so other ties, but every reported
  // index must still be a processed point with the label the result claims.
  pcl::IndicesPtr backwards (new pcl::Indices (finite->rbegin (), finite->rend ()));
  Extraction y;
  y.setIndices (backwards);
  ASSERT_TRUE (run (holes, y));
  const SemanticGraph& b = y.getSemanticGraph ();
  for (const auto& node : b.nodes)
  {
    EXPECT_TRUE (std::is_sorted (node.markers.begin (), node.markers.end ()));
    for (const auto m : node.markers)
      EXPECT_EQ (holes.labels[m], node.label) << "marker " << m;
  }
  EXPECT_EQ (holes.labels[b.core_point], b.nodes[b.core].label);
  const Skeleton& s = y.getInitialSkeleton ();
  for (std::size_t i = 0; i < s.size (); ++i)
  {
    ASSERT_GE (s.source[i], 0);
    EXPECT_EQ (holes.labels[s.source[i]], s.labels[i]) << "node " << i;
    EXPECT_EQ (s.points[i], (*holes.cloud)[s.source[i]].getVector3fMap ()) << "node " << i;
  }
  for (const auto& loop : y.getLoops ())
    for (const auto v : loop.points)
      EXPECT_GE (holes.labels[v], 0) << "loop point " << v << " is a NaN point";
}

TEST (SDAUSkeleton, BadInput)
{
  Extraction x;
  EXPECT_FALSE (x.compute ()); // no cloud
  pcl::PointCloud<pcl::PointXYZ>::Ptr empty (new pcl::PointCloud<pcl::PointXYZ>);
  x.setInputCloud (empty);
  EXPECT_FALSE (x.compute ());
  auto c = sdau_test::sampleUnion (sdau_test::starParts (), 500, 1);
  x.setInputCloud (c.cloud);
  x.setPointLabels (std::vector<int> (10, 0)); // wrong size
  EXPECT_FALSE (x.compute ());
  EXPECT_TRUE (x.getInitialSkeleton ().empty ());
  EXPECT_EQ (x.getCorePoint (), -1);
  x.setPointLabels (c.labels);
  x.setMarkers ({static_cast<pcl::index_t> (c.cloud->size ())}); // out of range
  EXPECT_FALSE (x.compute ());
  x.setMarkers ({});
  x.setStepFactor (0.0); // refused: the step stays
  EXPECT_EQ (x.getStepFactor (), pcl::SDAUSkeletonParameters ().contraction.step_factor);
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
  normals->resize (3);
  x.setInputNormals (normals);
  EXPECT_FALSE (x.compute ());
  x.setInputNormals (nullptr);
  (*c.cloud)[7].x = std::numeric_limits<float>::quiet_NaN ();
  EXPECT_FALSE (x.compute ());
  (*c.cloud)[7].x = 0.0f;
  EXPECT_TRUE (x.compute ());
}

TEST (SDAUSkeleton, ExportsLineSetsAndGraph)
{
  const auto c = sampleOrFixture ("table", sdau_test::tableParts ());
  Extraction x;
  ASSERT_TRUE (run (c, x));
  const std::string dir = ::testing::TempDir ();
  std::string error;
  const auto lines = x.getSimplifiedSkeleton ().toLineSet ();
  EXPECT_EQ (lines.edges.size (), lines.points.size () - 1); // a tree
  ASSERT_TRUE (pcl::decomp::writeLineSetPly (dir + "/skeleton.ply", lines, error)) << error;
  ASSERT_TRUE (pcl::decomp::writeLineSetJson (dir + "/skeleton.json", lines, error)) << error;
  ASSERT_TRUE (pcl::sdau::writeSemanticGraphDot (dir + "/graph.dot", x.getSemanticGraph (), error))
      << error;
  ASSERT_TRUE (pcl::sdau::writeSemanticGraphJson (dir + "/graph.json", x.getSemanticGraph (), error))
      << error;
  std::ifstream dot (dir + "/graph.dot");
  std::stringstream text;
  text << dot.rdbuf ();
  EXPECT_NE (text.str ().find ("graph semantic {"), std::string::npos);
  std::size_t edges = 0;
  for (std::size_t p = text.str ().find (" -- "); p != std::string::npos;
       p = text.str ().find (" -- ", p + 1))
    ++edges;
  EXPECT_EQ (edges, x.getSemanticGraph ().edges.size ());
  EXPECT_FALSE (pcl::sdau::writeSemanticGraphDot ("/nonexistent/dir/g.dot", x.getSemanticGraph (), error));
}
