// Every named strategy on every test mesh gives one valid closed strip, with the flip and
// flip-set invariants of sec. 6 and the documented fallback never needed.
#include "test_support.h"

#include <hamstrip/strategies.h>
#include <io/mesh_reader.h>

using namespace hamstrip;

namespace
{

std::vector<std::pair<std::string, QuadMesh>> strategy_meshes()
{
    std::vector<std::pair<std::string, QuadMesh>> out;
    for (auto [n, m] : {std::pair{3u, 3u}, {4u, 4u}, {5u, 7u}, {16u, 16u}, {31u, 17u}, {40u, 41u}})
        out.emplace_back("torus " + std::to_string(n) + "x" + std::to_string(m), test::quad_mesh(make_torus(n, m)));
    for (uint32_t level : {0u, 1u, 3u, 4u})
        out.emplace_back("cube " + std::to_string(level), test::quad_mesh(make_cube(level)));
    for (auto [n, m] : {std::pair{3u, 4u}, {5u, 5u}, {20u, 13u}})
        out.emplace_back("klein " + std::to_string(n) + "x" + std::to_string(m), test::quad_mesh(make_klein(n, m)));
    for (uint32_t g : {2u, 3u})
        out.emplace_back("genus " + std::to_string(g), test::quad_mesh(make_genus(g, 3)));
    for (const auto& path : test::shared_models("closed_quad"))
    {
        const io::ReadResult r = io::read_mesh(path.string());
        INFO(r.message);
        REQUIRE(r.ok);
        out.emplace_back(path.filename().string(), test::quad_mesh(r.mesh));
    }
    return out;
}

} // namespace

TEST_CASE("run_strategy: every strategy gives a valid single strip on every mesh", "[strategies]")
{
    for (const auto& [name, mesh] : strategy_meshes())
    {
        const bool colourable = !two_coloring(mesh).empty();
        const uint32_t s = min_flip_set_size(mesh);
        for (const std::string& strategy : strategy_names())
            for (Traversal tr : {Traversal::spiral, Traversal::input})
                for (uint32_t k : {16u, 64u})
                {
                    if (tr == Traversal::input && strategy != "valence" && strategy != "spiral") continue;
                    if (k != 16 && strategy != "cache") continue;
                    INFO(name << ", " << strategy << (tr == Traversal::input ? " input" : "") << " k=" << k);
                    StrategyOptions o;
                    o.name = strategy;
                    o.traversal = tr;
                    o.cache_size = k;
                    o.seed = 3;
                    StrategyResult r = run_strategy(mesh, o);
                    add_diagonal_statistics(mesh, r);
                    REQUIRE(r.bits.size() == mesh.num_faces());
                    CHECK(r.split.cycles_after_join == 1);
                    CHECK(r.min_flip_set == s);
                    CHECK(r.components == (colourable ? 2u : 1u));
                    // Already a single cycle: the checker's own JoinCycles must find nothing to do.
                    const SplitStats again = test::split_and_check(mesh, r.bits);
                    CHECK(again.flips == 0);
                    if (strategy == "random") continue;
                    // The forest-based strategies never need the S = F fallback, and flip at
                    // most |S| faces; the band strategies flip nothing on 2-colourable meshes.
                    CHECK_FALSE(r.fell_back);
                    CHECK(r.split.flips <= s);
                    if (strategy == "bands" || strategy == "default" || strategy == "cache" || strategy == "short")
                    {
                        CHECK(r.flip_candidates <= s);
                        if (colourable) CHECK(r.split.flips == 0);
                    }
                }
    }
}

TEST_CASE("run_strategy and extract_strip: large meshes, reused and fresh objects agree", "[strategies]")
{
    // From 175k faces (the strip's triangle list, 24 bytes a face) to 262k (the halfedge
    // tables, 16 bytes a face) the core's buffers reach 4 MB and take the huge-page path
    // (lib/src/support/huge_pages.h), which the small meshes above never reach. A Strip reused across growing and shrinking
    // meshes must hold exactly what a fresh one does, and every strip must verify (the
    // independent checker's maps would take seconds here; it checks the small meshes above).
    // The 520 x 521 torus is not 2-colourable (an odd cycle around it), so the general forest
    // and JoinCycles run; the 514 x 512 Klein bottle is 2-colourable (sec. 6.3).
    const std::vector<std::pair<std::string, PolyMesh>> meshes = {{"torus 6x5", make_torus(6, 5)},
                                                                  {"torus 520x521", make_torus(520, 521)},
                                                                  {"klein 7x5", make_klein(7, 5)},
                                                                  {"klein 514x512", make_klein(514, 512)},
                                                                  {"torus 4x4", make_torus(4, 4)}};
    Strip reused;
    for (const auto& [name, poly] : meshes)
    {
        const QuadMesh mesh = test::quad_mesh(poly);
        for (const std::string strategy : {"default", "random"})
        {
            INFO(name << ", " << strategy);
            StrategyOptions o;
            o.name = strategy;
            const StrategyResult r = run_strategy(mesh, o);
            REQUIRE(r.split.cycles_after_join == 1);
            Strip fresh;
            REQUIRE(extract_strip(mesh, r.bits, fresh));
            REQUIRE(extract_strip(mesh, r.bits, reused));
            CHECK(reused.triangle_ids == fresh.triangle_ids);
            CHECK(reused.triangles == fresh.triangles);
            CHECK(reused.generalized == fresh.generalized);
            CHECK(reused.swaps == fresh.swaps);
            CHECK(reused.gl == fresh.gl);
            CHECK(verify_strip(mesh, fresh.generalized, fresh.swaps, fresh.gl, fresh.closed).empty());
            if (strategy == "default") CHECK(r.split.flips <= min_flip_set_size(mesh));
        }
    }
}

