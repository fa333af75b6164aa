// The edges of a region's boundary in a uniform grid of square cells, asked which edges a segment
// may cross (the swept width's normal lines, swept_width.hpp). A segment visits only the cells it
// passes through — per column of the grid, the rows between its heights at the column's sides,
// widened by a margin for rounding (10⁻⁶ of a cell) — and each edge is filed in the cells it passes
// through the same way, so an edge that meets the segment at a point X shares with it the cell of X:
// every edge that crosses the segment is among the candidates, each reported once. An R-tree's
// query by the segment's bounding box returns the edges in that box, most of which a slanted
// segment does not come near.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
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

  /// True when the segment's bounding box, widened by twice the margin, lies in one cell (or there
  /// are no edges): then candidates(x0, y0, x1, y1) would visit that cell alone, whatever its
  /// rounding, and `cell_edges` gets its edges (indices into edges(), each once): exactly the candidates.
  /// False says nothing. A few operations instead of the query. (The width asks solid_cell() per
  /// sample instead; this is the segment's form, kept as the tests' statement of that property.)
  bool in_one_cell(double x0, double y0, double x1, double y1, std::span<const std::uint32_t>& cell_edges) const;

  /// The cell that holds the point's box widened by twice the margin, −1 when that box meets more
  /// than one (0 when there are no edges). in_one_cell(p, q) is solid_cell(p) ≥ 0 and solid_cell(p)
  /// = solid_cell(q): the cell coordinates are monotone in x and y, so the segment's box's low end
  /// and high end share a cell exactly when both points' boxes lie in that cell. A caller that asks
  /// about a chain of segments computes each point's once.
  std::ptrdiff_t solid_cell(double x, double y) const {
    if (nx_ == 0) return 0;
    const double u = (x - x0_) / cell_, v = (y - y0_) / cell_;
    const int c = cell_index(u - 2 * kMargin, nx_), r = cell_index(v - 2 * kMargin, ny_);
    if (c != cell_index(u + 2 * kMargin, nx_) || r != cell_index(v + 2 * kMargin, ny_)) return -1;
    return static_cast<std::ptrdiff_t>(r) * nx_ + c;
  }
  /// The edges of cell k (a solid_cell), indices into edges(), each once.
  std::span<const std::uint32_t> cell(std::ptrdiff_t k) const {
    return nx_ == 0 ? std::span<const std::uint32_t>() : std::span(items_).subspan(start_[k], start_[k + 1] - start_[k]);
  }

  /// Starts a query of one or more walks: each edge is visited at most once until the next `begin`.
  void begin(Scratch& scratch) const;

  /// The edges that may meet the ray (x, y) + t (dx, dy), 0 ≤ t ≤ t_max, not visited since `begin`:
  /// visit(edge) for each, cell by cell outward from t = 0 — by columns of the grid, or by rows when
  /// the ray is steeper than 45° (each column's, or row's, cells the ray's part over it passes, with
  /// the margin) — asking enough(t) after each column with t the ray's end in it: every edge that
  /// crosses the ray at t' ≤ t has been visited then. The walk stops when enough(t) is true.
  template <class Visit, class Enough>
  void walk(double x, double y, double dx, double dy, double t_max, Scratch& scratch, Visit&& visit, Enough&& enough) const;

 private:
  static constexpr double kMargin = 1e-6;  // of a cell: far above the rounding of the grid coordinates
  /// floor(c) clamped to [0, n − 1]: a cast of c clamped first truncates it to the same integer (c ≥ 0).
  /// c clamped to [0, n − 1], truncated; 0 for a NaN (which std::clamp would pass on to the cast).
  static int cell_index(double c, int n) { return c >= 0 ? static_cast<int>(std::min(c, n - 1.0)) : 0; }

  /// The cells segment (x0, y0)–(x1, y1) passes through (with the margin), in grid units.
  template <class F>
  void cover(double x0, double y0, double x1, double y1, F&& f) const;

  std::vector<Edge> edges_;
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_, items_;  // cell c's edges: items_[start_[c] .. start_[c + 1])
};

template <class Visit, class Enough>
void EdgeGrid::walk(double x, double y, double dx, double dy, double t_max, Scratch& scratch, Visit&& visit,
                    Enough&& enough) const {
  if (nx_ == 0) return;
  const bool columns = std::abs(dx) >= std::abs(dy);  // the major axis a: columns (x), else rows (y)
  const double a0 = (columns ? x - x0_ : y - y0_) / cell_, b0 = (columns ? y - y0_ : x - x0_) / cell_;
  const double da = (columns ? dx : dy) / cell_, db = (columns ? dy : dx) / cell_;
  const int na = columns ? nx_ : ny_, nb = columns ? ny_ : nx_, step = da >= 0 ? 1 : -1;
  // the major cells from t = 0's to t_max's, each widened by the margin away from the other end
  // (−1 and na stand for any cell before and after the grid's: no int overflow far outside it)
  const auto index = [na](double a) { return static_cast<int>(std::clamp(std::floor(a), -1.0, static_cast<double>(na))); };
  int k = index(a0 - step * kMargin), last = index(a0 + t_max * da + step * kMargin);
  if (step > 0 ? (last < 0 || k >= na) : (k < 0 || last >= na)) return;
  k = std::clamp(k, 0, na - 1), last = std::clamp(last, 0, na - 1);
  const std::uint32_t q = scratch.query;
  for (double t_in = 0.0;; k += step) {
    const double t_out = da != 0.0 ? std::min(t_max, (k + (step > 0) - a0) / da) : t_max;
    const double b_in = b0 + t_in * db, b_out = b0 + t_out * db;
    for (int r = cell_index(std::min(b_in, b_out) - kMargin, nb), r1 = cell_index(std::max(b_in, b_out) + kMargin, nb); r <= r1; ++r) {
      const std::size_t c = columns ? static_cast<std::size_t>(r) * nx_ + k : static_cast<std::size_t>(k) * nx_ + r;
      for (std::uint32_t i = start_[c]; i < start_[c + 1]; ++i)
        if (const std::uint32_t e = items_[i]; scratch.mark[e] != q) scratch.mark[e] = q, visit(edges_[e]);
    }
    if (k == last || enough(t_out)) return;
    t_in = std::max(t_out, 0.0);
  }
}

}  // namespace ntrailer
