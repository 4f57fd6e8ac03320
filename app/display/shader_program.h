#pragma once
// A linked GLSL program. Throws DisplayError with the driver's log when a
// stage does not compile or the program does not link.
#include <string>

#include "app/display/gl_api.h"

namespace tracelab::display {

class ShaderProgram {
 public:
  ShaderProgram(const char* vertex_source, const char* fragment_source, const std::string& name);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return program_; }
  // -1 when the program has no such (active) uniform.
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

 private:
  GLuint program_ = 0;
};

}  // namespace tracelab::display
