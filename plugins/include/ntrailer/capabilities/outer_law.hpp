// Optional tracker capability "ntrailer.tracker.outer_law/1": realise a linear outer law in the
// tracker's own parameters. `ntrailer design` computes an LQR on the straight-line linearisation
// and, in the cascade with β̇_d := 0, an outer law ω_dN = −c_θ θ − c_y y for the last trailer at
// v_t = v (gain_design.hpp); every tracker plugin that declares this capability says which of its
// parameters give that law (or why none do). A tracker declares it with
//   static OuterLawRealisation realise_outer_law(const OuterLaw&);
//   static std::vector<Capability> capabilities() { return {outer_law_capability<MyTracker>()}; }
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ntrailer/plugin_api.hpp"

namespace ntrailer {

/// ω_dN = −c_θ θ − c_y y, the linearised outer law on a straight line at v_t = v.
struct OuterLaw {
  double c_theta = 0.0;  // [1/s]
  double c_y = 0.0;      // [1/(m s)]
  double v = 0.0;        // v_t [m/s]
};

struct OuterLawRealisation {
  std::string model;  // the tracker's linearised loop, e.g. "poles -k_a, -k_p"
  std::vector<std::pair<std::string, double>> values;  // the parameters the design sets (print order)
  std::vector<std::pair<std::string, double>> fixed;   // parameters the realisation also fixes
  std::string why_not;                                 // non-empty: not realisable, and why
};

struct OuterLawCapability {
  static constexpr const char* kInterface = "ntrailer.tracker.outer_law/1";
  static InterfaceLayout layout() { return {sizeof(OuterLaw), sizeof(OuterLawRealisation)}; }
  OuterLawRealisation (*realise)(const OuterLaw&);
};

template <class P>
Capability outer_law_capability() {
  static const OuterLawCapability table{&P::realise_outer_law};
  return provide_capability(table);
}

}  // namespace ntrailer
