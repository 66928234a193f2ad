/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/normal_orientation.h>
#include <pcl/segmentation/sdau/detail/convex_hull.h>
#include <pcl/segmentation/sdau/impl/thread_count.h>

#include <pcl/decomp/union_find.h>

#include <pcl/common/centroid.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <tuple>
#include <utility>

namespace pcl
{
namespace sdau
{
namespace detail
{
namespace
{
// The vertices of the cloud's convex hull (none for fewer than 4 points or a flat cloud).
pcl::Indices
convexHullVertices (const pcl::PointCloud<pcl::PointXYZ>& points)
{
  if (points.size () < 4)
    return {};
  Eigen::Matrix3f covariance;
  Eigen::Vector4f centre;
  if (pcl::computeMeanAndCovarianceMatrix (points, covariance, centre) < 4)
    return {};
  const Eigen::Vector3f spread =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> (covariance).eigenvalues ();
  if (!(spread[0] > 1e-9f * spread[2]))
    return {};
  return convexHullVertices3D (points);
}

// Repair of flips the tree made (see the header): patches of points joined through confident
// arcs that agree, signed by a maximum spanning forest of the evidence between them, anchored
// on the convex hull. Returns, per component, whether the hull anchored it.
template <typename Mirror>
std::vector<char>
repairFlippedPatches (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, const std::vector<float>& arc_cos,
                      const Mirror& transported, const std::vector<pcl::index_t>& component,
                      const std::vector<Eigen::Vector3d>& centroid,
                      const std::vector<std::size_t>& size, const SDAUParameters::Normals& par,
                      pcl::PointCloud<pcl::Normal>& normals)
{
  const std::size_t n = points.size ();
  // Patches: points joined through confident arcs that agree, within a few arcs of the
  // patch's first point. A wrong arc of the tree flips whole patches.
  const int hops = par.patch_hops;
  const auto confident = static_cast<float> (par.patch_cosine);
  std::vector<pcl::index_t> patch (n, -1);
  std::vector<int> depth (n, 0);
  pcl::index_t patches = 0;
  std::vector<pcl::index_t> queue;
  for (std::size_t seed = 0; seed < n; ++seed)
  {
    if (patch[seed] >= 0)
      continue;
    queue.assign (1, static_cast<pcl::index_t> (seed));
    patch[seed] = patches;
    for (std::size_t q = 0; q < queue.size (); ++q)
    {
      const pcl::index_t u = queue[q];
      for (pcl::index_t a = graph.begin (u); depth[u] < hops && a < graph.end (u); ++a)
      {
        const pcl::index_t v = graph.target (a);
        if (patch[v] >= 0 || arc_cos[a] < confident ||
            transported (u, v).dot (normals[v].getNormalVector3fMap ()) < 0.0f)
          continue;
        patch[v] = patches;
        depth[v] = depth[u] + 1;
        queue.push_back (v);
      }
    }
    ++patches;
  }

  // Two patches agree by the sum over their arcs of the mirrored cosine (its sign says agree,
  // its size how sure). On a vertex of the convex hull the outward normal points away from
  // the centroid: a patch holding hull vertices links to a ground node by their majority,
  // before any other link.
  struct Link
  {
    double strength;
    pcl::index_t p, q;
    double evidence;
  };
  std::map<std::pair<pcl::index_t, pcl::index_t>, double> between;
  for (std::size_t u = 0; u < n; ++u)
    for (pcl::index_t a = graph.begin (u); a < graph.end (u); ++a)
    {
      const pcl::index_t v = graph.target (a);
      if (patch[u] != patch[v])
        between[std::minmax (patch[u], patch[v])] +=
            transported (static_cast<pcl::index_t> (u), v).dot (normals[v].getNormalVector3fMap ());
    }
  std::vector<Link> links;
  links.reserve (between.size ());
  for (const auto& [pq, e] : between)
    links.push_back ({std::abs (e), pq.first, pq.second, e});
  const pcl::index_t ground = patches;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero (); // of all points
  for (std::size_t c = 0; c < centroid.size (); ++c)
    centre += static_cast<double> (size[c]) * centroid[c];
  centre /= static_cast<double> (n);
  std::vector<char> anchored (centroid.size (), 0);
  std::map<pcl::index_t, long> outward;
  for (const auto v : convexHullVertices (points))
  {
    const Eigen::Vector3d away = (points[v].getVector3fMap ().cast<double> () - centre).normalized ();
    const double dot = away.dot (normals[v].getNormalVector3fMap ().cast<double> ());
    if (std::abs (dot) > par.hull_cosine) // a normal near the hull's tangent tells little
      outward[patch[v]] += dot > 0.0 ? 1 : -1;
    anchored[component[v]] = 1;
  }
  for (const auto& [p, votes] : outward)
    if (votes != 0)
      links.push_back ({std::numeric_limits<double>::infinity (), p, ground,
                        static_cast<double> (votes)});

  // Kruskal over the patches, strongest links first; then every tree of the forest is signed
  // from its root (the ground first): a patch flips when its link says the two disagree.
  std::sort (links.begin (), links.end (), [] (const Link& x, const Link& y) {
    return std::tie (y.strength, x.p, x.q) < std::tie (x.strength, y.p, y.q);
  });
  pcl::decomp::UnionFind sets (static_cast<std::size_t> (patches) + 1);
  std::vector<std::vector<std::pair<pcl::index_t, bool>>> forest (patches + 1);
  for (const auto& l : links)
    if (sets.unite (l.p, l.q) >= 0)
    {
      forest[l.p].emplace_back (l.q, l.evidence < 0.0);
      forest[l.q].emplace_back (l.p, l.evidence < 0.0);
    }
  std::vector<signed char> flip (patches + 1, -1);
  auto signTree = [&] (pcl::index_t root) {
    if (flip[root] >= 0)
      return;
    flip[root] = 0;
    queue.assign (1, root);
    for (std::size_t q = 0; q < queue.size (); ++q)
      for (const auto& [next, differ] : forest[queue[q]])
        if (flip[next] < 0)
        {
          flip[next] = static_cast<signed char> ((flip[queue[q]] != 0) != differ);
          queue.push_back (next);
        }
  };
  signTree (ground);
  for (pcl::index_t p = 0; p < patches; ++p)
    signTree (p);
  for (std::size_t i = 0; i < n; ++i)
    if (flip[patch[i]] > 0)
    {
      Eigen::Map<Eigen::Vector3f> nv = normals[i].getNormalVector3fMap ();
      nv = -nv;
    }
  return anchored;
}

// Both variants: without repair parameters, the tree and the centroid vote only.
void
orient (const pcl::PointCloud<pcl::PointXYZ>& points, const pcl::decomp::CsrGraph& graph,
        pcl::PointCloud<pcl::Normal>& normals, const SDAUParameters::Normals* repair_parameters,
        double noise_rise_distance, unsigned int threads)
{
  const bool repair = repair_parameters != nullptr;
  const std::size_t n = points.size ();
  if (normals.size () != n || graph.numNodes () != n)
    return;
  std::vector<pcl::index_t> component;
  const std::size_t num_components = pcl::decomp::connectedComponents (graph, component);
  std::vector<Eigen::Vector3d> centroid (num_components, Eigen::Vector3d::Zero ());
  std::vector<std::size_t> size (num_components, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    centroid[component[i]] += points[i].getVector3fMap ().cast<double> ();
    ++size[component[i]];
  }
  for (std::size_t c = 0; c < num_components; ++c)
    centroid[c] /= static_cast<double> (size[c]);
  for (std::size_t i = 0; i < n; ++i)
  {
    Eigen::Map<Eigen::Vector3f> nv = normals[i].getNormalVector3fMap ();
    if (!nv.allFinite () || nv.squaredNorm () < 1e-12f)
    {
      Eigen::Vector3f d = (points[i].getVector3fMap ().cast<double> () - centroid[component[i]])
                              .cast<float> ();
      nv = d.squaredNorm () > 0.0f ? d.normalized () : Eigen::Vector3f::UnitZ ();
    }
  }

  // The normal of u mirrored in the plane bisecting the arc u-v is what a circle through u
  // and v tangent to the surface at u gives at v. Comparing it with n_v (instead of n_u)
  // decides creases, facing sheets across a gap and the two sides of thin plates correctly,
  // where n_u . n_v is near 0 or has the wrong sign.
  const auto noise_rise = static_cast<float> (noise_rise_distance);
  auto transported = [&] (pcl::index_t u, pcl::index_t v) {
    const Eigen::Vector3f nu = normals[u].getNormalVector3fMap ();
    Eigen::Vector3f d = points[v].getVector3fMap () - points[u].getVector3fMap ();
    if (std::abs (nu.dot (d)) < noise_rise) // the arc rises by noise, not by the surface
      return nu;
    const float len = d.norm ();
    if (!(len > 0.0f))
      return nu;
    d /= len;
    return Eigen::Vector3f (nu - 2.0f * nu.dot (d) * d);
  };
  // Arc weights 1 - |transported . n_v| do not change when either normal flips, so they
  // are computed once, independently per arc, before the tree is grown.
  // Kept as the float |cos| (exact; half the memory of the double weight).
  const auto num_arcs = static_cast<std::ptrdiff_t> (graph.targets ().size ());
  std::vector<float> arc_cos (num_arcs);
  threads = threadCount (threads);
#pragma omp parallel for num_threads (threads) schedule (static)
  for (std::ptrdiff_t u = 0; u < static_cast<std::ptrdiff_t> (n); ++u)
    for (pcl::index_t a = graph.begin (u); a < graph.end (u); ++a)
    {
      const pcl::index_t v = graph.target (a);
      arc_cos[a] = std::abs (transported (static_cast<pcl::index_t> (u), v)
                                 .dot (normals[v].getNormalVector3fMap ()));
    }
  // Prim's algorithm from the lowest index of each component: deterministic, the heap
  // ordered by (weight, node, parent). A node's entry is only pushed when it beats the best
  // one pushed for it so far (weight, then parent): the entries left out could never pop
  // first, so the tree is the one of pushing every arc, with O(n) entries instead of O(m).
  using Entry = std::tuple<double, pcl::index_t, pcl::index_t>; // weight, node, parent
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::vector<char> done (n, 0);
  std::vector<std::pair<double, pcl::index_t>> best (
      n, {std::numeric_limits<double>::infinity (), std::numeric_limits<pcl::index_t>::max ()});
  for (std::size_t root = 0; root < n; ++root)
  {
    if (done[root])
      continue;
    heap.emplace (0.0, static_cast<pcl::index_t> (root), -1);
    while (!heap.empty ())
    {
      const auto [w, u, parent] = heap.top ();
      heap.pop ();
      if (done[u])
        continue;
      done[u] = 1;
      Eigen::Map<Eigen::Vector3f> nu = normals[u].getNormalVector3fMap ();
      // With repair a node takes the sign most of its oriented neighbours give it.
      int vote = 0;
      for (pcl::index_t a = graph.begin (u); repair && a < graph.end (u); ++a)
      {
        const pcl::index_t v = graph.target (a);
        if (done[v] && v != u)
          vote += transported (v, u).dot (nu) < 0.0f ? -1 : 1;
      }
      if (vote == 0 && parent >= 0) // no vote, or a tie: the parent decides
        vote = transported (parent, u).dot (nu) < 0.0f ? -1 : 1;
      if (vote < 0)
        nu = -nu;
      for (pcl::index_t a = graph.begin (u); a < graph.end (u); ++a)
      {
        const pcl::index_t v = graph.target (a);
        const std::pair<double, pcl::index_t> entry (1.0 - static_cast<double> (arc_cos[a]), u);
        if (done[v] || !(entry < best[v]))
          continue;
        best[v] = entry;
        heap.emplace (entry.first, v, u);
      }
    }
  }

  const std::vector<char> anchored =
      repair ? repairFlippedPatches (points, graph, arc_cos, transported, component,
                                     centroid, size, *repair_parameters, normals)
             : std::vector<char> (num_components, 0);

  // A component the hull does not reach is flipped as a whole when most of its normals
  // point towards its centroid.
  std::vector<long> vote (num_components, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector3d d = points[i].getVector3fMap ().cast<double> () - centroid[component[i]];
    const double s = d.dot (normals[i].getNormalVector3fMap ().cast<double> ());
    vote[component[i]] += s > 0.0 ? 1 : (s < 0.0 ? -1 : 0);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (vote[component[i]] < 0 && !anchored[component[i]])
    {
      Eigen::Map<Eigen::Vector3f> nv = normals[i].getNormalVector3fMap ();
      nv = -nv;
    }
}

} // namespace

void
orientNormalsOutward (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, pcl::PointCloud<pcl::Normal>& normals,
                      unsigned int threads)
{
  orient (points, graph, normals, nullptr, 0.0, threads);
}

void
orientNormalsOutward (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, pcl::PointCloud<pcl::Normal>& normals,
                      const SDAUParameters::Normals& repair, double noise_rise,
                      unsigned int threads)
{
  orient (points, graph, normals, &repair, noise_rise, threads);
}

} // namespace detail
} // namespace sdau
} // namespace pcl
