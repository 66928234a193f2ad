/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/normal_orientation.h>
#include <pcl/segmentation/sdau/thread_count.h>

#include <cmath>
#include <queue>
#include <tuple>

namespace pcl
{
namespace sdau
{

void
orientNormalsOutward (const pcl::PointCloud<pcl::PointXYZ>& points,
                      const pcl::decomp::CsrGraph& graph, pcl::PointCloud<pcl::Normal>& normals,
                      unsigned int threads, bool neighbour_vote)
{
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
  auto transported = [&] (pcl::index_t u, pcl::index_t v) {
    const Eigen::Vector3f nu = normals[u].getNormalVector3fMap ();
    Eigen::Vector3f d = points[v].getVector3fMap () - points[u].getVector3fMap ();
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
  // Prim's algorithm from the lowest index of each component: deterministic.
  using Entry = std::tuple<double, pcl::index_t, pcl::index_t>; // weight, node, parent
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::vector<char> done (n, 0);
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
      // With the vote, one wrong arc no longer flips all the tree reaches through it (a leg
      // of the 0.1 % table and the corner of the top above it: 629 wrong normals, 0 with it).
      int vote = 0;
      for (pcl::index_t a = graph.begin (u); neighbour_vote && a < graph.end (u); ++a)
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
        if (done[v])
          continue;
        heap.emplace (1.0 - static_cast<double> (arc_cos[a]), v, u);
      }
    }
  }

  std::vector<long> vote (num_components, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector3d d = points[i].getVector3fMap ().cast<double> () - centroid[component[i]];
    const double s = d.dot (normals[i].getNormalVector3fMap ().cast<double> ());
    vote[component[i]] += s > 0.0 ? 1 : (s < 0.0 ? -1 : 0);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (vote[component[i]] < 0)
    {
      Eigen::Map<Eigen::Vector3f> nv = normals[i].getNormalVector3fMap ();
      nv = -nv;
    }
}

} // namespace sdau
} // namespace pcl
