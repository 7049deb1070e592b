// glTF LOD chains: what gltf_writer.h writes, read back and checked field by field, and the
// Khronos validator (npm gltf-validator, installed by scripts/setup.sh) run over every output.
// The validator is required: without node or the package these tests fail, they never skip.
#include "cli_support.h"
#include "level_support.h"
#include "test_support.h"

#include <io/gltf_reader.h>
#include <io/gltf_writer.h>
#include <io/mesh_reader.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <map>

namespace fs = std::filesystem;

namespace
{

using clitest::slurp;
using Scratch = clitest::TempDir;

// Exit code and stdout of a shell command (stderr appended to `err`).
int shell(const std::string& cmd, const Scratch& dir, std::string& out, std::string& err)
{
    const fs::path o = dir / "sh.out", e = dir / "sh.err";
    const int status = std::system((cmd + " >'" + o.string() + "' 2>'" + e.string() + "' </dev/null").c_str());
    out = slurp(o);
    err = slurp(e);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The validator's report for each file, keyed by path. Fails the test when node or the
// package is missing: CI runs scripts/setup.sh, which installs both.
std::map<std::string, nlohmann::json> validate(const std::vector<fs::path>& files, const Scratch& dir)
{
    std::string out, err;
    REQUIRE(shell("command -v node", dir, out, err) == 0); // node missing: run scripts/setup.sh
    const fs::path script = fs::path(HAMSTRIP_SOURCE_DIR) / "tools" / "gltf_validate" / "validate.js";
    REQUIRE(fs::exists(script));
    std::string cmd = "node '" + script.string() + "'";
    for (const fs::path& f : files)
        cmd += " '" + f.string() + "'";
    const int code = shell(cmd, dir, out, err);
    INFO(err);
    REQUIRE(code != 2); // 2: gltf-validator not installed (scripts/setup.sh) or a file unreadable
    std::map<std::string, nlohmann::json> reports;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);)
    {
        const nlohmann::json j = nlohmann::json::parse(line);
        reports[j["file"].get<std::string>()] = j;
    }
    REQUIRE(reports.size() == files.size());
    return reports;
}

hamstrip::PolyMesh model(const std::string& name)
{
    const hamstrip::io::ReadResult r = hamstrip::io::read_mesh(std::string(HAMSTRIP_SOURCE_DIR) + "/models/" + name);
    INFO(r.message);
    REQUIRE(r.ok);
    return r.mesh;
}

// The GLB's JSON chunk, parsed independently of tinygltf.
nlohmann::json glb_json(const std::string& glb)
{
    REQUIRE(glb.size() >= 20);
    REQUIRE(glb.compare(0, 4, "glTF") == 0);
    uint32_t len = 0, type = 0;
    std::memcpy(&len, &glb[12], 4);
    std::memcpy(&type, &glb[16], 4);
    REQUIRE(type == 0x4E4F534Au); // "JSON"
    REQUIRE(20 + size_t(len) <= glb.size());
    return nlohmann::json::parse(glb.substr(20, len));
}

// The binary chunk's bytes.
std::string glb_bin(const std::string& glb)
{
    uint32_t jlen = 0, blen = 0, type = 0;
    std::memcpy(&jlen, &glb[12], 4);
    const size_t at = 20 + size_t(jlen);
    REQUIRE(at + 8 <= glb.size());
    std::memcpy(&blen, &glb[at], 4);
    std::memcpy(&type, &glb[at + 4], 4);
    REQUIRE(type == 0x004E4942u); // "BIN"
    return glb.substr(at + 8, blen);
}

