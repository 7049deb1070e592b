// OBJ text writer (see obj_writer.h): lines formatted in place into TextWriter blocks.
#include "obj_writer.h"

#include "mesh_reader.h"

#include <cassert>
#include <ostream>

namespace hamstrip::io
{
namespace
{

using detail::max_double_chars;
using detail::max_uint_chars;
using detail::put_double;
using detail::put_uint;
using detail::TextWriter;

// Faces up to this many corners are formatted with one room() check per line.
constexpr size_t corners_per_room = 64;

// One corner " v" or " v/vt" (or " v" for a no_uv corner).
inline char* put_corner(char* p, uint32_t v, const uint32_t* uv)
{
    *p++ = ' ';
    p = put_uint(p, uint64_t(v) + 1);
    if (uv && *uv != no_uv)
    {
        *p++ = '/';
        p = put_uint(p, uint64_t(*uv) + 1);
    }
    return p;
}

bool emit_obj(TextWriter& w, const ObjContent& c)
{
    assert(c.positions.size() % 3 == 0 && c.uvs.size() % 2 == 0);
    assert(c.uv_indices.empty() || c.uv_indices.size() == c.indices.size());
    for (std::string_view comment = c.comment; !comment.empty();)
    {
        const size_t nl = comment.find('\n');
        w.text("# ");
        w.text(comment.substr(0, nl));
        w.text("\n");
        comment = nl == std::string_view::npos ? std::string_view() : comment.substr(nl + 1);
    }
    const double* pos = c.positions.data();
    for (size_t v = 0; v + 2 < c.positions.size(); v += 3)
    {
        char* p = w.room(4 + 3 * (max_double_chars + 1));
        *p++ = 'v';
        for (size_t k = 0; k < 3; ++k)
        {
            *p++ = ' ';
            p = put_double(p, pos[v + k]);
        }
        *p++ = '\n';
        w.done(p);
    }
    for (size_t t = 0; t + 1 < c.uvs.size(); t += 2)
    {
        char* p = w.room(5 + 2 * (max_double_chars + 1));
        *p++ = 'v';
        *p++ = 't';
        *p++ = ' ';
        p = put_double(p, c.uvs[t]);
        *p++ = ' ';
        p = put_double(p, c.uvs[t + 1]);
        *p++ = '\n';
        w.done(p);
    }
    if (!w.ok()) return false;

    constexpr size_t corner_chars = 3 + 2 * max_uint_chars;
    const uint32_t* idx = c.indices.data();
    const uint32_t* uv = c.uv_indices.empty() ? nullptr : c.uv_indices.data();
    size_t k = 0;
    auto face = [&](size_t n)
    {
        char* p = w.room(2 + std::min(n, corners_per_room) * corner_chars);
        *p++ = 'f';
        for (size_t j = 0; j < n; ++j, ++k)
        {
            if (j > 0 && j % corners_per_room == 0) // a very large polygon: more room on the way
            {
                w.done(p);
                p = w.room(1 + corners_per_room * corner_chars);
            }
            p = put_corner(p, idx[k], uv ? uv + k : nullptr);
        }
        *p++ = '\n';
        w.done(p);
    };
    if (c.face_sizes.empty())
    {
        assert(c.fixed_size > 0 && c.indices.size() % c.fixed_size == 0);
        if (c.fixed_size > 0)
            while (k + c.fixed_size <= c.indices.size())
                face(c.fixed_size);
    }
    else
        for (uint32_t n : c.face_sizes)
        {
            assert(k + n <= c.indices.size());
            face(n);
        }
    assert(k == c.indices.size());
    return w.flush();
}

// An upper bound of the text's length, for reserving the string once.
size_t text_bound(const ObjContent& c)
{
    const size_t corner = c.uv_indices.empty() ? 1 + max_uint_chars : 2 + 2 * max_uint_chars;
    const size_t faces =
        c.face_sizes.empty() ? (c.fixed_size ? c.indices.size() / c.fixed_size : 0) : c.face_sizes.size();
    return c.comment.size() + 3 * (c.comment.size() + 1) +
           c.positions.size() / 3 * (4 + 3 * max_double_chars) +
           c.uvs.size() / 2 * (5 + 2 * max_double_chars) + c.indices.size() * corner + faces * 2 + 16;
}

} // namespace

void append_obj_text(std::string& out, const ObjContent& content)
{
    const TextSink sink = detail::appending_to(out, text_bound(content));
    TextWriter w(sink);
    emit_obj(w, content);
}

std::string obj_text(const ObjContent& content)
{
    std::string out;
    append_obj_text(out, content);
    return out;
}

std::string obj_text(std::span<const double> positions, std::span<const uint32_t> face_sizes,
                     std::span<const uint32_t> indices, uint32_t fixed_size, std::string_view comment)
{
    return obj_text(ObjContent{positions, face_sizes, indices, fixed_size, comment});
}

std::string obj_text(const PolyMesh& mesh, std::string_view comment)
{
    return obj_text(ObjContent{mesh.positions, mesh.face_sizes, mesh.indices, 0, comment});
}

bool stream_obj_text(const TextSink& sink, const ObjContent& content)
{
    TextWriter w(sink);
    return emit_obj(w, content);
}

bool write_obj(std::ostream& out, std::span<const double> positions, std::span<const uint32_t> face_sizes,
               std::span<const uint32_t> indices, uint32_t fixed_size, std::string_view comment)
{
    const TextSink sink = [&out](std::string_view block)
    {
        out.write(block.data(), std::streamsize(block.size()));
        return out.good();
    };
    return stream_obj_text(sink, ObjContent{positions, face_sizes, indices, fixed_size, comment}) &&
           out.good();
}

} // namespace hamstrip::io
