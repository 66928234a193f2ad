/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/segmentation/sdau/detail/reeb_loops.h>

#include <pcl/decomp/union_find.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <utility>

namespace pcl
{
namespace sdau
{
namespace detail
{

std::vector<ReebLoop>
findReebLoops (const pcl::decomp::CsrGraph& graph, const std::vector<double>& field,
               double bin_width, std::size_t min_piece_size, int min_span_bins)
{
  std::vector<ReebLoop> loops;
  const std::size_t n = graph.numNodes ();
  if (n == 0 || field.size () != n || !(bin_width > 0.0))
    return loops;
  std::vector<int> bin (n, -1);
  for (std::size_t v = 0; v < n; ++v)
    if (std::isfinite (field[v]) && field[v] >= 0.0)
      bin[v] = static_cast<int> (std::floor (field[v] / bin_width));

  // Level-set pieces: connected parts of each bin. On a random sample a band a few spacings
  // wide has gaps the size of one point, so two nodes of a bin that share a neighbour (in
  // any bin) are joined too; without this a band falls into dozens of pieces.
  pcl::decomp::UnionFind sets (n);
  std::vector<std::pair<int, pcl::index_t>> around;
  for (std::size_t u = 0; u < n; ++u)
  {
    around.clear ();
    if (bin[u] >= 0)
      around.push_back ({bin[u], static_cast<pcl::index_t> (u)});
    for (auto a = graph.begin (u); a < graph.end (u); ++a)
      if (bin[graph.target (a)] >= 0)
        around.push_back ({bin[graph.target (a)], graph.target (a)});
    std::sort (around.begin (), around.end ());
    for (std::size_t i = 1; i < around.size (); ++i)
      if (around[i].first == around[i - 1].first)
        sets.unite (around[i - 1].second, around[i].second);
  }
  std::vector<int> piece (n, -1), root_piece (n, -1), piece_bin;
  std::vector<pcl::Indices> piece_points;
  for (std::size_t v = 0; v < n; ++v)
  {
    if (bin[v] < 0 || sets.setSize (static_cast<pcl::index_t> (v)) < min_piece_size)
      continue;
    const auto r = sets.find (static_cast<pcl::index_t> (v));
    if (root_piece[r] < 0)
    {
      root_piece[r] = static_cast<int> (piece_bin.size ());
      piece_bin.push_back (bin[v]);
      piece_points.emplace_back ();
    }
    piece[v] = root_piece[r];
    piece_points[piece[v]].push_back (static_cast<pcl::index_t> (v));
  }
  const std::size_t num_pieces = piece_bin.size ();

  // Adjacent pieces, with one witness arc each (its smaller end first in node order).
  struct Link
  {
    int a, b;
    pcl::index_t witness;
  };
  std::vector<Link> links;
  for (std::size_t u = 0; u < n; ++u)
    for (auto arc = graph.begin (u); arc < graph.end (u); ++arc)
    {
      const auto v = graph.target (arc);
      const int a = piece[u], b = piece[v];
      // Only neighbouring levels touch in a Reeb graph; an arc that skips a bin would close a
      // triangle with the pieces in between.
      if (a >= 0 && b >= 0 && a < b && std::abs (piece_bin[a] - piece_bin[b]) == 1)
        links.push_back ({a, b, static_cast<pcl::index_t> (u)});
    }
  std::sort (links.begin (), links.end (), [] (const Link& x, const Link& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.witness < y.witness);
  });
  links.erase (std::unique (links.begin (), links.end (),
                            [] (const Link& x, const Link& y) { return x.a == y.a && x.b == y.b; }),
               links.end ());
  std::vector<std::vector<std::pair<int, int>>> adjacent (num_pieces); // (piece, link)
  for (std::size_t l = 0; l < links.size (); ++l)
  {
    adjacent[links[l].a].push_back ({links[l].b, static_cast<int> (l)});
    adjacent[links[l].b].push_back ({links[l].a, static_cast<int> (l)});
  }

  // Breadth-first spanning forest from the lowest bins: its cycles stay short where they can.
  std::vector<int> start (num_pieces);
  for (std::size_t p = 0; p < num_pieces; ++p)
    start[p] = static_cast<int> (p);
  std::stable_sort (start.begin (), start.end (),
                    [&] (int x, int y) { return piece_bin[x] < piece_bin[y]; });
  std::vector<int> tree_parent (num_pieces, -2), depth (num_pieces, 0);
  std::vector<char> tree_link (links.size (), 0);
  for (const int s : start)
  {
    if (tree_parent[s] != -2)
      continue;
    tree_parent[s] = -1;
    std::deque<int> queue{s};
    while (!queue.empty ())
    {
      const int p = queue.front ();
      queue.pop_front ();
      for (const auto& [q, l] : adjacent[p])
        if (tree_parent[q] == -2)
        {
          tree_parent[q] = p;
          depth[q] = depth[p] + 1;
          tree_link[l] = 1;
          queue.push_back (q);
        }
    }
  }

  std::vector<std::vector<int>> kept_cycles;
  std::vector<int> mark (num_pieces, -1);
  for (std::size_t l = 0; l < links.size (); ++l)
  {
    if (tree_link[l])
      continue;
    // The fundamental cycle: both tree paths up to their lowest common ancestor.
    std::vector<int> cycle;
    int a = links[l].a, b = links[l].b;
    while (a != b)
    {
      if (depth[a] >= depth[b])
      {
        cycle.push_back (a);
        a = tree_parent[a];
      }
      else
      {
        cycle.push_back (b);
        b = tree_parent[b];
      }
    }
    cycle.push_back (a);
    int lo = piece_bin[cycle.front ()], hi = lo;
    for (const int p : cycle)
    {
      lo = std::min (lo, piece_bin[p]);
      hi = std::max (hi, piece_bin[p]);
    }
    if (hi - lo + 1 < min_span_bins)
      continue;
    bool duplicate = false;
    for (std::size_t k = 0; k < kept_cycles.size () && !duplicate; ++k)
    {
      std::size_t shared = 0;
      for (const int p : cycle)
        shared += mark[p] == static_cast<int> (k) ? 1 : 0;
      duplicate = 2 * shared > std::min (cycle.size (), kept_cycles[k].size ());
    }
    if (duplicate)
      continue;
    // Pieces can belong to several kept cycles; mark keeps the first, which is enough to
    // recognise a repeat of that cycle.
    for (const int p : cycle)
      if (mark[p] < 0)
        mark[p] = static_cast<int> (kept_cycles.size ());
    kept_cycles.push_back (cycle);
    ReebLoop loop;
    loop.first_bin = lo;
    loop.last_bin = hi;
    loop.closing_point = links[l].witness;
    for (const int p : cycle)
      loop.points.insert (loop.points.end (), piece_points[p].begin (), piece_points[p].end ());
    std::sort (loop.points.begin (), loop.points.end ());
    loops.push_back (std::move (loop));
  }
  std::sort (loops.begin (), loops.end (), [] (const ReebLoop& x, const ReebLoop& y) {
    return x.closing_point < y.closing_point;
  });
  return loops;
}

} // namespace detail
} // namespace sdau
} // namespace pcl