// The writer's levels from StripHierarchy's, as `subdiv --gltf` assembles them: each level's
// own positions (none with a shared buffer), limit positions, GL strip, triangle list and a few
// statistics, and the geometric errors.
std::vector<hamstrip::io::GltfLevel> gltf_levels(const std::vector<hamstrip::subdiv::StripLevel>& chain, bool shared)
{
    std::vector<hamstrip::io::GltfLevel> out;
    for (const hamstrip::subdiv::StripLevel& c : chain)
    {
        const hamstrip::Strip& strip = c.strips[0].strip;
        hamstrip::io::GltfLevel g;
        g.level = c.level;
        g.num_vertices = c.mesh.num_vertices();
        g.positions = c.mesh.positions;
        g.limit_positions = c.limit_positions;
        g.gl = strip.gl;
        g.triangles = strip.triangles;
        g.stats = {{"swaps", strip.num_swaps()}, {"acmr", {{"16", c.strips[0].stats.acmr16}}}};
        out.push_back(std::move(g));
    }
    hamstrip::io::set_geometric_errors(out);
    if (shared)
        for (hamstrip::io::GltfLevel& g : out)
            g.positions.clear();
    return out;
}

struct Case
{
    std::string model;
    uint32_t levels;
    hamstrip::FineStrategy fine;
};

struct Written
{
    fs::path path;
    std::vector<hamstrip::subdiv::StripLevel> chain;
    hamstrip::io::GltfMode mode;
    bool shared;
};

Written write_case(const Case& c, hamstrip::io::GltfMode mode, bool shared, const Scratch& dir)
{
    Written w;
    w.mode = mode;
    w.shared = shared;
    INFO(c.model);
    w.chain = test::strip_levels(model(c.model), c.levels, c.fine, true);
    const std::vector<hamstrip::io::GltfLevel> levels = gltf_levels(w.chain, shared);
    hamstrip::io::GltfOptions o;
    o.mode = mode;
    if (shared) o.shared_positions = w.chain.back().limit_positions;
    o.asset_extras = {{"input", c.model}};
    w.path = dir / (fs::path(c.model).stem().string() + "_" + std::to_string(c.levels) + "_" +
                    hamstrip::fine_strategy_name(c.fine) + "_m" + std::to_string(int(mode)) + (shared ? "_shared" : "_own") +
                    ".glb");
    std::string error;
    INFO(error);
    REQUIRE(hamstrip::io::write_gltf(w.path.string(), levels, o, error));
    return w;
}

bool same_rotation(const uint32_t* a, const uint32_t* b)
{
    for (int r = 0; r < 3; ++r)
        if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
    return false;
}

