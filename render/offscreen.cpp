#include "render/offscreen.hpp"

#include <GL/osmesa.h>

#include <stdexcept>

#if defined(__SANITIZE_ADDRESS__)
#define TANDEM_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TANDEM_ASAN 1
#endif
#endif

#ifdef TANDEM_ASAN
// Mesa keeps a few hundred bytes per context that it never frees (OSMesaMakeCurrent's
// framebuffer wrappers, llvmpipe's state); LeakSanitizer would fail every program that
// draws. Only Mesa's own allocations are exempt: a leak of ours still fails.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\nleak:libLLVM\nleak:libglapi.so\n";
}
#endif

namespace tandem::render {

struct Offscreen::Impl {
  OSMesaContext context = nullptr;
};

Offscreen::Offscreen(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw std::runtime_error("a frame of " + std::to_string(width) + "x" + std::to_string(height) +
                             " pixels: width and height must be 1 to 8192");
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (impl_->context == nullptr) throw std::runtime_error("OSMesa could not create a GL context");
  buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  make_current();
}

Offscreen::~Offscreen() {
  if (impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

void Offscreen::make_current() {
  if (!OSMesaMakeCurrent(impl_->context, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa could not make its GL context current");
}

Image Offscreen::read_image() {
  glFinish();
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgb.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src =
        &buffer_[static_cast<std::size_t>(height_ - 1 - y) * static_cast<std::size_t>(width_) * 4];
    std::uint8_t* dst =
        &img.rgb[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) * 3];
    for (int x = 0; x < width_; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return img;
}

std::string Offscreen::describe() const {
  const auto text = [](GLenum what) {
    const auto* s = reinterpret_cast<const char*>(glGetString(what));
    return std::string(s ? s : "?");
  };
  return "OpenGL " + text(GL_VERSION) + ", " + text(GL_RENDERER);
}

}  // namespace tandem::render
