// The scene's fields, each declared once (sceneFields()): its name, type, default (SceneDef's),
// range or allowed values, unit, the one-line doc, and whether the sequencer sees it through
// host.config(). The scene reader, its messages, --set / set_scene, the sequencer's config and
// the table in docs/conventions.md §9.2 (`feedsim fields`, checked by SceneFields.*) come from it.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "feedsim/error.hpp"
#include "feedsim/scene.hpp"

namespace feedsim {

using StringMap = std::vector<std::pair<std::string, std::string>>;

// Where a field lives in a SceneDef; the pointer's type is the field's type.
using SceneFieldRef = std::variant<double*, int*, bool*, std::string*, Eigen::Vector3d*, PoseDef*, std::vector<double>*,
                                   std::vector<std::string>*, StringMap*>;

struct SceneField {
  const char* name = "";                     // dotted path in the scene table: "user.edge_height" ("seed" at the top)
  SceneFieldRef (*at)(SceneDef&) = nullptr;  // the field in a SceneDef
  double lo = -std::numeric_limits<double>::infinity();  // numbers (each component of a vector): the range;
  double hi = std::numeric_limits<double>::infinity();   // +-infinity = none
  bool lo_open = false, hi_open = false;     // the range excludes that bound
  const char* choices = nullptr;             // strings: the allowed values, "hold|toggle"; nullptr = any string
  const char* unit = "";                     // "m", "m/s", "N"; "" = none
  const char* checked_by = nullptr;          // the lower module whose validate() states the range ("plate.hpp"), or nullptr
  bool host = false;                         // the sequencer sees it in host.config() under its last name part
  const char* doc = "";                      // one line, Markdown
};

// Every field, in the order the reader reads and the docs list them.
const std::vector<SceneField>& sceneFields();
// The field named `name` ("user.mode"), or nullptr.
const SceneField* findSceneField(std::string_view name);
// The field's type as the docs write it: "number", "integer", "boolean", "string", "{x, y, z}", "pose", ...
std::string sceneFieldType(const SceneField& f);
// The default (SceneDef{}'s value) as Lua text: 0.025, "hold", {0, 0, 0}, identity, {}.
std::string sceneFieldDefault(const SceneField& f);
// The range or allowed values as the docs and messages write them: "in [0, 0.1]", "> 0",
// "\"hold\" or \"toggle\""; "" = any value of the type.
std::string sceneFieldRule(const SceneField& f);
// Checks one field's value in `def` against its range or choices; the message names the field:
// "user.edge_height must be in [0, 0.1] (m; got 0.2)". Fields with checked_by are left to that module.
Status checkSceneField(const SceneField& f, SceneDef& def);
// The Markdown table of every field, as docs/conventions.md §9.2 holds it.
std::string sceneFieldsMarkdown();

}  // namespace feedsim