// Everything the file must say, read back through the reader and through the raw JSON.
void check_written(const Written& w)
{
    INFO(w.path.string());
    const std::string glb = slurp(w.path);
    const nlohmann::json j = glb_json(glb);
    const std::string bin = glb_bin(glb);
    const hamstrip::io::GltfReadResult r = hamstrip::io::read_gltf_levels(w.path.string());
    INFO(r.message);
    REQUIRE(r.ok);
    const size_t n = w.chain.size();
    REQUIRE(r.levels.size() == n);

    // One mesh and node per level; the scene holds the finest, MSFT_lod lists the rest, coarsest last.
    REQUIRE(j["meshes"].size() == n);
    REQUIRE(j["scenes"][0]["nodes"].size() == 1);
    const nlohmann::json& root = j["nodes"][j["scenes"][0]["nodes"][0].get<size_t>()];
    CHECK(root["mesh"].get<size_t>() == n - 1);
    if (n > 1)
    {
        CHECK(j["extensionsUsed"] == nlohmann::json::array({"MSFT_lod"}));
        const nlohmann::json& ids = root["extensions"]["MSFT_lod"]["ids"];
        REQUIRE(ids.size() == n - 1);
        for (size_t k = 0; k < ids.size(); ++k)
            CHECK(j["nodes"][ids[k].get<size_t>()]["mesh"].get<size_t>() == n - 2 - k);
        const nlohmann::json& cov = root["extras"]["MSFT_screencoverage"];
        REQUIRE(cov.size() == n);
        CHECK(cov[n - 1].get<double>() == 0.0); // the coarsest level is never culled
        for (size_t k = 0; k < n; ++k)
        {
            CHECK(cov[k].get<double>() >= 0.0);
            CHECK(cov[k].get<double>() <= 1.0);
            if (k > 0) CHECK(cov[k].get<double>() <= cov[k - 1].get<double>());
        }
        // Coarser levels err more, so each finer level is needed above a positive coverage.
        if (n > 2) CHECK(cov[0].get<double>() > 0.0);
    }
    else
        CHECK_FALSE(j.contains("extensionsUsed"));

    int shared_view = -1;
    for (size_t l = 0; l < n; ++l)
    {
        const hamstrip::subdiv::StripLevel& c = w.chain[l];
        const hamstrip::Strip& strip = c.strips[0].strip;
        const hamstrip::io::GltfMeshLevel& g = r.levels[l];
        INFO("level " << c.level);
        CHECK(g.level == c.level);
        CHECK(g.mode == int(w.mode));
        const nlohmann::json& prim = j["meshes"][l]["primitives"][0];
        CHECK(prim["mode"].get<int>() == int(w.mode));

        // Indices: the GL strip (mode 5) or the list in strip order (mode 4), in a type whose
        // maximum value (the restart value glTF forbids) never appears.
        const std::vector<uint32_t>& expect = w.mode == hamstrip::io::GltfMode::triangle_strip ? strip.gl : strip.triangles;
        CHECK(g.indices == expect);
        const nlohmann::json& ia = j["accessors"][prim["indices"].get<size_t>()];
        const int ct = ia["componentType"].get<int>();
        REQUIRE((ct == 5123 || ct == 5125));
        const uint32_t restart = ct == 5123 ? 0xffffu : 0xffffffffu;
        CHECK(std::find(g.indices.begin(), g.indices.end(), restart) == g.indices.end());
        CHECK(j["bufferViews"][ia["bufferView"].get<size_t>()]["target"].get<int>() == 34963);

        // Decoded with glTF's rule, the strip is exactly the triangle list, each triangle with
        // its quad's winding (these models are consistently oriented).
        const std::vector<uint32_t> tris = hamstrip::io::gltf_triangles(g.indices, g.mode);
        REQUIRE(tris.size() == strip.triangles.size());
        size_t wound = 0;
        for (size_t t = 0; t < tris.size(); t += 3)
            wound += same_rotation(&tris[t], &strip.triangles[t]);
        CHECK(wound == tris.size() / 3);

        // Positions and unit normals for every level.
        const size_t V = c.mesh.num_vertices();
        REQUIRE(g.positions.size() == 3 * V);
        REQUIRE(g.normals.size() == 3 * V);
        for (size_t v = 0; v < V; ++v)
            CHECK(std::fabs(std::hypot(g.normals[3 * v], g.normals[3 * v + 1], g.normals[3 * v + 2]) - 1.0) < 1e-6);
        // With a shared buffer every level shows the finest level's limit positions' prefix.
        const std::vector<double>& finest = w.chain.back().limit_positions;
        const std::vector<double>& want = w.shared ? finest : c.mesh.positions;
        size_t same = 0;
        for (size_t i = 0; i < 3 * V; ++i)
            same += g.positions[i] == float(want[i]);
        CHECK(same == 3 * V);
        const nlohmann::json& pa = j["accessors"][prim["attributes"]["POSITION"].get<size_t>()];
        CHECK(pa["count"].get<size_t>() == V);
        CHECK(pa.contains("min"));
        CHECK(pa.contains("max"));
        if (w.shared)
        {
            // One buffer view for every level; each level's accessor is its prefix, whose
            // limit positions are the finest level's first V.
            const int view = pa["bufferView"].get<int>();
            if (shared_view < 0) shared_view = view;
            CHECK(view == shared_view);
            CHECK(pa.value("byteOffset", 0) == 0);
            // Each level's own limit positions (the level taken as a cage) are that prefix:
            // Catmull-Clark is stationary, so they agree up to rounding.
            REQUIRE(c.limit_positions.size() == 3 * V);
            CHECK(hamstrip::io::level_error(c.limit_positions, finest, hamstrip::io::bbox_diagonal(finest)) < 1e-12);
            for (uint32_t i : g.indices)
                REQUIRE(i < V);
        }

        // Per-level statistics and the geometric error behind the coverage hints.
        REQUIRE(g.extras.contains("hamstrip"));
        const nlohmann::json& h = g.extras["hamstrip"];
        CHECK(h["triangles"].get<uint32_t>() == strip.num_triangles());
        CHECK(h["stats"]["swaps"].get<uint32_t>() == strip.num_swaps());
        CHECK(h["stats"].contains("acmr"));
        CHECK(h["gl_winding_mismatches"].get<uint32_t>() == 0);
        CHECK(h["geometric_error"].get<double>() > 0.0);
        if (l > 0) CHECK(h["geometric_error"].get<double>() < r.levels[l - 1].extras["hamstrip"]["geometric_error"].get<double>());
    }
    if (w.shared)
    {
        // Shared: exactly one position view and one normal view hold vertex data.
        size_t vertex_views = 0;
        for (const nlohmann::json& v : j["bufferViews"])
            vertex_views += v["target"].get<int>() == 34962;
        CHECK(vertex_views == 2);
    }
    CHECK(bin.size() >= j["buffers"][0]["byteLength"].get<size_t>());
}

} // namespace

