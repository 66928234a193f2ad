/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * psb_sample_clouds: sample a point cloud on every benchmark mesh, uniformly by area with a
 * fixed seed, and keep each point's face so that face labels become point labels.
 */
#include "seg_eval_report.h"

#include <pcl/decomp/label_io.h>
#include <pcl/mesh_decomp/mesh_io.h>
#include <pcl/mesh_decomp/mesh_sampling.h>

#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <filesystem>

namespace fs = std::filesystem;
using pcl::console::print_error;
using pcl::console::print_info;

namespace
{
void
printHelp (const char* program)
{
  print_info ("Syntax: %s OFF_DIR OUT_DIR [options]\n\n", program);
  print_info ("For every OFF_DIR/<id>.off, samples points uniformly by area (deterministic for a\n"
              "given seed, on every platform) and writes OUT_DIR/<id>.pcd (binary, PointXYZ)\n"
              "and OUT_DIR/<id>.faces (the face index of each point, one per line, in point\n"
              "order; the label-file format).\n\n");
  print_info ("Options:\n");
  print_info ("  --points N     points per mesh (default 10000)\n");
  print_info ("  --seed S       random seed, the same for every mesh (default 1)\n");
  print_info ("  --ids LIST     meshes to sample, e.g. 1,2,21-24 (default: all)\n");
  print_info ("  -h, --help     this help\n");
}
} // namespace

int
main (int argc, char** argv)
{
  if (argc < 2 || pcl::console::find_switch (argc, argv, "-h") ||
      pcl::console::find_switch (argc, argv, "--help"))
  {
    printHelp (argv[0]);
    return argc < 2 ? 1 : 0;
  }
  int points = 10000, seed = 1;
  seg_eval::CommandLine line;
  std::string error;
  if (!seg_eval::parseCommandLine (argc, argv, {"--points", "--seed", "--ids"}, {}, line, error))
  {
    print_error ("Error: %s\n", error.c_str ());
    return 1;
  }
  pcl::console::parse_argument (argc, argv, "--points", points);
  pcl::console::parse_argument (argc, argv, "--seed", seed);
  const std::vector<std::string>& positional = line.positional;
  if (positional.size () != 2)
  {
    print_error ("Error: expected OFF_DIR OUT_DIR (see -h)\n");
    return 1;
  }
  if (points <= 0 || seed < 0)
  {
    print_error ("Error: --points must be positive and --seed non-negative\n");
    return 1;
  }
  const std::string off_dir = positional[0], out_dir = positional[1];
  if (!seg_eval::isDirectory (off_dir))
  {
    print_error ("Error: %s is not a directory\n", off_dir.c_str ());
    return 1;
  }
  std::error_code ec;
  fs::create_directories (out_dir, ec);
  if (!seg_eval::isDirectory (out_dir))
  {
    print_error ("Error: cannot create %s\n", out_dir.c_str ());
    return 1;
  }
  std::vector<int> ids;
  if (!seg_eval::selectIds (line.value ("--ids"), off_dir, ".off", ids, error))
  {
    print_error ("Error: %s\n", error.c_str ());
    return 1;
  }

  pcl::console::TicToc timer;
  timer.tic ();
  for (const int id : ids)
  {
    const std::string name = std::to_string (id);
    pcl::mesh_decomp::TriangleMesh mesh;
    if (!pcl::mesh_decomp::readOff ((fs::path (off_dir) / (name + ".off")).string (), mesh, error))
    {
      print_error ("Error: %s\n", error.c_str ());
      return 1;
    }
    pcl::mesh_decomp::SurfaceSamples samples;
    if (!pcl::mesh_decomp::sampleSurface (mesh, static_cast<std::size_t> (points),
                                          static_cast<std::uint32_t> (seed), samples))
    {
      print_error ("Error: cannot sample mesh %d\n", id);
      return 1;
    }
    pcl::PointCloud<pcl::PointXYZ> cloud;
    cloud.reserve (samples.points.size ());
    for (const auto& p : samples.points)
      cloud.push_back (pcl::PointXYZ (static_cast<float> (p.x ()), static_cast<float> (p.y ()),
                                      static_cast<float> (p.z ())));
    const std::string pcd_path = (fs::path (out_dir) / (name + ".pcd")).string ();
    if (pcl::io::savePCDFileBinary (pcd_path, cloud) != 0)
    {
      print_error ("Error: cannot write %s\n", pcd_path.c_str ());
      return 1;
    }
    const std::vector<int> faces (samples.faces.begin (), samples.faces.end ());
    if (!pcl::decomp::writeLabels ((fs::path (out_dir) / (name + ".faces")).string (), faces, error))
    {
      print_error ("Error: %s\n", error.c_str ());
      return 1;
    }
  }
  print_info ("Sampled %zu meshes, %d points each (seed %d) into %s in %.1f s\n", ids.size (),
              points, seed, out_dir.c_str (), timer.toc () / 1000.0);
  return 0;
}
