#include "cli/args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace feedsim::cli {

std::string ParsedArgs::get(const std::string& name, const std::string& fallback) const {
  auto it = values.find(name);
  return it == values.end() || it->second.empty() ? fallback : it->second.back();
}

const std::vector<std::string>& ParsedArgs::all(const std::string& name) const {
  static const std::vector<std::string> none;
  auto it = values.find(name);
  return it == values.end() ? none : it->second;
}

Result<ParsedArgs> parseArgs(const CommandSpec& spec, int argc, const char* const* argv, int first) {
  ParsedArgs out;
  const std::string me = "feedsim " + spec.name + ": ";
  const std::string see = " (see 'feedsim " + spec.name + " --help')";
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      out.help = true;
      continue;
    }
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string name = a.substr(2), value;
      bool inline_value = false;
      if (const size_t eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inline_value = true;
      }
      const OptionSpec* opt = nullptr;
      for (const auto& o : spec.options)
        if (o.name == name) opt = &o;
      if (!opt) return Error{me + "unknown option '--" + name + "'" + see};
      if (opt->value.empty()) {
        if (inline_value) return Error{me + "option '--" + name + "' takes no value" + see};
      } else if (!inline_value) {
        if (i + 1 >= argc) return Error{me + "option '--" + name + "' needs a value " + opt->value + see};
        value = argv[++i];
      }
      if (out.has(name) && !opt->repeatable)
        return Error{me + "option '--" + name + "' given more than once" + see};
      out.values[name].push_back(value);
      continue;
    }
    if (a.size() > 1 && a[0] == '-' && !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))
      return Error{me + "unknown option '" + a + "'" + see};
    out.positional.push_back(a);
  }
  if (out.help) return out;
  const int n = static_cast<int>(out.positional.size());
  if (n < spec.min_positional) return Error{me + "missing argument: expected " + spec.usage + see};
  if (n > spec.max_positional)
    return Error{me + "unexpected argument '" + out.positional[static_cast<size_t>(spec.max_positional)] + "'" + see};
  return out;
}

std::string helpText(const CommandSpec& spec) {
  std::ostringstream s;
  s << "usage: feedsim " << spec.name << " " << spec.usage << "\n\n" << spec.summary << "\n\noptions:\n";
  for (const auto& o : spec.options) {
    std::string left = "  --" + o.name + (o.value.empty() ? "" : " " + o.value);
    if (left.size() < 28) left.append(28 - left.size(), ' ');
    else left += "  ";
    s << left << o.help << (o.repeatable ? " (repeatable)" : "") << "\n";
  }
  s << "  --help                    show this help\n";
  return s.str();
}

Result<std::vector<double>> parseNumberList(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  int k = 0;
  while (std::getline(ss, item, ',')) {
    ++k;
    const char* b = item.c_str();
    char* e = nullptr;
    errno = 0;
    const double v = std::strtod(b, &e);
    while (e && *e == ' ') ++e;
    if (item.empty() || e == b || *e != '\0' || errno == ERANGE || !std::isfinite(v))
      return Error{"--" + option + ": item " + std::to_string(k) + " '" + item + "' is not a number"};
    out.push_back(v);
  }
  if (out.empty()) return Error{"--" + option + ": expected a comma-separated list of numbers"};
  return out;
}

Result<int> parseWholeNumber(const std::string& option, const std::string& text, int lo, int hi) {
  auto v = parseNumberList(option, text);
  if (!v || v->size() != 1 || !(v->front() >= lo && v->front() <= hi && v->front() == std::floor(v->front())))
    return Error{"--" + option + ": expected a whole number " + std::to_string(lo) + ".." + std::to_string(hi) + " (got '" + text + "')"};
  return static_cast<int>(v->front());
}

}  // namespace feedsim::cli
