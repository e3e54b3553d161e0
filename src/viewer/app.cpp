// The window loop.
#include "viewer/app.hpp"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "viewer/gl/hud.hpp"
#include "viewer/gl/offscreen.hpp"
#include "viewer/gl/png_writer.hpp"
#include "viewer/gl/scene_renderer.hpp"
#include "viewer/gl/window.hpp"

namespace feedsim::viewer {
namespace {

// What the GLFW callbacks reach (the window's user pointer).
struct Input {
  ViewerCore* core = nullptr;
  Camera camera;
  double x = 0, y = 0;  // last cursor position (px)
  int height = 1;       // window height (px)
};

Input& input(GLFWwindow* w) { return *static_cast<Input*>(glfwGetWindowUserPointer(w)); }

void onKey(GLFWwindow* w, int key, int, int action, int) {
  if (action == GLFW_REPEAT || key == GLFW_KEY_UNKNOWN) return;
  input(w).core->keyboard(key, action == GLFW_PRESS);
}

void onFocus(GLFWwindow* w, int focused) {
  if (!focused) input(w).core->releaseAll();  // no button stays held while the user is elsewhere
}

void onCursor(GLFWwindow* w, double x, double y) {
  Input& in = input(w);
  const double dx = x - in.x, dy = y - in.y;
  in.x = x;
  in.y = y;
  if (ImGui::GetIO().WantCaptureMouse) return;
  const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && !shift)
    in.camera.orbit(dx, dy);
  else if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
           glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS ||
           (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && shift))
    in.camera.pan(dx, dy, in.height);
}

void onScroll(GLFWwindow* w, double, double dy) {
  if (!ImGui::GetIO().WantCaptureMouse) input(w).camera.zoom(dy);
}

}  // namespace

Status runApp(ViewerCore& core, const AppOptions& o) {
  const SceneDef& def = core.session().scene().def;
  const std::string start_camera = o.camera.empty() ? def.viewer.camera : o.camera;
  auto camera = namedCamera(start_camera, def);
  if (!camera) return Error{"unknown camera '" + start_camera + "' (cameras: side, top, user)"};
  const bool offscreen = o.frames > 0 && !o.screenshot.empty();
  auto window = gl::Window::open(o.width, o.height, "feedsim view - " + def.name, !offscreen);
  if (!window) return window.error();
  GLFWwindow* w = window.value()->handle();

  Input in;
  in.core = &core;
  in.camera = *camera;
  glfwSetWindowUserPointer(w, &in);
  glfwSetKeyCallback(w, onKey);
  glfwSetWindowFocusCallback(w, onFocus);
  glfwSetCursorPosCallback(w, onCursor);
  glfwSetScrollCallback(w, onScroll);
  glfwSwapInterval(o.frames > 0 ? 0 : 1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's folder
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(w, true);  // chains to the callbacks above
  ImGui_ImplOpenGL3_Init("#version 330 core");
  struct ImGuiDown {
    ~ImGuiDown() {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
    }
  } imgui_down;

  Status status;
  {
    auto renderer = gl::SceneRenderer::create(core.session().scene());
    if (!renderer) return renderer.error();
    std::unique_ptr<gl::Offscreen> target;
    if (offscreen) {
      auto t = gl::Offscreen::create(o.width, o.height);
      if (!t) return t.error();
      target = std::move(t.value());
    }
    gl::HudState hud;
    hud.camera = start_camera;
    hud.help = o.frames == 0;  // pictures show the state, not the key list
    double last = glfwGetTime(), fps_t0 = last;
    int fps_frames = 0;
    for (int frame = 0;; ++frame) {
      glfwPollEvents();
      if (glfwWindowShouldClose(w) || core.quitRequested()) break;
      const double now = glfwGetTime();
      core.frame(now - last);
      last = now;
      if (++fps_frames, now - fps_t0 >= 0.5) {
        hud.fps = fps_frames / (now - fps_t0);
        fps_t0 = now;
        fps_frames = 0;
      }
      for (ActionKind k : core.takeViewRequests()) {
        if (k == ActionKind::Help) hud.help = !hud.help;
        if (k == ActionKind::Contacts) hud.contacts = !hud.contacts;
        const char* name = k == ActionKind::CameraSide ? "side"
                           : k == ActionKind::CameraTop ? "top"
                           : k == ActionKind::CameraUser ? "user"
                           : k == ActionKind::ResetCamera ? start_camera.c_str()
                                                          : nullptr;
        if (name) {
          in.camera = *namedCamera(name, def);
          hud.camera = name;
        }
      }
      int width = o.width, height = o.height;
      if (target)
        target->bind();
      else
        window.value()->framebufferSize(width, height);
      in.height = height;
      renderer.value()->draw(core.session(), in.camera, width, height, hud.contacts);
      if (o.hud) {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        gl::drawHud(core, hud);
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      }
      const bool last_frame = o.frames > 0 && frame + 1 >= o.frames;
      if (last_frame && target) {
        status = writePng(o.screenshot, o.width, o.height, target->read());
        break;
      }
      if (!target) glfwSwapBuffers(w);
      if (last_frame) break;
    }
  }
  return status;
}

}  // namespace feedsim::viewer
