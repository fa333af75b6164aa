#include "lane_groups.hpp"

#include <span>

#include "ntrailer/lane_simulation.hpp"
#include "summary_schema.hpp"

namespace ntrailer {
namespace {

/// A run's shape: its config file and its overrides but those under a lane key.
std::vector<std::string> shape(const BatchRun& r, const std::vector<std::string>& lane_keys) {
  std::vector<std::string> s{r.config.string()};
  for (const std::string& set : r.sets) {
    const std::string key = set.substr(0, set.find('='));
    bool own = false;
    for (const std::string& k : lane_keys) own = own || key == k || key.rfind(k + ".", 0) == 0;
    if (!own) s.push_back(set);
  }
  return s;
}

}  // namespace

std::vector<std::vector<long>> lane_groups(const std::vector<BatchRun>& runs, int lanes,
                                           const std::vector<std::string>& lane_keys) {
  std::vector<std::vector<long>> groups;
  std::vector<std::string> last;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::vector<std::string> s = lanes > 1 ? shape(runs[i], lane_keys) : std::vector<std::string>{};
    if (groups.empty() || lanes <= 1 || groups.back().size() >= std::size_t(lanes) || s != last) groups.emplace_back();
    groups.back().push_back(static_cast<long>(i));
    last = std::move(s);
  }
  return groups;
}

std::vector<nlohmann::ordered_json> simulate_in_lanes(const std::vector<Config>& configs, std::string& notice) {
  std::vector<RunSetup> setups;
  std::vector<ClosedLoop> loops;
  try {
    for (const Config& c : configs) setups.push_back(instantiate(c));
  } catch (const std::exception&) {
    return {};  // each run alone says what is wrong with it
  }
  for (const RunSetup& s : setups) loops.push_back(s.loop());
  if (const std::string why = lane_obstacle(loops.front()); !why.empty()) {
    notice = "--lanes: " + why + "; these runs run one by one";
    return {};
  }
  std::vector<nlohmann::ordered_json> out;
  for (std::size_t first = 0; first < loops.size(); first += kLaneWidth) {
    const std::size_t n = std::min<std::size_t>(kLaneWidth, loops.size() - first);
    const std::vector<RunSummary> s = simulate_lanes(std::span(loops).subspan(first, n));
    for (std::size_t l = 0; l < n; ++l) out.push_back(summary_object(s[l], configs[first + l].name));
  }
  return out;
}

}  // namespace ntrailer
