/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * bench_sdau_noise_set: SDAUSegmentation (in named configurations) and PCL's CPC (as
 * cloud_peer_segment --method cpc runs it) on the clouds of the noise benchmark
 * (make_sdau_noise_data), scored against every reference segmentation of each model. One
 * row per cloud and method goes to OUT_DIR/<method>.tsv as soon as it is known; rows already
 * there are not computed again, so runs can be stopped, resumed and extended. The tables
 * come from scripts/sdau_noise_tables.py. Prints progress; not a test.
 */
#include "manifest.h"
#include "seg_eval_report.h"

#include "cloud_peers.h"

#include <pcl/decomp/label_io.h>
#include <pcl/decomp/segmentation_metrics.h>
#include <pcl/segmentation/sdau_segmentation.h>
#include <pcl/segmentation/sdau_skeleton.h>
#include <pcl/segmentation/sdau/detail/noise_estimation.h>

#include <pcl/console/parse.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using noise_benchmark::CloudEntry;
using pcl::console::print_error;
using pcl::console::print_info;

namespace
{
void
printHelp (const char* program)
{
  print_info ("Syntax: %s DATA_DIR OUT_DIR [options]\n\n", program);
  print_info (
      "Runs the methods on the clouds of DATA_DIR/manifest.tsv (make_sdau_noise_data) and\n"
      "appends one row per cloud to OUT_DIR/<method>.tsv: 1-RI averaged over the model's\n"
      "reference segmentations, parts holding >= 1 %% of the points, the references' mean part\n"
      "count, the worst IoU of a reference part with its best found part (part-built shapes),\n"
      "the method's noise and spacing estimates, CPU seconds, and for SDAU on part-built shapes\n"
      "the semantic graph's core part (its most common true label) and limb count (leaf\n"
      "nodes). Rows already in the file are kept and not computed again.\n\n");
  print_info ("Options:\n");
  print_info ("  --method NAME[=OPTIONS]  a method to run (repeatable): cpc, or sdau with a name of\n"
              "                           your choice and OPTIONS `key=value,key=value` (SDAU\n"
              "                           parameters by name, see --list-options), e.g.\n"
              "                           --method sdau --method sdau_no_fold=fold_angle=0\n"
              "                           (a name starting with sdau is SDAU; noise_estimate runs\n"
              "                           SDAU's noise estimate alone; default: sdau, cpc)\n");
  print_info ("  --subset NAME            all (default) | dev: PSB models at positions 1 and 2 of\n"
              "                           each category and seeds 1 and 2, every shape | mini:\n"
              "                           position 1 and seed 1\n");
  print_info ("  --source S               psb | shape | all (default all)\n");
  print_info ("  --kinds LIST             uniform,scan1,scan3 (default all)\n");
  print_info ("  --levels LIST            only these noise levels, e.g. 0,0.005 (default all)\n");
  print_info ("  --max-seed N             only seeds 1..N\n");
  print_info ("  --max-position N         only PSB models at positions 1..N of their category\n");
  print_info ("  --jobs N                 clouds run at once, one thread each (default 1)\n");
  print_info ("  --list-options           the SDAU option names, then exit\n");
  print_info ("  -h, --help               this help\n");
}

using Sdau = pcl::SDAUSegmentation<pcl::PointXYZ>;

struct BenchCommandLine
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;

  std::string
  value (const std::string& name, const std::string& fallback = "") const
  {
    const auto it = values.find (name);
    return it == values.end () ? fallback : it->second;
  }
};

// SDAU options by parameter name: the leaf names of pcl::SDAUParameters' table (the tools'
// names with underscores), checked by the table.
bool
applySdauOption (Sdau& sdau, const std::string& key, const std::string& value,
                 std::string& error)
{
  pcl::SDAUParameters parameters = sdau.getParameters ();
  const std::string refused = parameters.table ().set (key, value);
  if (!refused.empty ())
  {
    error = refused + " (see --list-options)";
    return false;
  }
  sdau.setParameters (parameters);
  return true;
}

struct Method
{
  std::string name;                                  // file name
  bool sdau = false;
  std::vector<std::pair<std::string, std::string>> options; // SDAU key=value
  std::string text;                                  // as given, recorded in the file
};

