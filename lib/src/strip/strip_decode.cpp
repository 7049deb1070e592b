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

// The half of face f with the three vertices v: the diagonal bit it belongs to and which half
// it is (bit 0: the half without corner b + 3, bit 1: the one without corner b + 1), as
// face_triangles lays them out (bit b leaves out corner b + 3, then b + 1).
struct Half
{
    bool matched = false; // all three vertices are corners of f
    uint8_t bit = 0, half = 0;
};

Half half_of(const QuadMesh& mesh, uint32_t f, const uint32_t* v)
{
    const uint32_t* c = mesh.corners.data() + 4 * f;
    uint32_t matched = 0, missing = 0;
    for (uint32_t k = 0; k < 4; ++k)
    {
        const bool in = c[k] == v[0] || c[k] == v[1] || c[k] == v[2];
        matched += in;
        if (!in) missing = k;
    }
    Half h;
    h.matched = matched == 3;
    h.bit = uint8_t(1u - (missing & 1u));
    h.half = uint8_t(missing == ((h.bit + 3u) & 3u) ? 1u : 2u);
    return h;
}

// The side of face f joining u and v (an original edge, not the diagonal), or 4 if none.
uint32_t face_side(const QuadMesh& mesh, uint32_t f, uint32_t u, uint32_t v)
{
    const uint32_t* c = mesh.corners.data() + 4 * f;
    for (uint32_t k = 0; k < 4; ++k)
    {
        const uint32_t p = c[k], q = c[(k + 1) & 3u];
        if ((p == u && q == v) || (p == v && q == u)) return k;
    }
    return 4;
}

// Places triangle 0 in face f0 and every later triangle in the face across the original edge
// it shares with the one before (its entry window), checking that each is an unused half of
// its face on one diagonal per face and, when closed, that the last triangle leaves across
// {g0, g1} into the first one's face. Returns the first problem, or "" with face_of filled.
std::string assign_faces(const QuadMesh& mesh, const std::vector<uint32_t>& tris, std::span<const uint32_t> generalized,
                         std::span<const uint8_t> swaps, bool closed, uint32_t f0, std::vector<uint8_t>& diag,
                         std::vector<uint8_t>& seen, std::vector<uint32_t>& face_of)
{
    using std::to_string;
    const size_t nt = face_of.size();
    auto place = [&](size_t t, uint32_t f) {
        const uint32_t* v = tris.data() + 3 * t;
        const Half h = half_of(mesh, f, v);
        if (!h.matched || (seen[f] & h.half) || (diag[f] != 2 && diag[f] != h.bit)) return false;
        diag[f] = h.bit;
        seen[f] |= h.half;
        face_of[t] = f;
        return true;
    };
    auto not_half = [&](size_t t) {
        const uint32_t* v = tris.data() + 3 * t;
        return "triangle " + to_string(t) + " (" + to_string(v[0]) + "," + to_string(v[1]) + "," + to_string(v[2]) +
               ") is not half of an unused quad";
    };
    if (!place(0, f0)) return not_half(0);
    uint32_t a = generalized[0], b = generalized[1];
    for (size_t t = 0; t + 1 < nt; ++t)
    {
        const uint32_t c = generalized[t + 2];
        if (swaps[t]) b = c;
        else a = b, b = c;
        // (a, b) is the window triangle t + 1 is entered by, which it shares with triangle t.
        const uint32_t k = face_side(mesh, face_of[t], a, b);
        if (k == 4)
            return "triangles " + to_string(t) + " and " + to_string(t + 1) + " share (" + to_string(a) + "," +
                   to_string(b) + "), which is not an original edge";
        if (!place(t + 1, mesh.twin[4 * face_of[t] + k] >> 2)) return not_half(t + 1);
    }
    if (closed)
    {
        const uint32_t g0 = generalized[0], g1 = generalized[1];
        const uint32_t* last = tris.data() + 3 * (nt - 1);
        const bool has0 = last[0] == g0 || last[1] == g0 || last[2] == g0;
        const bool has1 = last[0] == g1 || last[1] == g1 || last[2] == g1;
        const uint32_t k = face_side(mesh, face_of[nt - 1], g0, g1);
        if (!has0 || !has1 || k == 4 || mesh.twin[4 * face_of[nt - 1] + k] >> 2 != face_of[0])
            return "strip is marked closed but the last triangle does not share original edge (" + to_string(g0) +
                   "," + to_string(g1) + ") with the first";
    }
    return "";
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
    for (size_t t = 0; t < nt; ++t)
    {
        const uint32_t* v = tris.data() + 3 * t;
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2])
            return "triangle " + to_string(t) + " is degenerate";
    }

    // Which face each triangle is half of. Three distinct corners of a quad are always half of
    // one of its two splits, but two faces can share three vertices (on a small enough mesh,
    // say a projective plane of three quads), so a triangle's vertices alone need not name its
    // face, and a greedy "first free face" lookup can pick the wrong one. What does name it:
    // each triangle after the first shares an original edge with the one before, and on an
    // edge-manifold mesh (one edge per vertex pair, two faces per edge) the next face is the
    // other face of that edge. So only the first triangle's face is looked up, by one pass over
    // the faces, and each face that fits it is tried in turn; every later one follows across
    // the twin. Linear time.
    //
    // Per face: the diagonal used (2 = none yet) and which of its two halves were seen (bit 0:
    // the half without corner b + 3, bit 1: the half without corner b + 1). Counting halves
    // instead would accept a strip that runs twice around a cycle holding one half of every
    // quad: 2F triangles, two per quad, consecutive ones sharing original edges, and closed.
    std::vector<uint8_t> diag, seen;
    std::vector<uint32_t> face_of(nt);
    std::string first_problem;
    bool assigned = false;
    for (uint32_t f0 = 0; f0 < nf && !assigned; ++f0)
    {
        if (!half_of(mesh, f0, tris.data()).matched) continue;
        diag.assign(nf, 2);
        seen.assign(nf, 0);
        std::string problem = assign_faces(mesh, tris, generalized, swaps, closed, f0, diag, seen, face_of);
        assigned = problem.empty();
        if (first_problem.empty()) first_problem = std::move(problem);
    }
    if (!assigned)
        return first_problem.empty() ? "triangle 0 (" + to_string(tris[0]) + "," + to_string(tris[1]) + "," +
                                           to_string(tris[2]) + ") is not half of a quad"
                                     : first_problem;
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