TEST_CASE("run_strategy: names, the default and reproducibility", "[strategies]")
{
    CHECK(is_strategy("default"));
    CHECK(is_strategy("cache"));
    CHECK_FALSE(is_strategy("fastest"));
    CHECK_FALSE(is_strategy(""));
    const QuadMesh mesh = test::quad_mesh(make_cube(3));
    StrategyOptions o;
    const StrategyResult d = run_strategy(mesh, o);
    CHECK(d.name == default_strategy());
    o.name = default_strategy();
    CHECK(run_strategy(mesh, o).bits == d.bits);
    o.name = "random";
    o.seed = 11;
    const StrategyResult r1 = run_strategy(mesh, o), r2 = run_strategy(mesh, o);
    CHECK(r1.bits == r2.bits);
    o.seed = 12;
    CHECK(run_strategy(mesh, o).bits != r1.bits);
}

TEST_CASE("band_diagonals: the comb keeps swaps well below random diagonals", "[strategies]")
{
    // Random diagonals swap at about 0.42 per triangle; along a comb's columns the strip
    // zigzags without swapping, so a band layout must stay far below that on a regular grid.
    const QuadMesh mesh = test::quad_mesh(make_torus(60, 60));
    Strip bands, random;
    const StrategyResult b = finish_split(mesh, band_diagonals(mesh, {11}), "bands");
    REQUIRE(extract_strip(mesh, b.bits, bands));
    std::vector<uint8_t> rb = random_diagonals(mesh.num_faces(), 5);
    hamiltonian_split(mesh, rb);
    REQUIRE(extract_strip(mesh, rb, random));
    CHECK(double(bands.num_swaps()) / bands.num_triangles() < 0.3);
    CHECK(bands.num_swaps() < random.num_swaps());
    // And it beats random diagonals' cache locality at every size.
    for (uint32_t k : {16u, 32u, 64u})
        CHECK(fifo_acmr(bands.triangles, mesh.num_vertices, k) < fifo_acmr(random.triangles, mesh.num_vertices, k));
}

TEST_CASE("cache_strategy: no grid width beats the width it keeps", "[strategies]")
{
    // The search scores each layout on its whole strip for meshes of at most 2^18 triangles,
    // so its pick must have no more misses than any width of the grid it searched.
    for (const char* name : {"torus", "cube", "genus"})
    {
        const QuadMesh mesh = test::quad_mesh(std::string(name) == "torus" ? make_torus(40, 36)
                                              : std::string(name) == "cube" ? make_cube(4)
                                                                             : make_genus(2, 3));
        for (uint32_t k : {16u, 32u, 64u})
        {
            INFO(name << " k=" << k);
            Strip strip;
            const StrategyResult r = cache_strategy(mesh, k);
            REQUIRE(extract_strip(mesh, r.bits, strip));
            const uint64_t kept = fifo_cache_misses(strip.triangles, mesh.num_vertices, k);
            for (uint32_t w : cache_width_grid(k))
            {
                const StrategyResult g = finish_split(mesh, band_diagonals(mesh, {w}), "bands");
                REQUIRE(extract_strip(mesh, g.bits, strip));
                CHECK(kept <= fifo_cache_misses(strip.triangles, mesh.num_vertices, k));
            }
        }
    }
}

TEST_CASE("band_diagonals: an explicit field source", "[strategies]")
{
    const QuadMesh mesh = test::quad_mesh(make_genus(3, 2));
    // The default source is the double sweep's far vertex: the lowest-numbered vertex of the last
    // level of a search from corner 0. Naming it gives the same layout.
    const uint32_t far = test::double_sweep_far(mesh);
    const DiagonalChoice by_default = band_diagonals(mesh, {13});
    CHECK(band_diagonals(mesh, {13, far}).bits == by_default.bits);
    // A source outside the mesh falls back to the double sweep.
    CHECK(band_diagonals(mesh, {13, mesh.num_vertices + 5}).bits == by_default.bits);
    // Another source draws other bands, still one strip with no flip (2-colourable mesh).
    const uint32_t other = mesh.corners[4 * (mesh.num_faces() / 2)];
    const StrategyResult r = finish_split(mesh, band_diagonals(mesh, {13, other}), "bands");
    CHECK(r.split.cycles_after_join == 1);
    CHECK(r.split.flips == 0);
    CHECK_FALSE(r.fell_back);
}

TEST_CASE("strip_mesh: the one-call job gives run_strategy's bits and their strip, checked", "[strategies]")
{
    std::mt19937_64 rng(77);
    for (int k = 0; k < 6; ++k)
    {
        const uint32_t n = 3 + uint32_t(rng() % 14), m = 3 + uint32_t(rng() % 14);
        const QuadMesh mesh = test::quad_mesh(test::scrambled(make_torus(n, m), rng));
        for (const std::string& name : strategy_names())
        {
            INFO(n << "x" << m << " " << name);
            StrategyOptions o;
            o.name = name;
            o.seed = uint64_t(k) + 1;
            MeshStrip got;
            REQUIRE(strip_mesh(mesh, o, got) == "");
            const StrategyResult want = run_strategy(mesh, o);
            CHECK(got.chosen.bits == want.bits);
            CHECK(got.chosen.name == want.name);
            Strip strip;
            REQUIRE(extract_strip(mesh, want.bits, strip));
            CHECK(got.strip.gl == strip.gl);
            CHECK(got.strip.generalized == strip.generalized);
            CHECK(checker::check_strip(mesh.corners, got.strip) == "");
            CHECK(got.split_ms >= 0);
            CHECK(got.strip_ms >= 0);
        }
    }
}
