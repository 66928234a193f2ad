/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * psb_sample_clouds: sample a point cloud on every benchmark mesh, uniformly by area with a
 * fixed seed, and keep each point's face so that face labels become point labels.
 */
#include "seg_eval_report.h"
#include "progress.h"
#include "tool_options.h"

#include <pcl/decomp/label_io.h>
#include <pcl/decomp/output_file.h>
#include <pcl/mesh_decomp/mesh_io.h>
#include <pcl/mesh_decomp/mesh_sampling.h>

#include <pcl/console/print.h>
#include <pcl/console/time.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <climits>
#include <filesystem>

namespace fs = std::filesystem;
using pcl::console::print_error;
using pcl::console::print_info;

int
main (int argc, char** argv)
{
  tool::CommandLine cli ("psb_sample_clouds", "OFF_DIR OUT_DIR [options]",
                         "For every OFF_DIR/<id>.off, samples points uniformly by area (deterministic for a\n"
                         "given seed, on every platform) and writes OUT_DIR/<id>.pcd (binary, PointXYZ)\n"
                         "and OUT_DIR/<id>.faces (the face index of each point, one per line, in point\n"
                         "order; the label-file format), each pair together and whole.");
  int points = 10000, seed = 1;
  std::string ids_text;
  std::vector<std::string> positional;
  cli.integer ("--points", points, 1, 100000000, "N", "points per mesh");
  cli.integer ("--seed", seed, 0, INT_MAX, "S", "random seed, the same for every mesh");
  cli.text ("--ids", ids_text, "LIST", "meshes to sample, e.g. 1,2,21-24 (default: all)");
  cli.positional ("OFF_DIR OUT_DIR", positional, 2, 2);
  if (const int status = cli.parse (argc, argv); status >= 0)
    return status;
  std::string error;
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
  if (!seg_eval::selectIds (ids_text, off_dir, ".off", ids, error))
  {
    print_error ("Error: %s\n", error.c_str ());
    return 1;
  }

  pcl::console::TicToc timer;
  timer.tic ();
  tool::Progress progress ("psb_sample_clouds", !cli.quiet ());
  for (const int& id : ids) // a reference: &id is its position in ids
  {
    const tool::ItemDone done (progress, static_cast<std::size_t> (&id - ids.data ()) + 1, ids.size (), "meshes");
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
    // The cloud and its faces are committed together: never a .pcd without its .faces.
    const std::string pcd_path = (fs::path (out_dir) / (name + ".pcd")).string ();
    pcl::decomp::OutputSet outputs;
    pcl::decomp::OutputFile* pcd = outputs.add (pcd_path, error);
    pcl::decomp::OutputFile* faces_file = pcd ? outputs.add ((fs::path (out_dir) / (name + ".faces")).string (), error) : nullptr;
    if (!faces_file || pcl::io::savePCDFileBinary (pcd->temporaryPath (), cloud) != 0)
    {
      print_error ("Error: %s\n", faces_file ? ("cannot write " + pcd_path).c_str () : error.c_str ());
      return 1;
    }
    const std::vector<int> faces (samples.faces.begin (), samples.faces.end ());
    pcl::decomp::writeLabels (faces_file->stream (), faces);
    if (!outputs.commit (error))
    {
      print_error ("Error: %s\n", error.c_str ());
      return 1;
    }
  }
  print_info ("Sampled %zu meshes, %d points each (seed %d) into %s in %.1f s\n", ids.size (),
              points, seed, out_dir.c_str (), timer.toc () / 1000.0);
  return 0;
}
