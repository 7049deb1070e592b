// The hamstrip CLI end to end: strip + verify on generated and shared meshes, and a clear
// one-line error, a documented exit code and no output file for each kind of bad input.
#include "test_support.h"

#include <io/mesh_reader.h>
#include <io/strip_file.h>

#include "cli_support.h"

#include <nlohmann/json.hpp>

#include <map>

using namespace clitest;
namespace fs = std::filesystem;

TEST_CASE("cli strip and verify: generated meshes give one closed strip that verify accepts", "[cli]")
{
    TempDir dir;
    const std::vector<std::pair<std::string, std::string>> gens = {
        {"torus 7 9", "torus"}, {"cube 3", "cube"}, {"klein 6 9", "klein"}, {"genus 3", "genus"}};
    for (const auto& [args, name] : gens)
    {
        INFO(args);
        const std::string mesh = (dir / (name + ".obj")).string();
        REQUIRE(run_cli("gen " + args + " -o '" + mesh + "'", dir).code == 0);
        const std::string obj = (dir / (name + ".tris.obj")).string(), strip = (dir / (name + ".strip")).string();
        const Run s = run_cli("strip '" + mesh + "' -o '" + obj + "' --strip '" + strip + "' --json --seed 5", dir);
        INFO(s.err);
        REQUIRE(s.code == 0);
        const nlohmann::json j = nlohmann::json::parse(s.out);
        const hamstrip::io::ReadResult in = hamstrip::io::read_mesh(mesh);
        REQUIRE(in.ok);
        CHECK(j["mesh"]["faces"] == in.mesh.num_faces());
        CHECK(j["strip"]["triangles"] == 2 * in.mesh.num_faces());
        CHECK(j["strip"]["strips"] == 1);
        CHECK(j["strip"]["flips"].get<uint32_t>() + 1 == j["strip"]["cycles_before_join"].get<uint32_t>());
        for (const char* k : {"load", "connectivity", "split", "strip", "total"})
            CHECK(j["time_ms"].contains(k));
        CHECK(run_cli("verify '" + mesh + "' '" + strip + "'", dir).code == 0);

        // The ACMR reported equals an independent recount over the triangles written to OUT.obj.
        const hamstrip::io::ReadResult tris = hamstrip::io::read_mesh(obj);
        INFO(tris.message);
        REQUIRE(tris.ok);
        CHECK(tris.mesh.num_faces() == 2 * in.mesh.num_faces());
        for (uint32_t k : {16u, 32u, 64u})
        {
            // A FIFO recount written out longhand: a deque of the last k distinct loads.
            std::vector<uint32_t> fifo;
            uint64_t misses = 0;
            for (uint32_t v : tris.mesh.indices)
                if (std::find(fifo.begin(), fifo.end(), v) == fifo.end())
                {
                    ++misses;
                    fifo.push_back(v);
                    if (fifo.size() > k) fifo.erase(fifo.begin());
                }
            CHECK(j["strip"]["acmr"][std::to_string(k)].get<double>() ==
                  Approx(double(misses) / double(tris.mesh.num_faces())).epsilon(1e-12));
        }
    }
}

TEST_CASE("cli verify: a corrupted strip is rejected with exit code 5", "[cli]")
{
    TempDir dir;
    const std::string mesh = (dir / "t.obj").string(), strip = (dir / "t.strip").string();
    REQUIRE(run_cli("gen torus 6 6 -o '" + mesh + "'", dir).code == 0);
    REQUIRE(run_cli("strip '" + mesh + "' --strip '" + strip + "'", dir).code == 0);
    std::string text = slurp(strip);
    // Flip one swap bit: the decoded window then walks across a diagonal or misses a quad.
    const size_t at = text.find("swaps ") + 6 + 10;
    text[at] = text[at] == '0' ? '1' : '0';
    const std::string bad = (dir / "bad.strip").string();
    write_text(bad, text);
    const Run r = run_cli("verify '" + mesh + "' '" + bad + "'", dir);
    CHECK(r.code == 5);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("bad.strip") != std::string::npos);
}

