// EdgeGrid (edge_grid.hpp): the candidates of a segment hold every edge that meets it (Boost.Geometry's
// intersects, touching included), each once — on a random outline of short chords and long slanted
// edges, and on a lattice of edges along the cell sides, where rounding decides which cell a point is in;
// and so do the edges a walk along the same segment as a ray visits before it stops (EdgeGrid::walk),
// for every part of the ray walked; in_one_cell()'s edges are the candidates where it says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/geometry.hpp>
#include <cmath>
#include <random>
#include <set>
#include <span>
#include <vector>

#include "ntrailer/edge_grid.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Segment = bg::model::segment<Point>;

Segment segment_of(const EdgeGrid::Edge& e) { return {Point(e[0], e[1]), Point(e[2], e[3])}; }

/// Walks each query (x0, y0) + t (x1 − x0, y1 − y0), 0 ≤ t ≤ 1, stopping at every column in turn: when
/// enough(t) stops it, every edge that meets the part t' ≤ t was visited, each once; returns how many
/// edges met such a part.
int check_walks(const EdgeGrid& grid, const std::vector<EdgeGrid::Edge>& queries) {
  EdgeGrid::Scratch scratch;
  int met = 0;
  for (const EdgeGrid::Edge& q : queries)
    for (int stop_at = 1;; ++stop_at) {  // stop after stop_at columns (or rows)
      std::vector<const EdgeGrid::Edge*> got;
      int columns = 0;
      double t_end = 1.0;
      grid.begin(scratch);
      grid.walk(q[0], q[1], q[2] - q[0], q[3] - q[1], 1.0, scratch, [&](const EdgeGrid::Edge& e) { got.push_back(&e); },
                [&](double t) { return ++columns == stop_at ? (t_end = t, true) : false; });
      const std::set<const EdgeGrid::Edge*> unique(got.begin(), got.end());
      EXPECT_EQ(unique.size(), got.size()) << "an edge visited twice";
      const double t = std::clamp(t_end, 0.0, 1.0);
      const Segment walked(Point(q[0], q[1]), Point(q[0] + t * (q[2] - q[0]), q[1] + t * (q[3] - q[1])));
      for (const EdgeGrid::Edge& e : grid.edges())
        if (bg::intersects(segment_of(e), walked)) {
          ++met;
          EXPECT_TRUE(unique.count(&e)) << "walk missed edge (" << e[0] << ", " << e[1] << ")-(" << e[2] << ", " << e[3]
                                        << ") of query (" << q[0] << ", " << q[1] << ")-(" << q[2] << ", " << q[3] << ") at t = " << t;
        }
      if (columns < stop_at || stop_at == 4) break;  // the whole ray walked, or enough stops checked
    }
  return met;
}

/// How many queries lay in one cell (in_one_cell()), and how many of those in a cell with edges.
struct OneCell {
  int queries = 0, with_edges = 0;
};

/// Checks the candidates of every query against all edges (and that in_one_cell()'s edges are the
/// candidates where it is true: `one` counts those queries), then its walks; returns how many edges
/// met a query or a walked part.
int check(const EdgeGrid& grid, const std::vector<EdgeGrid::Edge>& queries, OneCell& one) {
  EdgeGrid::Scratch scratch;
  std::vector<const EdgeGrid::Edge*> got;
  int met = 0;
  for (const EdgeGrid::Edge& q : queries) {
    grid.candidates(q[0], q[1], q[2], q[3], scratch, got);
    const std::set<const EdgeGrid::Edge*> unique(got.begin(), got.end());
    EXPECT_EQ(unique.size(), got.size()) << "an edge reported twice";
    if (std::span<const std::uint32_t> cell; grid.in_one_cell(q[0], q[1], q[2], q[3], cell)) {
      ++one.queries, one.with_edges += !cell.empty();
      std::set<const EdgeGrid::Edge*> edges;
      for (const std::uint32_t k : cell) edges.insert(&grid.edges()[k]);
      EXPECT_EQ(edges.size(), cell.size()) << "an edge twice in the cell";
      EXPECT_EQ(edges, unique) << "the cell's edges are not the candidates of (" << q[0] << ", " << q[1] << ")-(" << q[2] << ", " << q[3] << ")";
    }
    for (const EdgeGrid::Edge& e : grid.edges())
      if (bg::intersects(segment_of(e), segment_of(q))) {
        ++met;
        EXPECT_TRUE(unique.count(&e)) << "missed edge (" << e[0] << ", " << e[1] << ")-(" << e[2] << ", " << e[3]
                                      << ") of query (" << q[0] << ", " << q[1] << ")-(" << q[2] << ", " << q[3] << ")";
      }
  }
  return met + check_walks(grid, queries);
}

