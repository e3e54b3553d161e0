// The viewer's window loop: GLFW input into the ViewerCore (keys) and the camera (mouse), the
// scene and the HUD drawn each frame, and, for pictures, a fixed number of frames drawn off
// screen with the last one written as a PNG.
#pragma once

#include <string>

#include "feedsim/error.hpp"
#include "viewer/core/viewer_core.hpp"

namespace feedsim::viewer {

struct AppOptions {
  int width = 1280, height = 800;  // window (or picture) size, px
  int frames = 0;                  // > 0: stop after this many frames
  std::string screenshot;          // PNG of the last frame (with frames > 0; drawn off screen, the window hidden)
  std::string camera;              // starting camera ("side", "top", "user"); empty = the scene's viewer.camera
  bool hud = true;                 // draw the HUD and the key help
};

// Runs until Esc, the window's close button or the last frame. Errors: no window or GL 3.3
// context, a shader, the PNG.
Status runApp(ViewerCore& core, const AppOptions& options);

}  // namespace feedsim::viewer
