// The heads-up display (Dear ImGui, drawn by its GLFW/OpenGL 3 backends): the sequencer's state
// and step, the buttons down, the recorded mouth, plate centre and radius, bites and food, the
// tip's speed, the last events and safety stops, frame rate and real-time factor; and the key
// help (bindings.hpp). Call between ImGui::NewFrame() and ImGui::Render().
#pragma once

#include <string>

#include "viewer/core/viewer_core.hpp"

namespace feedsim::viewer::gl {

struct HudState {
  double fps = 0.0;          // frames per wall second
  std::string camera;        // name of the last camera chosen ("side", ...)
  bool help = true;          // show the key list
  bool contacts = true;      // contact points and arrows shown
};

void drawHud(const ViewerCore& core, const HudState& state);

}  // namespace feedsim::viewer::gl
