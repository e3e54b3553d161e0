// Input mapping and tick pacing of the viewer.
#include "viewer/core/viewer_core.hpp"

#include <algorithm>
#include <cmath>

namespace feedsim::viewer {
namespace {
constexpr double kTick = 0.01;  // s: Session::tick()
}

ViewerCore::ViewerCore(std::unique_ptr<LiveSession> live, Bindings bindings, Pacing pacing)
    : live_(std::move(live)), bindings_(std::move(bindings)), pacing_(pacing) {
  pacing_.speed = std::clamp(pacing_.speed, 1.0 / 64, 64.0);
  rtf_sim0_ = session().time();
}

std::optional<Action> ViewerCore::keyboard(int code, bool down) {
  if (down)
    down_.insert(code);
  else
    down_.erase(code);
  const auto action = bindings_.action(code);
  if (!action) return action;
  if (action->kind == ActionKind::Button) {
    session().key(action->key, down);
    return action;
  }
  if (!down) return action;
  switch (action->kind) {
    case ActionKind::Pause: paused_ = !paused_; break;
    case ActionKind::Step:
      paused_ = true;
      ++steps_;
      break;
    case ActionKind::Quit: quit_ = true; break;
    case ActionKind::Faster: pacing_.speed = std::min(64.0, pacing_.speed * 2); break;
    case ActionKind::Slower: pacing_.speed = std::max(1.0 / 64, pacing_.speed / 2); break;
    default: requests_.push_back(action->kind); break;
  }
  return action;
}

void ViewerCore::releaseAll() {
  const std::set<int> down = down_;
  for (int code : down) keyboard(code, false);
}

void ViewerCore::tick() {
  Session& s = session();
  const auto& ev = live_->playback();
  for (; next_ < ev.size() && ev[next_].t <= s.time(); ++next_) s.key(ev[next_].key, ev[next_].down);
  s.tick();
}

int ViewerCore::frame(double wall_dt) {
  int n = 0;
  if (paused_) {
    lag_ = 0.0;
    for (; steps_ > 0; --steps_, ++n) tick();
  } else if (pacing_.ticks_per_frame > 0) {
    for (; n < pacing_.ticks_per_frame; ++n) tick();
  } else {
    lag_ = std::min(lag_ + std::max(0.0, wall_dt) * pacing_.speed, pacing_.max_lag * pacing_.speed);
    // a tick is owed once lag_ reaches it (with a margin for rounding of the sum)
    for (; lag_ >= kTick * (1 - 1e-9); ++n) {
      tick();
      lag_ -= kTick;
    }
  }
  rtf_wall_ += std::max(0.0, wall_dt);
  if (rtf_wall_ >= 1.0) {
    rtf_ = (session().time() - rtf_sim0_) / rtf_wall_;
    rtf_wall_ = 0.0;
    rtf_sim0_ = session().time();
  }
  return n;
}

std::vector<ActionKind> ViewerCore::takeViewRequests() {
  std::vector<ActionKind> r;
  r.swap(requests_);
  return r;
}

}  // namespace feedsim::viewer
