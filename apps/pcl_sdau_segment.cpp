/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * pcl_sdau_segment: decompose a point cloud into parts with pcl::SDAUSegmentation. The output
 * keeps the input's points and fields, in input order, with a `label` field added.
 */
#include "cloud_file.h"
#include "cloud_output.h"
#include "progress.h"
#include "sdau_segment_skeleton.h" // --skeleton (issue 8)
#include "skeleton_outputs.h"
#include "tool_files.h"
#include "tool_options.h"

#include "batch_runner.h" // apps/batch
#include "peak_memory.h"  // apps/batch

#include <pcl/decomp/number_text.h>
#include <pcl/decomp/output_file.h>
#include <pcl/segmentation/sdau_segmentation.h>

#include <pcl/common/point_tests.h>
#include <pcl/conversions.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <filesystem>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

using pcl::console::print_error;
using pcl::console::print_info;
using Sdau = pcl::SDAUSegmentation<pcl::PointXYZ>;

namespace
{
bool
hasField (const pcl::PCLPointCloud2& cloud, const std::string& name)
{
  for (const auto& f : cloud.fields)
    if (f.name == name)
      return true;
  return false;
}

/** \brief The tool's settings: its own options, and the segmentation's parameters (the
  * class's defaults, then --parameters FILE, then the options). */
struct Settings
{
  Settings () = default;
  Settings (const Settings&) = delete; // the table is bound to this object's parameters
  std::string output, ply, skeleton, csv_path;
  bool batch_ply = false, batch_skeleton = false; ///< --ply, --skeleton with --batch (switches)
  batch::BatchOptions batch;
  std::vector<std::string> inputs;
  pcl::SDAUParameters parameters;
  const pcl::decomp::ParameterTable table = parameters.table ();
};

/** \brief The option names the tool had before it read the parameter table, each the same
  * option as its table entry's, and `--paper`, the preset SDAUParameters::paper (). */
const std::vector<tool::ParameterAlias>&
sdauOptionAliases ()
{
  static const std::vector<tool::ParameterAlias> aliases =
      tool::withPaperPreset<pcl::SDAUParameters> ({
          {"-k", "neighbours", ""},
          {"--max-dist", "max_neighbour_distance", ""},
          {"--markers", "marker_source", ""},
          {"--persistence", "geodesic_persistence", ""},
          {"--concavity", "concavity_threshold", ""},
          {"--no-core", "core_marker", "false"},
          {"--variation", "variation_threshold", ""},
          {"--merge-concave", "merge_concave_fraction", ""},
          {"--min-part", "min_part_fraction", ""},
          {"--no-orient", "orient_normals", "false"},
      });
  return aliases;
}

// With --batch, -o is a folder and --ply, --skeleton are switches (each input's outputs are
// named after it); the options are registered for the mode the command line asks for.
void
addOptions (tool::CommandLine& cli, Settings& s, bool batch_mode)
{
  if (!batch_mode)
  {
    cli.text ("-o", s.output, "FILE", "output labelled PCD (required)");
    cli.text ("--ply", s.ply, "FILE", "also write a PLY coloured by part");
    cli.text ("--skeleton", s.skeleton, "PREFIX",
              "also write PREFIX_skeleton.ply/.json, PREFIX_skeleton_full.ply,\n"
              "PREFIX_graph.dot/.json (skeleton and semantic graph)");
  }
  else
  {
    cli.text ("-o", s.output, "DIR", "output folder (required): OUTPUT_DIR/<input>.pcd");
    cli.flag ("--ply", s.batch_ply, "also write OUTPUT_DIR/<input>.ply coloured by part");
    cli.flag ("--skeleton", s.batch_skeleton, "also write the skeleton files, prefix OUTPUT_DIR/<input>");
  }
  cli.text ("--csv", s.csv_path, "FILE", "append per-cloud figures: name,points,parts,seconds,\nsegment_seconds,peak_rss_mb");
  batch::addBatchOptions (cli, s.batch, "cloud (.pcd .ply)");
  cli.table (s.table, "Segmentation options (pcl::SDAUParameters; lengths in mean point spacings s)",
             sdauOptionAliases ());
  cli.positional ("INPUT", s.inputs, batch_mode ? 0 : 1, batch_mode ? 0 : 1);
}

/** \brief Where one cloud's outputs go. */
struct CloudOutputs
{
  std::string labels, ply, skeleton; ///< the PCD; the PLY and the skeleton prefix when wanted
};

/** \brief Segment one cloud and write its outputs, all committed together (OutputSet). In a
  * batch (progress null) the per-cloud lines are left out and the cloud runs on one thread
  * unless --threads says otherwise (parallel batch jobs share the cores). */
batch::TaskResult
segmentCloud (const Settings& s, bool threads_given, const std::string& input, const CloudOutputs& files,
              tool::Progress* progress)
{
  batch::TaskResult result;
  std::string& error = result.error;
  const bool batch_job = progress == nullptr;
  pcl::SDAUParameters parameters = s.parameters;
  if (batch_job && !threads_given)
    parameters.run.threads = 1;
  Sdau sdau;
  if (!sdau.setParameters (parameters))
  {
    error = "segmentation parameters refused (see the message above)";
    return result;
  }
  if (progress)
    progress->stage ("reading");
  pcl::console::TicToc tt;
  tt.tic ();
  CloudFile file;
  if (!readCloudFile (input, file, error))
    return result;
  const pcl::PCLPointCloud2& blob = file.blob;
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = file.cloud;
  const pcl::IndicesPtr finite = file.finite;
  if (!batch_job)
    print_info ("Read %s: %zu points in %.0f ms\n", input.c_str (), cloud->size (), tt.toc ());
  if (finite->size () < cloud->size ())
    print_info ("%s: %zu points with non-finite coordinates are left out\n", input.c_str (),
                cloud->size () - finite->size ());
  sdau.setInputCloud (cloud);
  sdau.setIndices (finite);
  // Unoriented normals are the input's own: a cloud without them gets oriented estimates.
  if (!parameters.normals.orient_normals)
  {
    if (hasField (blob, "normal_x"))
    {
      pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
      pcl::fromPCLPointCloud2 (blob, *normals);
      sdau.setInputNormals (normals);
    }
    else
    {
      pcl::console::print_warn ("%s has no normal_x/y/z fields: its normals are estimated and oriented\n",
                                input.c_str ());
      sdau.setOrientNormals (true);
    }
  }
  if (progress)
  {
    progress->stage ("segmenting");
    sdau.setProgressCallback (progress->callback ());
  }
  std::vector<pcl::PointIndices> parts;
  pcl::console::TicToc timer;
  timer.tic ();
  const bool segmented = sdau.segment (parts);
  const double seconds = timer.toc () / 1000.0;
  if (!segmented)
  {
    error = input + ": segmentation failed (see above)";
    return result;
  }
  const pcl::SDAUStageTimings& t = sdau.getStageTimings ();
  if (!batch_job)
  {
    // The noise level as the docs define it (sigma over the bounding-box diagonal), then the
    // median k_p that gates the heavy-noise rules.
    const pcl::sdau::SurfaceNoise& noise = sdau.getNoiseEstimate ();
    print_info ("%zu parts from %zu markers (%zu contour points, %zu hull points); spacing %g; "
                "concavity threshold %g; noise sigma %g estimated (%.3g %% of the diagonal); "
                "median k_p %g; fits on %d neighbours\n",
                parts.size (), sdau.getMarkers ().size (), sdau.getContourPoints ().size (),
                sdau.getHullPoints ().size (), sdau.getSpacing (),
                sdau.getUsedConcavityThreshold (), noise.sigma, 100.0 * noise.level (),
                sdau.getNoiseLevel (), sdau.getFitNeighbours ());
    print_info ("Timings (ms): knn %.1f  normals %.1f  curvature %.1f  contour %.1f  hull %.1f  "
                "clustering %.1f  geodesic markers %.1f  growing %.1f  merging %.1f  total %.1f\n",
                t.knn, t.normals, t.curvature, t.contour, t.hull, t.clustering, t.markers, t.growing,
                t.merging, t.total);
  }

  // Every output goes into one set, committed at the end: all of them or none.
  const std::vector<int>& labels = sdau.getPointLabels ();
  pcl::decomp::OutputSet outputs;
  pcl::PCLPointCloud2 out;
  pcl::decomp::OutputFile* pcd = nullptr;
  if (!labelledCloud (blob, labels, out, error) || !(pcd = outputs.add (files.labels, error)))
    return result;
  writePcdBinary (pcd->stream (), out);
  if (!files.ply.empty ())
  {
    std::vector<float> xyz;
    pcl::decomp::OutputFile* ply = nullptr;
    if (!cloudCoordinates (blob, xyz, error) || !(ply = outputs.add (files.ply, error)))
      return result;
    writeLabelledPointsPly (ply->stream (), xyz, labels);
  }
  if (!files.skeleton.empty ())
  {
    if (progress)
      progress->stage ("skeleton");
    if (!writeSegmentationSkeleton (sdau, files.skeleton, outputs, error))
      return result;
  }
  if (progress)
    progress->stage ("writing");
  const std::vector<std::string> written = outputs.paths ();
  if (!outputs.commit (error))
    return result;
  if (!batch_job)
    for (const auto& w : written)
      print_info ("Wrote %s\n", w.c_str ());
  result.outputs = written;
  char line[96];
  std::snprintf (line, sizeof (line), "%zu points, %zu parts, %.3f s", cloud->size (), parts.size (), seconds);
  result.summary = line;
  if (!s.csv_path.empty ())
  {
    using pcl::decomp::formatNumber;
    std::ostringstream row;
    row << fs::path (input).stem ().string () << ',' << cloud->size () << ',' << parts.size () << ','
        << formatNumber (seconds) << ',' << formatNumber (t.total / 1000.0) << ','
        << formatNumber (batch::peakResidentMb ()) << '\n';
    if (!pcl::decomp::appendFileAtomically (s.csv_path, "name,points,parts,seconds,segment_seconds,peak_rss_mb\n",
                                            row.str (), error))
      return result;
  }
  result.ok = true;
  return result;
}

// --batch: the folder tree, resumable, optionally sharded and parallel (apps/batch).
int
runCloudBatch (const Settings& s, bool threads_given, batch::BatchSettings& settings, tool::Progress& progress,
               int argc, char** argv)
{
  settings.output_dir = s.output;
  settings.kind = "cloud";
  settings.what = "clouds";
  settings.extensions = tool::kCloudExtensions;
  settings.output_extension = ".pcd";
  if (s.batch_ply)
    settings.other_extensions.push_back (".ply");
  if (s.batch_skeleton)
    for (const auto& path : skeletonOutputPaths (""))
      settings.other_extensions.push_back (path);
  if (!s.csv_path.empty ())
    settings.extra_outputs.push_back (s.csv_path);
  settings.options = batch::optionsKey ("pcl_sdau_segment", argc, argv);
  settings.progress = &progress;
  const auto task = [&] (const batch::BatchTask& t) {
    CloudOutputs files;
    files.labels = t.output;
    if (s.batch_ply)
      files.ply = t.stem + ".ply";
    if (s.batch_skeleton)
      files.skeleton = t.stem;
    return segmentCloud (s, threads_given, t.input.path, files, nullptr);
  };
  return batch::runBatchTool (settings, task);
}
} // namespace

