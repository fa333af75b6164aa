// The swept path's width (swept_path.hpp): swept_width_max, the max over the reference samples of
// the width of the swept area along the normal of the reference at q̄_t(t_k): the length of the
// piece of the normal line inside the area that holds the reference point (or the piece nearest to
// it), from the line's crossings with the area's boundary (edge_grid.hpp finds them).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "ntrailer/posture.hpp"
#include "ntrailer/swept_union.hpp"

namespace ntrailer {

/// The reference samples of one run and, given the run's swept area, the max width over them.
class SweptWidth {
 public:
  SweptWidth() = default;
  /// The source is left empty (its place in the last block goes with the block).
  SweptWidth(SweptWidth&& o) noexcept
      : blocks_(std::move(o.blocks_)), next_(std::exchange(o.next_, nullptr)), end_(std::exchange(o.end_, nullptr)) {
    o.blocks_.clear();
  }
  SweptWidth& operator=(SweptWidth&& o) noexcept {
    blocks_ = std::move(o.blocks_), o.blocks_.clear();
    next_ = std::exchange(o.next_, nullptr), end_ = std::exchange(o.end_, nullptr);
    return *this;
  }
  /// Samples per block of the reference: 170 × 24 B = 4 080 B, a 4-kB heap chunk with malloc's header.
  static constexpr std::size_t kBlock = 170;
  using Block = std::array<Posture<double>, kBlock>;

  /// One sample: q̄_t at a sampled time (time order).
  void add(const Posture<double>& reference);
  /// The max width over the samples of `area` (the union of swept_union.hpp) within |s| ≤ `reach`
  /// of each reference point; `window` is the first half width looked at outside the area.
  double max(const swept::Area& area, double window, double reach) const;

 private:
  // q̄_t at the sampled times: sample j is (*blocks_[j / kBlock])[j % kBlock]. Blocks of fixed size, so
  // growing copies nothing and touches no page but the samples' own (a vector's doublings touch
  // about twice the pages, the copies' too).
  std::vector<std::unique_ptr<Block>> blocks_;
  Posture<double>* next_ = nullptr;  // the next sample's place in the last block (its end: none)
  Posture<double>* end_ = nullptr;
};

}  // namespace ntrailer