bool
parseMethod (const std::string& spec, Method& m, std::string& error)
{
  const auto eq = spec.find ('=');
  m.name = spec.substr (0, eq);
  m.text = eq == std::string::npos ? "" : spec.substr (eq + 1);
  if (m.name == "cpc")
  {
    if (!m.text.empty ())
    {
      error = m.name + " takes no options";
      return false;
    }
    return true;
  }
  if (m.name.compare (0, 14, "noise_estimate") == 0)
  {
    // reach=R,quantile=Q
    std::stringstream ss (m.text);
    std::string item;
    while (std::getline (ss, item, ','))
    {
      const auto e = item.find ('=');
      const std::string key = item.substr (0, e);
      if (e == std::string::npos || (key != "reach" && key != "quantile"))
      {
        error = "noise_estimate options: reach=R,quantile=Q";
        return false;
      }
      m.options.emplace_back (key, item.substr (e + 1));
    }
    return true;
  }
  if (m.name.compare (0, 4, "sdau") != 0 ||
      m.name.find_first_not_of ("abcdefghijklmnopqrstuvwxyz0123456789_-.") != std::string::npos)
  {
    error = "method " + m.name + ": cpc, noise_estimate, or a name sdau[_...] of [a-z0-9_-.]";
    return false;
  }
  m.sdau = true;
  std::stringstream ss (m.text);
  std::string item;
  Sdau probe;
  while (std::getline (ss, item, ','))
  {
    const auto e = item.find ('=');
    if (e == std::string::npos)
    {
      error = "method " + m.name + ": expected key=value, got " + item;
      return false;
    }
    m.options.emplace_back (item.substr (0, e), item.substr (e + 1));
    if (!applySdauOption (probe, m.options.back ().first, m.options.back ().second, error))
      return false;
  }
  return true;
}

struct Result
{
  double rand_error = 0.0, parts = 0.0, human_parts = 0.0, worst_iou = -1.0;
  double noise = -1.0, spacing = -1.0, used_spacing = -1.0, kp = -1.0, seconds = 0.0;
  int core = -2, limbs = -1, points = 0;
};

// The worst, over the reference's parts of >= 1 % of the points, of the best IoU with a
// found part.
double
worstIou (const std::vector<int>& found, const std::vector<int>& truth)
{
  std::map<int, std::size_t> truth_size, found_size;
  std::map<std::pair<int, int>, std::size_t> both;
  for (std::size_t i = 0; i < found.size (); ++i)
  {
    ++truth_size[truth[i]];
    ++found_size[found[i]];
    ++both[{truth[i], found[i]}];
  }
  double worst = 1.0;
  for (const auto& [t, ts] : truth_size)
  {
    if (100 * ts < truth.size ())
      continue;
    double best = 0.0;
    for (const auto& [f, fs] : found_size)
    {
      const auto it = both.find ({t, f});
      if (it != both.end ())
        best = std::max (best, double (it->second) / double (ts + fs - it->second));
    }
    worst = std::min (worst, best);
  }
  return worst;
}

