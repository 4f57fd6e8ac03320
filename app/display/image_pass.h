#pragma once
// Draws the frame texture into its rectangle of the window with the
// programs of shaders/ (exposure and gamma, or the heat map), or two
// textures of one size side by side at a divider (the A/B split).
#include <cstdint>

#include "app/display/display_settings.h"
#include "app/display/frame_texture.h"
#include "app/display/screen_rect.h"
#include "app/display/shader_program.h"

namespace tracelab::display {

class ImagePass {
 public:
  ImagePass();
  ~ImagePass();
  ImagePass(const ImagePass&) = delete;
  ImagePass& operator=(const ImagePass&) = delete;

  // rect is in top-left-origin window pixels; max_cost scales the heat map.
  void draw(const FrameTexture& texture, const ScreenRect& rect, int window_height,
            const DisplaySettings& settings, uint32_t max_cost) const;
  // left's texels left of split_x (pixels from rect's left), right's from
  // there on; both of one size, both shown as uploaded (tone mapped on the CPU).
  void draw_split(const FrameTexture& left, const FrameTexture& right, int split_x,
                  const ScreenRect& rect, int window_height) const;

 private:
  enum class Mode { colour = 0, heat_map = 1, split = 2 };  // shaders/image.frag's u_mode
  void draw_mode(Mode mode, const FrameTexture& texture, GLuint second, int split_x,
                 const ScreenRect& rect, int window_height, uint32_t max_cost) const;

  ShaderProgram program_;
  GLuint empty_vertex_array_ = 0;  // core profile draws need one bound, even without attributes
  GLint u_image_, u_cost_, u_rect_, u_texture_size_, u_mode_, u_cost_log_max_, u_second_,
      u_split_x_;
};

}  // namespace tracelab::display
