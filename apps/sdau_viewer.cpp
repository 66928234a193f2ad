/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * sdau_viewer: a point cloud coloured by its SDAU parts, with the method's contour points,
 * hull points, markers, skeleton stages and semantic graph one key away.
 */
#include "cloud_file.h"
#include "progress.h"
#include "tool_files.h"
#include "tool_options.h"
#include "viewer_support.h"

#include <pcl/segmentation/sdau_segmentation.h>
#include <pcl/segmentation/sdau_skeleton.h>

#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/common/common.h>
#include <pcl/mesh_decomp/mesh_io.h>
#include <pcl/point_types.h>

#include <pcl/common/point_tests.h>

#include <climits>
#include <memory>
#include <set>
#include <sstream>

using pcl::console::print_error;
using pcl::console::print_info;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

namespace
{
const char* kKeys = "keys: v contour points   y hull points   m markers   k skeleton stage (cycle)\n"
                    "      n semantic graph   shift+click a point: part, curvature, variation\n"
                    "      t hide/show this text   q quit";
const char* kStages[] = {"off", "initial", "contracted", "smoothed", "simplified"};

class CloudViewer
{
public:
  CloudViewer (Cloud::Ptr cloud, pcl::IndicesPtr finite, pcl::visualization::PCLVisualizer& viewer,
               int point_size)
    : cloud_ (std::move (cloud)), finite_ (std::move (finite)), viewer_ (viewer), point_size_ (point_size)
  {}

  /** The published algorithm (SDAUParameters::paper ()) instead of the defaults. */
  void
  usePaperPreset ()
  {
    sdau_.setPaperDefaults ();
  }

  bool
  run ()
  {
    // Non-finite points (organized depth images) are left out and shown unlabelled.
    sdau_.setInputCloud (cloud_);
    sdau_.setIndices (finite_);
    std::vector<pcl::PointIndices> parts;
    sdau_.segment (parts);
    if (parts.empty ())
      return false;
    labels_ = sdau_.getPointLabels ();
    has_sdau_ = true;
    skeleton_.setInputCloud (cloud_);
    skeleton_.setIndices (finite_);
    skeleton_.setPointLabels (labels_);
    skeleton_.setMarkers (sdau_.getMarkers ());
    has_skeleton_ = skeleton_.compute ();
    if (!has_skeleton_)
      print_error ("Warning: no skeleton could be extracted\n");
    print_info ("%zu points, %zu parts, %zu markers\n", cloud_->size (), parts.size (), sdau_.getMarkers ().size ());
    // Row of each input point in the per-processed-point arrays, for picking.
    row_.assign (cloud_->size (), -1);
    const auto& processed = sdau_.getProcessedIndices ();
    for (std::size_t i = 0; i < processed.size (); ++i)
      row_[processed[i]] = static_cast<int> (i);
    return true;
  }

  /** \brief Show the labels the cloud already has (no segmentation): the parts, and the
    * skeleton and semantic graph of these labels; the SDAU overlays are then not available. */
  bool
  runWithLabels (std::vector<int> labels)
  {
    labels_ = std::move (labels);
    skeleton_.setInputCloud (cloud_);
    skeleton_.setIndices (finite_);
    skeleton_.setPointLabels (labels_);
    has_skeleton_ = skeleton_.compute ();
    if (!has_skeleton_)
      print_error ("Warning: no skeleton could be extracted\n");
    std::set<int> distinct (labels_.begin (), labels_.end ());
    distinct.erase (-1);
    print_info ("%zu points, %zu parts (the file's labels)\n", cloud_->size (), distinct.size ());
    return true;
  }

  void
  showParts ()
  {
    pcl::PointCloud<pcl::PointXYZRGB>::Ptr colored (new pcl::PointCloud<pcl::PointXYZRGB>);
    const auto colors = viewer::labelColors (labels_);
    for (std::size_t i = 0; i < cloud_->size (); ++i)
    {
      pcl::PointXYZRGB p;
      p.getVector3fMap () = (*cloud_)[i].getVector3fMap ();
      p.r = colors[i][0];
      p.g = colors[i][1];
      p.b = colors[i][2];
      colored->push_back (p);
    }
    colored->is_dense = cloud_->is_dense; // NaN points are skipped by the renderer
    viewer_.addPointCloud<pcl::PointXYZRGB> (colored, "parts");
    viewer_.setPointCloudRenderingProperties (pcl::visualization::PCL_VISUALIZER_POINT_SIZE, point_size_, "parts");
  }

