// An independent strip checker for the tests: decodes both strip forms the way a GPU would and
// checks them against the raw quad list with plain std::map, sharing no code with the
// library's own verify path.
#pragma once

#include <hamstrip/hamstrip.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace checker
{

using Tri = std::array<uint32_t, 3>;

inline Tri sorted(Tri t)
{
    std::sort(t.begin(), t.end());
    return t;
}

inline bool cyclic_equal(const Tri& a, const Tri& b)
{
    for (int r = 0; r < 3; ++r)
        if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
    return false;
}

// The GPU's rule for GL_TRIANGLE_STRIP: triangle i is (j_i, j_i+1, j_i+2), odd ones have their
// first two vertices exchanged, and triangles with a repeated index produce no fragments.
inline std::vector<Tri> gpu_decode(const std::vector<uint32_t>& gl)
{
    std::vector<Tri> out;
    for (size_t i = 0; i + 2 < gl.size(); ++i)
    {
        Tri t{gl[i], gl[i + 1], gl[i + 2]};
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
        if (i % 2 == 1) std::swap(t[0], t[1]);
        out.push_back(t);
    }
    return out;
}

// The .strip format's rule for generalized strips. windows[t], when asked for, is the pair
// (a, b) triangle t is entered by, which it shares with triangle t - 1 (for t = 0: {g0, g1}).
inline std::vector<Tri> generalized_decode(const std::vector<uint32_t>& g, const std::vector<uint8_t>& s,
                                           std::vector<std::pair<uint32_t, uint32_t>>* windows = nullptr)
{
    std::vector<Tri> out;
    if (g.size() < 3) return out;
    uint32_t a = g[0], b = g[1];
    for (size_t t = 0; t + 2 < g.size(); ++t)
    {
        const uint32_t c = g[t + 2];
        out.push_back({a, b, c});
        if (windows) windows->push_back({a, b});
        if (t + 3 < g.size())
        {
            if (s.at(t)) b = c;
            else a = b, b = c;
        }
    }
    return out;
}

// Returns "" when the strip is a single closed Hamiltonian cover of the quads' triangulation.
inline std::string check_strip(const std::vector<uint32_t>& quads, const hamstrip::Strip& s)
{
    using Pair = std::pair<uint32_t, uint32_t>;
    const size_t nf = quads.size() / 4, nt = 2 * nf;
    std::map<Pair, std::vector<size_t>> sides;                 // original edge (sorted pair) -> its faces
    std::map<Pair, int> directed;                              // for the orientation test
    std::map<Tri, std::vector<size_t>> halves; // sorted triangle -> the faces it is half of
    for (size_t f = 0; f < nf; ++f)
    {
        const uint32_t* q = quads.data() + 4 * f;
        for (int k = 0; k < 4; ++k)
        {
            const uint32_t u = q[k], v = q[(k + 1) % 4];
            sides[{std::min(u, v), std::max(u, v)}].push_back(f);
            ++directed[{u, v}];
        }
        halves[sorted({q[0], q[1], q[2]})].push_back(f);
        halves[sorted({q[2], q[3], q[0]})].push_back(f);
        halves[sorted({q[1], q[2], q[3]})].push_back(f);
        halves[sorted({q[3], q[0], q[1]})].push_back(f);
    }
    bool oriented = true;
    for (auto& [e, n] : directed)
        if (n > 1) oriented = false;

    std::vector<Pair> windows;
    const std::vector<Tri> gen = generalized_decode(s.generalized, s.swaps, &windows);
    const std::vector<Tri> gpu = gpu_decode(s.gl);
    if (s.generalized.size() != nt + 2) return "generalized strip has the wrong length";
    if (s.swaps.size() != nt - 1) return "wrong number of swap bits";
    if (gen.size() != nt) return "generalized strip decodes to " + std::to_string(gen.size()) + " triangles";
    if (gpu.size() != nt) return "GL strip decodes to " + std::to_string(gpu.size()) + " triangles";
    if (s.triangles.size() != 3 * nt) return "triangle list has the wrong length";
    std::vector<Tri> listed(nt);
    for (size_t t = 0; t < nt; ++t)
    {
        listed[t] = {s.triangles[3 * t], s.triangles[3 * t + 1], s.triangles[3 * t + 2]};
        if (sorted(gen[t]) != sorted(listed[t])) return "triangle list differs from generalized at " + std::to_string(t);
        if (sorted(gpu[t]) != sorted(listed[t])) return "GL strip differs from the triangle list at " + std::to_string(t);
        if (halves.find(sorted(listed[t])) == halves.end()) return "triangle " + std::to_string(t) + " is not half of a quad";
    }

    // Which quad each triangle is half of. Consecutive triangles share their decoding window,
    // which must be an original edge, and the next triangle lies in the other quad of that edge.
    // Following the edges, rather than looking each triangle up by its vertices, matters on a
    // small mesh where two quads share three vertices (a projective plane of three quads).
    std::map<size_t, std::pair<int, int>> used; // face -> (diagonal, halves seen: bit 0 h0, bit 1 h1)
    std::vector<size_t> face_of(nt);
    auto place = [&](size_t t, size_t f) -> std::string {
        for (int d : {0, 1})
        {
            auto& u = used[f];
            if (u.second != 0 && u.first != d) continue;
            // The listed triangle must keep its quad's winding: it is a rotation of the quad's own
            // half. Each half counts once: the same half twice is not a cover.
            const uint32_t* q = quads.data() + 4 * f;
            const Tri h0 = d == 0 ? Tri{q[0], q[1], q[2]} : Tri{q[1], q[2], q[3]};
            const Tri h1 = d == 0 ? Tri{q[2], q[3], q[0]} : Tri{q[3], q[0], q[1]};
            const int half = cyclic_equal(listed[t], h0) ? 1 : cyclic_equal(listed[t], h1) ? 2 : 0;
            if (half == 0 || (u.second & half)) continue;
            if (oriented && !cyclic_equal(gpu[t], h0) && !cyclic_equal(gpu[t], h1))
                return "GL triangle " + std::to_string(t) + " has the wrong winding";
            u = {d, u.second | half};
            face_of[t] = f;
            return "";
        }
        return "triangle " + std::to_string(t) + " covers a quad twice or mixes diagonals";
    };
    // The quad across window w from quad f, or nf when w is not a side of f.
    auto across = [&](size_t f, Pair w) {
        auto it = sides.find({std::min(w.first, w.second), std::max(w.first, w.second)});
        if (it == sides.end() || it->second.size() != 2) return nf;
        if (it->second[0] == f) return it->second[1];
        return it->second[1] == f ? it->second[0] : nf;
    };
    auto assign = [&](size_t f0) -> std::string {
        used.clear();
        if (std::string e = place(0, f0); !e.empty()) return e;
        for (size_t t = 1; t < nt; ++t)
        {
            const size_t f = across(face_of[t - 1], windows[t]);
            if (f == nf)
                return "triangles " + std::to_string(t - 1) + " and " + std::to_string(t) + " share no original edge";
            if (std::string e = place(t, f); !e.empty()) return e;
        }
        return "";
    };
    // Every quad the first triangle fits is tried; the first one's problem is reported.
    std::string problem;
    bool assigned = false;
    for (const size_t f0 : halves.at(sorted(listed[0])))
    {
        std::string e = assign(f0);
        if (e.empty()) { assigned = true; break; }
        if (problem.empty()) problem = std::move(e);
    }
    if (!assigned) return problem;
    if (used.size() != nf) return "not every quad is covered";
    for (auto& [f, u] : used)
        if (u.second != 3) return "quad " + std::to_string(f) + " is not covered by both of its triangles";
    if (!s.closed) return "strip is not closed";
    const Tri& last = gen.back();
    auto in_last = [&](uint32_t v) { return v == last[0] || v == last[1] || v == last[2]; };
    if (!in_last(s.generalized[0]) || !in_last(s.generalized[1])) return "closing edge is not {g0,g1}";
    if (across(face_of.back(), windows.front()) != face_of.front()) return "last and first triangles share no original edge";
    return "";
}

} // namespace checker