TEST_CASE("gltf: LOD chains of the bundled cages, both modes and buffer layouts, read back and validator-clean",
          "[gltf]")
{
    Scratch dir;
    const std::vector<Case> cases = {
        {"cage_cube.obj", 4, hamstrip::FineStrategy::parallel},
        {"cage_cube.obj", 3, hamstrip::FineStrategy::orthogonal},
        {"cage_pentagonal_prism.obj", 3, hamstrip::FineStrategy::parallel},
        {"cage_icosahedron.obj", 2, hamstrip::FineStrategy::orthogonal},
        {"genus3.obj", 1, hamstrip::FineStrategy::parallel},
        {"torus_24x32.obj", 0, hamstrip::FineStrategy::parallel}, // one level: no MSFT_lod
    };
    std::vector<Written> written;
    for (const Case& c : cases)
        for (hamstrip::io::GltfMode mode : {hamstrip::io::GltfMode::triangle_strip, hamstrip::io::GltfMode::triangles})
            for (bool shared : {false, true})
                written.push_back(write_case(c, mode, shared, dir));
    for (const Written& w : written)
        check_written(w);

    std::vector<fs::path> files;
    for (const Written& w : written)
        files.push_back(w.path);
    const auto reports = validate(files, dir);
    for (const auto& [file, rep] : reports)
    {
        INFO(file << ": " << rep.dump());
        CHECK(rep["errors"].get<int>() == 0);
        CHECK(rep["warnings"].get<int>() == 0);
        // Only two kinds of information remain, both expected of an LOD chain: the validator
        // cannot check MSFT_lod itself, and the coarser levels' nodes are reached only through
        // MSFT_lod, not through the scene. Anything else is new and must be looked at.
        for (const nlohmann::json& m : rep["issues"])
        {
            INFO(m.dump());
            CHECK((m["code"] == "UNSUPPORTED_EXTENSION" || m["code"] == "UNUSED_OBJECT"));
            CHECK(m["severity"].get<int>() >= 2);
        }
    }
}

