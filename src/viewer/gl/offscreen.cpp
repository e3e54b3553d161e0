// Off-screen rendering for --screenshot.
#include "viewer/gl/offscreen.hpp"

#include <algorithm>
#include <memory>
#include <string>

namespace feedsim::viewer::gl {

Result<std::unique_ptr<Offscreen>> Offscreen::create(int width, int height) {
  std::unique_ptr<Offscreen> o(new Offscreen());
  o->w_ = width;
  o->h_ = height;
  glGenFramebuffers(1, &o->ms_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, o->ms_fbo_);
  glGenRenderbuffers(1, &o->ms_colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, o->ms_colour_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, o->ms_colour_);
  glGenRenderbuffers(1, &o->ms_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, o->ms_depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, o->ms_depth_);
  const GLenum ms = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glGenFramebuffers(1, &o->fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, o->fbo_);
  glGenRenderbuffers(1, &o->colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, o->colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, o->colour_);
  const GLenum plain = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (ms != GL_FRAMEBUFFER_COMPLETE || plain != GL_FRAMEBUFFER_COMPLETE)
    return Error{"the OpenGL driver refused a " + std::to_string(width) + " x " + std::to_string(height) + " off-screen framebuffer"};
  return o;
}

Offscreen::~Offscreen() {
  GLuint rbs[] = {ms_colour_, ms_depth_, colour_};
  glDeleteRenderbuffers(3, rbs);
  GLuint fbs[] = {ms_fbo_, fbo_};
  glDeleteFramebuffers(2, fbs);
}

void Offscreen::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo_); }

std::vector<std::uint8_t> Offscreen::read() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
  glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(w_) * h_ * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w_, h_, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::vector<std::uint8_t> rgb(bottom_up.size());
  const std::size_t row = static_cast<std::size_t>(w_) * 3;
  for (int y = 0; y < h_; ++y)
    std::copy_n(&bottom_up[static_cast<std::size_t>(h_ - 1 - y) * row], row, &rgb[static_cast<std::size_t>(y) * row]);
  return rgb;
}

}  // namespace feedsim::viewer::gl
