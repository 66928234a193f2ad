/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * What every benchmark program needs: best-of-N timing, peak memory, and the benchmark
 * meshes of a folder ordered by size.
 */
#pragma once

#include <pcl/mesh_decomp/mesh_io.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <utility>
#include <vector>

namespace bench
{
/** Peak resident memory of the process so far, in MB. */
inline double
peakRssMb ()
{
  rusage usage{};
  getrusage (RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

struct Timing
{
  double wall_ms;
  double cpu_ms; ///< CPU time of the calling thread
};

/** Best of `repeats` runs, wall and CPU separately: the least disturbed by the rest of the
  * machine. */
inline Timing
bestOf (int repeats, const std::function<void ()>& work)
{
  const auto thread_cpu_ms = [] {
    timespec t{};
    clock_gettime (CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
  };
  Timing best{1e300, 1e300};
  for (int r = 0; r < repeats; ++r)
  {
    const double c0 = thread_cpu_ms ();
    const auto t0 = std::chrono::steady_clock::now ();
    work ();
    const auto t1 = std::chrono::steady_clock::now ();
    best.wall_ms = std::min (best.wall_ms, std::chrono::duration<double, std::milli> (t1 - t0).count ());
    best.cpu_ms = std::min (best.cpu_ms, thread_cpu_ms () - c0);
  }
  return best;
}

/** The readable .off meshes of dir as (face count, path), smallest first. */
inline std::vector<std::pair<std::size_t, std::filesystem::path>>
offMeshesBySize (const std::filesystem::path& dir)
{
  std::vector<std::pair<std::size_t, std::filesystem::path>> sized;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator (dir, ec))
  {
    if (pcl::mesh_decomp::lowerExtension (entry.path ().string ()) != ".off")
      continue;
    pcl::mesh_decomp::TriangleMesh mesh;
    std::string error;
    if (pcl::mesh_decomp::readOff (entry.path ().string (), mesh, error))
      sized.emplace_back (mesh.numFaces (), entry.path ());
  }
  std::sort (sized.begin (), sized.end ());
  return sized;
}
/** \brief Run bench_one ("median" | "largest", mesh path, repeats) on the median and the
  * largest OFF mesh of dir, then print the count and the peak memory.
  * \return the process exit code: 1 when dir holds no readable mesh */
inline int
benchMedianAndLargest (const std::filesystem::path& dir, int repeats,
                       const std::function<void (const char*, const std::filesystem::path&, int)>& bench_one)
{
  const auto sized = offMeshesBySize (dir);
  if (sized.empty ())
  {
    std::fprintf (stderr, "Error: no readable .off files in %s\n", dir.string ().c_str ());
    return 1;
  }
  bench_one ("median", sized[sized.size () / 2].second, repeats);
  bench_one ("largest", sized.back ().second, repeats);
  std::printf ("meshes=%zu peak_rss=%.1f MB\n", sized.size (), peakRssMb ());
  return 0;
}

} // namespace bench
