// A tracker that never returns after t = 1 s (a plugin stuck in a loop): a batch's --run-timeout
// must end the run with termination time_limit, and a resumed batch must not hang on it again.
#include <ntrailer/sdk.hpp>

namespace fixture {
class Hanging final : public ntrailer::TrackerPlugin<Hanging> {
 public:
  static constexpr const char* kName = "hanging";
  static constexpr const char* kVersion = "0.0.1";
  static constexpr const char* kDescription = "test fixture: loops forever after t = 1 s";
  static constexpr const char* kCitation = "none";
  static std::vector<ntrailer::ParameterSpec> parameters() { return {}; }
  explicit Hanging(const ntrailer::ParameterValues&) {}
  template <class T>
  ntrailer::TrackerOutput<T> law(const ntrailer::TrackerInput<T>& in, ntrailer::TrackerContext<T>&) const {
    if (ntrailer::value(in.t) > 1.0)
      for (volatile unsigned long spin = 0;;) spin = spin + 1;
    return {in.ref.omega, in.ref.v};
  }
};
}  // namespace fixture
NTRAILER_TRACKER(fixture::Hanging)
