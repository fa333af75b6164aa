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

}  // namespace

SweptPath::SweptPath(const Plant& plant, Footprint footprint)
    : footprint_(std::move(footprint)), reach_(0.0) {
  if (!(footprint_.tolerance > 0 && std::isfinite(footprint_.tolerance)))
    throw std::invalid_argument("SweptPath: the footprint's tolerance must be finite and > 0");
  for (double L : plant.lengths()) reach_ += L;
  for (int i = 0; i < footprint_.segments(); ++i)
    reach_ += footprint_.front[i] + footprint_.rear[i] + footprint_.width[i];
  tolerance_ = footprint_.outline_tolerance();
  regions_.reserve(footprint_.segments());
  for (int i = 0; i < footprint_.segments(); ++i) regions_.emplace_back(footprint_, i, tolerance_);
}

void SweptPath::add(std::span<const Posture<double>> segments, const Posture<double>& reference) {
  for (int i = 0; i < footprint_.segments(); ++i) {
    regions_[i].add(segments[i]);
    if (regions_[i].rings() == 0) continue;
    regions_[i].take(closed_);
    for (Ring& r : closed_) union_.add(std::move(r));
  }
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
  for (SweptRegion& region : regions_)
    for (Ring& r : region.finish()) union_.add(std::move(r));
  const swept::Area area = union_.finish();
  const double window = 2 * *std::max_element(footprint_.width.begin(), footprint_.width.end());
  return {bg::area(area), width_.max(area, window, reach_)};
}

}  // namespace ntrailer