TEST_CASE("cli verify: a strip that runs twice around half of every quad is rejected", "[cli]")
{
    // Closed, 2F triangles, two per quad, consecutive ones sharing original edges: only the
    // cover is wrong (each quad's two triangles are the same half; tests/test_support.h).
    TempDir dir;
    const std::string mesh = (dir / "t.obj").string(), bad = (dir / "half.strip").string();
    REQUIRE(run_cli("gen torus 4 6 -o '" + mesh + "'", dir).code == 0);
    const hamstrip::io::ReadResult r = hamstrip::io::read_mesh(mesh);
    REQUIRE(r.ok);
    const hamstrip::QuadMesh quads = test::quad_mesh(r.mesh);
    hamstrip::Strip s;
    REQUIRE((test::doubled_half_cycle(quads, 0, s) || test::doubled_half_cycle(quads, 1, s)));
    write_text(bad, hamstrip::io::format_strip({s.num_vertices, s.closed, s.generalized, s.swaps, s.gl}));
    const Run v = run_cli("verify '" + mesh + "' '" + bad + "'", dir);
    CHECK(v.code == 5);
    CHECK(lines(v.err) == 1);
    CHECK(v.err.find("half.strip") != std::string::npos);
}

TEST_CASE("cli strip: bad input gets one line naming the file and the element, and no output", "[cli]")
{
    TempDir dir;
    // The cube: 8 vertices, 6 quads (1-based OBJ).
    const std::string verts = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
    const std::string cube_faces = "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    struct Case
    {
        std::string name, text;
        int code;
        std::string must_mention;
    };
    const std::vector<Case> cases = {
        // A triangle, an open box and two cubes are valid since issue 16: see the last test cases.
        {"fin.obj", verts + "v 2 0 0\nv 2 0 1\n" + cube_faces + "f 1 2 9 10\n", 3, "non-manifold edge (0,1)"},
        {"range.obj", verts + cube_faces + "f 1 2 3 99\n", 2, "99"},
    };
    for (const Case& c : cases)
    {
        INFO(c.name);
        const fs::path in = dir / c.name;
        write_text(in, c.text);
        const std::string before = slurp(in);
        const fs::path obj = dir / "out.obj", strip = dir / "out.strip";
        const Run r =
            run_cli("strip '" + in.string() + "' -o '" + obj.string() + "' --strip '" + strip.string() + "'", dir);
        INFO(r.err);
        CHECK(r.code == c.code);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find(c.name) != std::string::npos);
        CHECK(r.err.find(c.must_mention) != std::string::npos);
        CHECK_FALSE(fs::exists(obj));
        CHECK_FALSE(fs::exists(strip));
        CHECK(slurp(in) == before); // the input is never modified
    }
    SECTION("an unreadable or missing file")
    {
        const Run r = run_cli("strip '" + (dir / "missing.obj").string() + "'", dir);
        CHECK(r.code == 2);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find("missing.obj") != std::string::npos);
    }
    SECTION("a usage error")
    {
        const Run r = run_cli("strip", dir);
        CHECK(r.code == 1);
    }
}

