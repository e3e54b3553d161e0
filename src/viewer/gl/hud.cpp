// The HUD's windows.
#include "viewer/gl/hud.hpp"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "viewer/core/keyboard.hpp"

namespace feedsim::viewer::gl {
namespace {

void vec(const char* label, const std::optional<Eigen::Vector3d>& v) {
  if (v)
    ImGui::Text("%-12s %.3f %.3f %.3f m", label, v->x(), v->y(), v->z());
  else
    ImGui::TextDisabled("%-12s not recorded", label);
}

// The running step: the last "start" or "resume" event not followed by its end.
std::string runningStep(const std::vector<SessionEvent>& events) {
  for (auto it = events.rbegin(); it != events.rend(); ++it) {
    if (it->kind == "start" || it->kind == "resume") return it->detail;
    if (it->kind == "end" || it->kind == "stopped" || it->kind == "interrupted" || it->kind == "pause") return "";
  }
  return "";
}

}  // namespace

void drawHud(const ViewerCore& core, const HudState& state) {
  const Session& s = core.session();
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(8, vp->Size.y - 8), ImGuiCond_Always, ImVec2(0, 1));  // bottom left: the floor
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("feedsim", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::SetWindowFontScale(0.9f);
  if (core.pacing().ticks_per_frame > 0)
    ImGui::Text("t %.2f s   %d ticks a frame", s.time(), core.pacing().ticks_per_frame);
  else
    ImGui::Text("t %.2f s  %s x%.3g  real time x%.2f  %.0f fps", s.time(), core.paused() ? "PAUSED" : "running", core.speed(),
                core.realTimeFactor(), state.fps);
  const std::string step = runningStep(s.events());
  ImGui::Text("state %s  step %s  motion %s", s.state().c_str(), step.empty() ? "-" : step.c_str(), s.arm().state().c_str());
  std::string down;
  for (Key k : kAllKeys)
    if (s.isDown(k)) down += std::string(down.empty() ? "" : " ") + keyName(k);
  ImGui::Text("buttons %s  mode %s", down.empty() ? "-" : down.c_str(), s.scene().def.user.mode.c_str());
  ImGui::Text("tip %.1f mm/s  tool %s", 1000.0 * s.tipSpeed(), s.arm().tool().c_str());
  if (core.playbackLeft() > 0) ImGui::Text("key log: %zu key events to play", core.playbackLeft());
  ImGui::Separator();
  const SessionRecord& r = s.record();
  vec("mouth", r.mouth);
  vec("plate centre", r.plate_centre);
  if (r.plate_radius)
    ImGui::Text("%-12s %.1f mm, %d points", "plate radius", 1000.0 * *r.plate_radius, r.edge_points);
  else
    ImGui::TextDisabled("%-12s not fitted, %d points", "plate radius", r.edge_points);
  const MealStats& m = s.meal();
  const StepCounts n = countSteps(s.events());
  ImGui::Text("steps %d  cycles %d  bites %zu (%d successful)", n.steps, n.cycles, m.bites.size(), m.successfulBites());
  if (s.food()) {
    const FoodCounts& f = m.food;
    ImGui::Text("food %d: plate %d spoon %d eaten %d", f.initial, f.on_plate, f.on_spoon, f.delivered);
    ImGui::Text("         spilled %d on face %d", f.spilled, f.on_face);
  }
  ImGui::Separator();
  const auto& events = s.events();
  for (std::size_t i = events.size() > 4 ? events.size() - 4 : 0; i < events.size(); ++i)
    ImGui::Text("%7.2f s %-9s %.32s", events[i].t, events[i].kind.c_str(), events[i].detail.c_str());
  for (const SafetyStop& st : s.safetyStops())
    ImGui::TextColored(ImVec4(0.85f, 0.05f, 0.05f, 1), "SAFETY STOP %.2f s: %s\n  %s / %s, %.1f N", st.t, st.rule.c_str(),
                       st.a.c_str(), st.b.c_str(), st.force_n);
  for (const std::string& e : s.errors())
    ImGui::TextColored(ImVec4(0.85f, 0.05f, 0.05f, 1), "%.60s", e.substr(0, e.find('\n')).c_str());
  ImGui::End();

  if (!state.help) return;
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x - 8, 8), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("keys", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::SetWindowFontScale(0.9f);
  for (const Binding& b : core.bindings().all())
    ImGui::Text("%-9s %s", keyCodeName(b.code).c_str(), b.help.c_str());
  ImGui::TextDisabled("mouse: left drag orbits, right or middle drag pans, wheel zooms");
  ImGui::TextDisabled("camera %s, contacts %s", state.camera.c_str(), state.contacts ? "shown" : "hidden");
  ImGui::End();
}

}  // namespace feedsim::viewer::gl
