/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/impl/skeleton_pipeline.h>

#include <pcl/decomp/dijkstra.h>
#include <pcl/segmentation/sdau/detail/centrality.h>
#include <pcl/segmentation/sdau/detail/geodesic_extremities.h>
#include <pcl/segmentation/sdau/detail/normal_orientation.h>
#include <pcl/segmentation/sdau/detail/reeb_loops.h>
#include <pcl/segmentation/sdau/detail/semantic_graph.h>
#include <pcl/segmentation/sdau/detail/skeleton_contraction.h>
#include <pcl/segmentation/sdau/detail/skeleton_paths.h>
#include <pcl/segmentation/sdau/detail/skeleton_simplification.h>
#include <pcl/segmentation/sdau/detail/skeleton_smoothing.h>
#include <pcl/segmentation/sdau/detail/surface_fits.h>

#include <pcl/console/print.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <cmath>
#include <ctime>
#include <limits>

namespace pcl
{
namespace sdau
{
namespace detail
{
namespace
{
const char* where = "[pcl::SDAUSkeletonExtraction::compute]";

/** Wall and processor time since the last lap into a stage of the timings, in milliseconds. */
class Lap
{
public:
  Lap (SDAUSkeletonTimings& wall, SDAUSkeletonTimings& cpu) : wall_ (wall), cpu_ (cpu) {}

  void
  operator() (double SDAUSkeletonTimings::*stage)
  {
    const auto now = std::chrono::steady_clock::now ();
    const std::clock_t cpu = std::clock ();
    wall_.*stage = std::chrono::duration<double, std::milli> (now - last_).count ();
    cpu_.*stage = 1000.0 * static_cast<double> (cpu - last_cpu_) / CLOCKS_PER_SEC;
    last_ = now;
    last_cpu_ = cpu;
  }

