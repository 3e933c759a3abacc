// FrameStats: what one frame cost, counted where the GL draw calls are issued (every glDraw*
// in the renderer goes through the wrappers below), so tests can check that instancing holds.
#pragma once

#include <epoxy/gl.h>

namespace lahaut::render {

struct FrameStats {
  int draw_calls = 0;         // all glDraw* calls of the frame, shadow pass included
  int shadow_draw_calls = 0;  // of which in the shadow pass
  int balloons_drawn = 0;     // balloon instances (finite ones)
  int balloons_detailed = 0;  // of which drawn with the detailed mesh
  int balloons_impostor = 0;  // of which drawn as impostors (the rest: the low mesh)
  int balloons_skipped = 0;   // non-finite instances left out
  int balloons_culled = 0;    // of the drawn ones, hidden by others or off screen: not in the colour pass
  int shadow_balloons_culled = 0;  // hidden from the sun by others: not in the shadow pass
  int string_segments = 0;    // drawn
  int string_segments_culled = 0;  // hidden inside the canopy (render/occlusion_culler.hpp)
  int strings_thinned = 0;    // far strings left out (render/string_lod.hpp)
  int curtain_triangles = 0;
  int birds_drawn = 0;        // bird instances (one instanced draw, another in the shadow pass)
  int billboards_drawn = 0;   // smoke and flame quads (one instanced draw)
  long triangles = 0;         // submitted triangles, instances included, all passes
  double cpu_ms = 0.0;        // CPU time of draw() (GL may still be working)
};

namespace gl {

inline void draw_elements(FrameStats& s, GLenum mode, GLsizei count, GLuint first_index) {
  glDrawElements(mode, count, GL_UNSIGNED_INT, reinterpret_cast<const void*>(static_cast<size_t>(first_index) * 4));
  ++s.draw_calls;
  if (mode == GL_TRIANGLES) s.triangles += count / 3;
}

inline void draw_elements_instanced(FrameStats& s, GLenum mode, GLsizei count, GLuint first_index, GLsizei instances) {
  glDrawElementsInstanced(mode, count, GL_UNSIGNED_INT,
                          reinterpret_cast<const void*>(static_cast<size_t>(first_index) * 4), instances);
  ++s.draw_calls;
  if (mode == GL_TRIANGLES) s.triangles += static_cast<long>(count / 3) * instances;
}

inline void draw_arrays(FrameStats& s, GLenum mode, GLint first, GLsizei count) {
  glDrawArrays(mode, first, count);
  ++s.draw_calls;
  if (mode == GL_TRIANGLES) s.triangles += count / 3;
}

inline void draw_arrays_instanced(FrameStats& s, GLenum mode, GLint first, GLsizei count, GLsizei instances) {
  glDrawArraysInstanced(mode, first, count, instances);
  ++s.draw_calls;
  if (mode == GL_TRIANGLES) s.triangles += static_cast<long>(count / 3) * instances;
  if (mode == GL_TRIANGLE_STRIP) s.triangles += static_cast<long>(count - 2) * instances;
}

}  // namespace gl

}  // namespace lahaut::render
