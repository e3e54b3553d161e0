// feedsim fields [--markdown]: the scene's fields as sceneFields() declares them (docs/conventions.md
// §9.2 is `feedsim fields --markdown`; `make docs` writes it there, SceneFields.* checks it).
#include <iostream>

#include "cli/common.hpp"
#include "commands/commands.hpp"
#include "feedsim/scene_fields.hpp"

namespace feedsim::cli {
namespace {

const CommandSpec kSpec{"fields", "[--markdown]",
                        "Prints every scene field: its name, type, default, range or allowed values and unit,\n"
                        "one a line (the names --set and set_scene take).",
                        {{"markdown", "", "print the Markdown table of docs/conventions.md §9.2, with each field's meaning"}},
                        0, 0};

}  // namespace

int cmdFields(int argc, const char* const* argv, int first) {
  ParsedArgs args;
  int code = kExitOk;
  if (!parseOrExit(kSpec, argc, argv, first, args, code)) return code;
  if (args.has("markdown")) {
    std::cout << sceneFieldsMarkdown();
    return kExitOk;
  }
  for (const SceneField& f : sceneFields()) {
    std::string rule = f.checked_by ? std::string("checked by ") + f.checked_by : sceneFieldRule(f);
    std::cout << f.name << "  " << sceneFieldType(f) << "  default " << sceneFieldDefault(f) << (rule.empty() ? "" : "  " + rule)
              << (*f.unit ? std::string("  ") + f.unit : "") << "\n";
  }
  return kExitOk;
}

}  // namespace feedsim::cli