  void
  toggle (const std::string& overlay)
  {
    if ((overlay == "contour" || overlay == "hull") && !has_sdau_)
      print_info ("%s points: only after a segmentation (not with --labels)\n", overlay.c_str ());
    else if (overlay == "contour")
      togglePoints ("contour", sdau_.getContourPoints (), 1.0, 1.0, 1.0, point_size_ + 2);
    else if (overlay == "hull")
      togglePoints ("hull", sdau_.getHullPoints (), 1.0, 0.9, 0.1, point_size_ + 4);
    else if (overlay == "markers")
      togglePoints ("markers", has_sdau_ ? sdau_.getMarkers () : skeleton_.getMarkers (), 1.0, 0.1, 0.1,
                    point_size_ + 9);
    else if (overlay == "graph")
      toggleGraph ();
  }

  void
  setStage (int stage)
  {
    stage_ = has_skeleton_ ? stage % 5 : 0;
    viewer_.removeAllShapes ();
    graph_shown_ = false;
    keys_shown_ = false;
    if (stage_ == 0)
      return;
    const pcl::sdau::Skeleton* skeleton[] = {nullptr, &skeleton_.getInitialSkeleton (),
                                             &skeleton_.getContractedSkeleton (),
                                             &skeleton_.getSmoothedSkeleton (),
                                             &skeleton_.getSimplifiedSkeleton ()};
    const pcl::decomp::LineSet lines = skeleton[stage_]->toLineSet ();
    for (std::size_t e = 0; e < lines.edges.size (); ++e)
    {
      const auto& a = lines.points[lines.edges[e][0]];
      const auto& b = lines.points[lines.edges[e][1]];
      const std::string id = "skeleton" + std::to_string (e);
      viewer_.addLine (pcl::PointXYZ (a.x (), a.y (), a.z ()), pcl::PointXYZ (b.x (), b.y (), b.z ()), 1.0, 1.0, 1.0, id);
      viewer_.setShapeRenderingProperties (pcl::visualization::PCL_VISUALIZER_LINE_WIDTH, 4, id);
    }
    print_info ("skeleton: %s, %zu nodes\n", kStages[stage_], lines.points.size ());
  }

  void
  showKeys (bool shown)
  {
    keys_shown_ = shown;
    viewer::showKeys (viewer_, shown ? kKeys : "");
  }

  void
  onKey (const pcl::visualization::KeyboardEvent& event)
  {
    if (!event.keyDown ())
      return;
    const std::string key = event.getKeySym ();
    if (key == "v")
      toggle ("contour");
    else if (key == "y")
      toggle ("hull");
    else if (key == "m")
      toggle ("markers");
    else if (key == "n")
      toggle ("graph");
    else if (key == "k")
    {
      const bool keys = keys_shown_;
      setStage (stage_ + 1);
      showKeys (keys);
    }
    else if (key == "t")
      showKeys (!keys_shown_);
  }

  void
  onPick (const pcl::visualization::PointPickingEvent& event)
  {
    const int i = event.getPointIndex ();
    if (i < 0 || static_cast<std::size_t> (i) >= cloud_->size ())
      return;
    if (!has_sdau_)
    {
      print_info ("point %d: part %d\n", i, labels_[i]);
      return;
    }
    const int row = row_[i];
    if (row < 0)
    {
      print_info ("point %d: not processed\n", i);
      return;
    }
    const auto& c = sdau_.getCurvatures ()[row];
    print_info ("point %d: part %d, curvatures k1 %.4g k2 %.4g, normal variation %.4g\n", i, labels_[i], c.pc1, c.pc2, sdau_.getNormalVariation ()[row]);
  }

private:
  void
  togglePoints (const std::string& id, const pcl::Indices& indices, double r, double g, double b, int size)
  {
    if (viewer_.contains (id))
    {
      viewer_.removePointCloud (id);
      return;
    }
    Cloud::Ptr points (new Cloud);
    for (const auto i : indices)
      points->push_back ((*cloud_)[i]);
    pcl::visualization::PointCloudColorHandlerCustom<pcl::PointXYZ> color (points, 255 * r, 255 * g, 255 * b);
    viewer_.addPointCloud<pcl::PointXYZ> (points, color, id);
    viewer_.setPointCloudRenderingProperties (pcl::visualization::PCL_VISUALIZER_POINT_SIZE, size, id);
  }

