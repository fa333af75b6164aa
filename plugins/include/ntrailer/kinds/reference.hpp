// Plugin kind "reference" (the last-trailer reference q̄_t, core/include/ntrailer/reference.hpp),
// interface "ntrailer.reference/1". A reference is built for one run — its horizon, the vehicle's
// lengths (a path the chain cannot follow is refused), the folder a file parameter is relative to
// — so the plugin is a factory, like the controller kind. A plugin author writes one class with
//   static constexpr const char* kName, kVersion, kDescription, kCitation;
//   static std::vector<ParameterSpec> parameters();
//   explicit MyReference(const ParameterValues&);
//   std::unique_ptr<Reference> make(const ReferenceContext&) const override;
// derives from ReferenceFactory and ends the file with NTRAILER_REFERENCE(MyReference).
// Bad input found by make() is thrown as ReferenceInputError naming the parameter (and the row of
// a table, the line of a file), so the config reports it at its key: file:line:col: key.path.
#pragma once

#include <boost/config.hpp>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ntrailer/error.hpp"
#include "ntrailer/plugin_sdk.hpp"
#include "ntrailer/reference.hpp"

namespace ntrailer {

/// What a reference is built for.
struct ReferenceContext {
  double horizon = 0.0;            // the run's horizon T: the reference is queried on [0, T]
  std::vector<double> lengths;     // the vehicle's L_1 … L_N (N = size)
  std::filesystem::path base;      // the folder a relative file parameter is read from (the config's)
};

/// Bad input found while building a reference: `key` is the parameter ("points") with an optional
/// row ("points.3": the fourth row), `where` a location the config cannot know ("path.csv:12"),
/// possibly empty.
struct BOOST_SYMBOL_VISIBLE ReferenceInputError : std::invalid_argument {
  ReferenceInputError(std::string key, std::string message, std::string where = "")
      : std::invalid_argument(message), key(std::move(key)), where(std::move(where)) {}
  std::string key, where;
};

class BOOST_SYMBOL_VISIBLE ReferenceFactory {
 public:
  virtual ~ReferenceFactory() = default;
  /// Throws ReferenceInputError on bad input.
  virtual std::unique_ptr<Reference> make(const ReferenceContext& context) const = 0;
};

template <>
struct PluginKindTraits<ReferenceFactory> {
  static constexpr const char* kKind = "reference";
  /// Bump the number when ReferenceFactory, Reference or what they pass change.
  static constexpr const char* kInterface = "ntrailer.reference/1";
  static InterfaceLayout layout() {
    return {sizeof(ReferenceContext), sizeof(ReferenceSample<double>), sizeof(ReferenceJets),
            sizeof(ReferenceCursor), sizeof(Jet), static_cast<std::uint32_t>(Jet::kMaxOrder)};
  }
  static void check(const ReferenceFactory&, const std::string&) {}
};

}  // namespace ntrailer

#define NTRAILER_REFERENCE(Class) NTRAILER_PLUGIN(::ntrailer::ReferenceFactory, Class)
