// `ntrailer schema`: every key of a run config with type, bounds, default, unit and meaning.
#include <boost/program_options.hpp>
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "ntrailer/error.hpp"
#include "schema.hpp"

namespace po = boost::program_options;

namespace ntrailer {

int cmd_schema(const std::vector<std::string>& args) {
  bool help = false, json = false, markdown = false;
  po::options_description d("options");
  d.add_options()("help,h", po::bool_switch(&help), "show this help")(
      "json", po::bool_switch(&json), "machine-readable: every key path with type, default, bounds, unit, doc")(
      "markdown", po::bool_switch(&markdown), "the key reference of docs/configuration.md");
  std::vector<std::string> extra;
  parse_with_positional(args, d, "extra", extra);
  if (help) {
    std::cout << "usage: ntrailer schema [--json | --markdown]\n\n" << d;
    return 0;
  }
  if (!extra.empty()) throw InputError("ntrailer schema: unexpected argument '" + extra[0] + "' (see --help)");
  if (json && markdown) throw InputError("ntrailer schema: give --json or --markdown, not both");
  std::cout << (json ? schema_json() : markdown ? schema_markdown() : schema_text());
  return 0;
}

}  // namespace ntrailer