  void
  toggleGraph ()
  {
    if (!has_skeleton_)
      return;
    const auto& graph = skeleton_.getSemanticGraph ();
    const auto ids = [&graph] (const char* prefix, std::size_t n) {
      std::vector<std::string> out;
      for (std::size_t i = 0; i < n; ++i)
        out.push_back (prefix + std::to_string (i));
      return out;
    };
    if (graph_shown_)
    {
      for (const auto& id : ids ("node", graph.nodes.size ()))
        viewer_.removeShape (id);
      for (const auto& id : ids ("edge", graph.edges.size ()))
        viewer_.removeShape (id);
      graph_shown_ = false;
      return;
    }
    std::size_t largest = 1;
    for (const auto& n : graph.nodes)
      largest = std::max (largest, n.size);
    Eigen::Vector4f lo, hi;
    pcl::getMinMax3D (*cloud_, lo, hi);
    const double max_radius = 0.05 * (hi - lo).head<3> ().norm ();
    for (std::size_t i = 0; i < graph.nodes.size (); ++i)
    {
      const auto& n = graph.nodes[i];
      const auto color = viewer::labelColors ({n.label})[0];
      viewer_.addSphere (pcl::PointXYZ (n.centroid.x (), n.centroid.y (), n.centroid.z ()),
                         max_radius * std::cbrt (double (n.size) / largest), color[0] / 255.0,
                         color[1] / 255.0, color[2] / 255.0, "node" + std::to_string (i));
    }
    for (std::size_t e = 0; e < graph.edges.size (); ++e)
    {
      const auto& a = graph.nodes[graph.edges[e].source].centroid;
      const auto& b = graph.nodes[graph.edges[e].target].centroid;
      const std::string id = "edge" + std::to_string (e);
      // Loop edges (handles) in orange, the others white.
      const bool loop = graph.edges[e].kind == pcl::sdau::SemanticEdge::LOOP;
      viewer_.addLine (pcl::PointXYZ (a.x (), a.y (), a.z ()), pcl::PointXYZ (b.x (), b.y (), b.z ()), 1.0,
                       loop ? 0.6 : 1.0, loop ? 0.0 : 1.0, id);
      viewer_.setShapeRenderingProperties (pcl::visualization::PCL_VISUALIZER_LINE_WIDTH, 5, id);
    }
    graph_shown_ = true;
  }

  Cloud::Ptr cloud_;
  pcl::IndicesPtr finite_;
  pcl::visualization::PCLVisualizer& viewer_;
  int point_size_;
  pcl::SDAUSegmentation<pcl::PointXYZ> sdau_;
  pcl::SDAUSkeletonExtraction<pcl::PointXYZ> skeleton_;
  std::vector<int> row_;
  std::vector<int> labels_;
  bool has_sdau_ = false;
  bool has_skeleton_ = false, graph_shown_ = false, keys_shown_ = true;
  int stage_ = 0;
};

bool
loadCloud (const std::string& path, CloudFile& file, std::vector<int>* labels)
{
  std::string error;
  if (!readCloudFile (path, file, error))
  {
    print_error ("Error: %s\n", error.c_str ());
    return false;
  }
  if (file.finite->size () < file.cloud->size ())
    print_info ("%zu points with non-finite coordinates are left out\n",
                file.cloud->size () - file.finite->size ());
  if (labels)
  {
    bool has_label = false;
    for (const auto& f : file.blob.fields)
      has_label = has_label || f.name == "label";
    if (!has_label)
    {
      print_error ("Error: %s has no `label` field (--labels shows the labels a cloud has)\n", path.c_str ());
      return false;
    }
    if (!readLabelField (file.blob, path, *labels, error))
    {
      print_error ("Error: %s\n", error.c_str ());
      return false;
    }
  }
  return true;
}

// "" when every item of --show is an overlay this viewer knows.
std::string
checkOverlays (const std::string& show)
{
  std::stringstream items (show);
  std::string item;
  while (std::getline (items, item, ','))
  {
    bool known = item == "contour" || item == "hull" || item == "markers" || item == "graph";
    for (int s = 1; s < 5; ++s)
      known = known || item == std::string ("skeleton=") + kStages[s];
    if (!known)
      return "--show: unknown overlay '" + item +
             "' (contour, hull, markers, graph, skeleton=initial|contracted|smoothed|simplified)";
  }
  return "";
}
} // namespace

