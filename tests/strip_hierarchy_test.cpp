// hamstrip::subdiv::StripHierarchy, the per-level pipeline as a library call: its levels are
// OpenSubdiv's (one multi-level refine, up to the numbering of edge points), every strip is a single closed
// cover by the independent checker, its statistics are those of its strip, strategies do not disturb each
// other, limit positions nest, and bad input comes back as an error, never as a throw. Then the
// CLI on top of it: the same input and options give the same bytes.
#include "cli_support.h"
#include "test_support.h"

#include <hamstrip/strip_hierarchy.h>
#include <io/gltf_writer.h>
#include <io/mesh_reader.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <random>

namespace
{

using hamstrip::FineStrategy;
using hamstrip::PolyMesh;
namespace subdiv = hamstrip::subdiv;

PolyMesh bundled(const std::string& name)
{
    const hamstrip::io::ReadResult r =
        hamstrip::io::read_mesh(std::string(HAMSTRIP_SOURCE_DIR) + "/models/" + name);
    INFO(r.message);
    REQUIRE(r.ok);
    return r.mesh;
}

std::vector<subdiv::StripLevel> all_levels(const PolyMesh& cage, const subdiv::HierarchyOptions& o)
{
    std::vector<subdiv::StripLevel> out;
    std::string message;
    const subdiv::HierarchyError e = subdiv::build_strip_hierarchy(cage, o, out, message);
    INFO(message);
    REQUIRE(e == subdiv::HierarchyError::none);
    REQUIRE(message.empty());
    REQUIRE(out.size() == o.levels + 1);
    return out;
}

bool all_quads(const PolyMesh& m)
{
    return std::all_of(m.face_sizes.begin(), m.face_sizes.end(), [](uint32_t n) { return n == 4; });
}

// Everything one level must satisfy, against an independent refine of the cage to that level.
// `map` comes in as the coarse level's bijection (empty on level 0) and leaves as this one's.
void check_level(const subdiv::StripLevel& l, const subdiv::Level& want, std::vector<uint32_t>& map,
                 const subdiv::HierarchyOptions& o, uint32_t first_strip_level)
{
    INFO("level " << l.level);
    // Refined one level at a time, a level numbers its edge points in the order of its own
    // cage's edges, not of the multi-level refiner's: the same faces (child k of face f is face
    // 4f + k either way) with the same corners, under a bijection of the vertices that fixes the
    // coarse level's bijection (vertex children come first in both).
    REQUIRE(l.mesh.indices.size() == want.indices.size());
    CHECK(l.mesh.num_faces() == want.num_faces());
    if (!want.all_quads()) CHECK(l.mesh.face_sizes == want.face_sizes);
    CHECK(l.mesh.num_vertices() == want.num_vertices);
    REQUIRE(l.mesh.positions.size() == want.positions.size());
    std::vector<uint32_t> to_want(l.mesh.num_vertices(), hamstrip::invalid_index);
    size_t bijective = 0, fixed = 0;
    for (size_t i = 0; i < want.indices.size(); ++i)
    {
        const uint32_t a = l.mesh.indices[i], b = want.indices[i];
        if (to_want[a] == hamstrip::invalid_index) to_want[a] = b;
        bijective += to_want[a] == b;
        fixed += a < map.size() ? b == map[a] : b >= map.size();
    }
    CHECK(bijective == want.indices.size());
    CHECK(fixed == want.indices.size());
    map = to_want;
    std::sort(to_want.begin(), to_want.end());
    CHECK(std::adjacent_find(to_want.begin(), to_want.end()) == to_want.end());
    double worst = 0;
    for (size_t i = 0; i < want.indices.size(); ++i)
        for (int d = 0; d < 3; ++d)
            worst = std::max(worst, std::fabs(l.mesh.positions[3 * l.mesh.indices[i] + d] -
                                              want.positions[3 * want.indices[i] + d]));
    CHECK(worst < 1e-12 * hamstrip::io::bbox_diagonal(want.positions));
    if (l.level < first_strip_level)
    {
        CHECK(l.strips.empty());
        CHECK(l.quads.num_faces() == 0);
        return;
    }
    REQUIRE(l.strips.size() == o.strategies.size());
    CHECK(l.quads.num_faces() == l.mesh.num_faces());
    for (size_t i = 0; i < l.strips.size(); ++i)
    {
        const subdiv::LevelStrip& s = l.strips[i];
        INFO(hamstrip::fine_strategy_name(s.strategy));
        CHECK(s.strategy == o.strategies[i]);
        CHECK(checker::check_strip(l.mesh.indices, s.strip) == "");
        REQUIRE(s.split.bits.size() == l.mesh.num_faces());
        const subdiv::StripStats& t = s.stats;
        CHECK(t.triangles == 2 * l.mesh.num_faces());
        CHECK(t.swaps == s.strip.num_swaps());
        CHECK(t.flips == s.split.split.flips);
        CHECK(t.acmr16 == hamstrip::fifo_acmr(s.strip.triangles, l.mesh.num_vertices(), 16));
        CHECK(t.acmr64 == hamstrip::fifo_acmr(s.strip.triangles, l.mesh.num_vertices(), 64));
        CHECK(t.gl_indices_per_triangle == double(s.strip.gl.size()) / double(t.triangles));
        CHECK(t.has_pass_span == (l.level > first_strip_level));
        CHECK(t.inherited == (l.level > first_strip_level ? l.mesh.num_faces() / 2 : 0));
        CHECK((t.band_width > 0) == (s.strategy == FineStrategy::hier));
        if (t.has_pass_span) CHECK(t.pass_span.max >= t.pass_span.median);
    }
}

} // namespace

