/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/limb_boundaries.h>

#include <pcl/decomp/dijkstra.h>
#include <pcl/decomp/region_adjacency.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace pcl
{
namespace sdau
{
namespace detail
{
namespace
{
// Nodes of label `from` among `nodes` not connected to `keep` through `from` become `to`.
void
keepPieceWith (pcl::decomp::DijkstraSearch& search, const std::vector<pcl::index_t>& nodes,
               pcl::index_t keep, int from, int to, std::vector<int>& labels)
{
  pcl::decomp::DijkstraSearch::Options piece;
  piece.arc_filter = [&labels, from] (pcl::index_t, pcl::index_t v) { return labels[v] == from; };
  search.run ({keep}, piece);
  for (const auto v : nodes)
    if (labels[v] == from && !search.isSettled (v))
      labels[v] = to;
}

// Per ring of geodesic distance (width ring) from the last search's sources: the mean
// distance of the ring's points from their centroid (centre).
std::vector<double>
ringRadii (const pcl::PointCloud<pcl::PointXYZ>& points,
           const pcl::decomp::DijkstraSearch& search, double ring, std::size_t rings,
           std::vector<Eigen::Vector3d>& centre)
{
  centre.assign (rings, Eigen::Vector3d::Zero ());
  std::vector<double> members (rings, 0.0), radius (rings, 0.0);
  auto ringOf = [&] (pcl::index_t v) {
    return std::min (rings - 1, static_cast<std::size_t> (search.distance (v) / ring));
  };
  for (const auto v : search.settled ())
  {
    centre[ringOf (v)] += points[v].getVector3fMap ().cast<double> ();
    members[ringOf (v)] += 1.0;
  }
  for (std::size_t i = 0; i < rings; ++i)
    centre[i] /= std::max (1.0, members[i]);
  for (const auto v : search.settled ())
    radius[ringOf (v)] +=
        (points[v].getVector3fMap ().cast<double> () - centre[ringOf (v)]).norm () /
        members[ringOf (v)];
  return radius;
}

// The body of a part from the arcs it shares with each neighbour: the neighbour sharing the
// most, if that is at least body_share of them; -1 otherwise.
int
bodyOf (const std::map<int, pcl::decomp::RegionBoundary>& shared, double body_share)
{
  int body = -1;
  std::size_t most = 0, total = 0;
  for (const auto& [l, boundary] : shared)
  {
    total += boundary.arcs;
    if (boundary.arcs > most)
    {
      most = boundary.arcs;
      body = l;
    }
  }
  return body >= 0 && static_cast<double> (most) >= body_share * static_cast<double> (total)
             ? body
             : -1;
}

// The first of two rings in [from, to) whose radius exceeds wide (0: none).
double
widening (const std::vector<double>& radii, std::size_t from, std::size_t to, double wide)
{
  for (std::size_t i = std::max<std::size_t> (from, 1); i + 1 < to && i + 1 < radii.size (); ++i)
    if (std::min (radii[i], radii[i + 1]) > wide)
      return static_cast<double> (i);
  return 0.0;
}

// A ball on a neck: the first ring from `from` on that is narrower than waist_ratio times the
// widest ring before it starts a waist; the cut is at the narrowest ring before the rings
// grow (1 + tolerance) times wider than that widest one. With must_widen, they must grow that
// wide within the walk (a body's rings do; an arm's, seen from the body, do not). Returns the
// middle of the narrowest ring, or 0.
double
waist (const std::vector<double>& radii, std::size_t from, std::size_t to, double tolerance,
       double waist_ratio, bool must_widen)
{
  double widest = 0.0;
  for (std::size_t i = 1; i + 1 < to; ++i)
  {
    if (i >= from && radii[i] < waist_ratio * widest)
    {
      std::size_t narrowest = i, j = i;
      for (; j + 1 < to && radii[j] <= (1.0 + tolerance) * widest; ++j)
        if (radii[j] < radii[narrowest])
          narrowest = j;
      if (must_widen && j + 1 >= to)
        return 0.0;
      return static_cast<double> (narrowest) + 0.5;
    }
    widest = std::max (widest, radii[i]);
  }
  return 0.0;
}

// The end of a tip's cap: the first ring whose next two rings are at most `growth` times
// wider.
std::size_t
capEnd (const std::vector<double>& radii, double growth)
{
  std::size_t cap = 1;
  while (cap + 2 < radii.size () &&
         !(radii[cap + 1] <= growth * radii[cap] && radii[cap + 2] <= growth * radii[cap]))
    ++cap;
  return cap;
}

// Percentile q of values (reordered).
double
percentile (std::vector<double>& values, double q)
{
  const auto k = static_cast<std::size_t> (q * static_cast<double> (values.size () - 1));
  std::nth_element (values.begin (), values.begin () + k, values.end ());
  return values[k];
}

// A ring cut is square to the walk from the tip, but an arm that meets a sloping shoulder
// ends further along on its upper side. Beyond the cut (up to reach), the limb keeps the
// points that its tube, extended straight, still holds: the axis is the principal direction
// of the centroids of the noise.axis_rings rings that end `reach` before the cut; a point is
// held when its distance from the axis, averaged over its walked graph neighbours
// (noise.axis_smoothing times: the noise makes a single distance too rough), is at most
// noise.tube_hold times the median of that average over those rings. held[v] is set for the
// walked points from the cut to `reach` beyond it; returns false (nothing set) when the tube
// is too short. O(walk * k).
bool
holdByTube (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::decomp::CsrGraph& graph,
            const pcl::decomp::DijkstraSearch& search,
            const std::vector<Eigen::Vector3d>& centres, double ring, std::size_t first,
            double limit, double reach, const SDAUParameters::Noise& par,
            std::vector<double>& value, std::vector<double>& scratch, std::vector<char>& held)
{
  const auto end = static_cast<std::size_t> (std::max (0.0, (limit - reach) / ring));
  const auto axis_rings = static_cast<std::size_t> (par.axis_rings);
  const std::size_t begin = std::max (first, end > axis_rings ? end - axis_rings : 0);
  if (end < begin + static_cast<std::size_t> (par.min_axis_rings) || end > centres.size ())
    return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero ();
  for (std::size_t i = begin; i < end; ++i)
    mean += centres[i];
  mean /= static_cast<double> (end - begin);
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero ();
  for (std::size_t i = begin; i < end; ++i)
    scatter += (centres[i] - mean) * (centres[i] - mean).transpose ();
  const Eigen::Vector3d axis =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> (scatter).eigenvectors ().col (2);

  const std::vector<pcl::index_t>& walked = search.settled ();
  for (const auto v : walked)
  {
    const Eigen::Vector3d d = points[v].getVector3fMap ().cast<double> () - mean;
    value[v] = (d - d.dot (axis) * axis).norm ();
  }
  for (int pass = 0; pass < par.axis_smoothing; ++pass)
  {
    for (const auto v : walked)
    {
      double sum = value[v], count = 1.0;
      for (auto arc = graph.begin (v); arc < graph.end (v); ++arc)
        if (search.isSettled (graph.target (arc)))
        {
          sum += value[graph.target (arc)];
          count += 1.0;
        }
      scratch[v] = sum / count;
    }
    for (const auto v : walked)
      value[v] = scratch[v];
  }
  std::vector<double> tube;
  for (const auto v : walked)
    if (search.distance (v) >= static_cast<double> (begin) * ring &&
        search.distance (v) < static_cast<double> (end) * ring)
      tube.push_back (value[v]);
  if (tube.size () < static_cast<std::size_t> (par.min_axis_points))
    return false;
  const double hold = par.tube_hold * percentile (tube, 0.5);
  for (const auto v : walked)
    if (search.distance (v) >= limit && search.distance (v) < limit + reach)
      held[v] = value[v] <= hold;
  return true;
}
} // namespace

LimbBoundaryStats
refineLimbBoundaries (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, double spacing,
                      const SDAUParameters::Noise& par, std::vector<int>& labels,
                      LimbContext& context)
{
  LimbBoundaryStats stats;
  const std::size_t n = graph.numNodes ();
  const double tolerance = par.limb_widening;
  if (n == 0 || labels.size () != n || points.size () != n || !(spacing > 0.0) ||
      !(par.limb_window > 0.0) ||
      *std::min_element (labels.begin (), labels.end ()) < 0)
    return stats;
  const int parts = *std::max_element (labels.begin (), labels.end ()) + 1;
  context.body_of.assign (parts, -1);

  // The arcs every part shares with each neighbour, and its boundary points. A limb shares
  // most of its boundary arcs with one neighbour, its body (noise bridges narrow gaps, so two
  // legs may touch at the crotch). Sizes and adjacency are those before any move.
  const pcl::decomp::RegionAdjacency adjacency (graph, labels);
  std::vector<std::vector<std::pair<pcl::index_t, int>>> boundary (parts);
  for (std::size_t u = 0; u < n; ++u)
  {
    const int a = labels[u];
    for (auto arc = graph.begin (u); arc < graph.end (u); ++arc)
    {
      const int l = labels[graph.target (arc)];
      if (l == a)
        continue;
      const std::pair<pcl::index_t, int> entry (static_cast<pcl::index_t> (u), l);
      if (boundary[a].empty () || boundary[a].back () != entry)
        boundary[a].push_back (entry);
    }
  }

  const double ring = par.ring_width * spacing, window = par.limb_window * spacing;
  pcl::decomp::DijkstraSearch search (graph);
  std::vector<pcl::index_t> sources;
  std::vector<double> value (n, 0.0), scratch (n, 0.0); // holdByTube's work space
  std::vector<char> held (n, 0);
  for (int a = 0; a < parts; ++a)
  {
    const int b = bodyOf (adjacency.neighbours (a), par.body_share);
    if (b < 0)
      continue;
    // A move of an earlier limb changes this part only when this part was its body.
    sources.clear ();
    bool still_limb = true;
    for (const auto& [u, l] : boundary[a])
    {
      still_limb = still_limb && labels[u] == a;
      if (l == b && (sources.empty () || sources.back () != u))
        sources.push_back (u);
    }
    if (!still_limb || sources.empty ())
      continue;
    ++stats.limbs;

    // The tip: the limb's point farthest from its boundary.
    pcl::decomp::DijkstraSearch::Options inside;
    inside.arc_filter = [&labels, a] (pcl::index_t, pcl::index_t to) { return labels[to] == a; };
    search.run (sources, inside);
    const std::size_t limb_size = search.settled ().size ();
    pcl::index_t tip = -1;
    double length = 0.0;
    for (const auto v : search.settled ())
      if (search.distance (v) > length)
      {
        length = search.distance (v);
        tip = v;
      }
    if (tip < 0 || length < ring)
      continue;

    // Points per ring of geodesic distance from the tip, through the limb and its body.
    pcl::decomp::DijkstraSearch::Options both;
    both.max_distance = length + window;
    both.arc_filter = [&labels, a, b] (pcl::index_t, pcl::index_t to) {
      return labels[to] == a || labels[to] == b;
    };
    search.run ({tip}, both);
    const auto rings = static_cast<std::size_t> (both.max_distance / ring) + 2;
    std::vector<double> count (rings, 0.0), smooth (rings, 0.0);
    for (const auto v : search.settled ())
      count[static_cast<std::size_t> (search.distance (v) / ring)] += 1.0;
    for (std::size_t i = 1; i + 1 < rings; ++i)
      smooth[i] = (count[i - 1] + count[i] + count[i + 1]) / 3.0;

    // Past the tip (its cap left out) only a tube keeps its point count per ring (noise and a
    // bulge make it vary within count_variation), and a tube is longer than wide: up to where
    // it widens, at least tube_aspect times its rings' median radius (mean distance of a
    // ring's points from their centroid). The radius tells the boundary better than the point
    // count, which the noise makes vary more. Both are taken past the tip's cap (where the
    // radius stops growing) and over at least measured_rings rings: a short piece (the tip of
    // an arm whose rest went to the body) is judged on the rest of the arm beyond its end.
    std::vector<Eigen::Vector3d> centres;
    const std::vector<double> radii = ringRadii (points, search, ring, rings, centres);
    const auto last = static_cast<std::size_t> (length / ring);
    const std::size_t first = std::max (static_cast<std::size_t> (par.tip_skip * length / ring),
                                        capEnd (radii, par.cap_growth));
    const std::size_t last_ring = std::min (
        rings - 1, std::max (last, first + static_cast<std::size_t> (par.measured_rings)));
    if (last_ring < first + static_cast<std::size_t> (par.min_measured_rings))
      continue;
    std::vector<double> own (smooth.begin () + first, smooth.begin () + last_ring);
    const bool steady = percentile (own, 1.0 - par.count_quantile) <=
                        par.count_variation * percentile (own, par.count_quantile);
    std::vector<double> own_radii (radii.begin () + first, radii.begin () + last_ring);
    const double radius = percentile (own_radii, 0.5);
    // The boundary is searched from search_start of the limb's length (or a window before its
    // end) to a window beyond it; the last ring is partial.
    const auto from =
        static_cast<std::size_t> (std::max (par.search_start * length, length - window) / ring);
    const auto to = static_cast<std::size_t> (both.max_distance / ring) - 1;
    const double widens_at =
        steady ? widening (radii, from, to, (1.0 + tolerance) * radius) * ring : 0.0;
    // Not a tube: a ball on a neck. One smaller than its body is cut at its waist; one that
    // grew into its body (a head that took the upper torso, larger than the torso's rest)
    // only when the rings widen beyond its widest after the waist, and it may then give
    // the body more than max_limb_loss of itself. Sizes are those before any move.
    const bool tube = widens_at >= par.tube_aspect * radius;
    const bool grown_ball = !tube && adjacency.nodeCount (a) >= adjacency.nodeCount (b);
    const double limit =
        tube ? widens_at : waist (radii, from, to, tolerance, par.waist_ratio, grown_ball) * ring;
    if (!(limit > 0.0))
      continue;

    // A boundary moves; a limb is not split. A move is refused when it would give more than
    // max_limb_loss of the part to the body (a grown ball excepted), or give it another
    // extremity while part of the limb lies beyond the walk: that widening is another limb
    // fused to this one (two legs in one part), not the body. Legs that took the bottom of
    // the torso give it back.
    const std::vector<pcl::index_t> touched = search.settled ();
    const double reach = par.oblique_rings * ring;
    const bool oblique = tube && holdByTube (points, graph, search, centres, ring, first, limit,
                                             reach, par, value, scratch, held);
    auto wants = [&] (pcl::index_t v) {
      const double d = search.distance (v);
      return d < limit || (oblique && d < limit + reach && held[v]) ? a : b;
    };
    std::size_t changed = 0, lost = 0, reached = 0;
    for (const auto v : touched)
    {
      const int want = wants (v);
      changed += labels[v] != want;
      lost += labels[v] == a && want == b;
      reached += labels[v] == a;
    }
    const bool far = reached < limb_size;
    bool gives_extremity = !context.extremities_known;
    if (context.extremities_known)
      for (const auto e : context.extremities)
        gives_extremity = gives_extremity ||
                          (e >= 0 && static_cast<std::size_t> (e) < n && labels[e] == a &&
                           !(search.isSettled (e) && search.distance (e) < limit));
    if ((static_cast<double> (lost) > par.max_limb_loss * static_cast<double> (limb_size) &&
         !grown_ball) ||
        (far && gives_extremity))
      continue;
    context.body_of[a] = b;
    if (changed == 0)
      continue;
    for (const auto v : touched)
      labels[v] = wants (v);
    // Both parts stay in one piece: the limb around its tip, the body around its farthest
    // reached point.
    keepPieceWith (search, touched, tip, a, b, labels);
    pcl::index_t body = -1;
    for (auto it = touched.rbegin (); it != touched.rend () && body < 0; ++it)
      if (labels[*it] == b)
        body = *it;
    if (body >= 0)
    {
      std::vector<pcl::index_t> nodes_b;
      for (std::size_t u = 0; u < n; ++u)
        if (labels[u] == b)
          nodes_b.push_back (static_cast<pcl::index_t> (u));
      keepPieceWith (search, nodes_b, body, b, a, labels);
    }
    ++stats.moved;
    stats.changed += changed;
  }
  return stats;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
