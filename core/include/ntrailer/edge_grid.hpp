// The edges of a region's boundary in a uniform grid of square cells, asked which edges a segment
// may cross (the swept width's normal lines, swept_path.hpp). A segment visits only the cells it
// passes through — per column of the grid, the rows between its heights at the column's sides,
// widened by a margin for rounding (10⁻⁶ of a cell) — and each edge is filed in the cells it passes
// through the same way, so an edge that meets the segment at a point X shares with it the cell of X:
// every edge that crosses the segment is among the candidates, each reported once. An R-tree's
// query by the segment's bounding box returns the edges in that box, most of which a slanted
// segment does not come near.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace ntrailer {

class EdgeGrid {
 public:
  using Edge = std::array<double, 4>;  // {x_a, y_a, x_b, y_b}

  /// The per-query marks of the caller (one per edge): which edges a query has reported already.
  struct Scratch {
    std::vector<std::uint32_t> mark;
    std::uint32_t query = 0;
  };

  /// Cells of the side at which the edges would fill the edges' bounding box one per cell (Sim1
  /// with the robot's footprint, the whole run: 0.5, 0.75, 1.5, 2 times that side cost 1.9, 0.2,
  /// 1.4, 4.9·10⁶ instructions more), at most 2048 per axis.
  explicit EdgeGrid(std::vector<Edge> edges);

  const std::vector<Edge>& edges() const { return edges_; }

  /// Every edge that may meet the segment (x0, y0)–(x1, y1), each once, into `out` (cleared first):
  /// a superset of the edges that do.
  void candidates(double x0, double y0, double x1, double y1, Scratch& scratch, std::vector<const Edge*>& out) const;

  /// One query of several segments (pieces of one line walked outward, swept_path.cpp): `begin`, then
  /// per segment `more`, which appends to `out` the edges that may meet it and that no segment since
  /// `begin` has reported (`out` is not cleared).
  void begin(Scratch& scratch) const;
  void more(double x0, double y0, double x1, double y1, Scratch& scratch, std::vector<const Edge*>& out) const;

  /// The side of the cells.
  double cell() const { return cell_; }

 private:
  /// The cells segment (x0, y0)–(x1, y1) passes through (with the margin), in grid units.
  template <class F>
  void cover(double x0, double y0, double x1, double y1, F&& f) const;

  std::vector<Edge> edges_;
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_, items_;  // cell c's edges: items_[start_[c] .. start_[c + 1])
};

}  // namespace ntrailer
