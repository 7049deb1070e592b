// Strip decoding and verification: re-derives the triangles from a generalized strip or a GL
// strip and checks them against the quad mesh, independently of how the strip was made.
#include "hamstrip/hamstrip.h"
#include "vertex_star.h"

#include <algorithm>
#include <array>
#include <string>

namespace hamstrip
{

bool decode_generalized(std::span<const uint32_t> generalized, std::span<const uint8_t> swaps,
                        std::vector<uint32_t>& triangles)
{
    triangles.clear();
    if (generalized.size() < 3 || generalized.size() != swaps.size() + 3) return false;
    const size_t nt = generalized.size() - 2;
    triangles.reserve(3 * nt);
    uint32_t a = generalized[0], b = generalized[1];
    for (size_t t = 0; t < nt; ++t)
    {
        const uint32_t c = generalized[t + 2];
        triangles.insert(triangles.end(), {a, b, c});
        if (t + 1 < nt)
        {
            if (swaps[t]) b = c; // window (a, c)
            else a = b, b = c;   // window (b, c)
        }
    }
    return true;
}

void decode_gl_strip(std::span<const uint32_t> gl, std::vector<uint32_t>& triangles)
{
    triangles.clear();
    for (size_t i = 0; i + 2 < gl.size(); ++i)
    {
        uint32_t p = gl[i], q = gl[i + 1], r = gl[i + 2];
        if (p == q || q == r || p == r) continue;
        if (i & 1) std::swap(p, q);
        triangles.insert(triangles.end(), {p, q, r});
    }
}

namespace
{

using Triple = std::array<uint32_t, 3>;

Triple sorted3(uint32_t a, uint32_t b, uint32_t c)
{
    Triple t{a, b, c};
    std::sort(t.begin(), t.end());
    return t;
}

// True if (x,y,z) is a cyclic rotation of (a,b,c).
bool same_winding(const uint32_t* t, const uint32_t* u)
{
    for (int r = 0; r < 3; ++r)
        if (t[0] == u[r] && t[1] == u[(r + 1) % 3] && t[2] == u[(r + 2) % 3]) return true;
    return false;
}

// True if u and v are consecutive corners of face f (an original edge, not the diagonal).
bool is_face_side(const QuadMesh& mesh, uint32_t f, uint32_t u, uint32_t v)
{
    const uint32_t* c = mesh.corners.data() + 4 * f;
    for (uint32_t k = 0; k < 4; ++k)
    {
        const uint32_t p = c[k], q = c[(k + 1) & 3u];
        if ((p == u && q == v) || (p == v && q == u)) return true;
    }
    return false;
}

} // namespace

std::string verify_strip(const QuadMesh& mesh, std::span<const uint32_t> generalized,
                         std::span<const uint8_t> swaps, std::span<const uint32_t> gl, bool closed)
{
    using std::to_string;
    const uint32_t nf = mesh.num_faces();
    const size_t nt = size_t(2) * nf;
    if (generalized.size() != nt + 2)
        return "strip has " + to_string(generalized.size()) + " generalized vertices, expected " +
               to_string(nt + 2) + " for " + to_string(nf) + " quads";
    if (swaps.size() != nt - 1)
        return "strip has " + to_string(swaps.size()) + " swap bits, expected " + to_string(nt - 1);
    for (size_t i = 0; i < generalized.size(); ++i)
        if (generalized[i] >= mesh.num_vertices)
            return "generalized vertex " + to_string(i) + " is " + to_string(generalized[i]) +
                   ", out of range";
    std::vector<uint32_t> tris;
    decode_generalized(generalized, swaps, tris);

    // The corners around each vertex, in halfedge (so face) order. Three distinct corners of a
    // quad are always half of one of its two splits, so a triangle is looked up among the
    // faces of its least-shared vertex: linear time, where sorting all 4F candidate triangles
    // took O(F log F) and a cache miss per binary-search step (about 0.7 s for 270k quads).
    const detail::VertexStar around(mesh);
    auto degree = [&](uint32_t v) { return around.start[v + 1] - around.start[v]; };
    // Per face: the diagonal used (2 = none yet) and which of its two halves were seen (bit 0:
    // the half without corner b + 3, bit 1: the half without corner b + 1). Counting halves
    // instead would accept a strip that runs twice around a cycle holding one half of every
    // quad: 2F triangles, two per quad, consecutive ones sharing original edges, and closed.
    std::vector<uint8_t> diag(nf, 2), seen(nf, 0);
    std::vector<uint32_t> face_of(nt);
    for (size_t t = 0; t < nt; ++t)
    {
        const uint32_t* v = tris.data() + 3 * t;
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
            return "triangle " + to_string(t) + " is degenerate";
        uint32_t p = v[0];
        if (degree(v[1]) < degree(p)) p = v[1];
        if (degree(v[2]) < degree(p)) p = v[2];
        // Faces holding all three vertices, lowest face first; each has exactly one candidate
        // half with these vertices, the one without its fourth corner k, on diagonal bit
        // b = 1 - (k & 1) (face_triangles: bit b leaves out corner b + 3, then b + 1).
        bool placed = false;
        for (uint32_t i = around.start[p]; i < around.start[p + 1] && !placed; ++i)
        {
            const uint32_t f = around.corner[i] >> 2;
            const uint32_t* c = mesh.corners.data() + 4 * f;
            uint32_t matched = 0, missing = 0;
            for (uint32_t k = 0; k < 4; ++k)
            {
                const bool in = c[k] == v[0] || c[k] == v[1] || c[k] == v[2];
                matched += in;
                if (!in) missing = k;
            }
            const uint8_t bit = uint8_t(1u - (missing & 1u));
            const uint8_t half = uint8_t(missing == ((bit + 3u) & 3u) ? 1u : 2u);
            if (matched != 3 || (seen[f] & half) || (diag[f] != 2 && diag[f] != bit)) continue;
            diag[f] = bit;
            seen[f] |= half;
            face_of[t] = f;
            placed = true;
        }
        if (!placed)
            return "triangle " + to_string(t) + " (" + to_string(v[0]) + "," + to_string(v[1]) + "," +
                   to_string(v[2]) + ") is not half of an unused quad";
    }
    // Each triangle t is {a,b,c} with its entry window (a,b) shared with triangle t-1: that
    // shared pair must be an original edge of both faces, and faces of consecutive triangles
    // differ (two halves of one quad share only the diagonal).
    {
        uint32_t a = generalized[0], b = generalized[1];
        for (size_t t = 0; t < nt; ++t)
        {
            const uint32_t c = generalized[t + 2];
            if (t + 1 < nt)
            {
                if (swaps[t]) b = c;
                else a = b, b = c;
                if (!is_face_side(mesh, face_of[t], a, b) || !is_face_side(mesh, face_of[t + 1], a, b))
                    return "triangles " + to_string(t) + " and " + to_string(t + 1) + " share (" + to_string(a) +
                           "," + to_string(b) + "), which is not an original edge";
            }
        }
        if (closed)
        {
            const uint32_t g0 = generalized[0], g1 = generalized[1];
            const uint32_t* last = tris.data() + 3 * (nt - 1);
            const bool has0 = last[0] == g0 || last[1] == g0 || last[2] == g0;
            const bool has1 = last[0] == g1 || last[1] == g1 || last[2] == g1;
            if (!has0 || !has1 || !is_face_side(mesh, face_of[nt - 1], g0, g1) ||
                !is_face_side(mesh, face_of[0], g0, g1))
                return "strip is marked closed but the last triangle does not share original edge (" +
                       to_string(g0) + "," + to_string(g1) + ") with the first";
        }
    }
    if (!gl.empty())
    {
        std::vector<uint32_t> gtris;
        decode_gl_strip(gl, gtris);
        if (gtris.size() != tris.size())
            return "GL strip decodes to " + to_string(gtris.size() / 3) + " triangles, expected " +
                   to_string(nt);
        bool oriented = true;
        for (uint32_t h = 0; h < mesh.num_halfedges() && oriented; ++h)
            oriented = !mesh.twin_same_direction(h);
        for (size_t t = 0; t < nt; ++t)
        {
            const uint32_t* g = gtris.data() + 3 * t;
            const uint32_t* v = tris.data() + 3 * t;
            if (sorted3(g[0], g[1], g[2]) != sorted3(v[0], v[1], v[2]))
                return "GL triangle " + to_string(t) + " differs from generalized triangle " + to_string(t);
            if (oriented)
            {
                uint32_t q0[3], q1[3];
                face_triangles(mesh, face_of[t], diag[face_of[t]], q0, q1);
                if (!same_winding(g, q0) && !same_winding(g, q1))
                    return "GL triangle " + to_string(t) + " has the opposite winding to face " +
                           to_string(face_of[t]);
            }
        }
    }
    return {};
}

} // namespace hamstrip
