// The diagonal graph (paper, sec. 6): C = 1 + two_colourable for every Hamiltonian split, the
// figure 10 forest leaves |S| = C + F - V faces, the sec. 6.3 construction needs no flip, and
// JoinCycles restricted to S always joins every cycle.
#include "test_support.h"

#include <hamstrip/strategies.h>
#include <io/mesh_reader.h>

using namespace hamstrip;

namespace
{

struct Named
{
    std::string name;
    QuadMesh mesh;
};

std::vector<Named> test_meshes()
{
    std::vector<Named> out;
    for (uint32_t n : {3u, 4u, 5u, 6u, 7u, 8u, 9u, 12u})
        for (uint32_t m : {3u, 4u, 5u, 8u, 11u})
            out.push_back({"torus " + std::to_string(n) + "x" + std::to_string(m), test::quad_mesh(make_torus(n, m))});
    for (uint32_t level = 0; level <= 4; ++level)
        out.push_back({"cube " + std::to_string(level), test::quad_mesh(make_cube(level))});
    for (uint32_t n : {3u, 4u, 5u, 8u})
        for (uint32_t m : {3u, 4u, 6u, 9u})
            out.push_back({"klein " + std::to_string(n) + "x" + std::to_string(m), test::quad_mesh(make_klein(n, m))});
    for (uint32_t g : {1u, 2u, 3u, 5u})
        out.push_back({"genus " + std::to_string(g), test::quad_mesh(make_genus(g, 2))});
    for (const auto& path : test::shared_models("closed_quad"))
    {
        const io::ReadResult r = io::read_mesh(path.string());
        INFO(r.message);
        REQUIRE(r.ok);
        out.push_back({path.filename().string(), test::quad_mesh(r.mesh)});
    }
    return out;
}

uint32_t expected_components(const QuadMesh& mesh) { return two_coloring(mesh).empty() ? 1u : 2u; }

} // namespace

TEST_CASE("diagonal_components: C = 1 + two_colourable after any Hamiltonian split", "[diagonal_graph]")
{
    for (const Named& t : test_meshes())
    {
        INFO(t.name);
        for (uint64_t seed = 0; seed < 3; ++seed)
        {
            std::vector<uint8_t> bits = random_diagonals(t.mesh.num_faces(), seed);
            REQUIRE(hamiltonian_split(t.mesh, bits).cycles_after_join == 1);
            CHECK(diagonal_components(t.mesh, bits) == expected_components(t.mesh));
        }
    }
}

TEST_CASE("diagonal_components: bits that define several cycles can give more components", "[diagonal_graph]")
{
    // All-zero bits on an 8 x 8 torus: every diagonal is parallel, D is a set of disjoint
    // closed diagonal lines, far more than two components (negative case of the test above).
    const QuadMesh mesh = test::quad_mesh(make_torus(8, 8));
    const std::vector<uint8_t> zeros(mesh.num_faces(), 0);
    CHECK(count_cycles(mesh, zeros) > 1);
    CHECK(diagonal_components(mesh, zeros) > 2);
}

TEST_CASE("spanning_forest: C trees, |S| = C + F - V, one diagonal per face", "[diagonal_graph]")
{
    for (const Named& t : test_meshes())
    {
        INFO(t.name);
        const QuadMesh& mesh = t.mesh;
        const uint32_t c = expected_components(mesh);
        const uint32_t v = used_vertex_count(mesh);
        const uint32_t s = min_flip_set_size(mesh);
        CHECK(s == c + mesh.num_faces() - v);
        // Index order (figure 10 as printed) and a shuffled key order.
        std::vector<uint32_t> keys(2 * size_t(mesh.num_faces()));
        std::mt19937 rng(7);
        for (auto& k : keys)
            k = rng() & 0xffffu;
        for (int variant = 0; variant < 2; ++variant)
        {
            INFO("variant " << variant);
            const DiagonalForest forest = variant == 0 ? spanning_forest(mesh) : spanning_forest(mesh, keys);
            CHECK(forest.trees == c);
            CHECK(forest.left_out.size() == s);
            // The forest faces' diagonals form an acyclic graph with exactly C components.
            std::vector<uint8_t> bits = forest.bits;
            size_t forest_faces = 0;
            for (uint32_t f = 0; f < mesh.num_faces(); ++f)
                forest_faces += forest.in_forest[f];
            CHECK(forest_faces == v - c);
            // JoinCycles restricted to S joins every cycle (sec. 6.3), flipping only faces of S.
            const std::vector<uint8_t> before = bits;
            const SplitStats st = hamiltonian_split(mesh, bits, forest.left_out.empty() ? std::vector<uint32_t>{0} : forest.left_out);
            CHECK(st.cycles_after_join == 1);
            CHECK(st.flips <= s);
            for (uint32_t f = 0; f < mesh.num_faces(); ++f)
                if (forest.in_forest[f]) CHECK(bits[f] == before[f]);
            test::split_and_check(mesh, bits);
        }
    }
}

TEST_CASE("two_colorable_split: zero flips on every 2-colourable mesh, empty otherwise", "[diagonal_graph]")
{
    size_t colourable = 0, not_colourable = 0;
    for (const Named& t : test_meshes())
    {
        INFO(t.name);
        const std::vector<uint8_t> bits = two_colorable_split(t.mesh);
        if (two_coloring(t.mesh).empty())
        {
            CHECK(bits.empty());
            ++not_colourable;
            continue;
        }
        ++colourable;
        REQUIRE(bits.size() == t.mesh.num_faces());
        CHECK(count_cycles(t.mesh, bits) == 1);
        const SplitStats st = test::split_and_check(t.mesh, bits);
        CHECK(st.flips == 0);
        CHECK(diagonal_components(t.mesh, bits) == 2);
    }
    // Both kinds must actually have been exercised.
    CHECK(colourable > 10);
    CHECK(not_colourable > 10);
}
