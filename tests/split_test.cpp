// The Hamiltonian split on every family of closed quad meshes: one closed cycle of 2F
// triangles, each quad covered by its two halves, flips = cycles - 1 (paper, sec. 4-5).
#include "test_support.h"

#include <io/mesh_reader.h>

using namespace hamstrip;

TEST_CASE("hamiltonian_split: every n x m torus, 3 <= n, m <= 12", "[split]")
{
    for (uint32_t n = 3; n <= 12; ++n)
        for (uint32_t m = 3; m <= 12; ++m)
        {
            INFO("torus " << n << " x " << m);
            const QuadMesh mesh = test::quad_mesh(make_torus(n, m));
            test::split_and_check(mesh, test::random_bits(mesh.num_faces(), 100 * n + m));
            // All-zero bits are the worst case for cycle count (one per row or column family).
            test::split_and_check(mesh, std::vector<uint8_t>(mesh.num_faces(), 0));
        }
}

TEST_CASE("hamiltonian_split: cube levels 0 to 5", "[split]")
{
    for (uint32_t level = 0; level <= 5; ++level)
    {
        INFO("cube level " << level);
        const PolyMesh cube = make_cube(level);
        CHECK(cube.num_vertices() == 6u * (1u << (2 * level)) + 2u);
        const QuadMesh mesh = test::quad_mesh(cube);
        test::split_and_check(mesh, test::random_bits(mesh.num_faces(), level));
    }
}

TEST_CASE("hamiltonian_split: Klein bottles", "[split]")
{
    for (uint32_t n : {3u, 4u, 5u, 8u, 11u})
        for (uint32_t m : {3u, 4u, 6u, 9u})
        {
            INFO("klein " << n << " x " << m);
            const QuadMesh mesh = test::quad_mesh(make_klein(n, m));
            CHECK_FALSE(analyze_mesh(mesh).orientable);
            test::split_and_check(mesh, test::random_bits(mesh.num_faces(), 7 * n + m));
        }
}

TEST_CASE("hamiltonian_split: genus 2, 3 and 5 surfaces", "[split]")
{
    for (uint32_t g : {2u, 3u, 5u})
    {
        INFO("genus " << g);
        const QuadMesh mesh = test::quad_mesh(make_genus(g, 2));
        const MeshReport r = analyze_mesh(mesh);
        CHECK(r.genus == int64_t(g));
        test::split_and_check(mesh, test::random_bits(mesh.num_faces(), g));
    }
}

TEST_CASE("hamiltonian_split: 100 random seeds on several meshes", "[split]")
{
    const std::vector<PolyMesh> meshes = {make_torus(7, 9), make_torus(16, 16), make_cube(3), make_klein(6, 7),
                                          make_genus(3, 1)};
    for (size_t i = 0; i < meshes.size(); ++i)
    {
        const QuadMesh mesh = test::quad_mesh(meshes[i]);
        for (uint64_t seed = 0; seed < 100; ++seed)
        {
            INFO("mesh " << i << " seed " << seed);
            test::split_and_check(mesh, test::random_bits(mesh.num_faces(), seed * 7919 + i));
        }
    }
}

// The triangle cycles of a split, counted by walking them (no union-find): each walk enters
// a triangle across one original edge and leaves across the other, as extract_strip does.
static uint32_t cycles_by_walking(const QuadMesh& mesh, const std::vector<uint8_t>& bits)
{
    const uint32_t nf = mesh.num_faces();
    std::vector<uint8_t> seen(2 * size_t(nf), 0);
    auto triangle_of = [&](uint32_t h) { return 2 * (h >> 2) + (((h - (bits[h >> 2] & 1u)) & 3u) >> 1); };
    uint32_t cycles = 0;
    for (uint32_t t = 0; t < 2 * nf; ++t)
    {
        if (seen[t]) continue;
        ++cycles;
        const uint32_t f = t >> 1, b = bits[f] & 1u;
        uint32_t h = 4 * f + ((b + 2 * (t & 1u)) & 3u); // an original edge of triangle t
        while (!seen[triangle_of(h)])
        {
            seen[triangle_of(h)] = 1;
            h = mesh.twin[(bits[h >> 2] & 1u) ? h ^ 3u : h ^ 1u];
        }
    }
    return cycles;
}

