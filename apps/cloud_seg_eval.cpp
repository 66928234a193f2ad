/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * cloud_seg_eval: score per-point segmentations of clouds sampled by psb_sample_clouds
 * against the benchmark's human face segmentations, carried to the points by their faces.
 */
#include "cloud_file.h"
#include "seg_eval_report.h"
#include "progress.h"
#include "tool_options.h"

#include <pcl/decomp/label_io.h>
#include <pcl/decomp/pcd_check.h>
#include <pcl/decomp/segmentation_metrics.h>
#include <pcl/mesh_decomp/mesh_io.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/console/time.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <filesystem>

namespace fs = std::filesystem;
using pcl::console::print_error;
using pcl::console::print_info;

namespace
{
const std::vector<std::string> kNames = {"1-RI", "HD", "Rm", "Rf", "GCE", "LCE"};
const std::vector<std::string> kOverall = {"1-RI", "HD", "GCE", "LCE"};
// Parts smaller than this fraction of the points are not counted as segments.
constexpr double kMinPartFraction = 0.01;

// One label per point from a PCD `label` field or a .labels file; "" when neither exists.
bool
readPrediction (const std::string& pred_dir, const std::string& name, std::vector<int>& labels,
                std::string& source, std::string& error)
{
  labels.clear ();
  const std::string pcd = (fs::path (pred_dir) / (name + ".pcd")).string ();
  const std::string txt = (fs::path (pred_dir) / (name + ".labels")).string ();
  if (seg_eval::isFile (pcd))
  {
    source = pcd;
    pcl::PCLPointCloud2 blob;
    if (!readCloudBlob (pcd, blob, error) || !readLabelField (blob, pcd, labels, error))
      return false;
    return true;
  }
  if (seg_eval::isFile (txt))
  {
    source = txt;
    return pcl::decomp::readLabels (txt, labels, error);
  }
  source.clear ();
  return true;
}
} // namespace

