// RGB images on the CPU: the colour ramp, text labels, sheets of tiles, and PNG encoding.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hamstrip::render
{

// 8-bit RGB, rows top to bottom.
struct Image
{
    int width = 0, height = 0;
    std::vector<uint8_t> rgb; // 3 * width * height

    Image() = default;
    Image(int w, int h, std::array<uint8_t, 3> fill = {255, 255, 255});
    uint8_t* at(int x, int y) { return &rgb[3 * (size_t(y) * size_t(width) + size_t(x))]; }
    const uint8_t* at(int x, int y) const { return &rgb[3 * (size_t(y) * size_t(width) + size_t(x))]; }
};

// Viridis (perceptually uniform, readable in grey and by colour-blind readers) at t in [0, 1]:
// linear interpolation of its eleven published stops, each 0.1 apart.
std::array<float, 3> viridis(float t);

// Draws `text` with its top-left corner at (x, y), each font pixel `scale` image pixels. The font
// is stb_easy_font's built-in bitmap (printable ASCII); returns the width drawn.
int draw_text(Image& img, int x, int y, const std::string& text, std::array<uint8_t, 3> colour, int scale = 2);
int text_width(const std::string& text, int scale = 2);

// Copies `tile` into `img` with its top-left corner at (x, y), clipped.
void blit(Image& img, const Image& tile, int x, int y);

// PNG bytes of the image (stb_image_write), ready for an atomic write. Empty on failure.
std::string encode_png(const Image& img);

} // namespace hamstrip::render