TEST_CASE("count_cycles and cycles_before_join equal the cycles found by walking", "[split]")
{
    std::vector<PolyMesh> meshes = {make_cube(0), make_cube(2), make_klein(5, 4), make_klein(8, 9),
                                    make_genus(2, 1), make_genus(3, 2)};
    for (uint32_t n = 3; n <= 9; n += 2)
        for (uint32_t m = 3; m <= 10; m += 3)
            meshes.push_back(make_torus(n, m));
    for (size_t i = 0; i < meshes.size(); ++i)
    {
        const QuadMesh mesh = test::quad_mesh(meshes[i]);
        const uint32_t nf = mesh.num_faces();
        for (uint64_t seed = 0; seed < 22; ++seed)
        {
            INFO("mesh " << i << " seed " << seed);
            // Seeds 0 and 1 are the constant bits, which give the most cycles.
            std::vector<uint8_t> bits = seed < 2 ? std::vector<uint8_t>(nf, uint8_t(seed))
                                                 : test::random_bits(nf, 31 * seed + i);
            const uint32_t walked = cycles_by_walking(mesh, bits);
            CHECK(count_cycles(mesh, bits) == walked);
            const SplitStats st = hamiltonian_split(mesh, bits);
            CHECK(st.cycles_before_join == walked);
            CHECK(st.flips + 1 == walked);
            CHECK(cycles_by_walking(mesh, bits) == 1);
        }
    }
}

TEST_CASE("hamiltonian_split: a restricted flip set that is too small is reported", "[split]")
{
    // All-zero bits on a 6 x 6 torus give several cycles; an empty-but-explicit S cannot join
    // them, and the split must say so rather than pretend.
    const QuadMesh mesh = test::quad_mesh(make_torus(6, 6));
    std::vector<uint8_t> bits(mesh.num_faces(), 0);
    const uint32_t before = count_cycles(mesh, bits);
    REQUIRE(before > 1);
    const std::vector<uint32_t> only_face_0 = {0};
    const SplitStats st = hamiltonian_split(mesh, bits, only_face_0);
    CHECK(st.cycles_before_join == before);
    CHECK(st.cycles_after_join == before - st.flips);
    CHECK(st.cycles_after_join > 1);
    Strip strip;
    CHECK_FALSE(extract_strip(mesh, bits, strip));
}

TEST_CASE("extract_strip: GL strip indices are T + 2 + swaps", "[split]")
{
    const QuadMesh mesh = test::quad_mesh(make_torus(10, 10));
    Strip strip;
    test::split_and_check(mesh, test::random_bits(mesh.num_faces(), 3), &strip);
    CHECK(strip.gl.size() == size_t(strip.num_triangles()) + 2 + strip.num_swaps());
}

TEST_CASE("hamiltonian_split: every mesh of ../shared/models/closed_quad", "[split][shared]")
{
    const auto files = test::shared_models("closed_quad");
    for (const auto& path : files)
    {
        INFO(path.string());
        const hamstrip::io::ReadResult r = hamstrip::io::read_mesh(path.string());
        INFO(r.message);
        REQUIRE(r.ok);
        const QuadMesh mesh = test::quad_mesh(r.mesh);
        for (uint64_t seed = 0; seed < 5; ++seed)
            test::split_and_check(mesh, random_diagonals(mesh.num_faces(), seed));
    }
}


TEST_CASE("verify_strip: a strip that runs twice around half of every quad is rejected", "[split]")
{
    // On a 4 x 6 torus with parallel diagonals the split has two cycles, each holding exactly
    // one triangle of every quad. Walking one of them twice gives 2F triangles, every quad
    // "covered twice", consecutive triangles sharing original edges and the strip closing on
    // itself: everything but a Hamiltonian cover. Both verifiers must see that each quad's
    // two triangles are the same half.
    const QuadMesh mesh = test::quad_mesh(make_torus(4, 6));
    const uint32_t nf = mesh.num_faces();
    bool found = false;
    for (uint8_t b : {0, 1})
    {
        Strip s;
        if (!test::doubled_half_cycle(mesh, b, s)) continue;
        found = true;
        REQUIRE(s.generalized.size() == 2 * nf + 2);
        REQUIRE(s.swaps.size() == 2 * nf - 1);
        // Its first half holds one triangle of each quad: three of the quad's corners.
        std::vector<uint32_t> per_face(nf, 0);
        for (uint32_t t = 0; t < nf; ++t)
            for (uint32_t f = 0; f < nf; ++f)
            {
                const uint32_t* c = mesh.corners.data() + 4 * f;
                uint32_t in = 0;
                for (uint32_t k = 0; k < 4; ++k)
                    for (uint32_t i = 0; i < 3; ++i)
                        in += c[k] == s.triangles[3 * t + i];
                per_face[f] += in == 3;
            }
        CHECK(std::all_of(per_face.begin(), per_face.end(), [](uint32_t n) { return n == 1; }));
        const std::string verdict = verify_strip(mesh, s.generalized, s.swaps, s.gl, s.closed);
        INFO(verdict);
        CHECK_FALSE(verdict.empty());
        CHECK_FALSE(verify_strip(mesh, s.generalized, s.swaps, {}, s.closed).empty());
        const std::string problem = checker::check_strip(mesh.corners, s);
        INFO(problem);
        CHECK_FALSE(problem.empty());
        // The same encoder on the joined split's single cycle gives a strip both accept.
        std::vector<uint8_t> joined(nf, b);
        hamiltonian_split(mesh, joined);
        uint32_t h_start = 0;
        const std::vector<checker::Tri> whole = test::one_cycle(mesh, joined, h_start);
        REQUIRE(whole.size() == 2 * nf);
        const Strip good = test::encode_strip(mesh, whole, h_start);
        CHECK(verify_strip(mesh, good.generalized, good.swaps, good.gl, good.closed).empty());
        CHECK(checker::check_strip(mesh.corners, good).empty());
    }
    CHECK(found);
}

