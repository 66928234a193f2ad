/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * mesh_seg_eval: score per-face segmentations against the human segmentations of the
 * Princeton Segmentation Benchmark (Chen, Golovinskiy and Funkhouser 2009) with its four
 * measures, per category and overall.
 */
#include "seg_eval_report.h"
#include "progress.h"
#include "tool_options.h"

#include <pcl/decomp/label_io.h>
#include <pcl/decomp/segmentation_metrics.h>
#include <pcl/mesh_decomp/cut_discrepancy.h>
#include <pcl/mesh_decomp/mesh_io.h>

#include <pcl/console/print.h>
#include <pcl/console/time.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using pcl::console::print_error;
using pcl::console::print_info;

namespace
{
const std::vector<std::string> kNames = {"1-RI", "HD", "Rm", "Rf", "GCE", "LCE", "CD"};
const std::vector<std::string> kOverall = {"1-RI", "HD", "GCE", "LCE", "CD"};

std::vector<double>
toValues (const pcl::decomp::SegmentationScores& s, double cd)
{
  return {s.rand_index_error, s.hamming.distance, s.hamming.missing_rate,
          s.hamming.false_alarm_rate, s.consistency.gce, s.consistency.lce, cd};
}

bool
readSeg (const std::string& path, std::size_t faces, std::vector<int>& labels)
{
  std::string error;
  if (!pcl::decomp::readLabels (path, labels, error, static_cast<long> (faces)))
  {
    print_error ("Error: %s\n", error.c_str ());
    return false;
  }
  return true;
}
} // namespace