TEST_CASE("StripHierarchy: its levels are one multi-level refine's, each strip a verified single cycle",
          "[hierarchy]")
{
    struct Case
    {
        std::string name;
        PolyMesh cage;
        uint32_t levels;
    };
    std::vector<Case> cases = {
        {"cube", bundled("cage_cube.obj"), 3},
        {"tetrahedron (triangles)", bundled("cage_tetrahedron.obj"), 3},
        {"pentagonal prism", bundled("cage_pentagonal_prism.obj"), 2},
        {"genus 3", bundled("genus3.obj"), 1},
    };
    std::mt19937_64 rng(15);
    for (int k = 0; k < 4; ++k)
    {
        // Tori of random sizes, odd ones included (not 2-colourable on level 0).
        const uint32_t n = 3 + uint32_t(rng() % 9), m = 3 + uint32_t(rng() % 9);
        cases.push_back(
            {"torus " + std::to_string(n) + "x" + std::to_string(m), hamstrip::make_torus(n, m), 2});
    }
    for (const Case& c : cases)
    {
        INFO(c.name);
        subdiv::HierarchyOptions o;
        o.levels = c.levels;
        o.strategies.assign(hamstrip::fine_strategies().begin(), hamstrip::fine_strategies().end());
        o.verify = true;
        const std::vector<subdiv::StripLevel> levels = all_levels(c.cage, o);
        subdiv::RefineOptions ro;
        ro.levels = c.levels;
        subdiv::Hierarchy h;
        REQUIRE(subdiv::refine_uniform(c.cage, ro, h) == "");
        const uint32_t first = all_quads(c.cage) ? 0 : 1;
        std::vector<uint32_t> map;
        for (const subdiv::StripLevel& l : levels)
            check_level(l, h.levels[l.level], map, o, first);
    }
}

TEST_CASE("StripHierarchy: strategies run side by side give the bits each gives alone", "[hierarchy]")
{
    const PolyMesh cage = bundled("cage_pentagonal_prism.obj");
    subdiv::HierarchyOptions together;
    together.levels = 3;
    together.strategies.assign(hamstrip::fine_strategies().begin(), hamstrip::fine_strategies().end());
    const std::vector<subdiv::StripLevel> all = all_levels(cage, together);
    for (size_t i = 0; i < together.strategies.size(); ++i)
    {
        INFO(hamstrip::fine_strategy_name(together.strategies[i]));
        subdiv::HierarchyOptions alone = together;
        alone.strategies = {together.strategies[i]};
        const std::vector<subdiv::StripLevel> one = all_levels(cage, alone);
        for (uint32_t l = 1; l <= together.levels; ++l)
        {
            REQUIRE(one[l].strips.size() == 1);
            CHECK(one[l].strips[0].split.bits == all[l].strips[i].split.bits);
            CHECK(one[l].strips[0].strip.gl == all[l].strips[i].strip.gl);
        }
    }
}

TEST_CASE("StripHierarchy: consumed level by level, with limit positions that nest", "[hierarchy]")
{
    subdiv::HierarchyOptions o;
    o.levels = 3;
    o.limit_positions = true;
    subdiv::StripHierarchy h(bundled("cage_cube.obj"), o);
    REQUIRE(h.ok());
    std::vector<std::vector<double>> limits;
    std::vector<uint32_t> seen;
    while (h.next())
    {
        seen.push_back(h.level().level);
        REQUIRE(h.level().limit_positions.size() == h.level().mesh.positions.size());
        // A caller may take the strip and the limit positions away; the next level is unaffected.
        hamstrip::Strip taken = std::move(h.level().strips[0].strip);
        CHECK(taken.num_triangles() == 2 * h.level().mesh.num_faces());
        limits.push_back(std::move(h.level().limit_positions));
    }
    CHECK(h.ok());
    CHECK(seen == std::vector<uint32_t>{0, 1, 2, 3});
    CHECK_FALSE(h.next()); // done stays done
    // Vertex v keeps its index on every level and its limit position with it.
    const double diagonal = hamstrip::io::bbox_diagonal(limits.back());
    const std::vector<subdiv::StripLevel> plain = all_levels(bundled("cage_cube.obj"), {});
    for (size_t l = 0; l + 1 < limits.size(); ++l)
    {
        INFO("level " << l);
        CHECK(hamstrip::io::level_error(limits[l], limits.back(), diagonal) < 1e-12);
        // Not vacuous: the level's own positions are off the limit surface.
        CHECK(hamstrip::io::level_error(plain[l].mesh.positions, limits.back(), diagonal) > 1e-3);
    }
}