TEST_CASE("cli policies: --components each and --subdivide-first turn refusals into strips", "[cli]")
{
    TempDir dir;
    const fs::path bad = fs::path(HAMSTRIP_SOURCE_DIR) / "tests" / "data" / "bad";
    SECTION("two components: without the flag one .strip v2 of two strips; with it, one verified strip each")
    {
        const std::string in = (bad / "two_components.obj").string(), strip = (dir / "tc.strip").string();
        const Run whole = run_cli("strip '" + in + "' --strip '" + strip + "' --json", dir);
        REQUIRE(whole.code == 0);
        CHECK(nlohmann::json::parse(whole.out)["strip"]["strips"] == 2);
        CHECK(slurp(strip).rfind("hamstrip-strip 2\n", 0) == 0);
        CHECK(run_cli("verify '" + in + "' '" + strip + "'", dir).code == 0);
        fs::remove(strip);
        const Run r = run_cli("strip '" + in + "' --components each --strip '" + strip + "' --json", dir);
        REQUIRE(r.code == 0);
        const nlohmann::json j = nlohmann::json::parse(r.out);
        CHECK(j["strip"]["strips"] == 2);
        CHECK(j["mesh"]["components"] == 2);
        CHECK(j["parts"].size() == 2);
        CHECK(fs::exists(dir / "tc.0.strip"));
        CHECK(fs::exists(dir / "tc.1.strip"));
        CHECK_FALSE(fs::exists(strip));
        CHECK(run_cli("verify '" + in + "' '" + strip + "' --components each", dir).code == 0);
        // Each part's strip alone does not cover the whole mesh.
        CHECK(run_cli("verify '" + in + "' '" + (dir / "tc.0.strip").string() + "'", dir).code == 5);
    }
    SECTION("a triangle/quad pyramid: stripped as it is; with the flag, its level 1 is stripped")
    {
        const std::string in = (bad / "mixed_tri_quad.off").string(), strip = (dir / "p.strip").string();
        const Run direct = run_cli("strip '" + in + "' --strip '" + strip + "'", dir);
        REQUIRE(direct.code == 0);
        CHECK(run_cli("verify '" + in + "' '" + strip + "'", dir).code == 0);
        const Run r = run_cli("strip '" + in + "' --subdivide-first --strip '" + strip + "' --json", dir);
        REQUIRE(r.code == 0);
        const nlohmann::json j = nlohmann::json::parse(r.out);
        CHECK(j["mesh"]["faces"] == 16); // 4 triangles * 3 + 1 quad * 4 children
        CHECK(run_cli("verify '" + in + "' '" + strip + "' --subdivide-first", dir).code == 0);
        CHECK(run_cli("verify '" + in + "' '" + strip + "'", dir).code == 5); // level 1's vertices
    }
}

TEST_CASE("cli scale: a small run writes rows that add up, a median process and its spread", "[cli]")
{
    // No timing is asserted (speed belongs to the benchmark's own documents); only that the
    // report is consistent with itself: each row's ns per triangle is its stage times over 2F,
    // lies within its processes' spread, and the linearity table is written.
    TempDir dir;
    const std::string out = (dir / "scale.md").string();
    const Run r = run_cli("scale --max-faces 10000 --reps 3 --min-warm-ms 30 --out '" + out + "'", dir);
    REQUIRE(r.code == 0);
    const nlohmann::json rows = nlohmann::json::parse(slurp(dir / "scale.json"));
    REQUIRE(rows.size() == 2); // the 100 x 100 torus, random and default
    for (const auto& row : rows)
    {
        INFO(row.dump());
        const double faces = row["faces"].get<double>();
        CHECK(faces == 10000);
        const double sum = row["connectivity_ms"].get<double>() + row["split_ms"].get<double>() +
                           row["strip_ms"].get<double>();
        CHECK(row["ns_per_triangle"].get<double>() == Approx(sum * 1e6 / (2 * faces)));
        CHECK(row["processes"].get<unsigned>() == 7);
        // More warm repetitions than the reps - 1 asked for: on a mesh this small they go on
        // until they add up to 30 ms (the 10k-face pipeline takes under 10 ms a repetition even
        // under the sanitizers).
        CHECK(row["warm_repetitions"].get<unsigned>() > 2);
        CHECK(row["ns_per_triangle_fastest_process"].get<double>() <= row["ns_per_triangle"].get<double>());
        CHECK(row["ns_per_triangle"].get<double>() <= row["ns_per_triangle_slowest_process"].get<double>());
        CHECK(row["core_peak_bytes_per_face"].get<double>() > 0);
    }
    const std::string md = slurp(out);
    CHECK(md.find("## Linearity") != std::string::npos);
    CHECK(md.find("| default |") != std::string::npos);
}