TEST(EdgeGrid, CandidatesHoldEveryEdgeASegmentMeets) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0), angle(0.0, 2 * M_PI), length(0.0, 0.8);
  std::normal_distribution<double> turn(0.0, 0.3);
  std::vector<EdgeGrid::Edge> edges;
  double x = 0, y = 0, h = 0;
  for (int k = 0; k < 2000; ++k) {  // a wandering outline of short chords
    h += turn(rng);
    const double nx = x + 0.02 * std::cos(h), ny = y + 0.02 * std::sin(h);
    edges.push_back({x, y, nx, ny});
    x = nx, y = ny;
  }
  for (int k = 0; k < 50; ++k) edges.push_back({u(rng), u(rng), u(rng), u(rng)});  // long, slanted
  edges.push_back({-1.0, 0.5, 2.0, 0.5});                                          // axis-aligned
  edges.push_back({0.25, -2.0, 0.25, 2.0});
  const EdgeGrid grid(edges);
  std::vector<EdgeGrid::Edge> queries;
  for (int k = 0; k < 1200; ++k) {  // short and long, every direction, some beyond the outline's box
    const double cx = 1.5 * u(rng), cy = 1.5 * u(rng), a = angle(rng), l = k % 3 ? length(rng) : 5 * length(rng);
    queries.push_back({cx - l * std::cos(a), cy - l * std::sin(a), cx + l * std::cos(a), cy + l * std::sin(a)});
  }
  queries.push_back({0.25, -5.0, 0.25, 5.0});  // along an edge: vertical, then horizontal
  queries.push_back({-5.0, 0.5, 5.0, 0.5});
  queries.push_back({0.1, 0.1, 0.1, 0.1});  // a point
  for (int k = 0; k < 200; ++k) {  // steps of a few millimetres (the swept width's inside test), in one cell or not
    const double cx = u(rng), cy = u(rng), a = angle(rng);
    queries.push_back({cx, cy, cx + 0.005 * std::cos(a), cy + 0.005 * std::sin(a)});
  }
  OneCell one;
  EXPECT_GT(check(grid, queries, one), 1200);
  EXPECT_GT(one.queries - one.with_edges, 50);  // most short steps lie in one cell without edges…
  EXPECT_GT(one.with_edges, 5);                 // …some in one with edges
}

TEST(EdgeGrid, CandidatesOnALatticeAlongTheCellSides) {
  // Unit squares' sides, the outline's box [0, 8]²: the cells' sides fall on or next to the edges.
  std::vector<EdgeGrid::Edge> edges;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j < 8; ++j) edges.push_back({double(i), double(j), double(i), j + 1.0}), edges.push_back({double(j), double(i), j + 1.0, double(i)});
  const EdgeGrid grid(edges);
  std::vector<EdgeGrid::Edge> queries;
  for (int i = 0; i <= 8; ++i) {
    queries.push_back({double(i), -1.0, double(i), 9.0});  // along the lattice lines
    queries.push_back({-1.0, double(i), 9.0, double(i)});
    queries.push_back({double(i), 0.0, 8.0, 8.0 - i});  // through lattice points
    queries.push_back({double(i), double(i), double(i), double(i)});
    queries.push_back({i + 0.5, 4.0, i + 0.5, 4.0});
  }
  OneCell one;
  EXPECT_GT(check(grid, queries, one), 100);
  EXPECT_GT(one.with_edges, 0);  // the points on the lattice: in one cell with its edges, the doubled margin used
}

TEST(EdgeGrid, NoEdgesNoCandidates) {
  const EdgeGrid grid({});
  EdgeGrid::Scratch scratch;
  std::vector<const EdgeGrid::Edge*> got{nullptr};
  grid.candidates(0, 0, 1, 1, scratch, got);
  EXPECT_TRUE(got.empty());
  std::span<const std::uint32_t> cell;
  EXPECT_TRUE(grid.in_one_cell(0, 0, 1, 1, cell));
  EXPECT_TRUE(cell.empty());
}

}  // namespace
}  // namespace ntrailer