TEST_CASE("gltf: the validator run catches a broken file (a restart index written into a strip)", "[gltf]")
{
    Scratch dir;
    const Written w = write_case({"cage_cube.obj", 2, hamstrip::FineStrategy::parallel},
                                 hamstrip::io::GltfMode::triangle_strip, false, dir);
    std::string glb = slurp(w.path);
    const nlohmann::json j = glb_json(glb);
    // Overwrite the first index of the finest level with 0xffff, the forbidden restart value.
    const nlohmann::json& prim = j["meshes"][j["meshes"].size() - 1]["primitives"][0];
    const nlohmann::json& acc = j["accessors"][prim["indices"].get<size_t>()];
    REQUIRE(acc["componentType"].get<int>() == 5123);
    const nlohmann::json& view = j["bufferViews"][acc["bufferView"].get<size_t>()];
    uint32_t jlen = 0;
    std::memcpy(&jlen, &glb[12], 4);
    const size_t at = 20 + size_t(jlen) + 8 + view.value("byteOffset", size_t(0)) + acc.value("byteOffset", size_t(0));
    glb[at] = glb[at + 1] = char(0xff);
    const fs::path broken = dir / "broken.glb";
    std::ofstream(broken, std::ios::binary) << glb;
    const auto reports = validate({broken}, dir);
    const nlohmann::json& rep = reports.begin()->second;
    CHECK(rep["errors"].get<int>() > 0);
    bool restart = false;
    for (const nlohmann::json& m : rep["issues"])
        restart |= m["code"] == "ACCESSOR_INDEX_PRIMITIVE_RESTART";
    CHECK(restart);
}

TEST_CASE("gltf: the writer refuses inconsistent levels and leaves no file", "[gltf]")
{
    Scratch dir;
    const std::vector<hamstrip::subdiv::StripLevel> chain =
        test::strip_levels(model("cage_cube.obj"), 2, hamstrip::FineStrategy::parallel, true);
    const fs::path out = dir / "x.glb";
    std::string error;
    hamstrip::io::GltfOptions o;

    SECTION("an index outside the level's vertices")
    {
        std::vector<hamstrip::io::GltfLevel> levels = gltf_levels(chain, false);
        levels[1].gl[5] = levels[1].num_vertices;
        CHECK_FALSE(hamstrip::io::write_gltf(out.string(), levels, o, error));
        CHECK(error.find("level 1") != std::string::npos);
        CHECK(error.find("outside") != std::string::npos);
    }
    SECTION("a GL strip that is not the triangle list")
    {
        std::vector<hamstrip::io::GltfLevel> levels = gltf_levels(chain, false);
        std::swap(levels[2].gl[10], levels[2].gl[11]);
        CHECK_FALSE(hamstrip::io::write_gltf(out.string(), levels, o, error));
        CHECK(error.find("level 2") != std::string::npos);
    }
    SECTION("a shared buffer that disagrees with a level's limit positions")
    {
        std::vector<hamstrip::io::GltfLevel> levels = gltf_levels(chain, true);
        o.shared_positions = chain.back().limit_positions;
        o.shared_positions[3 * 7 + 1] += 0.01; // vertex 7 exists on every level
        CHECK_FALSE(hamstrip::io::write_gltf(out.string(), levels, o, error));
        CHECK(error.find("limit positions") != std::string::npos);
    }
    SECTION("a shared buffer smaller than the finest level")
    {
        std::vector<hamstrip::io::GltfLevel> levels = gltf_levels(chain, true);
        o.shared_positions = chain[1].limit_positions;
        CHECK_FALSE(hamstrip::io::write_gltf(out.string(), levels, o, error));
    }
    CHECK_FALSE(fs::exists(out));
    size_t left = 0;
    for (const auto& e : fs::directory_iterator(dir.path))
        left += e.path().filename().string().rfind("sh.", 0) != 0;
    CHECK(left == 0); // no temporary either
}

TEST_CASE("gltf: screen coverage from level errors", "[gltf]")
{
    // Errors coarse to fine 0.2, 0.05, 0.0125: the finest level is needed above the coverage at
    // which the middle one errs one pixel of 1000, (1 / (0.05 * 1000))^2 = 4e-4.
    const std::vector<double> c = hamstrip::io::screen_coverage(std::vector<double>{0.2, 0.05, 0.0125}, 1.0, 1000.0);
    REQUIRE(c.size() == 3);
    CHECK(c[0] == Approx(4e-4));
    CHECK(c[1] == Approx(2.5e-5));
    CHECK(c[2] == 0.0);
    // A coarse level with no error would do at any size: clamped to 1, still non-increasing.
    const std::vector<double> z = hamstrip::io::screen_coverage(std::vector<double>{0.1, 0.0, 0.0}, 1.0, 1000.0);
    CHECK(z[0] == 1.0);
    CHECK(z[1] == Approx(1e-4));
    CHECK(z[2] == 0.0);
}