int
main (int argc, char** argv)
{
  tool::CommandLine cli (
      "cloud_seg_eval", "OFF_DIR HUMAN_SEG_DIR SAMPLE_DIR PRED_DIR [options]",
      "SAMPLE_DIR holds <id>.faces from psb_sample_clouds (the face of each point). The\n"
      "prediction is PRED_DIR/<id>.pcd with a `label` field, or PRED_DIR/<id>.labels (one\n"
      "label per line), one label per point in sample order. Each human face labelling\n"
      "HUMAN_SEG_DIR/<id>/<id>_*.seg becomes a point labelling through the faces; scores\n"
      "are averaged over the humans, then per category and over all models:\n"
      "1-RI over point pairs, HD (unit weights) with Rm and Rf, GCE, LCE. #seg is the\n"
      "number of predicted parts holding >= 1 % of the points, #human the humans' mean.\n"
      "The last line is: overall 1-RI=<x> HD=<x> GCE=<x> LCE=<x> models=<n>\n"
      "Exit status: 0 on success; 1 on bad arguments or unreadable/malformed files;\n"
      "2 when predictions are missing (each named on stderr; the rest is scored).");
  std::string ids_text, csv_path;
  bool per_model = false;
  std::vector<std::string> positional;
  cli.text ("--ids", ids_text, "LIST", "models to score, e.g. 1,2,21-24 (default: every SAMPLE_DIR/<id>.faces)");
  cli.text ("--csv", csv_path, "OUT.csv", "also write per-model, per-category and overall rows");
  cli.flag ("--per-model", per_model, "print one row per model above its category row");
  cli.positional ("OFF_DIR HUMAN_SEG_DIR SAMPLE_DIR PRED_DIR", positional, 4, 4);
  if (const int status = cli.parse (argc, argv); status >= 0)
    return status;
  std::vector<int> ids;
  std::string error;
  for (const std::string& d : positional)
    if (!seg_eval::isDirectory (d))
    {
      print_error ("Error: %s is not a directory\n", d.c_str ());
      return 1;
    }
  const std::string off_dir = positional[0], human_dir = positional[1];
  const std::string sample_dir = positional[2], pred_dir = positional[3];
  if (!seg_eval::selectIds (ids_text, sample_dir, ".faces", ids, error))
  {
    print_error ("Error: %s\n", error.c_str ());
    return 1;
  }

  pcl::console::TicToc timer;
  timer.tic ();
  std::vector<seg_eval::ModelScores> models;
  int missing = 0;
  tool::Progress progress ("cloud_seg_eval", !cli.quiet ());
  for (const int& id : ids) // a reference: &id is its position in ids
  {
    const tool::ItemDone done (progress, static_cast<std::size_t> (&id - ids.data ()) + 1, ids.size (), "clouds");
    const std::string name = std::to_string (id);
    std::vector<int> predicted;
    std::string source;
    if (!readPrediction (pred_dir, name, predicted, source, error))
    {
      print_error ("Error: %s\n", error.c_str ());
      return 1;
    }
    if (source.empty ())
    {
      print_error ("Error: missing prediction %s/%s.pcd (or .labels)\n", pred_dir.c_str (),
                   name.c_str ());
      ++missing;
      continue;
    }
    std::vector<int> faces;
    const std::string faces_path = (fs::path (sample_dir) / (name + ".faces")).string ();
    if (!pcl::decomp::readLabels (faces_path, faces, error))
    {
      print_error ("Error: %s\n", error.c_str ());
      return 1;
    }
    if (predicted.size () != faces.size () || faces.empty ())
    {
      print_error ("Error: %s has %zu labels for the %zu points of %s\n", source.c_str (),
                   predicted.size (), faces.size (), faces_path.c_str ());
      return 1;
    }
    pcl::mesh_decomp::TriangleMesh mesh;
    if (!pcl::mesh_decomp::readOff ((fs::path (off_dir) / (name + ".off")).string (), mesh, error))
    {
      print_error ("Error: %s\n", error.c_str ());
      return 1;
    }
    for (const int f : faces)
      if (f < 0 || static_cast<std::size_t> (f) >= mesh.numFaces ())
      {
        print_error ("Error: %s: face %d outside the %zu faces of mesh %d\n", faces_path.c_str (),
                     f, mesh.numFaces (), id);
        return 1;
      }
    const auto human_files = seg_eval::humanSegmentationFiles (human_dir, id);
    if (human_files.empty ())
    {
      print_error ("Error: no human segmentations %s/%d/%d_*.seg\n", human_dir.c_str (), id, id);
      return 1;
    }

    seg_eval::ModelScores model;
    model.id = id;
    model.humans = static_cast<int> (human_files.size ());
    model.predicted_segments =
        static_cast<double> (pcl::decomp::segmentCount (predicted, kMinPartFraction));
    seg_eval::MeanAccumulator acc (kNames.size ());
    std::vector<double> human_counts;
    std::vector<int> face_labels, point_labels (faces.size ());
    for (const auto& file : human_files)
    {
      if (!pcl::decomp::readLabels (file, face_labels, error, static_cast<long> (mesh.numFaces ())))
      {
        print_error ("Error: %s\n", error.c_str ());
        return 1;
      }
      for (std::size_t p = 0; p < faces.size (); ++p)
        point_labels[p] = face_labels[faces[p]];
      human_counts.push_back (
          static_cast<double> (pcl::decomp::segmentCount (point_labels, kMinPartFraction)));
      pcl::decomp::SegmentationScores s;
      if (!pcl::decomp::compareSegmentations (predicted, point_labels, {}, s))
        return 1;
      acc.add ({s.rand_index_error, s.hamming.distance, s.hamming.missing_rate,
                s.hamming.false_alarm_rate, s.consistency.gce, s.consistency.lce});
    }
    model.values = acc.mean ();
    model.human_segments = seg_eval::finiteMean (human_counts);
    models.push_back (std::move (model));
  }

  if (models.empty ())
  {
    print_error ("Error: nothing to score\n");
    return missing > 0 ? 2 : 1;
  }
  if (!csv_path.empty () && !seg_eval::writeCsv (csv_path, kNames, models, error))
  {
    print_error ("Error: %s\n", error.c_str ());
    return 1;
  }
  print_info ("Scored %zu clouds in %.1f s\n", models.size (), timer.toc () / 1000.0);
  seg_eval::printReport (kNames, models, kOverall, per_model);
  return missing > 0 ? 2 : 0;
}
