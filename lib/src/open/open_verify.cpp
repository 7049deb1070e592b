// verify_strips: checks a StripSet against its polygon mesh from the strips alone (decoding,
// faces, triangulations, links, GL), sharing nothing with the construction but the decoders.
#include "hamstrip/open_strips.h"

#include <algorithm>
#include <array>
#include <string>

namespace hamstrip
{
namespace
{

using std::to_string;
using Tri = std::array<uint32_t, 3>;

Tri sorted3(const uint32_t* v)
{
    Tri t{v[0], v[1], v[2]};
    std::sort(t.begin(), t.end());
    return t;
}

bool rotation_of(const uint32_t* t, const uint32_t* u)
{
    for (int r = 0; r < 3; ++r)
        if (t[0] == u[r] && t[1] == u[(r + 1) % 3] && t[2] == u[(r + 2) % 3]) return true;
    return false;
}

// Position of vertex v among face f's corners, or n when it is not one.
uint32_t corner_pos(const PolygonMesh& m, uint32_t f, uint32_t v)
{
    const uint32_t n = m.face_size(f);
    const uint32_t* c = m.corners.data() + m.first[f];
    for (uint32_t i = 0; i < n; ++i)
        if (c[i] == v) return i;
    return n;
}

// "" when consecutive triangles of faces f and g share {a, b} legitimately: a mesh edge of f whose
// twin lies in g, or, when f == g, a diagonal of f (two non-adjacent corners).
std::string shared_ok(const PolygonMesh& m, uint32_t f, uint32_t g, uint32_t a, uint32_t b)
{
    const uint32_t n = m.face_size(f);
    if (f == g)
    {
        const uint32_t i = corner_pos(m, f, a), j = corner_pos(m, f, b);
        if (i == n || j == n) return "their window is not in their face";
        const uint32_t d = (i + n - j) % n;
        if (d == 1 || d == n - 1) return "they lie in one face but share its side, not a diagonal";
        return "";
    }
    for (uint32_t h = m.first[f]; h < m.first[f + 1]; ++h)
    {
        const uint32_t p = m.from(h), q = m.to(h);
        if (((p == a && q == b) || (p == b && q == a)) && m.twin[h] != invalid_index &&
            m.face_of[m.twin[h]] == g)
            return "";
    }
    return "they share (" + to_string(a) + "," + to_string(b) + "), which is no edge between faces " +
           to_string(f) + " and " + to_string(g);
}

// The triangles of face f (their corner positions, each in winding order) triangulate it: n - 2
// of them, every side on exactly one, every diagonal on two (once each way), no two crossing.
std::string triangulates(const PolygonMesh& m, uint32_t f, const std::vector<std::array<uint32_t, 3>>& pos)
{
    const uint32_t n = m.face_size(f);
    if (pos.size() != n - 2)
        return "face " + to_string(f) + " has " + to_string(pos.size()) + " triangles, not " +
               to_string(n - 2);
    std::vector<std::pair<uint32_t, uint32_t>> sides;
    for (const auto& p : pos)
        for (uint32_t k = 0; k < 3; ++k)
            sides.push_back({p[k], p[(k + 1) % 3]});
    std::sort(sides.begin(), sides.end());
    if (std::adjacent_find(sides.begin(), sides.end()) != sides.end())
        return "face " + to_string(f) + " has a side or diagonal on two triangles the same way";
    std::vector<std::pair<uint32_t, uint32_t>> chords;
    uint32_t edges = 0;
    for (const auto& [i, j] : sides)
    {
        if (j == (i + 1) % n)
        {
            ++edges;
            continue;
        }
        if (!std::binary_search(sides.begin(), sides.end(), std::make_pair(j, i)))
            return "face " + to_string(f) + "'s triangles do not cover it (diagonal on one triangle only)";
        if (i < j) chords.push_back({i, j});
    }
    if (edges != n) return "face " + to_string(f) + "'s triangles do not cover each of its sides";
    for (size_t x = 0; x < chords.size(); ++x)
        for (size_t y = x + 1; y < chords.size(); ++y)
        {
            const auto [a, b] = chords[x];
            const auto [c, d] = chords[y];
            if ((a < c && c < b && b < d) || (c < a && a < d && d < b))
                return "face " + to_string(f) + "'s triangles overlap (crossing diagonals)";
        }
    return "";
}

} // namespace

std::string verify_strips(const PolygonMesh& m, const StripSet& s)
{
    const uint32_t nf = m.num_faces();
    const size_t ns = s.strip_closed.size();
    if (s.strip_first.size() != ns + 1 || s.strip_first[0] != 0)
        return "strip offsets do not match the strip count";
    for (size_t k = 0; k < ns; ++k)
        if (s.strip_first[k + 1] <= s.strip_first[k]) return "strip " + to_string(k) + " is empty";
    const size_t nt = s.strip_first[ns];
    const size_t expected = m.num_halfedges() - 2 * size_t(nf);
    if (nt != expected)
        return "strips hold " + to_string(nt) + " triangles, the faces " + to_string(expected);
    if (s.triangle_face.size() != nt || s.triangles.size() != 3 * nt)
        return "triangle arrays have the wrong size";
    if (s.generalized.size() != nt + 2 * ns) return "generalized strips have the wrong total length";
    if (s.swaps.size() != nt - ns) return "swap bits have the wrong total length";

    // Each listed triangle: three corners of its face, in the face's winding.
    std::vector<uint32_t> count(nf + 1, 0);
    for (size_t t = 0; t < nt; ++t)
    {
        const uint32_t f = s.triangle_face[t];
        if (f >= nf) return "triangle " + to_string(t) + " names face " + to_string(f) + ", out of range";
        const uint32_t* v = s.triangles.data() + 3 * t;
        const uint32_t n = m.face_size(f);
        const uint32_t i = corner_pos(m, f, v[0]), j = corner_pos(m, f, v[1]), k = corner_pos(m, f, v[2]);
        if (i == n || j == n || k == n || i == j || j == k || i == k)
            return "triangle " + to_string(t) + " is not three corners of face " + to_string(f);
        if ((j + n - i) % n + (k + n - j) % n + (i + n - k) % n != n)
            return "triangle " + to_string(t) + " does not keep the winding of face " + to_string(f);
        ++count[f + 1];
    }

    // Each strip decodes to its triangles; consecutive ones share their window legitimately.
    std::vector<uint32_t> tris;
    for (size_t k = 0; k < ns; ++k)
    {
        const uint32_t k32 = uint32_t(k);
        const auto gen = s.strip_generalized(k32);
        const auto sw = s.strip_swaps(k32);
        for (uint32_t v : gen)
            if (v >= m.num_vertices)
                return "strip " + to_string(k) + " refers to vertex " + to_string(v) + ", out of range";
        if (!decode_generalized(gen, sw, tris)) return "strip " + to_string(k) + " does not decode";
        const size_t base = s.strip_first[k], len = s.strip_triangles(k32);
        uint32_t a = gen[0], b = gen[1];
        for (size_t i = 0; i < len; ++i)
        {
            const size_t t = base + i;
            if (sorted3(tris.data() + 3 * i) != sorted3(s.triangles.data() + 3 * t))
                return "strip " + to_string(k) + " triangle " + to_string(i) +
                       " decodes to other vertices than listed";
            if (i + 1 == len) break;
            const uint32_t c = gen[i + 2];
            if (sw[i])
                b = c;
            else
                a = b, b = c;
            const std::string e = shared_ok(m, s.triangle_face[t], s.triangle_face[t + 1], a, b);
            if (!e.empty())
                return "strip " + to_string(k) + " triangles " + to_string(i) + " and " + to_string(i + 1) +
                       ": " + e;
        }
        if (s.strip_closed[k])
        {
            const uint32_t* last = s.triangles.data() + 3 * (base + len - 1);
            auto in_last = [&](uint32_t v) { return last[0] == v || last[1] == v || last[2] == v; };
            if (len < 2 || !in_last(gen[0]) || !in_last(gen[1]))
                return "strip " + to_string(k) +
                       " is marked closed but its last triangle does not hold {g0, g1}";
            const std::string e =
                shared_ok(m, s.triangle_face[base + len - 1], s.triangle_face[base], gen[0], gen[1]);
            if (!e.empty())
                return "strip " + to_string(k) + " is marked closed, but its last and first triangles: " + e;
        }
    }

    // Every face covered exactly once, by a triangulation of it.
    for (uint32_t f = 0; f < nf; ++f)
        count[f + 1] += count[f];
    std::vector<uint32_t> by_face(nt), slot(count.begin(), count.end() - 1);
    for (size_t t = 0; t < nt; ++t)
        by_face[slot[s.triangle_face[t]]++] = uint32_t(t);
    std::vector<std::array<uint32_t, 3>> pos;
    for (uint32_t f = 0; f < nf; ++f)
    {
        pos.clear();
        for (uint32_t i = count[f]; i < count[f + 1]; ++i)
        {
            const uint32_t* v = s.triangles.data() + 3 * size_t(by_face[i]);
            pos.push_back({corner_pos(m, f, v[0]), corner_pos(m, f, v[1]), corner_pos(m, f, v[2])});
        }
        if (std::string e = triangulates(m, f, pos); !e.empty()) return e;
    }

    // The GL strip: the same triangles in the same order; the faces' winding where it is defined.
    std::vector<uint32_t> gtris;
    decode_gl_strip(s.gl, gtris);
    if (gtris.size() != 3 * nt)
        return "GL strip decodes to " + to_string(gtris.size() / 3) + " triangles, expected " + to_string(nt);
    for (size_t t = 0; t < nt; ++t)
    {
        const uint32_t* g = gtris.data() + 3 * t;
        const uint32_t* v = s.triangles.data() + 3 * t;
        if (sorted3(g) != sorted3(v))
            return "GL triangle " + to_string(t) + " differs from listed triangle " + to_string(t);
        if (m.consistently_oriented && !rotation_of(g, v))
            return "GL triangle " + to_string(t) + " has the opposite winding to face " +
                   to_string(s.triangle_face[t]);
    }
    return "";
}

} // namespace hamstrip
