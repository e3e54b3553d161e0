// A GLFW window with an OpenGL 3.3 core context (current on the calling thread). GLFW's error
// messages are caught, so that a missing display reads as one clear error.
#pragma once

#include <memory>
#include <string>

#include "feedsim/error.hpp"
#include "viewer/gl/gl.hpp"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace feedsim::viewer::gl {

class Window {
 public:
  // Opens a width x height px window (hidden when !visible) and makes its context current.
  // Error: "cannot open a window: GLFW: <why> (no display? headless pictures run under xvfb-run)".
  static Result<std::unique_ptr<Window>> open(int width, int height, const std::string& title, bool visible);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  GLFWwindow* handle() const { return window_; }
  // Framebuffer size in pixels.
  void framebufferSize(int& width, int& height) const;

 private:
  Window() = default;
  GLFWwindow* window_ = nullptr;
};

}  // namespace feedsim::viewer::gl
