// Shared helpers for the tests: building meshes from generators, listing the shared models,
// and the split-then-check property every strip must satisfy.
#pragma once

#include "strip_checker.h"

#include <hamstrip/hamstrip.h>
#include <hamstrip/shapes.h>
#include <hamstrip/strategies.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace test
{

inline hamstrip::QuadMesh quad_mesh(const hamstrip::PolyMesh& m)
{
    hamstrip::QuadMesh q;
    const hamstrip::Diagnostic d = hamstrip::build_quad_mesh(m.num_vertices(), m.face_sizes, m.indices, q);
    INFO(d.message());
    REQUIRE(d.ok());
    return q;
}

inline std::vector<uint8_t> random_bits(size_t n, uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::vector<uint8_t> bits(n);
    for (auto& b : bits)
        b = uint8_t(rng() & 1u);
    return bits;
}

// Random vertex relabelling, face order and corner rotation, none of which may change an answer;
// `extra_vertices` more vertices, referenced by no face, land at random indices.
inline hamstrip::PolyMesh scrambled(const hamstrip::PolyMesh& in, std::mt19937_64& rng, uint32_t extra_vertices = 0)
{
    const uint32_t nv = in.num_vertices() + extra_vertices, nf = in.num_faces();
    std::vector<uint32_t> perm(nv), order(nf), first(nf + 1, 0);
    std::iota(perm.begin(), perm.end(), 0u);
    std::shuffle(perm.begin(), perm.end(), rng);
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), rng);
    for (uint32_t f = 0; f < nf; ++f)
        first[f + 1] = first[f] + in.face_sizes[f];
    hamstrip::PolyMesh out;
    out.positions.assign(3 * size_t(nv), 0.0f);
    for (uint32_t v = 0; v < in.num_vertices(); ++v)
        for (uint32_t c = 0; c < 3; ++c)
            out.positions[3 * size_t(perm[v]) + c] = in.positions[3 * size_t(v) + c];
    for (uint32_t f : order)
    {
        const uint32_t n = in.face_sizes[f], r = uint32_t(rng() % n);
        out.face_sizes.push_back(n);
        for (uint32_t k = 0; k < n; ++k)
            out.indices.push_back(perm[in.indices[first[f] + (k + r) % n]]);
    }
    return out;
}

// The band strategies' default source, recomputed by the public search: the lowest-numbered
// vertex of the last level seen from corner 0 (the double sweep's far vertex).
inline uint32_t double_sweep_far(const hamstrip::QuadMesh& mesh)
{
    const std::vector<uint32_t> from0 = hamstrip::vertex_levels(mesh, mesh.corners[0]);
    uint32_t far = mesh.corners[0];
    for (uint32_t v = 0; v < mesh.num_vertices; ++v)
        if (from0[v] != hamstrip::invalid_index && from0[v] > from0[far]) far = v;
    return far;
}

// Files of ../shared/models/<folder>/, sorted; empty (with a warning) if the folder is absent.
inline std::vector<std::filesystem::path> shared_models(const std::string& folder)
{
    const std::filesystem::path dir = std::filesystem::path(HAMSTRIP_SHARED_MODELS) / folder;
    std::vector<std::filesystem::path> files;
    if (!std::filesystem::is_directory(dir))
    {
        WARN("skipping shared models: " << dir.string() << " is absent");
        return files;
    }
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".obj") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

// Splits with the given bits (JoinCycles over S = F), extracts the strip, and checks it with
// the independent checker and with the library's verify. Returns the split statistics.
inline hamstrip::SplitStats split_and_check(const hamstrip::QuadMesh& mesh, std::vector<uint8_t> bits,
                                            hamstrip::Strip* strip_out = nullptr)
{
    const hamstrip::SplitStats st = hamstrip::hamiltonian_split(mesh, bits);
    REQUIRE(st.cycles_after_join == 1);
    CHECK(st.flips == st.cycles_before_join - 1);
    REQUIRE(hamstrip::count_cycles(mesh, bits) == 1);
    hamstrip::Strip strip;
    REQUIRE(hamstrip::extract_strip(mesh, bits, strip));
    CHECK(strip.num_triangles() == 2 * mesh.num_faces());
    const std::string problem = checker::check_strip(mesh.corners, strip);
    INFO(problem);
    CHECK(problem.empty());
    CHECK(hamstrip::verify_strip(mesh, strip.generalized, strip.swaps, strip.gl, strip.closed).empty());
    if (strip_out) *strip_out = std::move(strip);
    return st;
}