TEST_CASE("StripHierarchy: bad cages and options come back as errors naming the problem", "[hierarchy]")
{
    auto failed = [](PolyMesh cage, const subdiv::HierarchyOptions& o, subdiv::HierarchyError want)
    {
        subdiv::StripHierarchy h(std::move(cage), o);
        while (h.next())
        {
        }
        CHECK(h.error() == want);
        CHECK_FALSE(h.next());
        CHECK_FALSE(h.message().empty());
        return h.message();
    };
    const subdiv::HierarchyOptions defaults;

    PolyMesh open = hamstrip::make_cube(0);
    open.face_sizes.pop_back();
    open.indices.resize(open.indices.size() - 4);
    const hamstrip::Diagnostic d =
        hamstrip::validate_polygon_mesh(open.num_vertices(), open.face_sizes, open.indices);
    REQUIRE_FALSE(d.ok());
    CHECK(failed(open, defaults, subdiv::HierarchyError::invalid_cage) == d.message());

    PolyMesh two = hamstrip::make_cube(0);
    const PolyMesh other = hamstrip::make_cube(0);
    for (uint32_t i : other.indices)
        two.indices.push_back(i + two.num_vertices());
    two.face_sizes.insert(two.face_sizes.end(), other.face_sizes.begin(), other.face_sizes.end());
    two.positions.insert(two.positions.end(), other.positions.begin(), other.positions.end());
    failed(two, defaults, subdiv::HierarchyError::invalid_cage);

    subdiv::HierarchyOptions big;
    big.levels = 12;
    big.max_faces = 1000;
    const std::string m = failed(hamstrip::make_cube(0), big, subdiv::HierarchyError::too_large);
    CHECK(m.find("level 12 would have 100663296 faces") != std::string::npos);

    subdiv::HierarchyOptions deep;
    deep.levels = 16; // OpenSubdiv's 4-bit level field would make it 0
    deep.max_faces = UINT64_MAX;
    failed(hamstrip::make_cube(0), deep, subdiv::HierarchyError::bad_options);
    subdiv::HierarchyOptions none;
    none.strategies.clear();
    failed(hamstrip::make_cube(0), none, subdiv::HierarchyError::bad_options);
    none.strips = false; // refining only needs no strategy
    subdiv::StripHierarchy refine_only(hamstrip::make_cube(0), none);
    while (refine_only.next())
        CHECK(refine_only.level().strips.empty());
    CHECK(refine_only.ok());

    // A Klein bottle's windings disagree: refused unless asked for, then stripped on every level.
    subdiv::HierarchyOptions klein;
    klein.levels = 1;
    CHECK(failed(hamstrip::make_klein(6, 8), klein, subdiv::HierarchyError::invalid_cage)
              .find("allow_non_manifold") != std::string::npos);
    klein.allow_non_manifold = true;
    const std::vector<subdiv::StripLevel> k = all_levels(hamstrip::make_klein(6, 8), klein);
    CHECK(checker::check_strip(k[1].mesh.indices, k[1].strips[0].strip) == "");
}

TEST_CASE("subdiv: the same input and options give the same bytes; times stay out of files",
          "[hierarchy][cli]")
{
    using namespace clitest;
    TempDir dir;
    const std::string cage = std::string(HAMSTRIP_SOURCE_DIR) + "/models/cage_pentagonal_prism.obj";
    const uint64_t before = checksum(cage);
    auto run = [&](const std::string& tag, const std::string& extra)
    {
        const Run r =
            run_cli("subdiv '" + cage + "' --levels 3 --fine hier --json -o '" + (dir / tag).string() +
                        "' --gltf '" + (dir / (tag + ".glb")).string() + "'" + extra,
                    dir);
        INFO(r.err);
        REQUIRE(r.code == 0);
        return r.out;
    };
    // The JSON's time_ms blocks and peak memory are the only parts allowed to differ.
    auto untimed = [](const std::string& out)
    {
        nlohmann::json j = nlohmann::json::parse(out);
        j.erase("time_ms");
        j.erase("peak_rss_mb");
        for (nlohmann::json& l : j["levels"])
            l.erase("time_ms");
        return j;
    };
    const std::string a = run("a", ""), b = run("b", "");
    CHECK(untimed(a) == untimed(b));
    const std::string glb = slurp(dir / "a.glb");
    CHECK(glb.size() > 1000);
    CHECK(glb == slurp(dir / "b.glb"));
    CHECK(glb.find("time_ms") == std::string::npos);
    CHECK(glb.find("\"input\":\"cage_pentagonal_prism.obj\"") != std::string::npos); // no local path
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir / "a"))
    {
        INFO(e.path().filename().string());
        CHECK(slurp(e.path()) == slurp(dir / "b" / e.path().filename()));
        ++files;
    }
    CHECK(files == 1 + 3 * 3); // level-0.obj alone (pentagons: no strip), then obj, tris.obj and strip
    // Asked for, the times go into the levels' extras.
    run("c", " --timings-in-extras");
    CHECK(slurp(dir / "c.glb").find("time_ms") != std::string::npos);
    CHECK(checksum(cage) == before);
}