  /** Both totals since the first lap began. */
  void
  totals ()
  {
    wall_.total =
        std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - first_).count ();
    cpu_.total = 1000.0 * static_cast<double> (std::clock () - first_cpu_) / CLOCKS_PER_SEC;
  }

private:
  SDAUSkeletonTimings &wall_, &cpu_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now (), first_ = last_;
  std::clock_t last_cpu_ = std::clock (), first_cpu_ = last_cpu_;
};

// Normals from each point's graph neighbourhood, oriented along the plain tree: only the path
// points need them, but the outward orientation is global.
void
estimateGraphNormals (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, pcl::PointCloud<pcl::Normal>& normals)
{
  std::vector<pcl::Indices> patches (points.size ());
  for (std::size_t i = 0; i < points.size (); ++i)
  {
    patches[i].assign (1, static_cast<pcl::index_t> (i));
    for (auto a = graph.begin (i); a < graph.end (i); ++a)
      patches[i].push_back (graph.target (a));
  }
  detail::estimateNormals (points, patches, 1, normals);
  detail::orientNormalsOutward (points, graph, normals);
}

// The extremities of the average geodesic distance.
pcl::Indices
extremityMarkers (const pcl::decomp::CsrGraph& graph, const SDAUSkeletonParameters::Markers& par)
{
  const std::size_t n = graph.numNodes ();
  const auto min_component = std::max (
      static_cast<std::size_t> (par.min_extremity_component),
      static_cast<std::size_t> (par.min_extremity_fraction * static_cast<double> (n)));
  std::vector<double> field;
  return detail::findGeodesicExtremities (graph, par.extremity_sources, par.extremity_persistence,
                                          min_component, field);
}

// Step 3: the initial skeleton contracted by the repulsive force.
bool
contract (const SkeletonInput& in, const pcl::PointCloud<pcl::Normal>& normals,
          const SDAUSkeletonParameters::Contraction& par, Skeleton& skeleton)
{
  // The force needs the surface near x, not every point of a dense cloud: above
  // force_max_points, every stride-th point is a force source. Far fewer points lie on the
  // near-equidistant ring around a point on the axis, which is what makes a query there
  // expensive.
  const pcl::PointCloud<pcl::PointXYZ>& points = *in.points;
  const std::size_t n = points.size ();
  const std::size_t max_points = par.force_max_points;
  const std::size_t stride =
      max_points > 0 && n > max_points ? (n + max_points - 1) / max_points : 1;
  pcl::PointCloud<pcl::PointXYZ>::Ptr sources (new pcl::PointCloud<pcl::PointXYZ>);
  if (stride > 1)
  {
    sources->reserve (n / stride + 1);
    for (std::size_t i = 0; i < n; i += stride)
      sources->push_back (points[i]);
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree (false);
  tree.setInputCloud (stride > 1 ? pcl::PointCloud<pcl::PointXYZ>::ConstPtr (sources) : in.points);
  const detail::NeighbourQuery query = [&tree, stride] (const Eigen::Vector3f& x, int k, pcl::Indices& nn,
                                                std::vector<float>& d2) {
    pcl::PointXYZ q (x.x (), x.y (), x.z ());
    tree.nearestKSearch (q, k, nn, d2);
    if (stride > 1)
      for (auto& i : nn)
        i = static_cast<pcl::index_t> (i * stride);
  };
  detail::ContractionParameters cp;
  cp.step = par.step_factor * in.spacing;
  // The push must clear the gaps of the sparser sources (spacing grows like sqrt (stride)
  // on a surface), or a start point just below them slides out between two of them.
  cp.push = par.push_factor * in.spacing * std::sqrt (static_cast<double> (stride));
  cp.neighbours = par.force_neighbours;
  cp.max_iterations = par.max_iterations;
  return detail::contractSkeleton (points, normals, query, cp, skeleton);
}

// Step 7: loops on the level sets of the distance from O. kNN arcs across a thin wall
// (opposite outward normals) are tunnels that the surface does not have; each would be a loop.
std::vector<ReebLoop>
findLoops (const pcl::decomp::CsrGraph& graph, const pcl::PointCloud<pcl::Normal>& normals,
           pcl::index_t core, double spacing, const SDAUSkeletonParameters::Loops& par)
{
  // Arc order is kept, so the CSR arrays are filtered in place of a rebuild and sort.
  const std::size_t n = graph.numNodes ();
  std::vector<pcl::index_t> offsets (n + 1, 0), targets;
  std::vector<double> weights;
  targets.reserve (graph.numArcs ());
  weights.reserve (graph.numArcs ());
  for (std::size_t u = 0; u < n; ++u)
  {
    const Eigen::Vector3f nu = normals[u].getNormalVector3fMap ();
    for (auto a = graph.begin (u); a < graph.end (u); ++a)
    {
      const auto v = graph.target (a);
      const Eigen::Vector3f nv = normals[v].getNormalVector3fMap ();
      if (!nu.allFinite () || !nv.allFinite () || nu.dot (nv) >= 0.0f)
      {
        targets.push_back (v);
        weights.push_back (graph.weight (a));
      }
    }
    offsets[u + 1] = static_cast<pcl::index_t> (targets.size ());
  }
  const pcl::decomp::CsrGraph surface (std::move (offsets), std::move (targets), std::move (weights));
  pcl::decomp::DijkstraSearch on_surface (surface);
  on_surface.run ({core});
  return detail::findReebLoops (surface, on_surface.distances (),
                                par.loop_bin_factor * spacing, par.min_loop_piece,
                                par.min_loop_span);
}

bool
failed (const char* message, SkeletonResults& res)
{
  PCL_ERROR ("%s %s\n", where, message);
  res = SkeletonResults ();
  return false;
}

// The given normals and markers, or estimated ones (normals along the graph, the extremities
// of the average geodesic distance).
bool
normalsAndMarkers (const SkeletonInput& in, const pcl::decomp::CsrGraph& graph,
                   const SDAUSkeletonParameters& par, Lap& lap, SkeletonResults& res)
{
  res.normals = in.normals;
  if (in.normals.empty ())
  {
    estimateGraphNormals (*in.points, graph, res.normals);
    lap (&SDAUSkeletonTimings::normals);
  }
  res.markers = in.markers;
  if (in.markers.empty ())
  {
    res.markers = extremityMarkers (graph, par.markers);
    lap (&SDAUSkeletonTimings::markers);
  }
  for (const auto m : res.markers)
    if (m < 0 || static_cast<std::size_t> (m) >= in.points->size ())
      return failed (("marker " + std::to_string (m) + " is not a point").c_str (), res);
  return true;
}

// Steps 1 and 2: the centrality, the core point O and the paths from the markers to O.
bool
initialSkeleton (const SkeletonInput& in, const pcl::decomp::CsrGraph& graph,
                 const SDAUSkeletonParameters::Centrality& par, Lap& lap, SkeletonResults& res)
{
  res.centrality = detail::estimateCentrality (graph, par.centrality_sources, par.centrality_seed,
                                               &res.centrality_sources, par.centrality_max_nodes,
                                               in.points.get ());
  res.core_point = detail::findCorePoint (graph, res.centrality);
  lap (&SDAUSkeletonTimings::centrality);
  if (res.core_point < 0)
    return failed ("no core point (empty graph)", res);
  pcl::decomp::DijkstraSearch from_core (graph);
  from_core.run ({res.core_point});
  res.core_distance = from_core.distances ();
  res.initial = detail::buildInitialSkeleton (*in.points, from_core, res.markers, in.labels);
  lap (&SDAUSkeletonTimings::paths);
  return true;
}
} // namespace

bool
runSkeletonPipeline (const SkeletonInput& in, const pcl::decomp::CsrGraph& graph,
                     const SDAUSkeletonParameters& par, SkeletonResults& res)
{
  res = SkeletonResults ();
  Lap lap (res.timings, res.cpu_timings);
  const std::size_t n = in.points ? in.points->size () : 0;
  if (n == 0 || graph.numNodes () != n || in.labels.size () != n || !(in.spacing > 0.0))
    return failed ("points, labels and graph must have the same non-zero size and the spacing "
                   "must be > 0",
                   res);
  if (!normalsAndMarkers (in, graph, par, lap, res) ||
      !initialSkeleton (in, graph, par.centrality, lap, res))
    return false;
  res.contracted = res.initial;
  if (!contract (in, res.normals, par.contraction, res.contracted))
  {
    res = SkeletonResults ();
    return false;
  }
  lap (&SDAUSkeletonTimings::contraction);
  res.smoothed = res.contracted;
  detail::smoothSkeleton (par.smoothing.smoothing_angle, par.smoothing.smoothing_passes, res.smoothed);
  lap (&SDAUSkeletonTimings::smoothing);
  res.simplified = detail::simplifySkeleton (res.smoothed, par.smoothing.min_label_run);
  lap (&SDAUSkeletonTimings::simplification);
  if (par.loops.find_loops)
    res.loops = findLoops (graph, res.normals, res.core_point, in.spacing, par.loops);
  lap (&SDAUSkeletonTimings::loops);
  res.graph = detail::buildSemanticGraph (*in.points, graph, in.labels, res.simplified,
                                          res.markers, res.core_point, res.loops,
                                          par.semantic_graph);
  lap (&SDAUSkeletonTimings::graph);
  lap.totals ();
  return true;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
