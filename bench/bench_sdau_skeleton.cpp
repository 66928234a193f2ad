/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * bench_sdau_skeleton: time of SDAUSkeletonExtraction (skeleton and semantic graph) on a
 * labelled humanoid of capsules, by stage. Prints figures; not a test.
 *   bench_sdau_skeleton [POINTS=100000] [REPEATS=3]
 * Two cases: from the labelled cloud alone (kNN graph, normals and markers computed), and
 * after a segmentation (graph, normals and markers given, as pcl_sdau_segment --skeleton
 * does). For each, the run of least processor time is printed with its stage times.
 */
#include "../tests/pcl_sdau/cloud_fixtures.h"

#include <pcl/segmentation/sdau_skeleton.h>

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
/** The humanoid of the tests (torso, head, arms, legs), with the head lowered onto the torso
  * so that the surface is connected. */
void
sampleHumanoid (std::size_t n, pcl::PointCloud<pcl::PointXYZ>& cloud, std::vector<int>& labels)
{
  auto parts = sdau_test::humanoidParts ();
  parts[1].a = parts[1].b = Eigen::Vector3d (0, 0, 1.12);
  const auto sample = sdau_test::sampleUnion (parts, n, 42);
  cloud = *sample.cloud;
  labels = sample.labels;
}

void
printStages (const char* clock, const pcl::SDAUSkeletonTimings& t)
{
  std::printf ("  %s by stage (ms): knn %.1f  normals %.1f  markers %.1f  centrality %.1f  paths %.1f  "
               "contraction %.1f  smoothing %.1f  simplification %.1f  loops %.1f  graph %.1f\n",
               clock, t.knn, t.normals, t.markers, t.centrality, t.paths, t.contraction, t.smoothing,
               t.simplification, t.loops, t.graph);
}

void
print (const char* what, const pcl::SDAUSkeletonTimings& wall, const pcl::SDAUSkeletonTimings& cpu,
       double cpu_ms)
{
  std::printf ("%-31s CPU %7.1f ms (whole compute ()), wall %7.1f ms\n", what, cpu_ms, wall.total);
  printStages ("CPU ", cpu);
  printStages ("wall", wall);
}
} // namespace

int
main (int argc, char** argv)
{
  const std::size_t n = argc > 1 ? std::strtoul (argv[1], nullptr, 10) : 100000;
  const int repeats = argc > 2 ? std::atoi (argv[2]) : 3;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<int> labels;
  sampleHumanoid (n, *cloud, labels);
  std::printf ("humanoid of 6 capsules, %zu points, best of %d runs\n", cloud->size (), repeats);

  // Everything from the labelled cloud alone.
  // CPU time is reported next to wall time: on a shared machine the wall time of a run
  // includes the time other processes hold the cores.
  pcl::SDAUSkeletonTimings best_full, best_reuse, cpu_best_full, cpu_best_reuse;
  double cpu_full = 1e300, cpu_reuse = 1e300;
  auto cpuMs = [] (std::clock_t since) {
    return 1000.0 * static_cast<double> (std::clock () - since) / CLOCKS_PER_SEC;
  };
  pcl::SDAUSkeletonExtraction<pcl::PointXYZ> full;
  for (int r = 0; r < repeats; ++r)
  {
    full.setInputCloud (cloud);
    full.setPointLabels (labels);
    const std::clock_t start = std::clock ();
    if (!full.compute ())
      return 1;
    const double cpu = cpuMs (start);
    if (cpu < cpu_full)
    {
      cpu_full = cpu;
      best_full = full.getTimings ();
      cpu_best_full = full.getCpuTimings ();
    }
  }
  print ("from the cloud alone:", best_full, cpu_best_full, cpu_full);

  // After a segmentation, which has the kNN graph, oriented normals and markers already.
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal> (full.getNormals ()));
  for (int r = 0; r < repeats; ++r)
  {
    pcl::SDAUSkeletonExtraction<pcl::PointXYZ> x;
    x.setInputCloud (cloud);
    x.setPointLabels (labels);
    x.setKnnGraph (full.getKnnGraph (), full.getSpacing ());
    x.setInputNormals (normals);
    x.setMarkers (full.getMarkers ());
    const std::clock_t start = std::clock ();
    if (!x.compute ())
      return 1;
    const double cpu = cpuMs (start);
    if (cpu < cpu_reuse)
    {
      cpu_reuse = cpu;
      best_reuse = x.getTimings ();
      cpu_best_reuse = x.getCpuTimings ();
    }
  }
  print ("graph, normals, markers given:", best_reuse, cpu_best_reuse, cpu_reuse);
  const auto& g = full.getSemanticGraph ();
  std::printf ("graph: %zu nodes, %zu edges, %zu loops; skeleton %zu nodes, simplified %zu; "
               "core point %d\n",
               g.nodes.size (), g.edges.size (), g.loops.size (), full.getSmoothedSkeleton ().size (),
               full.getSimplifiedSkeleton ().size (), static_cast<int> (full.getCorePoint ()));
  return 0;
}
