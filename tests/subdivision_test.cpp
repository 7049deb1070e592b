// Strips on Catmull-Clark levels (lib/src/subdivision_*.cpp): every strategy gives one valid
// strip per level, parallel and orthogonal keep every inherited diagonal and end with exactly
// one U-turn, hier never breaks and needs no flip, and the metrics mean what they say.
#include "test_support.h"

#include <hamstrip/strategies.h>
#include <hamstrip/subdiv.h>
#include <hamstrip/subdivision.h>
#include <io/mesh_reader.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <sys/wait.h>

namespace
{

using namespace hamstrip;

// Levels above this many faces skip the (std::map-based) independent checker; the library's
// verify_strip still runs on them. Keeps the suite in seconds.
constexpr uint32_t checker_faces = 1u << 17;

struct Case
{
    std::string name;
    PolyMesh cage;
    bool allow_non_manifold = false; // Klein bottles: their windings cannot agree
};

PolyMesh bundled(const std::string& name)
{
    io::ReadResult r = io::read_mesh(std::string(HAMSTRIP_SOURCE_DIR) + "/models/" + name);
    INFO(r.message);
    REQUIRE(r.ok);
    return std::move(r.mesh);
}

// The connectivity of one refined level (all quads from level 1 on).
QuadMesh level_mesh(const subdiv::Level& level)
{
    QuadMesh mesh;
    const Diagnostic d = build_quad_mesh(level.num_vertices, std::span<const uint32_t>(level.indices), mesh);
    INFO("level " << level.level << ": " << d.message());
    REQUIRE(d.ok());
    return mesh;
}

// The cage refined to `levels` levels in one OpenSubdiv call.
subdiv::Hierarchy refined(const PolyMesh& cage, uint32_t levels, bool allow_non_manifold = false)
{
    subdiv::RefineOptions ro;
    ro.levels = levels;
    ro.allow_non_manifold = allow_non_manifold;
    subdiv::Hierarchy h;
    const std::string e = subdiv::refine_uniform(cage, ro, h);
    INFO(e);
    REQUIRE(e.empty());
    return h;
}

bool all_quads(const PolyMesh& m)
{
    return std::all_of(m.face_sizes.begin(), m.face_sizes.end(), [](uint32_t n) { return n == 4; });
}

// Children of coarse face f on the coarse diagonal: the child at corner k contains p_k, and it
// is inherited when the coarse diagonal passes through p_k. Checked on vertex ids (V(v) = v),
// independently of the bit convention: the child's diagonal must end at p_k.
bool child_keeps_coarse_diagonal(const QuadMesh& fine, const std::vector<uint8_t>& fine_bits, uint32_t c,
                                 uint32_t coarse_corner)
{
    const uint32_t b = fine_bits[c];
    return fine.corners[4 * c + b] == coarse_corner || fine.corners[4 * c + b + 2] == coarse_corner;
}

struct LevelCheck
{
    uint32_t u_turns = 0;
    uint32_t kept = 0, inherited = 0;
};

// Recounts from the bits alone what split_fine_level reports.
LevelCheck recount(const QuadMesh& coarse, const std::vector<uint8_t>& coarse_bits, const QuadMesh& fine,
                   const std::vector<uint8_t>& fine_bits)
{
    LevelCheck r;
    for (uint32_t f = 0; f < coarse.num_faces(); ++f)
    {
        const uint32_t d = coarse_bits[f];
        for (uint32_t k = 0; k < 4; ++k)
        {
            const uint32_t c = 4 * f + k, corner = coarse.corners[4 * f + k];
            const bool on_diagonal = (k & 1u) == d; // p_d and p_{d+2} are the diagonal's ends
            if (on_diagonal)
            {
                ++r.inherited;
                r.kept += child_keeps_coarse_diagonal(fine, fine_bits, c, corner);
            }
            else
                // A U-turn child: its diagonal runs from its coarse corner to the face point,
                // orthogonal to the coarse diagonal.
                r.u_turns += child_keeps_coarse_diagonal(fine, fine_bits, c, corner);
        }
    }
    return r;
}

void check_strip_of(const QuadMesh& mesh, const LevelSplit& s, const std::string& where)
{
    INFO(where);
    REQUIRE(s.split.cycles_after_join == 1);
    REQUIRE(count_cycles(mesh, s.bits) == 1);
    Strip strip;
    REQUIRE(extract_strip(mesh, s.bits, strip));
    CHECK(strip.num_triangles() == 2 * mesh.num_faces());
    CHECK(verify_strip(mesh, strip.generalized, strip.swaps, strip.gl, strip.closed).empty());
    if (mesh.num_faces() <= checker_faces)
    {
        const std::string problem = checker::check_strip(mesh.corners, strip);
        INFO(problem);
        CHECK(problem.empty());
    }
}

// Refines the cage to `levels` levels and runs every fine strategy down them.
void check_pipeline(const Case& c, uint32_t levels)
{
    INFO(c.name);
    const subdiv::Hierarchy h = refined(c.cage, levels, c.allow_non_manifold);
    REQUIRE(h.levels.size() == levels + 1);

    const bool quad_cage = all_quads(c.cage);
    uint64_t corners = 0;
    for (uint32_t n : c.cage.face_sizes)
        corners += n;

    std::map<FineStrategy, std::vector<uint8_t>> bits;
    std::map<FineStrategy, LevelOptions> options;
    QuadMesh coarse;
    for (uint32_t l = quad_cage ? 0 : 1; l <= levels; ++l)
    {
        const subdiv::Level& level = h.levels[l];
        // Face counts: F 4^L for a quad cage, sum(sizes) 4^(L-1) otherwise.
        const uint64_t expected = quad_cage ? uint64_t(c.cage.num_faces()) << (2 * l) : corners << (2 * (l - 1));
        CHECK(level.num_faces() == expected);
        QuadMesh mesh = level_mesh(level);
        const bool base = l == (quad_cage ? 0u : 1u);
        for (FineStrategy s : fine_strategies())
        {
            const std::string where = c.name + " level " + std::to_string(l) + " " + fine_strategy_name(s);
            INFO(where);
            LevelSplit split = base ? split_base_level(mesh, s, options[s])
                                    : split_fine_level(mesh, bits[s], s, options[s]);
            check_strip_of(mesh, split, where);
            if (!base)
            {
                const LevelCheck r = recount(coarse, bits[s], mesh, split.bits);
                CHECK(r.inherited == 2 * coarse.num_faces());
                CHECK(split.inherited == r.inherited);
                CHECK(split.inherited_kept == r.kept);
                CHECK(split.u_turns == r.u_turns);
                if (s == FineStrategy::parallel || s == FineStrategy::orthogonal)
                {
                    // The restricted set always suffices, every inherited diagonal is kept, and
                    // exactly one U-turn is left, none where the two parallel strands already
                    // form one cycle.
                    CHECK(split.widened == 0);
                    CHECK(r.kept == r.inherited);
                    CHECK(split.split.flips + 1 == split.split.cycles_before_join);
                    if (s == FineStrategy::orthogonal)
                    {
                        // One 4-triangle cycle round every coarse edge.
                        CHECK(split.split.cycles_before_join == coarse.num_edges());
                        CHECK(r.u_turns == 1);
                    }
                    else
                    {
                        CHECK(split.split.cycles_before_join <= 2);
                        CHECK(r.u_turns == (split.split.cycles_before_join == 1 ? 0u : 1u));
                    }
                }
                if (s == FineStrategy::hier)
                {
                    // Catmull-Clark levels are 2-colourable: the nested comb is one cycle as it
                    // stands, so the join over the restricted set flips nothing.
                    CHECK(split.widened == 0);
                    CHECK(split.split.flips == 0);
                    CHECK(split.steered == r.inherited - r.kept);
                }
            }
            bits[s] = std::move(split.bits);
        }
        coarse = std::move(mesh);
    }
}

std::vector<Case> generated_cases()
{
    std::vector<Case> cases;
    cases.push_back({"torus 3x3 (not 2-colourable)", make_torus(3, 3)});
    cases.push_back({"torus 4x6", make_torus(4, 6)});
    cases.push_back({"torus 5x3", make_torus(5, 3)});
    cases.push_back({"cube", make_cube(0)});
    cases.push_back({"cube level 1", make_cube(1)});
    cases.push_back({"klein 4x4", make_klein(4, 4), true});
    cases.push_back({"klein 3x5", make_klein(3, 5), true});
    cases.push_back({"genus 2", make_genus(2, 1)});
    cases.push_back({"genus 3", make_genus(3, 1)});
    return cases;
}

// Levels for the two longest tests: 4 in the Release suite, 3 under the sanitizers, where they
// took 80 s and 216 + 106 s of the CI's 25 minutes. Level 3 already runs every code path the
// per-level loop has (inherited and fresh diagonals, the restricted join, the pass span), and
// the bundled cages keep level 4 in both builds.
#if defined(HAMSTRIP_TESTS_SANITIZED)
constexpr uint32_t long_test_levels = 3;
#else
constexpr uint32_t long_test_levels = 4;
#endif

} // namespace

