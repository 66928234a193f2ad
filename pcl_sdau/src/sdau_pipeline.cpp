/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/impl/sdau_pipeline.h>

#include <pcl/segmentation/sdau/detail/heavy_noise.h>
#include <pcl/segmentation/sdau/detail/marker_selection.h>
#include <pcl/segmentation/sdau/detail/minima_rule_growing.h>
#include <pcl/segmentation/sdau/detail/noise_step.h>
#include <pcl/segmentation/sdau/detail/normal_orientation.h>
#include <pcl/segmentation/sdau/detail/normal_variation.h>
#include <pcl/segmentation/sdau/detail/region_merging.h>
#include <pcl/segmentation/sdau/detail/surface_fits.h>
#include <pcl/segmentation/sdau/impl/thread_count.h>

#include <pcl/console/print.h>

#include <chrono>

namespace pcl
{
namespace sdau
{
namespace detail
{
namespace
{
// Where each step starts, as a share of a run (the progress callback's fraction; the kNN
// search before runPipeline is the share below kNoiseStart): the shares of a run's time
// measured on the sample clouds (docs/BENCHMARKS.md, "progress").
constexpr double kNoiseStart = 0.29, kGraphStart = 0.46, kNormalsStart = 0.5, kCurvatureStart = 0.66,
                 kMarkersStart = 0.73, kGrowingStart = 0.9, kMergingStart = 0.97;

class StageClock
{
public:
  /** Milliseconds since the previous call. */
  double
  lap ()
  {
    const auto now = std::chrono::steady_clock::now ();
    const double ms = std::chrono::duration<double, std::milli> (now - last_).count ();
    last_ = now;
    return ms;
  }

