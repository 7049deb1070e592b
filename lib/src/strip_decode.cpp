// Strip decoding and verification: re-derives the triangles from a generalized strip or a GL
// strip and checks them against the quad mesh, independently of how the strip was made.
#include "hamstrip/hamstrip.h"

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

    // Every candidate triangle of every face (both diagonals), keyed by its sorted vertices.
    struct Candidate
    {
        Triple key;
        uint32_t face;
        uint8_t bit;
    };
    std::vector<Candidate> cand;
    cand.reserve(size_t(4) * nf);
    for (uint32_t f = 0; f < nf; ++f)
        for (uint8_t bit = 0; bit < 2; ++bit)
        {
            uint32_t t0[3], t1[3];
            face_triangles(mesh, f, bit, t0, t1);
            cand.push_back({sorted3(t0[0], t0[1], t0[2]), f, bit});
            cand.push_back({sorted3(t1[0], t1[1], t1[2]), f, bit});
        }
    std::sort(cand.begin(), cand.end(), [](const Candidate& x, const Candidate& y) {
        return x.key != y.key ? x.key < y.key : x.face < y.face;
    });

    // Per face: the diagonal used (2 = none yet) and how many of its triangles were seen.
    std::vector<uint8_t> diag(nf, 2), seen(nf, 0);
    std::vector<uint32_t> face_of(nt);
    for (size_t t = 0; t < nt; ++t)
    {
        const uint32_t* v = tris.data() + 3 * t;
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
            return "triangle " + to_string(t) + " is degenerate";
        const Triple key = sorted3(v[0], v[1], v[2]);
        auto it = std::lower_bound(cand.begin(), cand.end(), key,
                                   [](const Candidate& c, const Triple& k) { return c.key < k; });
        bool placed = false;
        for (; it != cand.end() && it->key == key && !placed; ++it)
        {
            const uint32_t f = it->face;
            if (seen[f] >= 2 || (diag[f] != 2 && diag[f] != it->bit)) continue;
            diag[f] = it->bit;
            ++seen[f];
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