double
cpuSeconds ()
{
  timespec ts;
  clock_gettime (CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

bool
runCloud (const CloudEntry& e, const Method& m, Result& r, std::string& error)
{
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>> ();
  if (pcl::io::loadPCDFile (e.pcd, *cloud) != 0 || cloud->empty ())
  {
    error = e.pcd + ": cannot read";
    return false;
  }
  std::vector<int> faces;
  if (!pcl::decomp::readLabels (e.faces, faces, error) || faces.size () != cloud->size ())
  {
    error = e.faces + ": " + (error.empty () ? "not one face per point" : error);
    return false;
  }
  const auto refs = noise_benchmark::referenceSegmentations (e);
  if (refs.empty ())
  {
    error = e.segs + ": no reference segmentations of " + e.model;
    return false;
  }
  r.points = static_cast<int> (cloud->size ());
  std::vector<int> labels;
  const double start = cpuSeconds ();
  if (m.sdau)
  {
    Sdau sdau;
    for (const auto& [k, v] : m.options)
      if (!applySdauOption (sdau, k, v, error))
        return false;
    sdau.setInputCloud (cloud);
    std::vector<pcl::PointIndices> parts;
    sdau.segment (parts);
    labels = sdau.getPointLabels ();
    if (parts.empty ())
    {
      error = e.name + ": SDAU failed";
      return false;
    }
    r.seconds = cpuSeconds () - start;
    r.kp = sdau.getNoiseLevel ();
    // Both against the mesh's diagonal, the noise level's definition (the cloud's own box
    // grows with the noise).
    r.noise = sdau.getNoiseEstimate ().sigma / e.diagonal;
    r.spacing = sdau.getNoiseEstimate ().spacing / e.diagonal;
    r.used_spacing = sdau.getSpacing () / e.diagonal;
    if (e.source == "shape")
    {
      pcl::SDAUSkeletonExtraction<pcl::PointXYZ> skeleton;
      skeleton.setInputCloud (cloud);
      skeleton.setPointLabels (labels);
      skeleton.setKnnGraph (sdau.getKnnGraph (), sdau.getSpacing ());
      if (skeleton.compute ())
      {
        const auto& graph = skeleton.getSemanticGraph ();
        std::vector<int> degree (graph.nodes.size (), 0);
        for (const auto& edge : graph.edges)
          if (edge.source != edge.target)
          {
            ++degree[edge.source];
            ++degree[edge.target];
          }
        r.limbs = static_cast<int> (std::count (degree.begin (), degree.end (), 1));
        r.core = -1;
        if (graph.core >= 0)
        {
          // The core part's most common true label.
          std::vector<int> truth;
          if (pcl::decomp::readLabels (refs[0], truth, error))
          {
            std::map<int, int> votes;
            for (std::size_t i = 0; i < labels.size (); ++i)
              if (labels[i] == graph.nodes[graph.core].label)
                ++votes[truth[faces[i]]];
            int best = 0;
            for (const auto& [l, c] : votes)
              if (c > best)
              {
                best = c;
                r.core = l;
              }
          }
        }
      }
    }
  }
  else if (m.name.compare (0, 14, "noise_estimate") == 0)
  {
    // The estimate alone (sdau/detail/noise_estimation.h, as SDAUSegmentation runs it); one part.
    const pcl::SDAUParameters defaults;
    double reach = defaults.noise.estimate_reach, q = defaults.noise.estimate_quantile;
    for (const auto& [k, v] : m.options)
      (k == "reach" ? reach : q) = std::atof (v.c_str ());
    const pcl::sdau::SurfaceNoise est =
        pcl::sdau::detail::estimateSurfaceNoise (*cloud, reach, q);
    r.seconds = cpuSeconds () - start;
    r.noise = est.sigma / e.diagonal;
    r.spacing = est.spacing / e.diagonal;
    labels.assign (cloud->size (), 0);
  }
  else
  {
    labels.assign (cloud->size (), 0);
    cloud_peers::CloudScale scale;
    std::size_t supervoxels = 0;
    const cloud_peers::SupervoxelParams sv;
    const cloud_peers::LccpParams merge = cloud_peers::cpcMergeDefaults ();
    const cloud_peers::CpcParams cpc;
    if (!cloud_peers::measureScale (cloud, scale) ||
        !cloud_peers::segmentSupervoxels (cloud, scale.mean_spacing, sv, merge, &cpc, labels,
                                          supervoxels))
    {
      error = e.name + ": CPC failed";
      return false;
    }
    cloud_peers::assignUnlabelledToNearest (cloud, labels);
    r.seconds = cpuSeconds () - start;
  }
  r.parts = static_cast<double> (pcl::decomp::segmentCount (labels, 0.01));
  double sum = 0.0, human = 0.0;
  std::vector<int> face_labels, truth (faces.size ());
  for (const auto& file : refs)
  {
    if (!pcl::decomp::readLabels (file, face_labels, error))
      return false;
    for (std::size_t i = 0; i < faces.size (); ++i)
    {
      if (faces[i] < 0 || static_cast<std::size_t> (faces[i]) >= face_labels.size ())
      {
        error = e.faces + ": face outside the mesh";
        return false;
      }
      truth[i] = face_labels[faces[i]];
    }
    sum += pcl::decomp::randIndexError (labels, truth);
    human += static_cast<double> (pcl::decomp::segmentCount (truth, 0.01));
    if (e.source == "shape")
      r.worst_iou = worstIou (labels, truth);
  }
  r.rand_error = sum / refs.size ();
  r.human_parts = human / refs.size ();
  return true;
}

const char* kColumns = "cloud\trand_error\tparts\thuman_parts\tworst_iou\tnoise\tspacing\t"
                       "used_spacing\tkp\tseconds\tcore\tlimbs\tpoints";

// Rows already computed (by cloud name); a file made with other options is an error.
bool
readDone (const std::string& path, const Method& m, std::set<std::string>& done,
          std::string& error)
{
  std::ifstream in (path);
  if (!in)
    return true;
  std::string line;
  const std::string expect = "# options: " + m.text;
  if (!std::getline (in, line) || line != expect)
  {
    error = path + " was made with other options (" + line + "); use another method name";
    return false;
  }
  std::getline (in, line); // columns
  while (std::getline (in, line))
    if (!line.empty ())
      done.insert (line.substr (0, line.find ('\t')));
  return true;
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
  if (pcl::console::find_switch (argc, argv, "--list-options"))
  {
    pcl::SDAUParameters parameters;
    const pcl::decomp::ParameterTable table = parameters.table (); // outlives the loop
    for (const auto& entry : table.entries ())
      std::printf ("%s\n", entry.leaf ().c_str ());
    return 0;
  }
  // --method may repeat: collect it by hand, the rest by the strict parser.
  std::vector<std::string> method_specs;
  std::vector<char*> rest{argv[0]};
  for (int a = 1; a < argc; ++a)
    if (std::string (argv[a]) == "--method" && a + 1 < argc)
      method_specs.push_back (argv[++a]);
    else
      rest.push_back (argv[a]);
  // The rest: DATA_DIR OUT_DIR and options that take a value; anything else is an error.
  const std::set<std::string> value_options = {"--subset", "--source",   "--kinds",
                                               "--levels", "--max-seed", "--max-position",
                                               "--jobs"};
  BenchCommandLine line;
  std::string error;
  for (std::size_t a = 1; a < rest.size (); ++a)
  {
    const std::string arg = rest[a];
    if (value_options.count (arg) && a + 1 < rest.size ())
      line.values[arg] = rest[++a];
    else if (!arg.empty () && arg[0] == '-')
    {
      print_error ("Error: unknown option or missing value: %s (see -h)\n", arg.c_str ());
      return 1;
    }
    else
      line.positional.push_back (arg);
  }
  if (line.positional.size () != 2)
  {
    print_error ("Error: expected DATA_DIR OUT_DIR (see -h)\n");
    return 1;
  }
  if (method_specs.empty ())
    method_specs = {"sdau", "cpc"};
  std::vector<Method> methods;
  std::set<std::string> names;
  for (const auto& spec : method_specs)
  {
    Method m;
    if (!parseMethod (spec, m, error))
    {
      print_error ("Error: %s\n", error.c_str ());
      return 1;
    }
    if (!names.insert (m.name).second)
    {
      print_error ("Error: method %s given twice\n", m.name.c_str ());
      return 1;
    }
    methods.push_back (m);
  }
  const std::string subset = line.value ("--subset", "all"),
                    source = line.value ("--source", "all");
  if (subset != "all" && subset != "dev" && subset != "mini")
  {
    print_error ("Error: --subset must be all, dev or mini\n");
    return 1;
  }
  if (source != "all" && source != "psb" && source != "shape")
  {
    print_error ("Error: --source must be psb, shape or all\n");
    return 1;
  }
  std::set<std::string> kinds{"uniform", "scan1", "scan3"};
  if (!line.value ("--kinds").empty ())
  {
    kinds.clear ();
    std::stringstream ss (line.value ("--kinds"));
    std::string k;
    while (std::getline (ss, k, ','))
    {
      if (k != "uniform" && k != "scan1" && k != "scan3")
      {
        print_error ("Error: unknown kind %s\n", k.c_str ());
        return 1;
      }
      kinds.insert (k);
    }
  }
  std::vector<double> levels;
  if (!line.value ("--levels").empty ())
  {
    std::stringstream ss (line.value ("--levels"));
    std::string l;
    while (std::getline (ss, l, ','))
      levels.push_back (std::atof (l.c_str ()));
  }
  int max_seed = 1 << 30, max_position = 1 << 30, jobs = 1;
  pcl::console::parse_argument (static_cast<int> (rest.size ()), rest.data (), "--max-seed", max_seed);
  pcl::console::parse_argument (static_cast<int> (rest.size ()), rest.data (), "--max-position",
                                max_position);
  pcl::console::parse_argument (static_cast<int> (rest.size ()), rest.data (), "--jobs", jobs);
  if (jobs < 1 || jobs > 64 || max_seed < 1 || max_position < 1)
  {
    print_error ("Error: --jobs must be in 1..64, --max-seed and --max-position >= 1\n");
    return 1;
  }

  const fs::path data = line.positional[0], out = line.positional[1];
  std::vector<CloudEntry> entries;
  if (!noise_benchmark::readManifest ((data / "manifest.tsv").string (), entries, error))
  {
    print_error ("Error: %s\n", error.c_str ());
    return 1;
  }
  std::vector<CloudEntry> selected;
  for (const auto& e : entries)
  {
    if (!kinds.count (e.kind) || e.seed > max_seed || (source != "all" && e.source != source) ||
        (e.source == "psb" && e.position > max_position))
      continue;
    if (subset == "dev" && (e.seed > 2 || (e.source == "psb" && e.position > 2)))
      continue;
    if (subset == "mini" && (e.seed > 1 || (e.source == "psb" && e.position > 1)))
      continue;
    if (!levels.empty () &&
        std::none_of (levels.begin (), levels.end (),
                      [&] (double l) { return std::abs (l - e.level) < 1e-9; }))
      continue;
    selected.push_back (e);
  }
  fs::create_directories (out);
  pcl::console::setVerbosityLevel (pcl::console::L_ALWAYS);

  for (const Method& m : methods)
  {
    const std::string path = (out / (m.name + ".tsv")).string ();
    std::set<std::string> done;
    if (!readDone (path, m, done, error))
    {
      print_error ("Error: %s\n", error.c_str ());
      return 1;
    }
    std::vector<const CloudEntry*> todo;
    for (const auto& e : selected)
      if (!done.count (e.name))
        todo.push_back (&e);
    const bool fresh = !fs::exists (path);
    std::ofstream file (path, std::ios::app);
    if (!file)
    {
      print_error ("Error: cannot write %s\n", path.c_str ());
      return 1;
    }
    if (fresh)
      file << "# options: " << m.text << '\n' << kColumns << '\n' << std::flush;
    std::fprintf (stderr, "%s: %zu clouds (%zu done before)\n", m.name.c_str (), todo.size (),
                  selected.size () - todo.size ());
    std::atomic<std::size_t> next{0};
    std::size_t finished = 0, failed = 0;
    std::mutex lock;
    const auto begin = std::chrono::steady_clock::now ();
    auto work = [&] () {
      for (std::size_t t = next++; t < todo.size (); t = next++)
      {
        Result r;
        std::string err;
        const bool ok = runCloud (*todo[t], m, r, err);
        std::lock_guard<std::mutex> guard (lock);
        ++finished;
        if (!ok)
        {
          ++failed;
          std::fprintf (stderr, "\nError: %s\n", err.c_str ());
          continue;
        }
        char row[512];
        std::snprintf (row, sizeof (row),
                       "%s\t%.6f\t%.0f\t%.3f\t%.4f\t%.6g\t%.6g\t%.6g\t%.6g\t%.3f\t%d\t%d\t%d\n",
                       todo[t]->name.c_str (), r.rand_error, r.parts, r.human_parts, r.worst_iou,
                       r.noise, r.spacing, r.used_spacing, r.kp, r.seconds, r.core, r.limbs,
                       r.points);
        file << row << std::flush;
        const double elapsed = std::chrono::duration<double> (std::chrono::steady_clock::now () - begin).count ();
        std::fprintf (stderr, "\r%s: %zu/%zu, %.0f s, about %.0f s left   ", m.name.c_str (),
                      finished, todo.size (), elapsed,
                      elapsed / finished * (todo.size () - finished));
      }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j)
      threads.emplace_back (work);
    for (auto& t : threads)
      t.join ();
    std::fprintf (stderr, "\n");
    if (failed > 0)
    {
      print_error ("Error: %zu clouds failed\n", failed);
      return 1;
    }
  }
  return 0;
}
