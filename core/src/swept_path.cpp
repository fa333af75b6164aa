#include "ntrailer/swept_path.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <iterator>
#include <utility>

#include "ntrailer/swept_region.hpp"
#include "ntrailer/swept_union.hpp"

namespace ntrailer {
namespace {
namespace bg = boost::geometry;
}  // namespace

SweptPath::SweptPath(const Plant& plant, Footprint footprint)
    : footprint_(std::move(footprint)), reach_(0.0), poses_(footprint_.segments()) {
  for (double L : plant.lengths()) reach_ += L;
  for (int i = 0; i < footprint_.segments(); ++i)
    reach_ += footprint_.front[i] + footprint_.rear[i] + footprint_.width[i];
  tolerance_ = 5e-4 * *std::min_element(footprint_.width.begin(), footprint_.width.end());
}

void SweptPath::add(std::span<const Posture<double>> segments, const Posture<double>& reference) {
  for (int i = 0; i < footprint_.segments(); ++i) poses_[i].push_back(segments[i]);
  width_.add(reference);
}

std::optional<LoopStop> SweptSampler::on_sample(const LoopState& s) {
  if (segments_.sampled(s.k())) swept_.add(segments_.latest(), s.reference().q);
  return std::nullopt;
}

void SweptPath::finish(RunSummary& out) const {
  std::vector<Ring> rings;
  for (int i = 0; i < footprint_.segments(); ++i) {
    std::vector<Ring> r = swept_region(footprint_, i, poses_[i], tolerance_);
    rings.insert(rings.end(), std::make_move_iterator(r.begin()), std::make_move_iterator(r.end()));
  }
  const swept::Area area = swept_union(rings);
  out.swept_area = bg::area(area);
  const double window = 2 * *std::max_element(footprint_.width.begin(), footprint_.width.end());
  out.swept_width_max = width_.max(area, window, reach_);
}

}  // namespace ntrailer
