// OSMesa drawing (gl_draw.h): an off-screen GL context per image, expanded vertex arrays, one draw.
#include "gl_draw.h"

#include <GL/osmesa.h>
// osmesa.h brings GL/gl.h.

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

namespace hamstrip::render
{
namespace
{

// OSMesa and the fixed-function state are per thread and process-global in places; one image
// at a time keeps the library safe to call from test threads.
std::mutex& gl_mutex()
{
    static std::mutex m;
    return m;
}

// A compatibility-profile context drawing into our own RGBA buffer (rows bottom to top).
class Canvas
{
public:
    Canvas(int w, int h) : w_(w), h_(h), rgba_(4 * size_t(w) * size_t(h))
    {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                               OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
        ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!ctx_) error_ = "OSMesa could not create a GL context";
        else if (!OSMesaMakeCurrent(ctx_, rgba_.data(), GL_UNSIGNED_BYTE, w, h))
            error_ = "OSMesa could not bind a " + std::to_string(w) + "x" + std::to_string(h) + " buffer";
    }
    ~Canvas()
    {
        if (ctx_) OSMesaDestroyContext(ctx_);
    }
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    const std::string& error() const { return error_; }
    // Pixel (x, y) with y counted from the top.
    const uint8_t* pixel(int x, int y) const { return &rgba_[4 * (size_t(h_ - 1 - y) * size_t(w_) + size_t(x))]; }

private:
    int w_, h_;
    std::vector<uint8_t> rgba_;
    OSMesaContext ctx_ = nullptr;
    std::string error_;
};

using Vec3 = std::array<float, 3>;
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
float dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 normalize(const Vec3& a)
{
    const float l = std::sqrt(dot(a, a));
    return l > 0 ? Vec3{a[0] / l, a[1] / l, a[2] / l} : Vec3{0, 0, 0};
}

// Column-major projection and view matrices for glLoadMatrixf (no GLU needed).
void load_camera(const View& v, float aspect)
{
    const float f = 1.0f / std::tan(v.fov_y_deg * 3.14159265f / 360.0f);
    const float n = v.near_plane, fa = v.far_plane;
    const float proj[16] = {f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (fa + n) / (n - fa), -1, 0, 0, 2 * fa * n / (n - fa), 0};
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(proj);
    const Vec3 fw = normalize(sub(v.center, v.eye));
    const Vec3 s = normalize(cross(fw, v.up));
    const Vec3 u = cross(s, fw);
    const float view[16] = {s[0], u[0], -fw[0], 0, s[1], u[1], -fw[1], 0, s[2], u[2], -fw[2], 0,
                            -dot(s, v.eye), -dot(u, v.eye), dot(fw, v.eye), 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(view);
}

// The triangle GL assembles at position i of the sequence (GL's parity rule for strips).
void gl_triangle(std::span<const uint32_t> idx, Primitive p, size_t i, uint32_t tri[3])
{
    if (p == Primitive::triangles)
    {
        tri[0] = idx[3 * i], tri[1] = idx[3 * i + 1], tri[2] = idx[3 * i + 2];
        return;
    }
    if (i % 2 == 0) tri[0] = idx[i], tri[1] = idx[i + 1];
    else tri[0] = idx[i + 1], tri[1] = idx[i];
    tri[2] = idx[i + 2];
}

size_t gl_triangle_count(std::span<const uint32_t> idx, Primitive p)
{
    if (p == Primitive::triangles) return idx.size() / 3;
    return idx.size() >= 3 ? idx.size() - 2 : 0;
}

// Index of the vertex (in the expanded array) whose colour GL gives triangle i: the last one.
size_t provoking(Primitive p, size_t i) { return p == Primitive::triangles ? 3 * i + 2 : i + 2; }

std::string check_indices(std::span<const float> positions, std::span<const uint32_t> idx, Primitive p)
{
    const size_t V = positions.size() / 3;
    for (uint32_t i : idx)
        if (i >= V) return "index " + std::to_string(i) + " outside " + std::to_string(V) + " vertices";
    if (p == Primitive::triangles && idx.size() % 3 != 0) return "triangle list length is not a multiple of 3";
    return {};
}

// Expanded arrays: one vertex per index, and a colour per vertex set by `colour_of(i, tri)` for
// the triangle whose provoking vertex it is (every vertex of a list triangle, for clarity).
template <class ColourOf>
void expand(std::span<const float> positions, std::span<const uint32_t> idx, Primitive p, std::vector<float>& xyz,
            std::vector<uint8_t>& rgb, ColourOf colour_of)
{
    xyz.resize(3 * idx.size());
    rgb.assign(3 * idx.size(), 0);
    for (size_t k = 0; k < idx.size(); ++k)
        std::copy_n(&positions[3 * size_t(idx[k])], 3, &xyz[3 * k]);
    const size_t n = gl_triangle_count(idx, p);
    for (size_t i = 0; i < n; ++i)
    {
        uint32_t tri[3];
        gl_triangle(idx, p, i, tri);
        std::array<uint8_t, 3> c{};
        if (!colour_of(i, tri, c)) continue;
        const size_t pv = provoking(p, i);
        std::copy(c.begin(), c.end(), &rgb[3 * pv]);
        if (p == Primitive::triangles)
            for (size_t k = 3 * i; k < pv; ++k)
                std::copy(c.begin(), c.end(), &rgb[3 * k]);
    }
}

bool degenerate(const uint32_t t[3]) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

void draw_arrays(const std::vector<float>& xyz, const std::vector<uint8_t>& rgb, Primitive p)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, xyz.data());
    if (!rgb.empty())
    {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(3, GL_UNSIGNED_BYTE, 0, rgb.data());
    }
    glDrawArrays(p == Primitive::triangle_strip ? GL_TRIANGLE_STRIP : GL_TRIANGLES, 0, GLsizei(xyz.size() / 3));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

void common_state(bool cull)
{
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glDisable(GL_LIGHTING);
    glDisable(GL_MULTISAMPLE);
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glFrontFace(GL_CCW);
    if (cull)
    {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    }
    else
        glDisable(GL_CULL_FACE);
}

} // namespace

