// Helpers shared by the subcommands: one place for error output and model loading.
#pragma once

#include <string>

#include <memory>

#include "cli/args.hpp"
#include "feedsim/scene_model.hpp"
#include "feedsim/urdf.hpp"

namespace feedsim::cli {

constexpr int kExitOk = 0, kExitFailure = 1, kExitUsage = 2;

// Prints "feedsim: error: MESSAGE" to stderr; returns kExitFailure.
int reportError(const std::string& message);
// Parses args for `spec`; on --help prints help (returns kExitOk via `exit_code`), on error
// prints it (kExitUsage). Returns true when the command should go on.
bool parseOrExit(const CommandSpec& spec, int argc, const char* const* argv, int first,
                 ParsedArgs& out, int& exit_code);
// The --package-path option (repeatable), for commands that load URDFs.
OptionSpec packagePathOption();
// Loads a URDF with the --package-path folders from args.
Result<RobotModel> loadModel(const std::string& path, const ParsedArgs& args);

// A scene loaded and built into a physics world, ready to run.
struct LoadedScene {
  SceneModel scene;
  std::unique_ptr<PhysicsWorld> world;
  SceneBodies bodies;
};
// Loads `path` (default scene when empty), compiles it and populates a world (arm at home).
// Without allow_io the files the scene names stay in its folder or the data folder (SceneLoadOptions).
Result<std::unique_ptr<LoadedScene>> loadScene(const std::string& path, const PhysicsDef& physics = {}, bool allow_io = false);

}  // namespace feedsim::cli