  double
  total () const
  {
    return std::chrono::duration<double, std::milli> (std::chrono::steady_clock::now () - first_)
        .count ();
  }

private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now (), first_ = last_;
};

// Step 2: the given normals or estimated ones, oriented outward (the noise's rise rule needs
// the noise layer's thickness).
void
orientedNormals (const PipelineInput& in, const std::vector<pcl::Indices>& neighbourhoods,
                 const pcl::decomp::CsrGraph& graph, const detail::NoiseEstimate& noise,
                 const SDAUParameters& par, unsigned int threads,
                 pcl::PointCloud<pcl::Normal>& normals)
{
  if (!in.normals.empty ())
    normals = in.normals;
  else
    estimateNormals (in.points, neighbourhoods, threads, normals);
  if (!par.normals.orient_normals && !in.normals.empty ())
    return;
  if (par.normals.repair_orientation)
    detail::orientNormalsOutward (in.points, graph, normals, par.normals,
                                  par.noise.rise_threshold * noise.thickness, threads);
  else
    detail::orientNormalsOutward (in.points, graph, normals, threads);
}
// Steps 5 to 7, unless the caller gave the markers.
detail::MarkerSet
markersFor (const PipelineInput& in, const PipelineResults& res, const detail::NoiseEstimate& noise,
            const SDAUParameters& par, unsigned int threads)
{
  if (in.markers.empty ())
    return detail::findMarkers (in.points, res.graph, res.spacing, noise, par, in.scan_order, threads);
  detail::MarkerSet given;
  given.markers = in.markers;
  return given;
}

void
storeMarkers (detail::MarkerSet& markers, PipelineResults& res)
{
  res.markers = std::move (markers.markers);
  res.contour = std::move (markers.contour);
  res.hull = std::move (markers.hull);
  res.timings.contour = markers.contour_ms;
  res.timings.hull = markers.hull_ms;
  res.timings.clustering = markers.clustering_ms;
  res.timings.markers = markers.geodesic_ms;
}
// Step 1's graph: the mean spacing, then the kNN graph without its long arcs. False when all
// points coincide.
bool
buildGraph (const PipelineInput& in, const SDAUParameters& par, unsigned int threads,
            PipelineResults& res)
{
  res.spacing = meanSpacing (in.neighbours.indices, in.neighbours.sqr_distances);
  if (!(res.spacing > 0.0))
  {
    PCL_ERROR ("[pcl::SDAUSegmentation::segment] all points coincide: no point spacing\n");
    return false;
  }
  res.graph = neighbourGraph (in.neighbours, res.spacing, par.graph, threads);
  return true;
}

// What the surface steps hand on to the markers and the growing.
struct SurfaceStep
{
  detail::NoiseEstimate noise;
  double fit_radius = 0.0; ///< median radius of the wide fits (heavy noise; 0: none)
};

// Steps 2 to 4 into res.surface: the normal variation first (its median is the noise estimate
// the next steps adapt to), the fit neighbourhoods, the oriented normals, the curvatures.
SurfaceStep
estimateSurface (const PipelineInput& in, const SDAUParameters& par, unsigned int threads,
                 pcl::decomp::detail::ProgressReporter& progress, StageClock& clock,
                 PipelineResults& res)
{
  SurfaceEstimate& surface = res.surface;
  progress.report ("normals", kNormalsStart);
  detail::computeNormalVariation (in.points, in.neighbours.indices, surface.variation,
                                  surface.variation_variance, threads);
  detail::NoiseEstimate noise =
      detail::estimateNoise (in.points, in.neighbours.indices, surface.variation, par.noise, threads);
  if (par.noise.adaptive_scale && !in.neighbours.indices.empty ())
    noise.scale = detail::noiseScale (res.surface_noise,
                                      static_cast<int> (in.neighbours.indices[0].size ()),
                                      par.growing.concavity_threshold, par.noise.curvature_gain,
                                      par.noise.fit_growth_limit, in.points.size ());
  const detail::FitNeighbourhoods fit =
      detail::fitNeighbourhoods (in.points, in.neighbours.indices, noise, par.noise, threads);
  const std::vector<pcl::Indices>& neighbourhoods = fit.lists (in.neighbours.indices);
  orientedNormals (in, neighbourhoods, res.graph, noise, par, threads, surface.normals);
  res.timings.normals = clock.lap ();
  progress.report ("curvature", kCurvatureStart);
  fitCurvatures (in.points, surface.normals, neighbourhoods, threads, surface.curvatures);
  res.timings.curvature = clock.lap ();

  res.noise_level = noise.level;
  res.noise_thickness = noise.thickness;
  res.fit_neighbours = fit.neighbours;
  return {noise, fit.radius};
}
} // namespace

bool
runPipeline (const PipelineInput& caller, const SDAUParameters& par, PipelineResults& res,
             pcl::decomp::detail::ProgressReporter& progress)
{
  res = PipelineResults ();
  StageClock clock;
  const unsigned int threads = threadCount (par.run.threads);
  // The noise estimate, sigma and the spacing apart; with the projection on, every later step
  // works on the points moved onto their local surface.
  detail::NoiseStepResult noise_step;
  progress.report ("noise", kNoiseStart);
  detail::runNoiseStep (caller, par.noise, threads, noise_step);
  const PipelineInput& in = noise_step.work (caller);
  res.surface_noise = noise_step.estimate;
  res.projected = noise_step.projected;
  res.timings.noise = clock.lap ();
  progress.report ("graph", kGraphStart);
  if (!buildGraph (in, par, threads, res))
  {
    res = PipelineResults ();
    return false;
  }
  res.timings.knn = clock.lap ();

  const SurfaceStep surface_step = estimateSurface (in, par, threads, progress, clock, res);
  const detail::NoiseEstimate& noise = surface_step.noise;

  progress.report ("markers", kMarkersStart);
  detail::MarkerSet markers = markersFor (in, res, noise, par, threads);
  clock.lap ();
  progress.report ("growing", kGrowingStart);
  detail::Growth growth = detail::growParts (in.points, res.graph, res.spacing, res.surface, noise,
                                             surface_step.fit_radius, markers.markers, par);
  res.concavity_threshold = growth.threshold;
  res.timings.growing = clock.lap ();
  progress.report ("merging", kMergingStart);
  detail::mergeParts (in.points, res.graph, res.spacing, growth.concave, noise, markers.tips, par,
                      growth.labels);
  res.labels = std::move (growth.labels);
  storeMarkers (markers, res);
  res.timings.merging = clock.lap ();
  res.timings.total = clock.total ();
  return true;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
