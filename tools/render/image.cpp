// CPU image helpers (image.h): viridis ramp, stb_easy_font labels, blits, PNG via stb_image_write.
#include "image.h"

#include <stb_easy_font.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>

namespace hamstrip::render
{

Image::Image(int w, int h, std::array<uint8_t, 3> fill) : width(w), height(h), rgb(3 * size_t(w) * size_t(h))
{
    for (size_t i = 0; i < rgb.size(); i += 3)
        std::copy(fill.begin(), fill.end(), rgb.begin() + std::ptrdiff_t(i));
}

std::array<float, 3> viridis(float t)
{
    // matplotlib's viridis at 0, 0.1, ..., 1 (#440154 ... #fde725).
    static const uint8_t stops[11][3] = {{68, 1, 84},    {72, 36, 117},  {65, 68, 135},  {53, 95, 141},
                                         {42, 120, 142}, {33, 145, 140}, {34, 168, 132}, {68, 191, 112},
                                         {122, 209, 81}, {189, 223, 38}, {253, 231, 37}};
    const float x = std::clamp(t, 0.0f, 1.0f) * 10.0f;
    const int i = std::min(int(x), 9);
    const float f = x - float(i);
    std::array<float, 3> c{};
    for (int k = 0; k < 3; ++k)
        c[size_t(k)] = ((1 - f) * float(stops[i][k]) + f * float(stops[i + 1][k])) / 255.0f;
    return c;
}

namespace
{
// stb_easy_font wants a mutable, NUL-terminated buffer.
std::vector<char> c_text(const std::string& s)
{
    std::vector<char> v(s.begin(), s.end());
    v.push_back('\0');
    return v;
}
} // namespace

int text_width(const std::string& text, int scale)
{
    std::vector<char> t = c_text(text);
    return stb_easy_font_width(t.data()) * scale;
}

int draw_text(Image& img, int x, int y, const std::string& text, std::array<uint8_t, 3> colour, int scale)
{
    std::vector<char> t = c_text(text);
    // 270 bytes of quads per character is stb_easy_font's documented worst case.
    std::vector<char> quads(300 * t.size() + 64);
    const int n = stb_easy_font_print(0, 0, t.data(), nullptr, quads.data(), int(quads.size()));
    for (int q = 0; q < n; ++q)
    {
        // Each quad is 4 vertices of 16 bytes (x, y, z, rgba); its corners 0 and 2 span it.
        const float* v0 = reinterpret_cast<const float*>(&quads[size_t(q) * 64]);
        const float* v2 = reinterpret_cast<const float*>(&quads[size_t(q) * 64 + 32]);
        const int x0 = x + int(std::lround(v0[0] * float(scale))), y0 = y + int(std::lround(v0[1] * float(scale)));
        const int x1 = x + int(std::lround(v2[0] * float(scale))), y1 = y + int(std::lround(v2[1] * float(scale)));
        for (int yy = std::max(0, y0); yy < std::min(img.height, y1); ++yy)
            for (int xx = std::max(0, x0); xx < std::min(img.width, x1); ++xx)
                std::copy(colour.begin(), colour.end(), img.at(xx, yy));
    }
    return stb_easy_font_width(t.data()) * scale;
}

void blit(Image& img, const Image& tile, int x, int y)
{
    for (int ty = 0; ty < tile.height; ++ty)
    {
        const int iy = y + ty;
        if (iy < 0 || iy >= img.height) continue;
        for (int tx = 0; tx < tile.width; ++tx)
        {
            const int ix = x + tx;
            if (ix >= 0 && ix < img.width) std::copy_n(tile.at(tx, ty), 3, img.at(ix, iy));
        }
    }
}

std::string encode_png(const Image& img)
{
    std::string out;
    auto sink = [](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
    };
    if (img.width <= 0 || img.height <= 0) return {};
    if (!stbi_write_png_to_func(sink, &out, img.width, img.height, 3, img.rgb.data(), 3 * img.width)) return {};
    return out;
}

} // namespace hamstrip::render
