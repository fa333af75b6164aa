#include "ntrailer/edge_grid.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ntrailer {
namespace {
constexpr int kMaxCells = 2048;   // per axis
}  // namespace

template <class F>
void EdgeGrid::cover(double x0, double y0, double x1, double y1, F&& f) const {
  if (nx_ == 0) return;
  double u0 = (x0 - x0_) / cell_, v0 = (y0 - y0_) / cell_, u1 = (x1 - x0_) / cell_, v1 = (y1 - y0_) / cell_;
  if (u0 > u1) std::swap(u0, u1), std::swap(v0, v1);
  const double slope = u1 > u0 ? (v1 - v0) / (u1 - u0) : 0.0;
  for (int c = cell_index(u0 - kMargin, nx_), c1 = cell_index(u1 + kMargin, nx_); c <= c1; ++c) {
    // The part of the segment over column c (all of it when it lies within one column).
    const double a = std::clamp(static_cast<double>(c), u0, u1), b = std::clamp(c + 1.0, u0, u1);
    const double va = u1 > u0 ? v0 + (a - u0) * slope : v0, vb = u1 > u0 ? v0 + (b - u0) * slope : v1;
    for (int r = cell_index(std::min(va, vb) - kMargin, ny_), r1 = cell_index(std::max(va, vb) + kMargin, ny_); r <= r1; ++r)
      f(static_cast<std::size_t>(r) * nx_ + c);
  }
}

EdgeGrid::EdgeGrid(std::vector<Edge> edges) : edges_(std::move(edges)) {
  if (edges_.empty()) return;
  double x1 = -HUGE_VAL, y1 = -HUGE_VAL;
  x0_ = y0_ = HUGE_VAL;
  for (const Edge& e : edges_) {
    x0_ = std::min({x0_, e[0], e[2]}), y0_ = std::min({y0_, e[1], e[3]});
    x1 = std::max({x1, e[0], e[2]}), y1 = std::max({y1, e[1], e[3]});
  }
  const double w = x1 - x0_, h = y1 - y0_, n = static_cast<double>(edges_.size());
  cell_ = std::max({std::sqrt(w * h / n), w / kMaxCells, h / kMaxCells});
  if (!(cell_ > 0.0)) cell_ = std::max({w, h, 1.0});
  nx_ = static_cast<int>(w / cell_) + 1, ny_ = static_cast<int>(h / cell_) + 1;
  // Two passes over the edges' covers (CSR, no other array): the count per cell into start_[c],
  // summed to the end of each cell's range, then the edges filed last to first, each at its cells'
  // ends, moved down by one: start_[c] ends at the cell's first, and every cell lists its edges in
  // increasing order (an edge covers a cell at most once).
  start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (const Edge& e : edges_) cover(e[0], e[1], e[2], e[3], [&](std::size_t c) { ++start_[c]; });
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(start_.back());
  for (std::uint32_t k = static_cast<std::uint32_t>(edges_.size()); k-- > 0;)
    cover(edges_[k][0], edges_[k][1], edges_[k][2], edges_[k][3], [&](std::size_t c) { items_[--start_[c]] = k; });
}

void EdgeGrid::candidates(double x0, double y0, double x1, double y1, Scratch& scratch,
                          std::vector<const Edge*>& out) const {
  out.clear();
  begin(scratch);
  const std::uint32_t q = scratch.query;
  cover(x0, y0, x1, y1, [&](std::size_t c) {
    for (std::uint32_t i = start_[c]; i < start_[c + 1]; ++i)
      if (const std::uint32_t k = items_[i]; scratch.mark[k] != q) scratch.mark[k] = q, out.push_back(&edges_[k]);
  });
}

bool EdgeGrid::in_one_cell(double x0, double y0, double x1, double y1, std::span<const std::uint32_t>& cell_edges) const {
  const std::ptrdiff_t k = solid_cell(x0, y0);
  cell_edges = {};
  if (k < 0 || k != solid_cell(x1, y1)) return false;
  cell_edges = cell(k);
  return true;
}

void EdgeGrid::begin(Scratch& scratch) const {
  if (scratch.mark.size() != edges_.size()) scratch.mark.assign(edges_.size(), 0), scratch.query = 0;
  ++scratch.query;
}

}  // namespace ntrailer
