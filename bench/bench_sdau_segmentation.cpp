/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * bench_sdau_segmentation: time of SDAUSegmentation::segment () with default parameters on
 * clouds of growing size sampled from one mesh, by stage, with peak memory and the growth
 * exponent (least-squares slope of log time against log points). Prints figures; not a test.
 *   bench_sdau_segmentation [MESH.off] [--sizes 10000,100000,1000000] [--threads N]
 *                           [--repeats R] [--max-points M [--transfer K] [--agreement]]
 * The default mesh is samples/humanoid.off. Repeats (default 3) apply below 500k points;
 * larger clouds run once. --max-points and --transfer set resolution.max_points and
 * resolution.transfer_neighbours (multi-resolution); --agreement also runs every point and
 * prints 1 - RI between the two labellings.
 */
#include "bench_support.h"

#include <pcl/decomp/segmentation_metrics.h>
#include <pcl/mesh_decomp/mesh_sampling.h>
#include <pcl/segmentation/sdau_segmentation.h>

#include <pcl/console/print.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

namespace
{
double
processCpuMs ()
{
  timespec t{};
  clock_gettime (CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// Slope of the least-squares line through (log x, log y).
double
logLogSlope (const std::vector<double>& x, const std::vector<double>& y)
{
  const std::size_t m = x.size ();
  if (m < 2)
    return std::nan ("");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < m; ++i)
  {
    const double lx = std::log (x[i]), ly = std::log (y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}
} // namespace

int
main (int argc, char** argv)
{
  std::string mesh_path = std::string (SHAPE_DECOMP_SAMPLES_DIR) + "/humanoid.off";
  std::vector<std::size_t> sizes{10000, 100000, 1000000};
  unsigned int threads = 1;
  int repeats = 3;
  std::size_t max_points = 0;
  bool agreement = false;
  int transfer = pcl::SDAUParameters ().resolution.transfer_neighbours;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--sizes" && i + 1 < argc)
    {
      sizes.clear ();
      std::stringstream list (argv[++i]);
      std::string item;
      while (std::getline (list, item, ','))
        sizes.push_back (std::strtoul (item.c_str (), nullptr, 10));
    }
    else if (a == "--threads" && i + 1 < argc)
      threads = static_cast<unsigned int> (std::atoi (argv[++i]));
    else if (a == "--repeats" && i + 1 < argc)
      repeats = std::max (1, std::atoi (argv[++i]));
    else if (a == "--max-points" && i + 1 < argc)
      max_points = std::strtoul (argv[++i], nullptr, 10);
    else if (a == "--transfer" && i + 1 < argc)
      transfer = std::atoi (argv[++i]);
    else if (a == "--agreement")
      agreement = true;
    else if (a == "-h" || a == "--help")
    {
      std::printf ("usage: %s [MESH.off] [--sizes N,N,...] [--threads N] [--repeats R] "
                   "[--max-points M [--transfer K] [--agreement]]\n",
                   argv[0]);
      return 0;
    }
    else
      mesh_path = a;
  }
  pcl::mesh_decomp::TriangleMesh mesh;
  std::string error;
  if (!pcl::mesh_decomp::readOff (mesh_path, mesh, error))
  {
    std::fprintf (stderr, "cannot read %s: %s\n", mesh_path.c_str (), error.c_str ());
    return 1;
  }
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  std::printf ("SDAUSegmentation, default parameters, %u thread(s), mesh %s, max points %zu\n",
               threads, mesh_path.c_str (), max_points);
  std::printf ("%9s %9s %9s %8s %6s | wall ms by stage: knn normals curvature contour hull "
               "clustering markers growing merging\n",
               "points", "wall ms", "CPU ms", "RSS MB", "parts");
  std::vector<double> xs, walls, cpus;
  for (const std::size_t n : sizes)
  {
    pcl::mesh_decomp::SurfaceSamples samples;
    if (!pcl::mesh_decomp::sampleSurface (mesh, n, 1, samples))
      return 1;
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
    cloud->resize (n);
    for (std::size_t i = 0; i < n; ++i)
      (*cloud)[i].getVector3fMap () = samples.points[i].cast<float> ();

    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    pcl::SDAUParameters parameters;
    parameters.resolution.max_points = max_points;
    parameters.resolution.transfer_neighbours = transfer;
    parameters.run.threads = threads;
    sdau.setParameters (parameters);
    sdau.setInputCloud (cloud);
    std::vector<pcl::PointIndices> parts;
    pcl::SDAUStageTimings best;
    best.total = 1e300;
    double best_cpu = 1e300;
    const int runs = n >= 500000 ? 1 : repeats;
    for (int r = 0; r < runs; ++r)
    {
      const double c0 = processCpuMs ();
      sdau.segment (parts);
      best_cpu = std::min (best_cpu, processCpuMs () - c0);
      if (sdau.getStageTimings ().total < best.total)
        best = sdau.getStageTimings ();
    }
    std::printf ("%9zu %9.1f %9.1f %8.1f %6zu | %.1f %.1f %.1f %.1f %.1f %.1f %.1f %.1f %.1f\n",
                 n, best.total, best_cpu, bench::peakRssMb (), parts.size (), best.knn,
                 best.normals, best.curvature, best.contour, best.hull, best.clustering,
                 best.markers, best.growing, best.merging);
    if (agreement && max_points > 0)
    {
      const std::vector<int> sampled = sdau.getPointLabels ();
      parameters.resolution.max_points = 0;
      sdau.setParameters (parameters);
      sdau.segment (parts);
      std::printf ("%9s 1 - RI against every point segmented: %.5f (%zu parts there)\n", "",
                   pcl::decomp::randIndexError (sampled, sdau.getPointLabels ()), parts.size ());
    }
    std::fflush (stdout);
    xs.push_back (static_cast<double> (n));
    walls.push_back (best.total);
    cpus.push_back (best_cpu);
  }
  std::printf ("growth exponent (log-log slope over all sizes): wall %.3f, CPU %.3f\n",
               logLogSlope (xs, walls), logLogSlope (xs, cpus));
  return 0;
}