TEST_CASE("subdivision: every strategy gives one valid strip per level on generated meshes", "[subdivision]")
{
    for (const Case& c : generated_cases())
        check_pipeline(c, long_test_levels);
}

TEST_CASE("subdivision: bundled cages, including triangle and pentagon cages from level 1", "[subdivision]")
{
    for (const char* name : {"cage_cube.obj", "cage_tetrahedron.obj", "cage_icosahedron.obj",
                             "cage_pentagonal_prism.obj"})
        check_pipeline({name, bundled(name)}, 4);
}

namespace
{

// The closed shapes of OpenSubdiv's regression suite whose position in the sorted listing has
// the given parity, through the whole pipeline. Two halves, so that ctest runs them on two cores
// (the suite is the longest test: about 5 minutes under the sanitizers at level 4). Returns how
// many shapes refine_uniform accepted.
uint32_t check_osd_regression_half(uint32_t parity)
{
    uint32_t tried = 0, index = 0;
    for (const auto& path : test::shared_models("osd_regression"))
    {
        if (index++ % 2 != parity) continue;
        io::ReadResult r = io::read_mesh(path.string());
        if (!r.ok) continue;
        // Only what refine_uniform accepts as a cage: closed, connected, manifold.
        subdiv::RefineOptions probe;
        probe.levels = 1;
        subdiv::Hierarchy h;
        if (!subdiv::refine_uniform(r.mesh, probe, h).empty()) continue;
        ++tried;
        check_pipeline({path.filename().string(), std::move(r.mesh)}, long_test_levels);
    }
    return tried;
}

bool have_osd_regression()
{
    return std::filesystem::is_directory(std::filesystem::path(HAMSTRIP_SHARED_MODELS) / "osd_regression");
}

} // namespace

