// The band strategies' level field (lib/src/strategies/strategy_bands.cpp), checked from the inside: its
// sweeps run on a vertex adjacency of their own with a bitmap as the visited mark, take the far
// vertex from the first sweep's queue and the 2-colouring from a pass over the faces, so every
// level is compared with the public vertex_levels, an independent search over the corner star,
// on meshes with valences from 2 to 48, scrambled numberings and unreferenced vertices.
#include "test_support.h"

#include "strategies/strategy_bands.h"

#include <hamstrip/strategies.h>

using namespace hamstrip;

namespace
{

// A prism over an n-gon: two n-gon caps and n quad sides, closed and consistently oriented.
// Catmull-Clark turns each cap's centre into a vertex of valence n.
PolyMesh prism(uint32_t n)
{
    PolyMesh p;
    for (uint32_t i = 0; i < 2 * n; ++i)
        p.positions.insert(p.positions.end(), {float(i % n), float(i / n), 0.0f});
    const auto bottom = [](uint32_t i) { return i; };
    const auto top = [n](uint32_t i) { return n + i; };
    p.face_sizes.push_back(n);
    for (uint32_t i = 0; i < n; ++i)
        p.indices.push_back(top(i));
    p.face_sizes.push_back(n);
    for (uint32_t i = n; i-- > 0;)
        p.indices.push_back(bottom(i));
    for (uint32_t i = 0; i < n; ++i)
    {
        const uint32_t j = (i + 1) % n;
        p.face_sizes.push_back(4);
        p.indices.insert(p.indices.end(), {bottom(i), bottom(j), top(j), top(i)});
    }
    return p;
}

// What band_field promises, recomputed from vertex_levels.
void check_field(const QuadMesh& mesh, uint32_t source)
{
    const detail::BandField field = detail::band_field(mesh, source);
    const bool referenced = std::find(mesh.corners.begin(), mesh.corners.end(), source) != mesh.corners.end();
    // Otherwise the double sweep.
    const std::vector<uint32_t> expected =
        vertex_levels(mesh, referenced ? source : test::double_sweep_far(mesh));
    REQUIRE(field.phi.size() == expected.size());
    CHECK(field.phi == expected);
    CHECK(field.two_colourable == !two_coloring(mesh).empty());
    uint32_t used = 0, red = 0, parity = invalid_index;
    for (uint32_t p : expected)
        if (p != invalid_index)
        {
            if (parity == invalid_index) parity = p & 1u;
            ++used;
            red += (p & 1u) == parity;
        }
    CHECK(field.used_vertices == used);
    CHECK(field.red_parity == parity);
    if (field.two_colourable) CHECK(field.red_vertices == red);
}

} // namespace

TEST_CASE("band_field: levels equal an independent search, at every valence and numbering", "[strategies]")
{
    std::vector<std::pair<std::string, PolyMesh>> meshes = {{"torus 5x7", make_torus(5, 7)},
                                                            {"torus 40x3", make_torus(40, 3)},
                                                            {"klein 6x5", make_klein(6, 5)},
                                                            {"cube 0", make_cube(0)},
                                                            {"cube 3", make_cube(3)},
                                                            {"genus 3", make_genus(3, 2)},
                                                            {"prism 3", refine_catmull_clark(prism(3))}};
    for (uint32_t n : {5u, 6u, 7u, 8u, 12u, 48u})
        meshes.emplace_back("refined prism " + std::to_string(n), refine_catmull_clark(prism(n)));
    std::mt19937_64 rng(20261218);
    for (const auto& [name, poly] : meshes)
        for (uint32_t round = 0; round < 6; ++round)
        {
            INFO(name << ", round " << round);
            // Round 0 keeps the generator's numbering; the others scramble it, and rounds 3 to 5
            // add unreferenced vertices, which must keep invalid_index.
            const PolyMesh p = round == 0 ? poly : test::scrambled(poly, rng, round < 3 ? 0 : round * 5);
            const QuadMesh mesh = test::quad_mesh(p);
            check_field(mesh, invalid_index);
            check_field(mesh, mesh.corners[4 * (mesh.num_faces() / 2) + 1]);
            check_field(mesh, mesh.num_vertices + 3); // outside the mesh: the double sweep
            std::vector<uint8_t> seen(mesh.num_vertices, 0);
            for (uint32_t v : mesh.corners)
                seen[v] = 1;
            for (uint32_t v = 0; v < mesh.num_vertices; ++v)
                if (!seen[v])
                {
                    check_field(mesh, v); // referenced by no face: the double sweep too
                    break;
                }
        }
}
