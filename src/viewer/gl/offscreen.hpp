// An off-screen framebuffer of an exact size for pictures: 4x multisampled colour and depth,
// resolved into a plain one to read its pixels.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "feedsim/error.hpp"
#include "viewer/gl/gl.hpp"

namespace feedsim::viewer::gl {

class Offscreen {
 public:
  // Needs a current GL 3.3 context; error if the driver refuses the framebuffer.
  static Result<std::unique_ptr<Offscreen>> create(int width, int height);
  ~Offscreen();
  Offscreen(const Offscreen&) = delete;
  Offscreen& operator=(const Offscreen&) = delete;
  // Makes it the target of drawing.
  void bind() const;
  // Resolves and reads the picture: RGB bytes, the top row first.
  std::vector<std::uint8_t> read() const;
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  Offscreen() = default;
  int w_ = 0, h_ = 0;
  GLuint ms_fbo_ = 0, ms_colour_ = 0, ms_depth_ = 0, fbo_ = 0, colour_ = 0;
};

}  // namespace feedsim::viewer::gl
