// The default meal as the viewer's starting session.
#include "viewer/core/default_view.hpp"

#include <filesystem>

#include "feedsim/data_dir.hpp"
#include "feedsim/run.hpp"

namespace fs = std::filesystem;

namespace feedsim::viewer {

Result<LiveOptions> defaultMeal() {
  const std::string path = dataPath("scripts/scenarios/default_meal.lua");
  RunOptions o;
  o.write_profile = false;
  o.after_tick = [](const Session&) { return false; };
  const RunResult r = runScenario(path, o);
  if (r.scene.empty())
    return Error{path + ": the default meal did not start a simulation: " + (r.errors.empty() ? "no error reported" : r.errors.front())};
  LiveOptions live;
  live.scene = fs::path(r.scene).is_absolute() ? r.scene : dataPath(r.scene);  // reports name it inside the data folder
  live.settings = r.settings;
  live.seed = r.seed;
  return live;
}

}  // namespace feedsim::viewer