TEST_CASE("cli bench and scale: the report goes to stdout and docs/ is left as it was", "[cli]")
{
    // Issue 22: a measurement never rewrites the published pages unless --out names them. Both
    // commands run with the working directory in a scratch copy of the repository's docs/ (their
    // old defaults, docs/results.md and docs/scale.md, were relative to it), on inputs small
    // enough for a few seconds: one small torus for the benchmark (its fixed throughput run on
    // the 1000 x 1000 torus is about 2 s in Release), the 10k-face torus for scale.
    TempDir dir;
    const fs::path docs = dir / "docs";
    fs::copy(fs::path(HAMSTRIP_SOURCE_DIR) / "docs", docs, fs::copy_options::recursive);
    auto snapshot = [&]
    {
        std::map<std::string, std::string> files;
        for (const auto& e : fs::recursive_directory_iterator(docs))
            if (e.is_regular_file()) files[fs::relative(e.path(), docs).string()] = slurp(e.path());
        return files;
    };
    const std::map<std::string, std::string> before = snapshot();
    REQUIRE(before.count("results.md") == 1);
    REQUIRE(before.count("scale.md") == 1);

    // The working directory is the process's: put it back even when a REQUIRE fails.
    struct WorkingDirectory
    {
        fs::path saved = fs::current_path();
        explicit WorkingDirectory(const fs::path& p) { fs::current_path(p); }
        ~WorkingDirectory() { fs::current_path(saved); }
    } in_copy(dir.path);

    const Run bench = run_cli("bench --quick torus:20:20", dir);
    REQUIRE(bench.code == 0);
    const std::string first_line = bench.out.substr(0, bench.out.find('\n'));
    CHECK(first_line.find("quick") != std::string::npos);
    CHECK(bench.out.find("## Targets") != std::string::npos);
    CHECK(bench.out.find("### torus:20:20") != std::string::npos); // the whole report, per-mesh tables too

    const Run scale = run_cli("scale --max-faces 10000 --reps 2 --min-warm-ms 5", dir);
    REQUIRE(scale.code == 0);
    CHECK(scale.out.rfind("# Scale", 0) == 0);
    CHECK(scale.out.find("| torus:100:100 | default |") != std::string::npos);
    const Run scale_json = run_cli("scale --max-faces 10000 --reps 2 --min-warm-ms 5 --json", dir);
    REQUIRE(scale_json.code == 0);
    CHECK(nlohmann::json::parse(scale_json.out).size() == 2);

    CHECK(snapshot() == before);
    std::vector<std::string> left; // nothing written beside docs/ either
    for (const auto& e : fs::directory_iterator(dir.path))
        if (e.path().filename() != "docs") left.push_back(e.path().filename().string());
    CHECK(left.empty());
}

namespace
{

// The cube: 8 vertices, 6 quads (1-based OBJ), as in the bad-input case above.
const std::string cube_verts = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
const std::string cube_quads = "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

// Strips `mesh` with -o, --strip and --json, checks the JSON against the files and verify, and
// returns the JSON.
nlohmann::json strip_and_verify(const std::string& mesh, const TempDir& dir, const std::string& extra = "")
{
    const std::string obj = (dir / "out.obj").string(), strip = (dir / "out.strip").string();
    for (const char* name : {"out.obj", "out.strip", "out.0.strip", "out.1.strip"})
        fs::remove(dir / name);
    const bool parts = extra.find("--components each") != std::string::npos;
    const Run s =
        run_cli("strip '" + mesh + "' -o '" + obj + "' --strip '" + strip + "' --json " + extra, dir);
    INFO(s.err);
    REQUIRE(s.code == 0);
    const nlohmann::json j = nlohmann::json::parse(s.out);
    const nlohmann::json& st = j["strip"];
    for (const char* k : {"strips", "lower_bound", "boundary_edges", "half_boundary", "pass_through_faces"})
        CHECK(st.contains(k));
    CHECK(st["strips"].get<uint32_t>() >= st["lower_bound"].get<uint32_t>());
    CHECK(st["half_boundary"].get<uint32_t>() == (st["boundary_edges"].get<uint32_t>() + 1) / 2);

    // Version 1 exactly for one closed strip; the OBJ's groups, one per strip, otherwise.
    if (parts) // closed quad pieces: version 1 files, one per piece, and no groups
    {
        CHECK_FALSE(fs::exists(strip));
        for (const char* name : {"out.0.strip", "out.1.strip"})
            CHECK(slurp(dir / name).rfind("hamstrip-strip 1\n", 0) == 0);
        CHECK(slurp(obj).find("\ng ") == std::string::npos);
    }
    else
    {
        hamstrip::io::StripSetFile f;
        std::string error;
        REQUIRE(hamstrip::io::read_strip_set_file(strip, f, error));
        CHECK(f.num_strips() == st["strips"].get<uint32_t>());
        CHECK(f.num_triangles() == st["triangles"].get<uint32_t>());
        const bool single_closed = f.num_strips() == 1 && f.strip_closed[0] == 1;
        CHECK(f.version == (single_closed ? 1 : 2));
        const std::string text = slurp(obj);
        size_t groups = 0;
        for (size_t at = text.find("\ng strip-"); at != std::string::npos;
             at = text.find("\ng strip-", at + 1))
            ++groups;
        CHECK(groups == (single_closed ? 0 : f.num_strips()));
        const hamstrip::io::ReadResult tris = hamstrip::io::read_mesh(obj);
        INFO(tris.message);
        REQUIRE(tris.ok);
        CHECK(tris.mesh.num_faces() == f.num_triangles());
    }
    const Run v = run_cli("verify '" + mesh + "' '" + strip + "' " + extra, dir);
    INFO(v.err);
    CHECK(v.code == 0);
    return j;
}

} // namespace

