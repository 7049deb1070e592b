// The FIFO cache simulator against meshoptimizer's meshopt_analyzeVertexCache with warp and
// primitive-group sizes of 0, which is a pure FIFO: the miss counts must agree exactly.
#include "test_support.h"

#include <meshoptimizer.h>

using namespace hamstrip;

TEST_CASE("fifo_cache_misses: agrees with meshopt_analyzeVertexCache on random orders", "[cache]")
{
    std::mt19937 rng(2024);
    for (int trial = 0; trial < 60; ++trial)
    {
        const uint32_t nv = 3 + rng() % 400, nt = 1 + rng() % 2000;
        // Mostly local indices, as in real meshes, with some far jumps.
        std::vector<uint32_t> idx(3 * size_t(nt));
        uint32_t centre = 0;
        for (auto& i : idx)
        {
            if (rng() % 50 == 0) centre = rng() % nv;
            i = (centre + rng() % 24) % nv;
        }
        for (uint32_t k : {3u, 8u, 16u, 32u, 64u})
        {
            INFO("trial " << trial << " k " << k);
            const meshopt_VertexCacheStatistics st = meshopt_analyzeVertexCache(idx.data(), idx.size(), nv, k, 0, 0);
            CHECK(uint64_t(st.vertices_transformed) == fifo_cache_misses(idx, nv, k));
        }
    }
}

TEST_CASE("fifo_acmr: agrees with meshoptimizer on a strip of a real layout", "[cache]")
{
    const QuadMesh mesh = test::quad_mesh(make_cube(3));
    std::vector<uint8_t> bits = random_diagonals(mesh.num_faces(), 1);
    hamiltonian_split(mesh, bits);
    Strip s;
    REQUIRE(extract_strip(mesh, bits, s));
    for (uint32_t k : {16u, 32u, 64u})
    {
        const meshopt_VertexCacheStatistics st =
            meshopt_analyzeVertexCache(s.triangles.data(), s.triangles.size(), mesh.num_vertices, k, 0, 0);
        CHECK(double(st.acmr) == Approx(fifo_acmr(s.triangles, mesh.num_vertices, k)).epsilon(1e-6));
    }
}
