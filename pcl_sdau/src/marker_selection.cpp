/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/marker_selection.h>

#include <pcl/segmentation/sdau/detail/contour_points.h>
#include <pcl/segmentation/sdau/detail/critical_markers.h>
#include <pcl/segmentation/sdau/detail/geodesic_extremities.h>

#include <pcl/common/centroid.h>

#include <algorithm>
#include <chrono>

namespace pcl
{
namespace sdau
{
namespace detail
{
namespace
{
// Milliseconds since the previous call.
class Lap
{
public:
  double
  operator() ()
  {
    const auto now = std::chrono::steady_clock::now ();
    const double ms = std::chrono::duration<double, std::milli> (now - last_).count ();
    last_ = now;
    return ms;
  }

private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now ();
};

// The paper's markers: per view, the clustered hull points of the contour.
void
addContourMarkers (const pcl::PointCloud<pcl::PointXYZ>& points, double spacing,
                   const SDAUParameters::Markers& par, unsigned int threads, MarkerSet& set)
{
  Lap lap;
  Eigen::Vector4f centroid;
  pcl::compute3DCentroid (points, centroid);
  const auto d_th = static_cast<float> (par.marker_distance * spacing);
  pcl::PointCloud<pcl::PointXYZ> projected;
  for (int view = 0; view < std::clamp (par.views, 1, 3); ++view)
  {
    projectToPlane (points, principalPlane (points, view), projected);
    const pcl::Indices contour =
        findContourPoints (projected, static_cast<float> (par.contour_radius * spacing), threads);
    set.contour_ms += lap ();
    const pcl::Indices hull =
        findHullPoints (projected, contour, static_cast<float> (par.hull_tolerance * spacing));
    set.hull_ms += lap ();
    const auto clusters = clusterByDistance (
        points, hull, d_th, static_cast<std::size_t> (std::max (1, par.min_marker_cluster)));
    const pcl::Indices reps = clusterRepresentatives (points, clusters, centroid.head<3> ());
    set.markers.insert (set.markers.end (), reps.begin (), reps.end ());
    set.contour.insert (set.contour.end (), contour.begin (), contour.end ());
    set.hull.insert (set.hull.end (), hull.begin (), hull.end ());
    set.clustering_ms += lap ();
  }
  for (pcl::Indices* list : {&set.contour, &set.hull})
  {
    std::sort (list->begin (), list->end ());
    list->erase (std::unique (list->begin (), list->end ()), list->end ());
  }
}

// The geodesic extremities ahead of the contour markers, those in a tip's noise cap dropped,
// and the core marker after the tips.
void
addGeodesicMarkers (const pcl::decomp::CsrGraph& graph, const NoiseEstimate& noise,
                    const SDAUParameters& par, const std::vector<pcl::index_t>& scan_order,
                    MarkerSet& set)
{
  Lap lap;
  const std::size_t n = graph.numNodes ();
  std::vector<double> field;
  const auto min_component = static_cast<std::size_t> (
      std::max (static_cast<double> (par.markers.min_marker_component),
                par.merging.min_part_fraction * static_cast<double> (n)));
  const double tip_floor = noise.heavy ? par.noise.tip_floor * noise.thickness : 0.0;
  set.tips = findGeodesicExtremities (graph, par.markers.geodesic_sources,
                                      par.markers.geodesic_persistence, min_component, field,
                                      scan_order, tip_floor);
  const pcl::Indices& tips = set.tips;
  set.markers.insert (set.markers.begin (), tips.begin (), tips.end ());
  if (noise.heavy && !tips.empty ())
  {
    const std::vector<char> cap = noiseCaps (graph, field, tips, tip_floor);
    set.markers.erase (std::remove_if (set.markers.begin () + tips.size (), set.markers.end (),
                                       [&] (pcl::index_t m) { return cap[m] != 0; }),
                       set.markers.end ());
  }
  if (par.markers.core_marker && !tips.empty ())
  {
    pcl::index_t core = -1;
    for (std::size_t v = 0; v < n; ++v)
      if (field[v] > 0.0 && (core < 0 || field[v] < field[core]))
        core = static_cast<pcl::index_t> (v);
    if (core >= 0)
      set.markers.insert (set.markers.begin () + tips.size (), core);
  }
  set.geodesic_ms = lap ();
}

// Markers closer than distance to an earlier one are dropped.
pcl::Indices
fuseMarkers (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::Indices& markers,
             double distance)
{
  pcl::Indices kept;
  const double d2 = distance * distance;
  for (const auto m : markers)
  {
    bool near = false;
    for (const auto k : kept)
      if ((points[m].getVector3fMap () - points[k].getVector3fMap ()).squaredNorm () < d2)
      {
        near = true;
        break;
      }
    if (!near)
      kept.push_back (m);
  }
  return kept;
}
} // namespace

MarkerSet
findMarkers (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::decomp::CsrGraph& graph,
             double spacing, const NoiseEstimate& noise, const SDAUParameters& parameters,
             const std::vector<pcl::index_t>& scan_order, unsigned int threads)
{
  MarkerSet set;
  using Source = SDAUParameters::MarkerSource;
  if (parameters.markers.marker_source != Source::GEODESIC)
    addContourMarkers (points, spacing, parameters.markers, threads, set);
  if (parameters.markers.marker_source != Source::CONTOUR)
    addGeodesicMarkers (graph, noise, parameters, scan_order, set);
  set.markers = fuseMarkers (points, set.markers, parameters.markers.marker_distance * spacing);
  return set;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
