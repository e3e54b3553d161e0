#include "cli/common.hpp"

#include <iostream>

namespace feedsim::cli {

int reportError(const std::string& message) {
  std::cerr << "feedsim: error: " << message << "\n";
  return kExitFailure;
}

bool parseOrExit(const CommandSpec& spec, int argc, const char* const* argv, int first,
                 ParsedArgs& out, int& exit_code) {
  auto parsed = parseArgs(spec, argc, argv, first);
  if (!parsed) {
    std::cerr << parsed.error().message << "\n";
    exit_code = kExitUsage;
    return false;
  }
  if (parsed->help) {
    std::cout << helpText(spec);
    exit_code = kExitOk;
    return false;
  }
  out = std::move(parsed.value());
  return true;
}

OptionSpec packagePathOption() {
  return {"package-path", "DIR", "folder holding ROS packages for package:// URIs (also ROS_PACKAGE_PATH)", true};
}

Result<RobotModel> loadModel(const std::string& path, const ParsedArgs& args) {
  UrdfOptions opt;
  opt.packages.dirs = args.all("package-path");
  return loadUrdfFile(path, opt);
}

Result<std::unique_ptr<LoadedScene>> loadScene(const std::string& path, const PhysicsDef& physics, bool allow_io) {
  SceneLoadOptions o;
  o.allow_io = allow_io;
  auto def = loadSceneFile(path.empty() ? defaultScenePath() : path, {}, o);
  if (!def) return def.error();
  auto scene = compileScene(def.value());
  if (!scene) return scene.error();
  auto out = std::make_unique<LoadedScene>();
  out->scene = std::move(scene.value());
  out->world = std::make_unique<PhysicsWorld>(physics);
  auto bodies = populateWorld(out->scene, *out->world);
  if (!bodies) return bodies.error();
  out->bodies = bodies.value();
  return out;
}

}  // namespace feedsim::cli
