// Drawing strips with a real OpenGL: Mesa's headless OSMesa (llvmpipe), no window, no display.
//
// Everything is drawn with the fixed-function pipeline from client-side vertex arrays, one
// glDrawArrays call per image, so that GL itself assembles the triangles: the strip is drawn
// as GL_TRIANGLE_STRIP (triangle i = vertices i, i+1, i+2, odd ones reversed, degenerate ones
// rasterising nothing), the list as GL_TRIANGLES. To give each triangle its own colour, the
// index sequence is expanded into one vertex per index and drawn with flat shading: GL takes a
// triangle's colour from its provoking vertex, the last one (vertex i+2 of strip triangle i).
#pragma once

#include "image.h"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hamstrip::render
{

enum class Primitive : uint8_t
{
    triangle_strip, // GL_TRIANGLE_STRIP
    triangles,      // GL_TRIANGLES
};

// A fixed perspective camera: looking at the centre of a box from one fixed direction
// (azimuth about -60 degrees, elevation about 30, z up), far enough that the box's bounding
// sphere (or the given radius) fills the view. The same box gives the same view, so levels of one surface line up.
struct View
{
    std::array<float, 3> eye{}, center{}, up{0, 0, 1};
    float fov_y_deg = 30, near_plane = 0.1f, far_plane = 100;
};
// `radius` bounds the distance of every drawn point from the box's centre (0: half the box's
// diagonal, the sphere around the box).
View frame_box(const std::array<float, 3>& lo, const std::array<float, 3>& hi, float aspect, float radius = 0);
// The largest distance of 3V positions from `center`.
float max_distance(std::span<const float> positions, const std::array<float, 3>& center);
// Bounding box of 3V float positions (lo, hi); both zero when empty.
void bounds(std::span<const float> positions, std::array<float, 3>& lo, std::array<float, 3>& hi);

struct DrawOptions
{
    int width = 512, height = 512;
    // Outline every triangle in dark grey (on coarse levels it shows the strip's diagonals).
    bool edges = false;
    bool cull_back_faces = false; // pictures draw both sides: a Klein bottle has no outside
    std::array<uint8_t, 3> background{255, 255, 255};
};

// Draws the triangles that GL assembles from `indices`, each coloured by its position along the
// sequence (viridis, the first triangle dark purple, the last yellow) and shaded by a fixed light
// (Lambert on the face normal, both sides lit). Returns "" or the reason GL could not draw.
std::string draw_shaded(std::span<const float> positions, std::span<const uint32_t> indices, Primitive primitive,
                        const View& view, const DrawOptions& options, Image& out);

// An id image: each pixel holds 1 + the id of the triangle visible there, 0 where none is.
struct IdImage
{
    int width = 0, height = 0;
    std::vector<uint32_t> ids;
};

// Draws the triangles GL assembles from `indices` with the depth test on (and back faces
// culled when `cull_back_faces`), triangle number t (counting only non-degenerate triangles,
// in drawing order) in the colour that encodes triangle_ids[t] + 1 as 24-bit RGB; dithering,
// blending, lighting and multisampling are off so the colour reaches the framebuffer exactly.
// triangle_ids must have one entry per non-degenerate triangle; ids must be < 2^24 - 1.
std::string draw_ids(std::span<const float> positions, std::span<const uint32_t> indices, Primitive primitive,
                     std::span<const uint32_t> triangle_ids, const View& view, int width, int height,
                     bool cull_back_faces, IdImage& out);

// The GL renderer string of the context these functions use, e.g. "llvmpipe (LLVM 15.0.6, 256
// bits)"; empty if no context can be created.
std::string gl_renderer();

} // namespace hamstrip::render
