#include "ntrailer/swept_path.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "ntrailer/swept_region.hpp"
#include "ntrailer/swept_union.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;

/// The segments' polygons merged in the order their pieces were closed (ties: the tractor's
/// first), so that a trailer's ring comes soon after the tractor's rings of the same time: the
/// ground it crosses again (the union's groups are runs of consecutive rings, and a ring the
/// latest groups hold is left out: swept_union.cpp). By segment, its rings came after every ring of
/// the segment ahead, far from the ground that held them: on headland-turn 8.6·10⁶ instructions
/// more, of the metrics' 136 (docs/performance.md, "Scenario metrics", seventeenth session).
std::vector<Ring> in_time_order(std::vector<SweptRegion::Timed> parts) {
  std::size_t total = 0;
  for (const SweptRegion::Timed& p : parts) total += p.rings.size();
  std::vector<Ring> rings;
  rings.reserve(total);
  std::vector<std::size_t> at(parts.size(), 0);
  while (rings.size() < total) {
    std::size_t next = parts.size();
    for (std::size_t i = 0; i < parts.size(); ++i)
      if (at[i] < parts[i].rings.size() && (next == parts.size() || parts[i].closed_at[at[i]] < parts[next].closed_at[at[next]]))
        next = i;
    rings.push_back(std::move(parts[next].rings[at[next]++]));
  }
  return rings;
}
}  // namespace

SweptPath::SweptPath(const Plant& plant, Footprint footprint)
    : footprint_(std::move(footprint)), reach_(0.0) {
  if (!(footprint_.tolerance > 0 && std::isfinite(footprint_.tolerance)))
    throw std::invalid_argument("SweptPath: the footprint's tolerance must be finite and > 0");
  for (double L : plant.lengths()) reach_ += L;
  for (int i = 0; i < footprint_.segments(); ++i)
    reach_ += footprint_.front[i] + footprint_.rear[i] + footprint_.width[i];
  tolerance_ = footprint_.tolerance * *std::min_element(footprint_.width.begin(), footprint_.width.end());
  regions_.reserve(footprint_.segments());
  for (int i = 0; i < footprint_.segments(); ++i) regions_.emplace_back(footprint_, i, tolerance_);
}

void SweptPath::add(std::span<const Posture<double>> segments, const Posture<double>& reference) {
  for (int i = 0; i < footprint_.segments(); ++i) regions_[i].add(segments[i]);
  width_.add(reference);
}

std::optional<LoopStop> SweptSampler::on_sample(const LoopState& s) {
  if (segments_.sampled(s.k())) swept_.add(segments_.latest(), s.reference().q);
  return std::nullopt;
}

void SweptPath::finish(RunSummary& out) {
  if (!result_) result_ = unite();
  out.swept_area = (*result_)[0];
  out.swept_width_max = (*result_)[1];
}

std::array<double, 2> SweptPath::unite() {
  std::vector<SweptRegion::Timed> parts;
  for (SweptRegion& region : regions_) parts.push_back(region.finish_timed());
  const swept::Area area = swept_union(in_time_order(std::move(parts)));  // each ring freed once on the grid
  const double window = 2 * *std::max_element(footprint_.width.begin(), footprint_.width.end());
  return {bg::area(area), width_.max(area, window, reach_)};
}

}  // namespace ntrailer
