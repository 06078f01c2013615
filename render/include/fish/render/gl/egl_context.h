#pragma once
/// \file
/// A headless OpenGL 3.3 core context: Mesa's EGL surfaceless platform (docs/architecture.md
/// section 9), no display, no GPU needed (llvmpipe). Draw into an OffscreenTarget.

#include <memory>
#include <string>

#include "fish/sim/result.h"

namespace fish::render::gl {

/// Owns an EGL display and context, current on the creating thread while alive.
class EglContext {
 public:
  /// Creates the context and makes it current; the error says which EGL call failed.
  static sim::Result<std::shared_ptr<EglContext>> Create();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile)".
  std::string Describe() const;

 private:
  EglContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace fish::render::gl