// The suite has about 30 closed, connected shapes, so each half holds at least 10.
TEST_CASE("subdivision: closed shapes of OpenSubdiv's regression suite: even half", "[subdivision]")
{
    const uint32_t tried = check_osd_regression_half(0);
    if (have_osd_regression()) CHECK(tried >= 10);
}

TEST_CASE("subdivision: closed shapes of OpenSubdiv's regression suite: odd half", "[subdivision]")
{
    const uint32_t tried = check_osd_regression_half(1);
    if (have_osd_regression()) CHECK(tried >= 10);
}

TEST_CASE("subdivision: the fine level field is the coarse one doubled", "[subdivision]")
{
    for (const Case& c : generated_cases())
    {
        INFO(c.name);
        const subdiv::Hierarchy h = refined(c.cage, 3, c.allow_non_manifold);
        const uint32_t source = c.cage.num_vertices() / 2; // any coarse vertex keeps its index
        QuadMesh coarse = test::quad_mesh({h.levels[0].positions, std::vector<uint32_t>(c.cage.num_faces(), 4),
                                           h.levels[0].indices});
        std::vector<uint32_t> field = vertex_levels(coarse, source);
        for (uint32_t l = 1; l <= 3; ++l)
        {
            const QuadMesh fine = level_mesh(h.levels[l]);
            const std::vector<uint32_t> nested = nested_field(fine, field);
            field = vertex_levels(fine, source);
            CHECK(nested == field);
        }
    }
}

