// GLFW window and context.
#include "viewer/gl/window.hpp"

#include "viewer/core/keyboard.hpp"

namespace feedsim::viewer::gl {
namespace {

// The viewer's key codes are GLFW's.
static_assert(keycode::Space == GLFW_KEY_SPACE && keycode::Escape == GLFW_KEY_ESCAPE && keycode::Up == GLFW_KEY_UP &&
              keycode::PageDown == GLFW_KEY_PAGE_DOWN && keycode::End == GLFW_KEY_END && keycode::F1 == GLFW_KEY_F1 &&
              keycode::KP0 == GLFW_KEY_KP_0 && keycode::KPAdd == GLFW_KEY_KP_ADD && keycode::Equal == GLFW_KEY_EQUAL &&
              keycode::Grave == GLFW_KEY_GRAVE_ACCENT && 'A' == GLFW_KEY_A && '0' == GLFW_KEY_0);

std::string g_last_error;
void onError(int, const char* description) { g_last_error = description ? description : "unknown error"; }

}  // namespace

Result<std::unique_ptr<Window>> Window::open(int width, int height, const std::string& title, bool visible) {
  const std::string hint = " (no display? headless pictures run under xvfb-run, docs/viewer.md)";
  glfwSetErrorCallback(onError);
  if (!glfwInit()) return Error{"cannot open a window: GLFW: " + g_last_error + hint};
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  std::unique_ptr<Window> w(new Window());
  w->window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!w->window_) {
    glfwTerminate();
    return Error{"cannot open a window with OpenGL 3.3 core: GLFW: " + g_last_error + hint};
  }
  glfwMakeContextCurrent(w->window_);
  return w;
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void Window::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(window_, &width, &height); }

}  // namespace feedsim::viewer::gl