TEST_CASE("cli strip (issue 16): an open box, a triangle face and two cubes are valid and verify",
          "[cli][open]")
{
    TempDir dir;
    SECTION("an open box: one boundary loop of 4 edges, bound 1")
    {
        const std::string in = (dir / "open.obj").string();
        write_text(in, cube_verts + cube_quads.substr(0, cube_quads.size() - 10));
        const nlohmann::json j = strip_and_verify(in, dir);
        CHECK(j["strip"]["boundary_edges"] == 4);
        CHECK(j["strip"]["half_boundary"] == 2);
        CHECK(j["strip"]["lower_bound"] == 1);
        CHECK(j["strip"]["strips"] == 1);
        CHECK(j["strip"]["triangles"] == 10);
        CHECK(j["mesh"]["faces"] == 5);
    }
    SECTION("a cube with one quad as two triangles")
    {
        const std::string in = (dir / "triangle.obj").string();
        write_text(in, cube_verts + "f 1 4 3\nf 1 3 2\n" + cube_quads.substr(10));
        const nlohmann::json j = strip_and_verify(in, dir);
        CHECK(j["strip"]["boundary_edges"] == 0);
        CHECK(j["strip"]["triangles"] == 12);
        CHECK(j["strip"]["pass_through_faces"].get<uint32_t>() >= 2);
    }
    SECTION("two closed cubes: two strips, one per piece")
    {
        const std::string in =
            (fs::path(HAMSTRIP_SOURCE_DIR) / "tests" / "data" / "bad" / "two_components.obj").string();
        const nlohmann::json j = strip_and_verify(in, dir);
        CHECK(j["strip"]["strips"] == 2);
        CHECK(j["strip"]["lower_bound"] == 2);
        // --components each keeps one version 1 strip per piece, and no OBJ groups.
        strip_and_verify(in, dir, "--components each");
    }
    SECTION("a closed connected quad mesh keeps the paper's path: version 1, no groups, 1 of 1")
    {
        const std::string in = (dir / "cube.obj").string();
        write_text(in, cube_verts + cube_quads);
        const nlohmann::json j = strip_and_verify(in, dir);
        CHECK(j["strip"]["strips"] == 1);
        CHECK(j["strip"]["lower_bound"] == 1);
        CHECK(j["strip"]["boundary_edges"] == 0);
        CHECK(j["strip"]["pass_through_faces"] == 0);
        CHECK(j.contains("diagonals"));
        CHECK(slurp(dir / "out.obj").find("\ng ") == std::string::npos);
    }
    SECTION("non-manifold input keeps its one-line refusal")
    {
        const std::string in = (dir / "fin.obj").string(), strip = (dir / "fin.strip").string();
        write_text(in, cube_verts + "v 2 0 0\nv 2 0 1\n" + cube_quads + "f 1 2 9 10\n");
        const Run r = run_cli("strip '" + in + "' --strip '" + strip + "'", dir);
        CHECK(r.code == 3);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find("non-manifold edge (0,1)") != std::string::npos);
        CHECK_FALSE(fs::exists(strip));
        // A non-manifold mesh with a triangle too: still refused, by the polygon mesh's check.
        write_text(in, cube_verts + "v 2 0 0\nv 2 0 1\n" + cube_quads + "f 1 2 9\n" + "f 1 2 10\n");
        const Run t = run_cli("strip '" + in + "' --strip '" + strip + "'", dir);
        CHECK(t.code == 3);
        CHECK(lines(t.err) == 1);
        CHECK(t.err.find("fin.obj") != std::string::npos);
        CHECK_FALSE(fs::exists(strip));
    }
}