TEST_CASE("gltf cli: subdiv and strip --gltf write validator-clean files; render draws them; failures leave nothing",
          "[gltf][cli]")
{
    Scratch dir;
    const std::string models = std::string(HAMSTRIP_SOURCE_DIR) + "/models/";
    // The README's example first: levels 0-4 of the bundled cube cage.
    const std::vector<std::pair<std::string, size_t>> runs = {
        {"subdiv " + models + "cage_cube.obj --levels 4 --fine parallel --gltf " + (dir / "cube.glb").string(), 5},
        {"subdiv " + models + "cage_cube.obj --levels 3 --fine orthogonal --shared-vertices --gltf " +
             (dir / "cube_shared.glb").string(), 4},
        {"subdiv " + models + "cage_icosahedron.obj --levels 3 --fine hier --gltf-mode triangles --shared-vertices "
                              "--gltf " + (dir / "ico.glb").string(), 3},
        {"strip " + models + "genus3.obj --gltf " + (dir / "genus3.glb").string(), 1},
    };
    std::vector<fs::path> files;
    for (const auto& [args, levels] : runs)
    {
        INFO(args);
        const clitest::Run r = clitest::run_cli(args, dir);
        INFO(r.err);
        REQUIRE(r.code == 0);
        files.push_back(args.substr(args.rfind(' ') + 1));
        const hamstrip::io::GltfReadResult g = hamstrip::io::read_gltf_levels(files.back().string());
        INFO(g.message);
        REQUIRE(g.ok);
        CHECK(g.levels.size() == levels);
        CHECK(g.levels.back().mode == (args.find("triangles") != std::string::npos ? 4 : 5));
    }
    for (const auto& [file, rep] : validate(files, dir))
    {
        INFO(file << ": " << rep.dump());
        CHECK(rep["errors"].get<int>() == 0);
        CHECK(rep["warnings"].get<int>() == 0);
    }

    const fs::path sheet = dir / "sheet.png", one = dir / "one.png";
    CHECK(clitest::run_cli("render " + files[0].string() + " --sheet --size 128 -o " + sheet.string(), dir).code == 0);
    CHECK(clitest::run_cli("render " + models + "cage_cube.obj --level 2 --fine parallel,orthogonal --size 128 -o " +
                               one.string(), dir).code == 0);
    for (const fs::path& p : {sheet, one})
        CHECK(clitest::slurp(p).compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);

    SECTION("unwritable outputs: exit 4, no file")
    {
        const std::string missing = (dir / "no" / "such").string();
        CHECK(clitest::run_cli("subdiv " + models + "cage_cube.obj --levels 2 --fine parallel --gltf " + missing +
                                   "/a.glb", dir).code == 4);
        CHECK(clitest::run_cli("render " + files[0].string() + " -o " + missing + "/a.png", dir).code == 4);
        CHECK_FALSE(fs::exists(dir / "no"));
    }
    SECTION("usage errors: exit 1")
    {
        CHECK(clitest::run_cli("subdiv " + models + "cage_cube.obj --levels 2 --fine all --gltf " +
                                   (dir / "all.glb").string(), dir).code == 1);
        CHECK(clitest::run_cli("render " + files[0].string() + " --level 9 -o " + (dir / "l9.png").string(), dir).code ==
              1);
        CHECK_FALSE(fs::exists(dir / "all.glb"));
        CHECK_FALSE(fs::exists(dir / "l9.png"));
    }
    SECTION("a file that is not glTF: exit 2")
    {
        clitest::write_text(dir / "bad.glb", "glTF but not really");
        CHECK(clitest::run_cli("render " + (dir / "bad.glb").string() + " -o " + (dir / "bad.png").string(), dir).code ==
              2);
        CHECK_FALSE(fs::exists(dir / "bad.png"));
    }
}
