// Command-line options for feedsim subcommands: declared per command, parsed strictly (unknown
// options are errors), with generated --help text.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "feedsim/error.hpp"

namespace feedsim::cli {

struct OptionSpec {
  std::string name;          // long name without dashes, e.g. "package-path"
  std::string value;         // value placeholder ("DIR"); empty for a flag
  std::string help;          // one line
  bool repeatable = false;   // may be given several times
};

struct CommandSpec {
  std::string name;                  // "check"
  std::string usage;                 // "MODEL.urdf [options]"
  std::string summary;               // one line
  std::vector<OptionSpec> options;
  int min_positional = 0, max_positional = 0;
};

struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> values;  // option -> values ("" for flags)
  bool help = false;                                        // --help or -h was given
  bool has(const std::string& name) const { return values.count(name) > 0; }
  // Last value of the option, or `fallback`.
  std::string get(const std::string& name, const std::string& fallback = "") const;
  const std::vector<std::string>& all(const std::string& name) const;
};

// Parses argv[first..argc) against spec: "--opt VALUE", "--opt=VALUE", flags, positionals.
// Errors read "feedsim check: unknown option '--x' (see 'feedsim check --help')".
Result<ParsedArgs> parseArgs(const CommandSpec& spec, int argc, const char* const* argv, int first);

// "usage: feedsim check MODEL.urdf [options]\n\nsummary\n\noptions:\n  --json  ...".
std::string helpText(const CommandSpec& spec);

// Parses "a,b,c" into doubles; error names the option and the bad item.
Result<std::vector<double>> parseNumberList(const std::string& option, const std::string& text);
// Parses one whole number in lo..hi; error "--OPTION: expected a whole number LO..HI".
Result<int> parseWholeNumber(const std::string& option, const std::string& text, int lo, int hi);

}  // namespace feedsim::cli