TEST_CASE("hamiltonian_split: the two-quad pillow, whose quads share all four vertices", "[split]")
{
    // The smallest closed quad mesh: a sphere of two faces on the same four vertices, opposite
    // windings. Every triangle's vertex set belongs to both quads, the case where the verifiers'
    // lookup by vertices is ambiguous; every start must still give one strip both accept.
    const std::vector<uint32_t> quads = {0, 1, 2, 3, 3, 2, 1, 0};
    QuadMesh mesh;
    REQUIRE(build_quad_mesh(4, std::span<const uint32_t>(quads), mesh).ok());
    CHECK(mesh.num_edges() == 4);
    for (uint8_t b0 : {0, 1})
        for (uint8_t b1 : {0, 1})
        {
            INFO("bits " << int(b0) << int(b1));
            test::split_and_check(mesh, {b0, b1});
        }
}

TEST_CASE("verify_strip: a projective plane of three quads, where two faces share three vertices", "[split]")
{
    // Found by the core fuzzer: three quads on four vertices, closed, edge-manifold and
    // non-orientable (V - E + F = 4 - 6 + 3 = 1). Faces 0 and 1 share the vertex set {0, 2, 3}
    // (and faces 0 and 2 the set {0, 1, 3}), so a triangle's vertices fit two faces, and a
    // verifier that places each triangle in the first free face that fits refused a valid strip.
    // Every diagonal choice, under relabelled vertices and rotated faces, must give one strip
    // that both verifiers accept; a strip with one swap bit changed must be refused.
    const std::vector<uint32_t> base = {0, 1, 2, 3, 2, 3, 1, 0, 1, 2, 0, 3};
    std::mt19937_64 rng(2026);
    for (int trial = 0; trial < 24; ++trial)
    {
        std::vector<uint32_t> label = {0, 1, 2, 3};
        std::vector<uint32_t> quads(base.size());
        if (trial > 0) std::shuffle(label.begin(), label.end(), rng);
        for (uint32_t f = 0; f < 3; ++f)
        {
            const uint32_t r = trial > 0 ? uint32_t(rng() % 4) : 0;
            for (uint32_t k = 0; k < 4; ++k)
                quads[4 * f + k] = label[base[4 * f + (k + r) % 4]];
        }
        QuadMesh mesh;
        REQUIRE(build_quad_mesh(4, std::span<const uint32_t>(quads), mesh).ok());
        const MeshReport report = analyze_mesh(mesh);
        REQUIRE(report.euler == 1);
        REQUIRE_FALSE(report.orientable);
        for (uint32_t pattern = 0; pattern < 8; ++pattern)
        {
            INFO("trial " << trial << " bits " << pattern);
            const std::vector<uint8_t> bits = {uint8_t(pattern & 1u), uint8_t((pattern >> 1) & 1u),
                                               uint8_t((pattern >> 2) & 1u)};
            Strip strip;
            test::split_and_check(mesh, bits, &strip);
            for (size_t i = 0; i < strip.swaps.size(); ++i)
            {
                std::vector<uint8_t> swaps = strip.swaps;
                swaps[i] ^= 1u;
                CHECK_FALSE(verify_strip(mesh, strip.generalized, swaps, {}, true).empty());
            }
        }
    }
}