void bounds(std::span<const float> positions, std::array<float, 3>& lo, std::array<float, 3>& hi)
{
    lo = hi = {0, 0, 0};
    if (positions.size() < 3) return;
    for (int d = 0; d < 3; ++d)
        lo[size_t(d)] = hi[size_t(d)] = positions[size_t(d)];
    for (size_t i = 0; i < positions.size(); ++i)
    {
        lo[i % 3] = std::min(lo[i % 3], positions[i]);
        hi[i % 3] = std::max(hi[i % 3], positions[i]);
    }
}

float max_distance(std::span<const float> positions, const std::array<float, 3>& center)
{
    float r = 0;
    for (size_t i = 0; i + 2 < positions.size(); i += 3)
    {
        const Vec3 d = {positions[i] - center[0], positions[i + 1] - center[1], positions[i + 2] - center[2]};
        r = std::max(r, std::sqrt(dot(d, d)));
    }
    return r;
}

View frame_box(const std::array<float, 3>& lo, const std::array<float, 3>& hi, float aspect, float radius)
{
    View v;
    v.center = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    const Vec3 half = {(hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2, (hi[2] - lo[2]) / 2};
    float r = radius > 0 ? radius : std::sqrt(dot(half, half));
    if (!(r > 0)) r = 1;
    const Vec3 dir = normalize({0.55f, -0.95f, 0.62f});
    // The sphere of radius r fits the smaller of the two fields of view.
    const float half_fov = v.fov_y_deg * 3.14159265f / 360.0f;
    const float fit = aspect >= 1 ? std::sin(half_fov) : std::sin(std::atan(std::tan(half_fov) * aspect));
    const float dist = 1.02f * r / fit;
    v.eye = {v.center[0] + dir[0] * dist, v.center[1] + dir[1] * dist, v.center[2] + dir[2] * dist};
    v.near_plane = std::max(dist - 1.5f * r, 1e-3f * dist);
    v.far_plane = dist + 1.5f * r;
    return v;
}

std::string draw_shaded(std::span<const float> positions, std::span<const uint32_t> indices, Primitive primitive,
                        const View& view, const DrawOptions& o, Image& out)
{
    if (std::string p = check_indices(positions, indices, primitive); !p.empty()) return p;
    // Light from over the viewer's left shoulder; |n.l| lights both sides.
    const Vec3 to_eye = normalize(sub(view.eye, view.center));
    const Vec3 right = normalize(cross(sub(view.center, view.eye), view.up));
    const Vec3 light = normalize({to_eye[0] - 0.5f * right[0] + 0.6f * view.up[0], to_eye[1] - 0.5f * right[1] + 0.6f * view.up[1],
                                  to_eye[2] - 0.5f * right[2] + 0.6f * view.up[2]});
    size_t drawn = 0;
    const size_t n = gl_triangle_count(indices, primitive);
    for (size_t i = 0; i < n; ++i)
    {
        uint32_t t[3];
        gl_triangle(indices, primitive, i, t);
        drawn += degenerate(t) ? 0u : 1u;
    }
    std::vector<float> xyz;
    std::vector<uint8_t> rgb;
    size_t t_index = 0;
    expand(positions, indices, primitive, xyz, rgb, [&](size_t, const uint32_t tri[3], std::array<uint8_t, 3>& c) {
        if (degenerate(tri)) return false;
        const float s = drawn > 1 ? float(t_index) / float(drawn - 1) : 0.0f;
        ++t_index;
        const Vec3 a{positions[3 * tri[0]], positions[3 * tri[0] + 1], positions[3 * tri[0] + 2]};
        const Vec3 b{positions[3 * tri[1]], positions[3 * tri[1] + 1], positions[3 * tri[1] + 2]};
        const Vec3 d{positions[3 * tri[2]], positions[3 * tri[2] + 1], positions[3 * tri[2] + 2]};
        const float shade = 0.3f + 0.7f * std::fabs(dot(normalize(cross(sub(b, a), sub(d, a))), light));
        const std::array<float, 3> col = viridis(s);
        for (size_t k = 0; k < 3; ++k)
            c[k] = uint8_t(std::lround(255.0f * std::clamp(col[k] * shade, 0.0f, 1.0f)));
        return true;
    });

    std::lock_guard<std::mutex> lock(gl_mutex());
    Canvas canvas(o.width, o.height);
    if (!canvas.error().empty()) return canvas.error();
    glViewport(0, 0, o.width, o.height);
    glClearColor(float(o.background[0]) / 255, float(o.background[1]) / 255, float(o.background[2]) / 255, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    common_state(o.cull_back_faces);
    load_camera(view, float(o.width) / float(o.height));
    if (o.edges)
    {
        // Filled triangles pushed back a little so the outlines drawn over them win the depth test.
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
    }
    draw_arrays(xyz, rgb, primitive);
    if (o.edges)
    {
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glColor3ub(40, 40, 40);
        draw_arrays(xyz, {}, primitive);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    glFinish();
    if (glGetError() != GL_NO_ERROR) return "GL reported an error while drawing";
    out = Image(o.width, o.height);
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x)
            std::copy_n(canvas.pixel(x, y), 3, out.at(x, y));
    return {};
}

std::string draw_ids(std::span<const float> positions, std::span<const uint32_t> indices, Primitive primitive,
                     std::span<const uint32_t> triangle_ids, const View& view, int width, int height,
                     bool cull_back_faces, IdImage& out)
{
    if (std::string p = check_indices(positions, indices, primitive); !p.empty()) return p;
    std::vector<float> xyz;
    std::vector<uint8_t> rgb;
    size_t t = 0;
    std::string problem;
    expand(positions, indices, primitive, xyz, rgb, [&](size_t, const uint32_t tri[3], std::array<uint8_t, 3>& c) {
        if (degenerate(tri)) return false;
        if (t >= triangle_ids.size())
        {
            problem = "more non-degenerate triangles than ids (" + std::to_string(triangle_ids.size()) + ")";
            return false;
        }
        const uint32_t code = triangle_ids[t++] + 1;
        c = {uint8_t(code & 0xffu), uint8_t((code >> 8) & 0xffu), uint8_t((code >> 16) & 0xffu)};
        return true;
    });
    if (!problem.empty()) return problem;
    if (t != triangle_ids.size())
        return std::to_string(t) + " non-degenerate triangles for " + std::to_string(triangle_ids.size()) + " ids";

    std::lock_guard<std::mutex> lock(gl_mutex());
    Canvas canvas(width, height);
    if (!canvas.error().empty()) return canvas.error();
    glViewport(0, 0, width, height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    common_state(cull_back_faces);
    load_camera(view, float(width) / float(height));
    draw_arrays(xyz, rgb, primitive);
    glFinish();
    if (glGetError() != GL_NO_ERROR) return "GL reported an error while drawing";
    out.width = width;
    out.height = height;
    out.ids.assign(size_t(width) * size_t(height), 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
        {
            const uint8_t* p = canvas.pixel(x, y);
            out.ids[size_t(y) * size_t(width) + size_t(x)] = uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16;
        }
    return {};
}

std::string gl_renderer()
{
    std::lock_guard<std::mutex> lock(gl_mutex());
    Canvas canvas(8, 8);
    if (!canvas.error().empty()) return {};
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s ? s : "";
}

} // namespace hamstrip::render