int
main (int argc, char** argv)
{
  tool::CommandLine cli ("pcl_sdau_segment",
                         "INPUT.pcd|ply -o LABELS.pcd [options]\n"
                         "--batch INPUT_DIR -o OUTPUT_DIR [--ply] [--skeleton] [options]",
                         "Decomposes a point cloud into parts (SDAU: kNN graph, oriented normals, cubic-fit\n"
                         "curvature, markers, minima-rule region growing) and writes the input points, in\n"
                         "input order and with all their fields, with a `label` field after x, y and z\n"
                         "(binary PCD). Points with non-finite coordinates are not segmented and get label\n"
                         "4294967295 (-1). Lengths are in units of the mean point spacing s. Outputs are\n"
                         "written whole (a temporary file renamed into place) and never over an input.\n"
                         "With --batch, -o is a folder and --ply, --skeleton are switches.");
  Settings s;
  const bool batch_mode = !tool::CommandLine::peek (argc, argv, "--batch").empty ();
  addOptions (cli, s, batch_mode);
  if (const int status = cli.parse (argc, argv); status >= 0)
    return status;
  if (s.output.empty ())
  {
    cli.error (batch_mode ? "-o OUTPUT_DIR is required" : "-o OUTPUT.pcd is required");
    return 1;
  }
  batch::BatchSettings settings;
  if (std::string why; !batch::applyBatchOptions (cli, s.batch, settings, why))
  {
    cli.error (why);
    return 1;
  }
  const bool threads_given = cli.given ("--threads");
  tool::Progress progress ("pcl_sdau_segment", !cli.quiet ());
  if (batch_mode)
    return runCloudBatch (s, threads_given, settings, progress, argc, argv);

  const std::string& input = s.inputs[0];
  tool::FilePlan files;
  files.input (input);
  files.output (s.output);
  if (!s.ply.empty ())
    files.output (s.ply);
  if (!s.skeleton.empty ())
    for (const auto& path : skeletonOutputPaths (s.skeleton))
      files.output (path);
  if (!s.csv_path.empty ())
    files.output (s.csv_path);
  std::string why = tool::checkExtension (input, tool::kCloudExtensions, "cloud");
  if (why.empty ())
    why = files.check ();
  if (!why.empty ())
  {
    print_error ("Error: %s\n", why.c_str ());
    return 1;
  }
  const batch::TaskResult r = segmentCloud (s, threads_given, input, {s.output, s.ply, s.skeleton}, &progress);
  if (!r.ok)
  {
    print_error ("Error: %s\n", r.error.c_str ());
    return 1;
  }
  return 0;
}
