// The bad-input corpus (tests/data/bad/) through `strip` and `subdiv`: a documented non-zero
// exit code, one line naming the file, no signal, no output file left, the input unchanged.
#include "cli_support.h"

#include <map>
#include <sys/stat.h>

using namespace clitest;

namespace
{

struct Expect
{
    int strip, subdiv; // exit codes (docs/cli.md): 0 ok, 2 input, 3 topology
};

// Every file of the corpus and what each command must answer. A file missing from this table
// fails the test, so the corpus and the expectations cannot drift apart.
const std::map<std::string, Expect>& expectations()
{
    static const std::map<std::string, Expect> e = {
        {"bad_number.off", {2, 2}},
        {"billion.off", {2, 2}},
        {"billion.ply", {2, 2}},
        // An open box: valid for strip since issue 16 (a verified strip); subdiv as before.
        {"boundary.obj", {0, 3}},
        {"bowtie.obj", {3, 3}},
        {"duplicate_face.obj", {3, 3}},
        {"empty.obj", {2, 2}},
        {"face_one_vertex.obj", {2, 2}},
        {"face_two_vertices.obj", {2, 2}},
        {"fin.obj", {3, 3}},
        {"garbage.obj", {2, 2}},
        // Valid for strip (no orientation needed); refused by subdiv (OpenSubdiv would sharpen it).
        {"inconsistent_winding.obj", {0, 3}},
        {"index_2pow31.obj", {2, 2}},
        {"inf.obj", {2, 2}},
        // A pyramid: triangles and a quad, stripped as it is since issue 16; a fine cage for subdiv.
        {"mixed_tri_quad.off", {0, 0}},
        {"nan.obj", {2, 2}},
        {"negative_index.obj", {2, 2}},
        {"negative_index.off", {2, 2}},
        {"only_vertices.obj", {2, 2}},
        {"out_of_range.obj", {2, 2}},
        {"repeated_vertex.obj", {2, 2}},
        {"text_as_stl.stl", {2, 2}},
        // A cube with one quad split in two triangles: valid for both since issue 16.
        {"triangle.obj", {0, 0}},
        {"truncated.obj", {3, 3}},
        {"truncated.off", {2, 2}},
        {"truncated.ply", {2, 2}},
        {"truncated_binary.ply", {2, 2}},
        // Two cubes: two strips in one .strip v2 since issue 16; subdiv as before.
        {"two_components.obj", {0, 3}},
        {"unknown_extension.xyz", {2, 2}},
    };
    return e;
}

const fs::path corpus = fs::path(HAMSTRIP_SOURCE_DIR) / "tests" / "data" / "bad";

} // namespace

TEST_CASE("bad input: every corpus file gets its exit code, one line, no output", "[bad_input]")
{
    TempDir dir;
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(corpus))
    {
        const std::string name = entry.path().filename().string();
        if (name == "README.md") continue;
        ++files;
        INFO(name);
        const auto it = expectations().find(name);
        REQUIRE(it != expectations().end());
        const uint64_t before = checksum(entry.path());
        const fs::path obj = dir / "out.obj", strip = dir / "out.strip", outdir = dir / "levels";

        const Run s = run_cli("strip '" + entry.path().string() + "' -o '" + obj.string() + "' --strip '" +
                                  strip.string() + "'",
                              dir);
        INFO("strip: " << s.err);
        CHECK(s.code == it->second.strip);
        if (s.code != 0)
        {
            CHECK(lines(s.err) == 1);
            CHECK(s.err.find(name) != std::string::npos);
            CHECK_FALSE(fs::exists(obj));
            CHECK_FALSE(fs::exists(strip));
        }
        else
            CHECK(run_cli("verify '" + entry.path().string() + "' '" + strip.string() + "'", dir).code == 0);

        const Run d = run_cli("subdiv '" + entry.path().string() + "' --levels 2 -o '" + outdir.string() + "'", dir);
        INFO("subdiv: " << d.err);
        CHECK(d.code == it->second.subdiv);
        if (d.code != 0)
        {
            CHECK(lines(d.err) == 1);
            CHECK(d.err.find(name) != std::string::npos);
            CHECK((!fs::exists(outdir) || fs::is_empty(outdir)));
        }
        CHECK(checksum(entry.path()) == before); // the input is never modified
        fs::remove_all(outdir);
        fs::remove(obj);
        fs::remove(strip);
    }
    CHECK(files == expectations().size());
    CHECK(files >= 25);
}

TEST_CASE("bad input: a directory, missing and read-only output folders, output = input", "[bad_input]")
{
    TempDir dir;
    const std::string mesh = (dir / "cube.obj").string();
    REQUIRE(run_cli("gen cube 1 -o '" + mesh + "'", dir).code == 0);
    const uint64_t before = checksum(mesh);

    SECTION("a directory as the input")
    {
        const Run r = run_cli("strip '" + dir.path.string() + "'", dir);
        CHECK(r.code == 2);
        CHECK(lines(r.err) == 1);
    }
    SECTION("an output path in a missing directory")
    {
        const fs::path out = dir / "missing" / "out.obj";
        const Run r = run_cli("strip '" + mesh + "' -o '" + out.string() + "'", dir);
        CHECK(r.code == 4);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find("missing") != std::string::npos);
        CHECK_FALSE(fs::exists(out));
    }
    SECTION("an output path in a read-only directory")
    {
        const fs::path ro = dir / "ro";
        fs::create_directories(ro);
        fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
        const fs::path out = ro / "out.strip";
        // root ignores directory permissions, so as root the command runs as nobody (setpriv,
        // util-linux) to meet a directory it really cannot write.
        const std::string as = ::geteuid() == 0 ? "--as-nobody " : "";
        const Run r = run_cli(as + "strip '" + mesh + "' --strip '" + out.string() + "'", dir);
        CHECK(r.code == 4);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find("ro") != std::string::npos);
        CHECK_FALSE(fs::exists(out));
        fs::permissions(ro, fs::perms::owner_all);
    }
    SECTION("the output path equal to the input path")
    {
        const Run r = run_cli("strip '" + mesh + "' -o '" + mesh + "'", dir);
        CHECK(r.code == 4);
        CHECK(lines(r.err) == 1);
        CHECK(r.err.find("cube.obj") != std::string::npos);
    }
    CHECK(checksum(mesh) == before);
}
