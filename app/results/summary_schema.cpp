#include "summary_schema.hpp"

#include <cmath>
#include <sstream>

namespace ntrailer {

namespace {
using nlohmann::json;
json real(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
template <class T>
json maybe(const std::optional<T>& x) {
  if (!x) return nullptr;
  if constexpr (std::is_floating_point_v<T>) return real(*x);
  else return json(*x);
}
}  // namespace

const char* to_string(FieldType t) {
  switch (t) {
    case FieldType::Text: return "text";
    case FieldType::Real: return "real";
    case FieldType::Integer: return "integer";
    case FieldType::RealList: return "list of reals";
    case FieldType::TextList: return "list of texts";
  }
  return "text";
}

const char* sql_type(FieldType t) {
  switch (t) {
    case FieldType::Text: return "TEXT";
    case FieldType::Real: return "REAL";
    case FieldType::Integer: return "INTEGER";
    case FieldType::RealList: return "TEXT";
    case FieldType::TextList: return "TEXT";
  }
  return "TEXT";
}

// The definitions of the metrics are in docs/mathematics.md §10 (simulator.cpp computes them).
const std::vector<SummaryField>& summary_fields() {
  using T = FieldType;
  using S = const RunSummary&;
  using N = const std::string&;
  static const std::vector<SummaryField> fields = {
      {"name", T::Text, "", "the config's `name`", false, nullptr, false, [](S, N n) { return json(n); }},
      {"status", T::Text, "", "`ok`, or why the run ended early, in words (`jack-knife: …`, `diverged: …`, "
       "`plugin error: …`, each with `at t = … s`)", true, "%s", false, [](S s, N) { return json(s.status); }},
      {"termination", T::Text, "", "how the run ended: `ok`, `jack_knife`, `divergence`, `non_finite`, "
       "`plugin_error`, `time_limit`; in a batch also `invalid_input`, `crashed`, `error` (never simulated)",
       true, "%s", false, [](S s, N) { return json(to_string(s.termination)); }},
      {"detail.time", T::Real, "s", "when the run ended early", true, nullptr, false,
       [](S s, N) { return maybe(s.detail.time); }},
      {"detail.joint", T::Integer, "", "which joint i (1-based) hit the jack-knife limit", true, nullptr, false,
       [](S s, N) { return maybe(s.detail.joint); }},
      {"detail.plugin", T::Text, "", "which plugin failed", true, nullptr, false,
       [](S s, N) { return maybe(s.detail.plugin); }},
      {"detail.module", T::Integer, "", "which SCM module (1-based) when the plugin is a module's estimator", true,
       nullptr, false, [](S s, N) { return maybe(s.detail.module); }},
      {"detail.value", T::Real, "", "the value that ended the run (|β_i| in rad, ‖ē‖)", true, nullptr, false,
       [](S s, N) { return maybe(s.detail.value); }},
      {"t_end", T::Real, "s", "time of the last sample", true, nullptr, false, [](S s, N) { return real(s.t_end); }},
      {"e_norm_final", T::Real, "", "‖ē(t_end)‖", true, nullptr, false, [](S s, N) { return real(s.e_norm_final); }},
      {"e_norm_tail_max", T::Real, "", "max ‖ē‖ over the control samples in [¾·horizon, t_end]; null if the "
       "run ended before ¾·horizon", true, "%.3g", true, [](S s, N) { return maybe(s.e_norm_tail_max); }},
      {"e_norm_wrapped_final", T::Real, "", "‖ē(t_end)‖ with e_θ wrapped to (−π, π]: small for a run that converged "
       "whole turns off (see e_theta_turns_final)", true, nullptr, false,
       [](S s, N) { return real(s.e_norm_wrapped_final); }},
      {"e_norm_wrapped_tail_max", T::Real, "", "max over the control samples in [¾·horizon, t_end] of ‖ē‖ with e_θ "
       "wrapped to (−π, π]; null if the run ended before ¾·horizon", true, "%.3g", true,
       [](S s, N) { return maybe(s.e_norm_wrapped_tail_max); }},
      {"e_theta_turns_final", T::Integer, "", "whole turns of e_θ at t_end, (e_θ − wrap(e_θ))/2π: 0 on the "
       "reference's branch, −1 for a vehicle tracking at θ_t + 2π; null if e_θ is not finite", true, "%.0f", false,
       [](S s, N) { return maybe(s.e_theta_turns_final); }},
      {"e_beta_norm_final", T::Real, "rad", "‖β_t − β‖ at t_end", true, nullptr, false,
       [](S s, N) { return real(s.e_beta_norm_final); }},
      {"beta_final", T::RealList, "rad", "β_1 … β_N at t_end", false, nullptr, false, [](S s, N) {
         json a = json::array();
         for (double x : s.beta_final) a.push_back(real(x));
         return a;
       }},
      {"max_abs_beta", T::Real, "rad", "max |β_i| over all samples", true, "%.3g", false,
       [](S s, N) { return real(s.max_abs_beta); }},
      {"settle_time_1e-2", T::Real, "s", "for an ok run ending with ‖ē‖ < 1e-2: the first sample after the "
       "last one with ‖ē‖ ≥ 1e-2; else null", true, "%.3g", false, [](S s, N) { return maybe(s.settle_time_1e2); }},
      {"e_norm_integral", T::Real, "s", "∫‖ē‖dτ (right Riemann sum over the samples)", true, "%.3g", false,
       [](S s, N) { return real(s.e_norm_integral); }},
      {"max_abs_omega0", T::Real, "rad/s", "max |ω_0| applied", true, "%.3g", false,
       [](S s, N) { return real(s.max_abs_omega0); }},
      {"max_abs_v0", T::Real, "m/s", "max |v_0| applied", true, "%.3g", false, [](S s, N) { return real(s.max_abs_v0); }},
      {"omega0_peak", T::Real, "rad/s", "max_k |ω_0,k| of the applied ω_0 over the control samples k",
       true, "%.3g", false, [](S s, N) { return real(s.omega0_peak); }},
      {"omega0_rms", T::Real, "rad/s", "sqrt(Σ_k ω_0,k² / K) of the applied ω_0 over the K control samples", true,
       nullptr, false, [](S s, N) { return real(s.omega0_rms); }},
      {"v0_peak", T::Real, "m/s", "max_k |v_0,k| of the applied v_0 over the control samples k", true, nullptr,
       false, [](S s, N) { return real(s.v0_peak); }},
      {"v0_rms", T::Real, "m/s", "sqrt(Σ_k v_0,k² / K) of the applied v_0 over the K control samples", true, nullptr,
       false, [](S s, N) { return real(s.v0_rms); }},
      {"saturated_fraction", T::Real, "", "#{k : a bound of plant.actuator (magnitude or rate) cut the command at t_k} / K "
       "over the K control samples; 0 without plant.actuator", true, "%.3g", false,
       [](S s, N) { return real(s.saturated_fraction); }},
      {"off_tracking_max", T::Real, "m", "max over t_k = j·log_period of the distance from the following end's "
       "axle midpoint (the last trailer's when v_0 ≥ 0, else the tractor's) to the polyline traced by the leading "
       "end's since the last gear change (sign change of v_0), counting only the samples where the follower is abreast of that path (its nearest point is neither "
       "end of the polyline); null if never. On a steady circle: R_0 − R_N, R_{i−1}² = R_i² + L_i²", true, "%.3g", false,
       [](S s, N) { return maybe(s.off_tracking_max); }},
      {"cross_track_max", T::Real, "m", "max_j |d_j|, d_j = sin θ_t e_x − cos θ_t e_y: the last trailer's offset "
       "along the normal of the reference at q̄_t(t_j), t_j = j·log_period", true, "%.3g", false, [](S s, N) { return real(s.cross_track_max); }},
      {"cross_track_rms", T::Real, "m", "sqrt(Σ_j d_j² / J) over the J samples t_j = j·log_period (d_j as in cross_track_max)", true,
       nullptr, false, [](S s, N) { return real(s.cross_track_rms); }},
      {"jack_knife_margin", T::Real, "rad", "simulation.jackknife_limit − max_k max_i |β_i(t_k)|; < 0 when the run "
       "ended by jack-knife", true, "%.3g", false, [](S s, N) { return real(s.jack_knife_margin); }},
      {"completed", T::Integer, "", "1 if the run ended ok with the last trailer within 0.1·Σ L_i of the end of the "
       "path, else 0; the unicycle reference is endless: its end is q̄_t(horizon)", true, "%.0f", false,
       [](S s, N) { return json(s.completed ? 1 : 0); }},
      {"time_lost", T::Real, "s", "how much the reference clock was slowed (the time-scaling governor); 0 without it",
       true, nullptr, false, [](S s, N) { return real(s.time_lost); }},
      {"swept_area", T::Real, "m²", "area of the region every segment's footprint F_i (plant.footprint) sweeps "
       "through its postures at t_j = j·log_period: per segment a footprint and the ribbons its leading edges sweep, "
       "outlines within plant.footprint.tolerance·min_i w_i (2e-3 by default), united by Clipper (exact integer arithmetic); null without plant.footprint", true, "%.3g", false,
       [](S s, N) { return maybe(s.swept_area); }},
      {"swept_width_max", T::Real, "m", "max_j of the length of the piece of the reference's normal line at q̄_t(t_j) "
       "that lies in that region and holds (or is nearest to) the reference point; null without plant.footprint",
       true, "%.3g", false, [](S s, N) { return maybe(s.swept_width_max); }},
      {"steps", T::Integer, "", "integrated sample intervals", true, nullptr, false, [](S s, N) { return json(s.steps); }},
      {"controller_step_median_s", T::Real, "s", "median wall time of one controller step (the cascade's, or a "
       "controller plugin's; a multi-rate controller's held samples included; not a result)", true, "%.3g", false,
       [](S s, N) { return maybe(s.controller_step_median_s); }},
      {"controller_step_max_s", T::Real, "s", "maximum wall time of one controller step (not a result)", true, "%.3g",
       false, [](S s, N) { return maybe(s.controller_step_max_s); }},
      {"wall_s", T::Real, "s", "wall-clock time of the simulation (not a result: differs between identical runs)",
       true, "%.3f", false, [](S s, N) { return real(s.wall_s); }},
      {"notices", T::TextList, "", "the run's notices, each once, in the order they came (e.g. `off-axle reference: "
       "beta_t jumps by … rad at the cusp t = … s`; printed on stderr as `NAME: note: …`); [] for most runs; in "
       "results.db / runs.csv the array's JSON text", true, nullptr, false, [](S s, N) { return json(s.notices); }},
  };
  return fields;
}

bool simulated(const std::string& t) { return t != kInvalidInput && t != kCrashed && t != kError; }

nlohmann::ordered_json summary_object(const RunSummary& s, const std::string& name) {
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  for (const SummaryField& f : summary_fields()) {
    const std::string key = f.name;
    const auto dot = key.find('.');
    const json v = f.value(s, name);
    if (dot == std::string::npos) {
      o[key] = v;
    } else {
      auto& parent = o[key.substr(0, dot)];
      if (parent.is_null()) parent = nlohmann::ordered_json::object();
      if (!v.is_null()) parent[key.substr(dot + 1)] = v;  // detail holds what is known
    }
  }
  return o;
}

std::string summary_json(const RunSummary& s, const std::string& name) {
  // Invalid UTF-8 (a name is bytes) is replaced rather than thrown on.
  return summary_object(s, name).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

json field_value(const json& summary, const SummaryField& f) {
  const std::string key = f.name;
  const auto dot = key.find('.');
  const json* v = &summary;
  for (const std::string& part : dot == std::string::npos ? std::vector<std::string>{key}
                                                          : std::vector<std::string>{key.substr(0, dot), key.substr(dot + 1)}) {
    if (!v->is_object()) return nullptr;
    const auto it = v->find(part);
    if (it == v->end()) return nullptr;
    v = &*it;
  }
  return *v;
}

std::string results_schema_markdown() {
  std::ostringstream o;
  o << "| field | type | unit | in runs.csv | in compare's table | meaning |\n|---|---|---|---|---|---|\n";
  for (const SummaryField& f : summary_fields()) {
    std::string doc = f.doc;
    for (std::size_t i = 0; (i = doc.find('|', i)) != std::string::npos; i += 2) doc.replace(i, 1, "\\|");
    o << "| `" << f.name << "` | " << to_string(f.type) << " | " << (*f.unit ? f.unit : "—") << " | "
      << (f.column ? "yes" : "no") << " | " << (f.table ? "yes" : "no") << " | " << doc << " |\n";
  }
  return o.str();
}

}  // namespace ntrailer
