// A run's notices: short texts for the user that a controller, a plugin or a reference emits while
// the run is built or simulated (e.g. the off-axle reference's "beta_t jumps by 0.52 rad at the
// cusp t = 26.18 s"), not errors: the run goes on. Each has a key (what it is about, e.g.
// "off_axle_reference.jump@26.18"); a key emitted again is dropped, so a notice raised at every
// sample is kept once. One object per run, owned by the run (nothing global): the run's context
// hands it in (ControllerContext::notices, ClosedLoop::notices) and the run reports the texts in
// summary.json's `notices`, in the order they came. `on_new` (set by the run) is called once per
// kept text, e.g. to print it on stderr with the run's label.
#pragma once

#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace ntrailer {

class RunNotices {
 public:
  explicit RunNotices(std::function<void(const std::string&)> on_new = {}) : on_new_(std::move(on_new)) {}
  RunNotices(const RunNotices&) = delete;
  RunNotices& operator=(const RunNotices&) = delete;

  /// Keeps `text` under `key` unless that key came before; true when kept.
  bool emit(const std::string& key, std::string text) {
    if (std::find(keys_.begin(), keys_.end(), key) != keys_.end()) return false;
    keys_.push_back(key);
    texts_.push_back(std::move(text));
    if (on_new_) on_new_(texts_.back());
    return true;
  }
  /// The kept texts, in the order they were emitted.
  const std::vector<std::string>& texts() const { return texts_; }

 private:
  std::function<void(const std::string&)> on_new_;
  std::vector<std::string> keys_, texts_;  // a run has a handful: a linear search is enough
};

}  // namespace ntrailer