TEST_CASE("subdivision: fine connectivity derived from the coarse level", "[subdivision]")
{
    for (const Case& c : generated_cases())
    {
        INFO(c.name);
        const subdiv::Hierarchy h = refined(c.cage, 2, c.allow_non_manifold);
        QuadMesh coarse = test::quad_mesh(c.cage);
        for (uint32_t l = 1; l <= 2; ++l)
        {
            const subdiv::Level& level = h.levels[l];
            QuadMesh built = level_mesh(level), derived;
            REQUIRE(refine_connectivity(coarse, std::vector<uint32_t>(level.indices), level.num_vertices, derived));
            CHECK(derived.corners == built.corners);
            CHECK(derived.twin == built.twin);
            CHECK(derived.num_edges() == built.num_edges());
            for (uint32_t e = 0; e < derived.num_edges(); ++e)
                CHECK(derived.edge[derived.edge_halfedge[e]] == e);
            // Same splits and strips on either connectivity.
            std::vector<uint8_t> a = test::random_bits(built.num_faces(), l), b = a;
            const SplitStats sa = hamiltonian_split(built, a), sb = hamiltonian_split(derived, b);
            CHECK(a == b);
            CHECK(sa.flips == sb.flips);
            Strip x, y;
            REQUIRE(extract_strip(built, a, x));
            REQUIRE(extract_strip(derived, b, y));
            CHECK(x.generalized == y.generalized);
            CHECK(x.gl == y.gl);

            // A level whose corners break the child rule is refused, not mis-connected.
            std::vector<uint32_t> rotated(level.indices);
            std::rotate(rotated.begin(), rotated.begin() + 1, rotated.begin() + 4);
            QuadMesh bad;
            CHECK_FALSE(refine_connectivity(coarse, std::move(rotated), level.num_vertices, bad));
            coarse = std::move(built);
        }
    }
}

TEST_CASE("subdivision: parallel is not local, hier is", "[subdivision]")
{
    // Cube level 1 as the cage, levels 1-3: 6144 faces at the end.
    const subdiv::Hierarchy h = refined(make_cube(1), 3);
    std::map<FineStrategy, std::vector<uint8_t>> bits;
    std::map<FineStrategy, LevelOptions> options;
    for (uint32_t l = 0; l <= 3; ++l)
    {
        const QuadMesh mesh = level_mesh(h.levels[l]);
        for (FineStrategy s : {FineStrategy::parallel, FineStrategy::orthogonal, FineStrategy::hier})
        {
            LevelSplit split = l == 0 ? split_base_level(mesh, s, options[s]) : split_fine_level(mesh, bits[s], s, options[s]);
            if (l > 0)
            {
                Strip strip;
                REQUIRE(extract_strip(mesh, split.bits, strip));
                const PassSpan span = pass_span(strip, bits[s], split.bits);
                const double T = strip.num_triangles();
                INFO(fine_strategy_name(s) << " level " << l << " median " << span.median << " p75 " << span.p75);
                if (s == FineStrategy::hier)
                {
                    CHECK(span.median <= 32);
                    CHECK(span.p75 <= 128);
                    CHECK(double(split.inherited_kept) >= 0.75 * split.inherited);
                }
                else
                    // One U-turn: a coarse triangle's two passes lie about T/2 - 2t apart.
                    CHECK(span.median >= T / 8);
            }
            bits[s] = std::move(split.bits);
        }
    }
}