int
main (int argc, char** argv)
{
  tool::CommandLine cli (
      "mesh_seg_eval", "OFF_DIR HUMAN_SEG_DIR PRED_DIR [options]\nOFF_DIR HUMAN_SEG_DIR --human-vs-human [options]",
      "Scores PRED_DIR/<id>.seg (one label per face of OFF_DIR/<id>.off) against every\n"
      "human segmentation HUMAN_SEG_DIR/<id>/<id>_*.seg and averages over the humans,\n"
      "then over the models of each category (id blocks of 20) and over all models.\n"
      "Measures (errors, lower is better): 1-RI Rand Index error over face pairs; HD\n"
      "area-weighted Hamming distance with its missing rate Rm and false-alarm rate Rf;\n"
      "GCE, LCE consistency errors; CD cut discrepancy (geodesic, over the average\n"
      "radius; undefined, and skipped in the means, when a side has no cut). #seg is the\n"
      "mean number of predicted segments, #human that of the humans.\n"
      "The last line is: overall 1-RI=<x> HD=<x> GCE=<x> LCE=<x> CD=<x> models=<n>\n"
      "Exit status: 0 on success; 1 on bad arguments or unreadable/malformed files;\n"
      "2 when predictions are missing (each named on stderr; the rest is scored).");
  std::string ids_text, csv_path;
  bool human_vs_human = false, per_model = false;
  std::vector<std::string> positional;
  cli.text ("--ids", ids_text, "LIST", "models to score, e.g. 1,2,21-24 (default: every OFF_DIR/<id>.off)");
  cli.text ("--csv", csv_path, "OUT.csv", "also write per-model, per-category and overall rows");
  cli.flag ("--human-vs-human", human_vs_human,
            "score each human segmentation against the other humans of\nthe same model (no PRED_DIR); models "
            "with one human are skipped");
  cli.flag ("--per-model", per_model, "print one row per model above its category row");
  cli.positional ("OFF_DIR HUMAN_SEG_DIR [PRED_DIR]", positional, 2, 3);
  if (const int status = cli.parse (argc, argv); status >= 0)
    return status;
  std::vector<int> ids;
  std::string error;
  const std::size_t expected = human_vs_human ? 2 : 3;
  if (positional.size () != expected)
  {
    cli.error (human_vs_human ? "expected OFF_DIR HUMAN_SEG_DIR" : "expected OFF_DIR HUMAN_SEG_DIR PRED_DIR");
    return 1;
  }
  const std::string off_dir = positional[0], human_dir = positional[1];
  const std::string pred_dir = human_vs_human ? "" : positional[2];
  for (const std::string& d : positional)
    if (!seg_eval::isDirectory (d))
    {
      print_error ("Error: %s is not a directory\n", d.c_str ());
      return 1;
    }
  if (!seg_eval::selectIds (ids_text, off_dir, ".off", ids, error))
  {
    print_error ("Error: %s\n", error.c_str ());
    return 1;
  }

  pcl::console::TicToc timer;
  timer.tic ();
  std::vector<seg_eval::ModelScores> models;
  int missing = 0;
  tool::Progress progress ("mesh_seg_eval", !cli.quiet ());
  for (const int& id : ids) // a reference: &id is its position in ids
  {
    const tool::ItemDone done (progress, static_cast<std::size_t> (&id - ids.data ()) + 1, ids.size (), "models");
    const std::string name = std::to_string (id);
    const std::string pred_path = (fs::path (pred_dir) / (name + ".seg")).string ();
    if (!human_vs_human && !seg_eval::isFile (pred_path))
    {
      print_error ("Error: missing prediction %s\n", pred_path.c_str ());
      ++missing;
      continue;
    }
    pcl::mesh_decomp::TriangleMesh mesh;
    const std::string off_path = (fs::path (off_dir) / (name + ".off")).string ();
    if (!pcl::mesh_decomp::readOff (off_path, mesh, error) || mesh.numFaces () == 0)
    {
      print_error ("Error: %s\n", error.empty () ? (off_path + ": no faces").c_str () : error.c_str ());
      return 1;
    }
    const auto human_files = seg_eval::humanSegmentationFiles (human_dir, id);
    if (human_files.empty ())
    {
      print_error ("Error: no human segmentations %s/%d/%d_*.seg\n", human_dir.c_str (), id, id);
      return 1;
    }
    if (human_vs_human && human_files.size () < 2)
    {
      print_info ("Skipping model %d: only one human segmentation\n", id);
      continue;
    }
    std::vector<std::vector<int>> humans (human_files.size ());
    for (std::size_t h = 0; h < human_files.size (); ++h)
      if (!readSeg (human_files[h], mesh.numFaces (), humans[h]))
        return 1;
    const std::vector<double> areas = pcl::mesh_decomp::computeFaceGeometry (mesh).areas;

    pcl::mesh_decomp::CutDiscrepancy cut_discrepancy (mesh);
    std::vector<pcl::mesh_decomp::CutField> fields (humans.size ());
    for (std::size_t h = 0; h < humans.size (); ++h)
      cut_discrepancy.computeCutField (humans[h], fields[h]);

    seg_eval::ModelScores model;
    model.id = id;
    model.humans = static_cast<int> (humans.size ());
    std::vector<double> human_counts;
    for (const auto& h : humans)
      human_counts.push_back (static_cast<double> (pcl::decomp::segmentCount (h)));
    model.human_segments = seg_eval::finiteMean (human_counts);

    // Score `predicted` against every reference except `skip`; mean over those references.
    const auto scoreAgainst = [&] (const std::vector<int>& predicted,
                                   const pcl::mesh_decomp::CutField& field, std::size_t skip,
                                   std::vector<double>& values) {
      seg_eval::MeanAccumulator acc (kNames.size ());
      for (std::size_t h = 0; h < humans.size (); ++h)
      {
        if (h == skip)
          continue;
        pcl::decomp::SegmentationScores s;
        if (!pcl::decomp::compareSegmentations (predicted, humans[h], areas, s))
          return false;
        acc.add (toValues (s, cut_discrepancy.compare (field, fields[h])));
      }
      values = acc.mean ();
      return true;
    };

    if (human_vs_human)
    {
      seg_eval::MeanAccumulator acc (kNames.size ());
      for (std::size_t i = 0; i < humans.size (); ++i)
      {
        std::vector<double> values;
        if (!scoreAgainst (humans[i], fields[i], i, values))
        {
          print_error ("Error: cannot score model %d (degenerate mesh?)\n", id);
          return 1;
        }
        acc.add (values);
      }
      model.values = acc.mean ();
      model.predicted_segments = model.human_segments;
    }
    else
    {
      std::vector<int> predicted;
      if (!readSeg (pred_path, mesh.numFaces (), predicted))
        return 1;
      pcl::mesh_decomp::CutField field;
      cut_discrepancy.computeCutField (predicted, field);
      if (!scoreAgainst (predicted, field, humans.size (), model.values))
      {
        print_error ("Error: cannot score model %d (degenerate mesh?)\n", id);
        return 1;
      }
      model.predicted_segments = static_cast<double> (pcl::decomp::segmentCount (predicted));
    }
    models.push_back (std::move (model));
  }

  if (models.empty ())
  {
    print_error ("Error: nothing to score\n");
    return missing > 0 ? 2 : 1;
  }
  if (!csv_path.empty ())
  {
    std::string error;
    if (!seg_eval::writeCsv (csv_path, kNames, models, error))
    {
      print_error ("Error: %s\n", error.c_str ());
      return 1;
    }
  }
  print_info ("Scored %zu models in %.1f s%s\n", models.size (), timer.toc () / 1000.0,
              human_vs_human ? " (each human against the other humans)" : "");
  seg_eval::printReport (kNames, models, kOverall, per_model);
  return missing > 0 ? 2 : 0;
}
