#include "session/sequencer_host.hpp"

#include <filesystem>
#include <utility>

#include "feedsim/profile.hpp"
#include "session/arm_bindings.hpp"

namespace fs = std::filesystem;

namespace feedsim {

SequencerHost::SequencerHost(const SceneDef& scene, ArmInterface& arm, Links links)
    : scene_(scene), arm_(arm), links_(std::move(links)) {}

SequencerHost::~SequencerHost() = default;

Result<std::unique_ptr<SequencerHost>> SequencerHost::create(const SceneDef& scene, const SessionOptions& options,
                                                             ArmInterface& arm, Links links) {
  auto host = std::unique_ptr<SequencerHost>(new SequencerHost(scene, arm, std::move(links)));
  host->write_profile_ = options.write_profile;
  if (Status e = host->loadUserProfile(options); !e.ok()) return e.error();
  if (Status e = host->start(options); !e.ok()) return e.error();
  if (host->visited_.empty()) host->setState(host->state_);
  return host;
}

Status SequencerHost::loadUserProfile(const SessionOptions& options) {
  const std::string& file = scene_.user.profile;
  if (file.empty()) return {};
  profile_path_ = fs::path(file).is_absolute() ? file : (fs::path(scene_.dir) / file).lexically_normal().string();
  if (options.initial_profile) {
    user_profile_ = *options.initial_profile;
  } else {
    auto p = loadProfile(profile_path_);
    if (!p) return p.error();
    user_profile_ = p.value();
  }
  initial_profile_ = user_profile_;
  return {};
}

Status SequencerHost::start(const SessionOptions& options) {
  lua::SandboxOptions sandbox;
  sandbox.seed = options.seed;
  sandbox.instruction_budget = options.instruction_budget;
  lua_ = std::make_unique<lua::LuaState>(sandbox);
  if (Status e = lua::bindArm(*lua_, arm_); !e.ok()) return e;
  if (Status e = lua::bindFeeding(*lua_, *this); !e.ok()) return e;
  if (Status e = lua_->runFile(options.entry, 1); !e.ok()) return e;
  lua_State* L = lua_->L();
  if (lua_type(L, -1) != LUA_TTABLE) {
    lua_pop(L, 1);
    return feedsim::fail(options.entry, "must return a table with functions key(name, down) and tick()");
  }
  for (const char* fn : {"key", "tick"}) {
    lua_pushstring(L, fn);
    const bool ok = lua_rawget(L, -2) == LUA_TFUNCTION;
    lua_pop(L, 1);
    if (!ok) {
      lua_pop(L, 1);
      return feedsim::fail(options.entry, std::string("the returned table has no function '") + fn + "'");
    }
  }
  mode_ref_ = luaL_ref(L, LUA_REGISTRYINDEX);
  if (mode_ref_ == LUA_REFNIL || mode_ref_ == LUA_NOREF) return feedsim::fail(options.entry, "cannot keep the returned table");
  return {};
}

template <typename Push>
void SequencerHost::call(const char* fn, int nargs, Push push, bool optional) {
  if (dead_) return;
  lua_State* L = lua_->L();
  lua_rawgeti(L, LUA_REGISTRYINDEX, mode_ref_);
  lua_pushstring(L, fn);
  const bool present = lua_rawget(L, -2) == LUA_TFUNCTION;
  lua_remove(L, -2);
  if (optional && !present) {
    lua_pop(L, 1);
    return;
  }
  push(L);
  if (Status s = lua_->call(nargs, 0); !s.ok()) fail(s.error().message);
}

void SequencerHost::key(Key key, bool down) {
  call("key", 2, [&](lua_State* L) {
    lua_pushstring(L, keyName(key));
    lua_pushboolean(L, down);
  });
}

void SequencerHost::tick() {
  call("tick", 0, [](lua_State*) {});
}

void SequencerHost::safetyStop(const std::string& detail) {
  call("safety_stop", 1, [&](lua_State* L) { lua_pushstring(L, detail.c_str()); }, true);
}

void SequencerHost::fail(const std::string& message) {
  errors_.push_back(message);
  emit("error", message.substr(0, message.find('\n')));
  arm_.pause();
  arm_.jog({}, TwistFrame::World);
  dead_ = true;
}

void SequencerHost::emit(const std::string& kind, const std::string& detail) {
  events_.push_back({links_.clock(), kind, detail});
  if (links_.on_event) links_.on_event(events_.back());
}

void SequencerHost::setState(const std::string& s) {
  state_ = s;
  for (const auto& v : visited_)
    if (v == s) return;
  visited_.push_back(s);
}

Status SequencerHost::setRecord(const SessionRecord& r, const UserProfile& p) {
  recorded_ = r;
  if (profile_path_.empty() || p == user_profile_) return {};
  user_profile_ = p;
  if (!write_profile_) return {};
  return saveProfile(profile_path_, p);
}

}  // namespace feedsim