// The triangles of the cycle of `bits` through face 0, walked as extract_strip walks (entering
// each triangle across one original edge and leaving across the other), in quad winding, with
// the halfedge each was entered by. The walk stops where it started: a cycle of one split
// that need not cover the whole mesh.
inline std::vector<checker::Tri> one_cycle(const hamstrip::QuadMesh& mesh, const std::vector<uint8_t>& bits, uint32_t& h_start)
{
    std::vector<checker::Tri> out;
    h_start = bits[0] & 1u;
    uint32_t h = h_start;
    do
    {
        const uint32_t f = h >> 2, bf = bits[f] & 1u, l = (h - bf) & 3u, base = bf + (l & 2u);
        const uint32_t* c = mesh.corners.data() + 4 * f;
        out.push_back({c[base & 3u], c[(base + 1) & 3u], c[(base + 2) & 3u]});
        h = mesh.twin[bf ? h ^ 3u : h ^ 1u];
    } while (h != h_start && out.size() <= 2 * mesh.num_faces());
    return out;
}

// Encodes a closed sequence of triangles, each sharing an edge with the next, in all three
// forms of a Strip, entering the first across {from(h_start), to(h_start)}.
inline hamstrip::Strip encode_strip(const hamstrip::QuadMesh& mesh, const std::vector<checker::Tri>& tris, uint32_t h_start)
{
    hamstrip::Strip s;
    s.num_vertices = mesh.num_vertices;
    s.closed = true;
    uint32_t a = mesh.from(h_start), b = mesh.to(h_start);
    s.generalized = {a, b};
    s.gl = {a, b};
    for (size_t t = 0; t < tris.size(); ++t)
    {
        const checker::Tri& tri = tris[t];
        s.triangles.insert(s.triangles.end(), tri.begin(), tri.end());
        uint32_t c = tri[0];
        for (uint32_t v : tri)
            if (v != a && v != b) c = v;
        s.generalized.push_back(c);
        if (t + 1 == tris.size())
        {
            s.gl.push_back(c);
            break;
        }
        // Keep a (a swap) when the next triangle holds a, else keep b.
        const checker::Tri& next = tris[t + 1];
        const bool keep_a = std::find(next.begin(), next.end(), a) != next.end();
        s.swaps.push_back(uint8_t(keep_a));
        if (keep_a) s.gl.push_back(a);
        s.gl.push_back(c);
        if (!keep_a) a = b;
        b = c;
    }
    return s;
}


// The strip that runs twice around the cycle through face 0 of the split with every diagonal
// bit b, when that split has two cycles of F triangles each (on the 4 x 6 torus each holds one
// half of every quad): closed, 2F triangles, consecutive ones sharing original edges, two per
// quad, and still no cover. Returns false when the split is not like that.
inline bool doubled_half_cycle(const hamstrip::QuadMesh& mesh, uint8_t b, hamstrip::Strip& out)
{
    const std::vector<uint8_t> bits(mesh.num_faces(), b);
    if (hamstrip::count_cycles(mesh, bits) != 2) return false;
    uint32_t h_start = 0;
    std::vector<checker::Tri> tris = one_cycle(mesh, bits, h_start);
    if (tris.size() != mesh.num_faces()) return false;
    tris.insert(tris.end(), tris.begin(), tris.end());
    out = encode_strip(mesh, tris, h_start);
    return true;
}

} // namespace test