TEST_CASE("cli verify (issue 16): corrupted version 2 files are refused in one line", "[cli][open]")
{
    TempDir dir;
    const std::string in =
        (fs::path(HAMSTRIP_SOURCE_DIR) / "tests" / "data" / "bad" / "two_components.obj").string();
    const std::string strip = (dir / "tc.strip").string(), bad = (dir / "bad.strip").string();
    REQUIRE(run_cli("strip '" + in + "' --strip '" + strip + "'", dir).code == 0);
    const std::string good = slurp(strip);
    REQUIRE(good.rfind("hamstrip-strip 2\n", 0) == 0);
    auto refused = [&](const std::string& text, int code, const std::string& mention)
    {
        write_text(bad, text);
        const Run r = run_cli("verify '" + in + "' '" + bad + "'", dir);
        INFO(r.err);
        CHECK(r.code == code);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find("bad.strip") != std::string::npos);
        CHECK(r.err.find(mention) != std::string::npos);
    };
    SECTION("a bad swaps character: malformed, exit 2, with the line")
    {
        std::string t = good;
        const size_t at = t.find("\nswaps ") + 7;
        REQUIRE(t[at] != '\n');
        t[at] = 'x';
        refused(t, 2, "line 7: ");
    }
    SECTION("a wrong triangle count: malformed, exit 2")
    {
        std::string t = good;
        const size_t at = t.find("\ntriangles ") + 11;
        t.insert(at, "1");
        refused(t, 2, "line ");
    }
    SECTION("a triangle outside its face: exit 5, naming the strip's line")
    {
        std::string t = good;
        const size_t at = t.find("\ngeneralized ") + 13;
        const size_t end = t.find('\n', at);
        std::istringstream in_line(t.substr(at, end - at));
        std::vector<uint32_t> g;
        for (uint32_t v; in_line >> v;)
            g.push_back(v);
        REQUIRE(g.size() >= 3);
        g[2] = g[0] < 8 ? 8 : 0; // a vertex of the other cube
        std::string line;
        for (uint32_t v : g)
            line += (line.empty() ? "" : " ") + std::to_string(v);
        t.replace(at, end - at, line);
        refused(t, 5, "line 6: strip 0");
    }
    SECTION("a swap bit flipped: exit 5")
    {
        std::string t = good;
        const size_t at = t.find("\nswaps ") + 7 + 3;
        REQUIRE(t[at] != '\n');
        t[at] = t[at] == '0' ? '1' : '0';
        refused(t, 5, "bad.strip: ");
    }
}

TEST_CASE("cli strip (issue 16): every mesh of ../shared/models/boundary_or_mixed strips and verifies",
          "[cli][open][shared]")
{
    TempDir dir;
    const auto files = test::shared_models("boundary_or_mixed");
    REQUIRE(files.size() >= 6);
    for (const auto& path : files)
    {
        INFO(path.string());
        const nlohmann::json j = strip_and_verify(path.string(), dir);
        CHECK(j["strip"]["strips"].get<uint32_t>() >= 1);
    }
}