int
main (int argc, char** argv)
{
  tool::CommandLine cli ("sdau_viewer", "INPUT.pcd|INPUT.ply [options]",
                         "Segments a cloud with pcl::SDAUSegmentation (default parameters, or --paper), or takes the\n"
                         "labels it has (--labels), extracts its skeleton and semantic graph, and shows them.\n\n"
                         "Keys (also on screen):\n"
                         "  v       contour points (white)\n"
                         "  y       convex-hull points (yellow)\n"
                         "  m       critical markers (red, large)\n"
                         "  k       skeleton stage: off, initial, contracted, smoothed, simplified\n"
                         "  n       semantic graph: a sphere per part sized by its points, edges as lines\n"
                         "  shift+left click   print the picked point's part, curvatures and variation\n"
                         "  t       hide / show the key list;  q  quit");
  std::string show = "markers", screenshot, size = "1024,768";
  int point_size = 3;
  bool use_labels = false, screenshot_keys = false, paper = false;
  std::vector<std::string> inputs;
  cli.flag ("--labels", use_labels, "show the cloud's own `label` field instead of segmenting it");
  cli.flag ("--paper", paper, "segment with the published algorithm (pcl::SDAUParameters::paper ())");
  cli.text ("--show", show, "LIST",
            "comma-separated overlays shown first: contour, hull,\nmarkers, graph, skeleton=STAGE (initial, "
            "contracted,\nsmoothed, simplified)");
  cli.text ("--screenshot", screenshot, "FILE.png", "render once to a PNG and exit (no window needed)");
  cli.flag ("--screenshot-keys", screenshot_keys, "keep the key list in the screenshot");
  cli.text ("--size", size, "W,H", "window size in pixels, each in [16, 16384]");
  cli.integer ("--point-size", point_size, 1, 64, "N", "point size in pixels");
  cli.positional ("INPUT", inputs, 1, 1);
  if (const int status = cli.parse (argc, argv); status >= 0)
    return status;
  const std::string& input = inputs[0];
  int width = 0, height = 0;
  std::string why = viewer::parseSize (size, width, height);
  if (why.empty ())
    why = checkOverlays (show);
  if (why.empty ())
    why = tool::checkExtension (input, tool::kCloudExtensions, "cloud");
  if (why.empty () && !screenshot.empty ())
  {
    tool::FilePlan files;
    files.input (input);
    files.output (screenshot);
    why = files.check ();
  }
  if (!why.empty ())
  {
    print_error ("Error: %s\n", why.c_str ());
    return 1;
  }
  // Progress of the reading and the segmentation on stderr; it stops before the window opens.
  auto progress = std::make_unique<tool::Progress> ("sdau_viewer", !cli.quiet ());
  progress->stage ("reading");
  CloudFile file;
  std::vector<int> labels;
  if (!loadCloud (input, file, use_labels ? &labels : nullptr))
    return 1;
  if (file.finite->empty ())
  {
    print_error ("Error: %s: the input has no points with finite coordinates\n", input.c_str ());
    return 1;
  }
  pcl::visualization::PCLVisualizer viewer ("sdau_viewer", screenshot.empty ());
  viewer.setSize (width, height);
  viewer.setBackgroundColor (0.12, 0.12, 0.14);
  viewer.setShowFPS (false);
  CloudViewer app (file.cloud, file.finite, viewer, point_size);
  if (paper)
    app.usePaperPreset ();
  progress->stage (use_labels ? "extracting the skeleton" : "segmenting");
  if (use_labels ? !app.runWithLabels (std::move (labels)) : !app.run ())
  {
    print_error ("Error: the SDAU segmentation of %s failed\n", input.c_str ());
    return 1;
  }
  progress.reset ();
  app.showParts ();
  std::stringstream overlays (show);
  std::string item;
  while (std::getline (overlays, item, ','))
  {
    if (item.rfind ("skeleton=", 0) == 0)
    {
      const std::string stage = item.substr (9);
      for (int s = 1; s < 5; ++s)
        if (stage == kStages[s])
          app.setStage (s);
    }
    else if (!item.empty ())
      app.toggle (item);
  }
  // A screenshot shows the shape alone unless asked (for docs); the window shows the keys.
  app.showKeys (screenshot.empty () || screenshot_keys);
  std::vector<Eigen::Vector3d> points;
  for (const auto i : *file.finite)
    points.emplace_back ((*file.cloud)[i].x, (*file.cloud)[i].y, (*file.cloud)[i].z);
  viewer::fitCamera (viewer, points);
  if (!screenshot.empty ())
    return viewer::saveScreenshot (viewer, screenshot) ? 0 : 1;
  viewer.registerKeyboardCallback ([&app] (const pcl::visualization::KeyboardEvent& e) { app.onKey (e); });
  viewer.registerPointPickingCallback ([&app] (const pcl::visualization::PointPickingEvent& e) { app.onPick (e); });
  viewer.spin ();
  return 0;
}
