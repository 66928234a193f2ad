/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * bench_critical_point_decomposition: time and peak memory of pcl::CriticalPointDecomposition
 * with default parameters on the median and the largest mesh of a folder, from the mesh in
 * memory to the face labels (subdivision, topology, fields, flooding, clean-up), and of a
 * second segment () after a parameter change, which reuses the set-up.
 */
#include "bench_support.h"

#include <pcl/mesh_decomp/mesh_io.h>
#include <pcl/segmentation/critical_point_decomposition.h>

#include <pcl/console/print.h>


#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>

namespace fs = std::filesystem;
using pcl::mesh_decomp::TriangleMesh;

namespace
{
void
benchOne (const std::string& label, const fs::path& path, int repeats)
{
  auto mesh = std::make_shared<TriangleMesh> ();
  std::string error;
  if (!pcl::mesh_decomp::loadMesh (path.string (), *mesh, error))
  {
    std::fprintf (stderr, "%s\n", error.c_str ());
    return;
  }
  std::vector<pcl::PointIndices> parts;
  const auto full = bench::bestOf (repeats, [&] {
    pcl::CriticalPointDecomposition cpd;
    cpd.setInputMesh (mesh);
    cpd.segment (parts);
  });
  pcl::CriticalPointDecomposition cpd;
  cpd.setInputMesh (mesh);
  cpd.segment (parts);
  const auto again = bench::bestOf (repeats, [&] {
    cpd.setMinPartArea (cpd.getMinPartArea ());
    cpd.segment (parts);
  });
  std::printf ("%-8s %-10s faces=%7zu verts=%7zu working_faces=%7zu parts=%2zu | segment %7.2f ms "
               "(cpu %7.2f ms) | again with the set-up kept %6.2f ms (cpu %6.2f ms)\n",
               label.c_str (), path.filename ().string ().c_str (), mesh->numFaces (), mesh->numVertices (),
               cpd.getWorkingMesh ().numFaces (), parts.size (), full.wall_ms, full.cpu_ms, again.wall_ms,
               again.cpu_ms);
}
} // namespace

int
main (int argc, char** argv)
{
  if (argc < 2 || std::string (argv[1]) == "-h" || std::string (argv[1]) == "--help")
  {
    std::printf ("Syntax: %s MESH_DIR [repeats=5]\n"
                 "Decomposes the median and the largest mesh of MESH_DIR (by face count) with\n"
                 "pcl::CriticalPointDecomposition (default parameters) and prints best-of-repeats\n"
                 "wall and CPU times and the peak memory of the process.\n",
                 argv[0]);
    return argc < 2 ? 1 : 0;
  }
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  const int repeats = argc > 2 ? std::max (1, std::atoi (argv[2])) : 5;
  return bench::benchMedianAndLargest (argv[1], repeats, benchOne);
}
