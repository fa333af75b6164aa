// SweptWidth (swept_width.hpp): the max width is that of every sample, whichever block of the
// reference it lies in (the first or last of a block, the last sample) and whichever pass measures it
// (the first pass's every 64th or the second's): a strip 2 wide along the x axis with one cross bar 6
// wide, the samples every 1 along the axis, gives 6 exactly wherever the bar is, 2 without it; and a
// reference outside the strip measures its nearest piece, 2, and the bar's 6 where it is inside that.
#include <gtest/gtest.h>

#include <cstddef>
#include <utility>
#include <vector>

#include "ntrailer/swept_width.hpp"

namespace ntrailer {
namespace {

/// The strip [−1, n] × [−1, 1] with, if bar ≥ 0, the bar [bar − ½, bar + ½] × [−3, 3] (one polygon,
/// counter-clockwise, closed).
swept::Area strip_with_bar(std::size_t n, double bar) {
  swept::Polygon p;
  auto& r = p.outer();
  const double end = static_cast<double>(n);
  r.emplace_back(-1.0, -1.0);
  if (bar >= 0) {
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{{bar - 0.5, -1.0}, {bar - 0.5, -3.0}, {bar + 0.5, -3.0}, {bar + 0.5, -1.0}})
      r.emplace_back(x, y);
  }
  r.emplace_back(end, -1.0), r.emplace_back(end, 1.0);
  if (bar >= 0) {
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{{bar + 0.5, 1.0}, {bar + 0.5, 3.0}, {bar - 0.5, 3.0}, {bar - 0.5, 1.0}})
      r.emplace_back(x, y);
  }
  r.emplace_back(-1.0, 1.0), r.emplace_back(-1.0, -1.0);
  return {p};
}

/// The samples (θ 0, x = 0 … n − 1, y).
SweptWidth samples_along(std::size_t n, double y) {
  SweptWidth w;
  for (std::size_t j = 0; j < n; ++j) w.add({.theta = 0.0, .x = static_cast<double>(j), .y = y});
  return w;
}

TEST(SweptWidth, EverySampleOfEveryBlockIsMeasured) {
  constexpr std::size_t k = SweptWidth::kBlock, n = 3 * k + 7;
  EXPECT_EQ(samples_along(n, 0.0).max(strip_with_bar(n, -1), 1.0, 10.0), 2.0);
  for (const std::size_t bar : {std::size_t{0}, std::size_t{1}, std::size_t{64}, k - 1, k, k + 1, 2 * k, 3 * k - 1, n - 1}) {
    SCOPED_TRACE(bar);
    EXPECT_EQ(samples_along(n, 0.0).max(strip_with_bar(n, static_cast<double>(bar)), 1.0, 10.0), 6.0);
  }
}

TEST(SweptWidth, ExactBlockSizesAndNoSamples) {
  constexpr std::size_t k = SweptWidth::kBlock;
  for (const std::size_t n : {std::size_t{1}, k, 2 * k}) {
    SCOPED_TRACE(n);
    EXPECT_EQ(samples_along(n, 0.0).max(strip_with_bar(n, static_cast<double>(n - 1)), 1.0, 10.0), 6.0);
  }
  EXPECT_EQ(SweptWidth().max(strip_with_bar(10, 5.0), 1.0, 10.0), 0.0);
}

TEST(SweptWidth, AMovedFromWidthIsEmptyAndKeepsOnlyWhatItIsGivenAfter) {
  // The move hands the blocks over with the place of the next sample in the last one: the source
  // must not write there (into the destination's block) nor count the destination's samples.
  constexpr std::size_t n = SweptWidth::kBlock + 3;
  SweptWidth a = samples_along(n, 0.0);
  SweptWidth b = std::move(a);
  EXPECT_EQ(a.max(strip_with_bar(n, 5.0), 1.0, 10.0), 0.0);  // NOLINT(bugprone-use-after-move): that is the test
  for (std::size_t j = 0; j < 3; ++j) a.add({.theta = 0.0, .x = static_cast<double>(j), .y = 0.0});
  EXPECT_EQ(a.max(strip_with_bar(n, 1.0), 1.0, 10.0), 6.0);  // its own three samples, the bar at x = 1
  EXPECT_EQ(a.max(strip_with_bar(n, 5.0), 1.0, 10.0), 2.0);  // not b's sample at x = 5
  EXPECT_EQ(b.max(strip_with_bar(n, static_cast<double>(n - 1)), 1.0, 10.0), 6.0);  // b's last one
  SweptWidth c;
  c = std::move(b);
  EXPECT_EQ(b.max(strip_with_bar(n, 5.0), 1.0, 10.0), 0.0);  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(c.max(strip_with_bar(n, 5.0), 1.0, 10.0), 6.0);
}

TEST(SweptWidth, OutsideTheAreaTheNearestPiece) {
  // the reference ½ above the strip: the strip's piece [−2.5, −0.5] of each normal line (the first
  // window, 1, holds only its near side; the doubled ones close it), and the one sample inside the
  // bar (found by the parity of the crossings from the first sample, outside) measures the bar's 6
  constexpr std::size_t n = 2 * SweptWidth::kBlock + 3, bar = SweptWidth::kBlock + 2;
  EXPECT_EQ(samples_along(n, 1.5).max(strip_with_bar(n, -1), 1.0, 10.0), 2.0);
  EXPECT_EQ(samples_along(n, 1.5).max(strip_with_bar(n, static_cast<double>(bar)), 1.0, 10.0), 6.0);
}

}  // namespace
}  // namespace ntrailer
