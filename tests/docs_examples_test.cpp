// The examples of docs/lua-api.md run: every ```lua block after an `<!-- example: KIND -->` line
// is extracted and run as what KIND names -- a scene file (loaded and checked), an arm snippet
// (in a sandbox with the arm bindings on the default scene; it must not raise) or a scenario
// (`feedsim run`, exit code 0). A document whose examples drift from the code fails here.
#include <gtest/gtest.h>

#include <sstream>

#include "feedsim/arm_interface.hpp"
#include "feedsim/scene_model.hpp"
#include "session/arm_bindings.hpp"
#include "lua/lua_state.hpp"
#include "test_util.hpp"

namespace feedsim {
namespace {

struct Example {
  std::string kind, code;
  int line = 0;  // of the ```lua line in the document
};

std::vector<Example> examples(const std::string& path) {
  std::vector<Example> out;
  std::istringstream in(test::readFile(path));
  std::string line, kind;
  bool inside = false;
  for (int n = 1; std::getline(in, line); ++n) {
    if (inside) {
      if (line == "```") {
        inside = false;
        kind.clear();
      } else {
        out.back().code += line + "\n";
      }
    } else if (line.rfind("<!-- example: ", 0) == 0) {
      kind = line.substr(14, line.find(" -->") - 14);
    } else if (line == "```lua" && !kind.empty()) {
      inside = true;
      out.push_back({kind, "", n});
    }
  }
  return out;
}

TEST(DocsExamples, LuaApiExamplesRun) {
  const auto all = examples("docs/lua-api.md");
  ASSERT_GE(all.size(), 5u) << "examples found in docs/lua-api.md";
  const std::string dir = test::tempDir();
  for (const Example& e : all) {
    const std::string where = "docs/lua-api.md:" + std::to_string(e.line) + " (" + e.kind + ")";
    const std::string file = test::writeFile(dir + "/example" + std::to_string(e.line) + ".lua", e.code);
    if (e.kind == "scene") {
      auto s = loadSceneFile(file);
      EXPECT_TRUE(s) << where << ": " << s.error().message;
    } else if (e.kind == "arm") {
      SceneModel scene = compileScene(loadSceneFile(defaultScenePath()).value()).value();
      PhysicsWorld world;
      SceneBodies bodies = populateWorld(scene, world).value();
      ArmController controller(world, bodies.robot, scene.arm, scene.def.arm.mount.transform());
      SimArm arm(controller);
      lua::LuaState lua;
      ASSERT_TRUE(test::ok(lua::bindArm(lua, arm)));
      Status s = lua.runFile(file, 0);
      EXPECT_TRUE(test::ok(s)) << where;
    } else if (e.kind == "scenario") {
      const auto r = test::run("feedsim", "run " + file + " --quiet");
      EXPECT_EQ(r.exit_code, 0) << where << ":\n" << r.err;
    } else {
      ADD_FAILURE() << where << ": unknown example kind '" << e.kind << "'";
    }
  }
}

}  // namespace
}  // namespace feedsim
