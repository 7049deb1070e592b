// Randomised property test: 10,000 random closed quad meshes per run, each of which must give a
// valid single closed strip under the independent GPU-style checker. Seeds are fixed; a failure
// prints the seed and the recipe that built the mesh.
#include "test_support.h"

#include <numeric>
#include <sstream>

using namespace hamstrip;

namespace
{

using Rng = std::mt19937_64;

uint32_t uniform(Rng& rng, uint32_t lo, uint32_t hi) // inclusive
{
    return lo + uint32_t(rng() % (uint64_t(hi - lo) + 1));
}

// Merges random pairs of faces across an edge into one polygon, keeping the mesh closed and
// manifold: the two faces must traverse the edge in opposite directions and share no other
// vertex, so the merged polygon has distinct corners. Gives random polygon meshes (pentagons,
// hexagons, ...) for Catmull-Clark to turn back into quads.
PolyMesh merge_random_faces(const PolyMesh& in, Rng& rng, uint32_t merges)
{
    std::vector<std::vector<uint32_t>> faces;
    size_t o = 0;
    for (uint32_t n : in.face_sizes)
    {
        faces.emplace_back(in.indices.begin() + long(o), in.indices.begin() + long(o + n));
        o += n;
    }
    for (uint32_t attempt = 0; attempt < 4 * merges && merges > 0; ++attempt)
    {
        // Pick a face and one of its edges, then look for the face across it.
        const uint32_t f = uniform(rng, 0, uint32_t(faces.size() - 1));
        if (faces[f].empty() || faces[f].size() > 8) continue;
        const auto& F = faces[f];
        const uint32_t k = uniform(rng, 0, uint32_t(F.size() - 1));
        const uint32_t a = F[k], b = F[(k + 1) % F.size()];
        uint32_t g = invalid_index;
        for (uint32_t h = 0; h < faces.size() && g == invalid_index; ++h)
        {
            if (h == f || faces[h].empty()) continue;
            const auto& G = faces[h];
            for (size_t j = 0; j < G.size(); ++j)
                if (G[j] == b && G[(j + 1) % G.size()] == a) g = h;
        }
        if (g == invalid_index || faces[g].size() > 8) continue;
        std::vector<uint32_t> fr, gr; // f as (b, ..., a), g as (a, ..., b)
        const auto& G = faces[g];
        for (size_t j = 0; j < F.size(); ++j)
            fr.push_back(F[(k + 1 + j) % F.size()]);
        size_t ga = 0;
        while (G[ga] != a)
            ++ga;
        for (size_t j = 0; j < G.size(); ++j)
            gr.push_back(G[(ga + j) % G.size()]);
        std::vector<uint32_t> merged(fr.begin(), fr.end());
        merged.insert(merged.end(), gr.begin() + 1, gr.end() - 1);
        std::vector<uint32_t> sorted = merged;
        std::sort(sorted.begin(), sorted.end());
        if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
        faces[f] = merged;
        faces[g].clear();
        --merges;
    }
    PolyMesh out;
    out.positions = in.positions;
    for (const auto& F : faces)
        if (!F.empty())
        {
            out.face_sizes.push_back(uint32_t(F.size()));
            out.indices.insert(out.indices.end(), F.begin(), F.end());
        }
    return out;
}


// One random closed quad mesh; `recipe` says how it was made.
PolyMesh random_quad_mesh(Rng& rng, std::string& recipe)
{
    std::ostringstream why;
    PolyMesh base;
    switch (uniform(rng, 0, 4))
    {
    case 0:
    {
        const uint32_t n = uniform(rng, 3, 14), m = uniform(rng, 3, 14);
        base = make_torus(n, m);
        why << "torus " << n << "x" << m;
        break;
    }
    case 1:
    {
        const uint32_t n = uniform(rng, 3, 12), m = uniform(rng, 3, 12);
        base = make_klein(n, m);
        why << "klein " << n << "x" << m;
        break;
    }
    case 2:
    {
        const uint32_t g = uniform(rng, 0, 3);
        base = make_genus(g, 1);
        why << "genus " << g;
        break;
    }
    case 3:
    {
        const uint32_t l = uniform(rng, 0, 2);
        base = make_cube(l);
        why << "cube " << l;
        break;
    }
    default:
    {
        const uint32_t n = uniform(rng, 3, 6), m = uniform(rng, 3, 6);
        base = make_torus(n, m);
        why << "small torus " << n << "x" << m;
        break;
    }
    }
    // Half of the meshes become random polygon meshes refined once by Catmull-Clark.
    if (rng() & 1u)
    {
        const uint32_t merges = uniform(rng, 1, std::max(1u, base.num_faces() / 3));
        base = refine_catmull_clark(merge_random_faces(base, rng, merges));
        why << ", " << merges << " random face merges, Catmull-Clark once";
    }
    why << ", scrambled";
    recipe = why.str();
    return test::scrambled(base, rng);
}

} // namespace

TEST_CASE("random closed quad meshes: 10,000 give a valid single strip", "[random]")
{
    constexpr uint64_t count = 10000;
    uint64_t checked = 0;
    for (uint64_t seed = 0; seed < count; ++seed)
    {
        Rng rng(0x5eed0000u + seed);
        std::string recipe;
        const PolyMesh poly = random_quad_mesh(rng, recipe);
        INFO("seed " << seed << ": " << recipe);
        QuadMesh mesh;
        const Diagnostic d = build_quad_mesh(poly.num_vertices(), poly.face_sizes, poly.indices, mesh);
        INFO(d.message());
        REQUIRE(d.ok());
        std::vector<uint8_t> bits = random_diagonals(mesh.num_faces(), seed);
        const SplitStats st = hamiltonian_split(mesh, bits);
        REQUIRE(st.cycles_after_join == 1);
        REQUIRE(st.flips + 1 == st.cycles_before_join);
        Strip strip;
        REQUIRE(extract_strip(mesh, bits, strip));
        const std::string problem = checker::check_strip(mesh.corners, strip);
        INFO(problem);
        REQUIRE(problem.empty());
        REQUIRE(verify_strip(mesh, strip.generalized, strip.swaps, strip.gl, true).empty());
        ++checked;
    }
    CHECK(checked == count);
}
