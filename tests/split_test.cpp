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

namespace
{

// The triangles of the cycle of `bits` through face 0, walked as extract_strip walks (entering
// each triangle across one original edge and leaving across the other), in quad winding, with
// the halfedge each was entered by. The walk stops where it started: a cycle of one split
// that need not cover the whole mesh.
std::vector<checker::Tri> one_cycle(const QuadMesh& mesh, const std::vector<uint8_t>& bits, uint32_t& h_start)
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
Strip encode(const QuadMesh& mesh, const std::vector<checker::Tri>& tris, uint32_t h_start)
{
    Strip s;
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

} // namespace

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
        const std::vector<uint8_t> bits(nf, b);
        if (count_cycles(mesh, bits) != 2) continue;
        uint32_t h_start = 0;
        const std::vector<checker::Tri> half = one_cycle(mesh, bits, h_start);
        if (half.size() != nf) continue;
        found = true;
        std::vector<checker::Tri> twice = half;
        twice.insert(twice.end(), half.begin(), half.end());
        const Strip s = encode(mesh, twice, h_start);
        REQUIRE(s.generalized.size() == 2 * nf + 2);
        REQUIRE(s.swaps.size() == 2 * nf - 1);
        // The walk is a valid strip in every other respect: one half of each quad, a cycle.
        std::vector<uint32_t> per_face(nf, 0);
        for (const checker::Tri& t : half)
            for (uint32_t f = 0; f < nf; ++f)
            {
                const uint32_t* c = mesh.corners.data() + 4 * f;
                uint32_t in = 0;
                for (uint32_t k = 0; k < 4; ++k)
                    in += c[k] == t[0] || c[k] == t[1] || c[k] == t[2];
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
        // The same encoder on the split's own single cycle gives a strip both accept.
        std::vector<uint8_t> joined = bits;
        hamiltonian_split(mesh, joined);
        const std::vector<checker::Tri> whole = one_cycle(mesh, joined, h_start);
        REQUIRE(whole.size() == 2 * nf);
        const Strip good = encode(mesh, whole, h_start);
        CHECK(verify_strip(mesh, good.generalized, good.swaps, good.gl, good.closed).empty());
        CHECK(checker::check_strip(mesh.corners, good).empty());
    }
    CHECK(found);
}
