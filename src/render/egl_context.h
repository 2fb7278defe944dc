#pragma once
// A headless OpenGL context for MuJoCo's renderer: EGL on Mesa's surfaceless platform (llvmpipe on the CPU, or
// a GPU driver where one is installed), no window system and no display. The one place that includes EGL.
#include <string>

namespace tandem {

/// An OpenGL (compatibility profile) context, current on the creating thread while it lives.
class EglContext {
 public:
  /// Creates the context and makes it current; a UserError says why when EGL cannot initialise (no EGL library,
  /// no Mesa surfaceless platform, no OpenGL-capable config).
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  /// "EGL 1.5, Mesa Project: llvmpipe (LLVM 15.0.6, 256 bits)": the EGL version, vendor and GL renderer.
  const std::string& description() const { return description_; }

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string description_;
};

}  // namespace tandem