TEST_CASE("subdivision: pass span counts four fine triangles per coarse triangle", "[subdivision]")
{
    // coarse_triangle_of must map exactly four fine triangles to every coarse triangle, and for
    // kept inherited diagonals those four lie inside it: they use only the coarse triangle's
    // corners, the face point, and edge points of its two sides.
    const PolyMesh cage = make_torus(4, 4);
    const subdiv::Hierarchy h = refined(cage, 1);
    const QuadMesh coarse = test::quad_mesh(cage);
    const QuadMesh fine = level_mesh(h.levels[1]);
    const std::vector<uint8_t> cb = test::random_bits(coarse.num_faces(), 7);
    for (FineStrategy s : {FineStrategy::parallel, FineStrategy::orthogonal})
    {
        LevelOptions o;
        const LevelSplit split = split_fine_level(fine, cb, s, o);
        std::vector<uint32_t> count(2 * coarse.num_faces(), 0);
        for (uint32_t t = 0; t < 2 * fine.num_faces(); ++t)
        {
            const uint32_t ct = coarse_triangle_of(t, cb, split.bits);
            ++count.at(ct);
            // The coarse triangle's corners: triangle 2f holds corners b, b+1, b+2.
            const uint32_t f = ct >> 1, b = cb[f], first = (ct & 1u) ? b + 2 : b;
            std::set<uint32_t> allowed;
            for (uint32_t k = 0; k < 3; ++k)
                allowed.insert(coarse.corners[4 * f + ((first + k) & 3u)]);
            uint32_t tri0[3], tri1[3];
            face_triangles(fine, t >> 1, split.bits[t >> 1], tri0, tri1);
            const uint32_t* tri = (t & 1u) ? tri1 : tri0;
            for (int i = 0; i < 3; ++i)
                if (tri[i] < coarse.num_vertices) CHECK(allowed.count(tri[i]) == 1);
        }
        for (uint32_t n : count)
            CHECK(n == 4);
    }
}

TEST_CASE("subdivision: hamstrip subdiv writes every level and refuses bad cages", "[subdivision]")
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hamstrip_subdiv_test";
    std::filesystem::remove_all(dir);
    const std::string cli = HAMSTRIP_CLI;
    const std::string cage = std::string(HAMSTRIP_SOURCE_DIR) + "/models/cage_tetrahedron.obj";
    auto run = [&](const std::string& args) {
        const int rc = std::system((cli + " subdiv " + args + " >/dev/null 2>&1").c_str());
        return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    };
    CHECK(run(cage + " --levels 2 --fine all -o " + dir.string()) == 0);
    for (const char* f : {"level-0.obj", "level-1.obj", "level-2.obj", "level-1.hier.strip", "level-2.hier.tris.obj",
                          "level-2.orthogonal.strip", "level-2.native.strip"})
        CHECK(std::filesystem::exists(dir / f));
    CHECK_FALSE(std::filesystem::exists(dir / "level-0.hier.strip")); // a triangle cage: strips from level 1
    CHECK(run(cage + " --levels 1 --fine hier -o " + (dir / "one").string()) == 0);
    CHECK(std::filesystem::exists(dir / "one" / "level-1.strip"));

    // Bad input: missing file (2), open surface (3), too large (7), unknown strategy (1).
    CHECK(run((dir / "missing.obj").string() + " --levels 1") == 2);
    {
        std::ofstream open_quad(dir / "open.obj");
        open_quad << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    }
    CHECK(run((dir / "open.obj").string() + " --levels 1") == 3);
    CHECK(run(cage + " --levels 12 --max-faces 1000") == 7);
    CHECK(run(cage + " --levels 1 --fine sideways") == 1);
    std::filesystem::remove_all(dir);
}
