// The .strip version 2 text (several strips): exact round trips of build_strips' output, the
// version 1 bytes kept for one closed strip, and one-line refusals of malformed files.
#include <io/strip_file.h>

#include <hamstrip/open_strips.h>

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace hamstrip;

namespace
{

// An n x m grid of quads (open, one boundary loop), with every `tri_every`-th quad split in
// two triangles (0: none) and, when `second_piece`, a second grid beside it.
void grid(uint32_t n, uint32_t m, uint32_t tri_every, bool second_piece, std::vector<uint32_t>& sizes,
          std::vector<uint32_t>& indices, uint32_t& num_vertices)
{
    const uint32_t pieces = second_piece ? 2 : 1, per = (n + 1) * (m + 1);
    num_vertices = pieces * per;
    uint32_t q = 0;
    for (uint32_t p = 0; p < pieces; ++p)
        for (uint32_t i = 0; i < n; ++i)
            for (uint32_t j = 0; j < m; ++j, ++q)
            {
                const uint32_t a = p * per + i * (m + 1) + j, b = a + 1, c = a + m + 2, d = a + m + 1;
                if (tri_every && q % tri_every == 0)
                {
                    sizes.insert(sizes.end(), {3, 3});
                    indices.insert(indices.end(), {a, b, c, a, c, d});
                }
                else
                {
                    sizes.push_back(4);
                    indices.insert(indices.end(), {a, b, c, d});
                }
            }
}

StripSet strips_of(uint32_t n, uint32_t m, uint32_t tri_every, bool second_piece, PolygonMesh& mesh)
{
    std::vector<uint32_t> sizes, indices;
    uint32_t nv = 0;
    grid(n, m, tri_every, second_piece, sizes, indices, nv);
    REQUIRE(build_polygon_mesh(nv, sizes, indices, mesh).ok());
    StripSet s = build_strips(mesh);
    REQUIRE(verify_strips(mesh, s).empty());
    return s;
}

io::StripSetView view_of(const StripSet& s)
{
    return {s.num_vertices, s.strip_first, s.strip_closed, s.generalized, s.swaps, s.gl};
}

} // namespace

TEST_CASE("strip file v2: build_strips' output round-trips exactly, text and arrays", "[io][strip_v2]")
{
    for (const auto& [n, m, tri, two] : std::vector<std::tuple<uint32_t, uint32_t, uint32_t, bool>>{
             {1, 1, 0, false}, {3, 4, 0, false}, {6, 5, 3, false}, {4, 4, 0, true}, {5, 7, 4, true}})
    {
        INFO(n << " x " << m << ", triangles every " << tri << ", two pieces " << two);
        PolygonMesh mesh;
        const StripSet s = strips_of(n, m, tri, two, mesh);
        const std::string text = io::strip_set_text(view_of(s));
        CHECK(text.rfind("hamstrip-strip 2\nvertices ", 0) == 0);
        CHECK(text.find("\nstrips " + std::to_string(s.num_strips()) + "\n") != std::string::npos);
        io::StripSetFile f;
        std::string error;
        REQUIRE(io::parse_strip_set(text, f, error));
        CHECK(error.empty());
        CHECK(f.version == 2);
        CHECK(f.num_vertices == s.num_vertices);
        CHECK(f.strip_first == s.strip_first);
        CHECK(f.strip_closed == s.strip_closed);
        CHECK(f.generalized == s.generalized);
        CHECK(f.swaps == s.swaps);
        CHECK(f.gl == s.gl);
        CHECK(io::strip_set_text(f.view()) == text); // and the text again, byte for byte

        // Streamed in blocks: the same bytes.
        std::string streamed;
        REQUIRE(io::stream_strip_set_text(
            [&](std::string_view b)
            {
                streamed += b;
                return true;
            },
            view_of(s)));
        CHECK(streamed == text);
    }
}

TEST_CASE("strip file v2: a version 1 file reads as one strip, and v1 bytes are unchanged", "[io][strip_v2]")
{
    const io::StripFile one{5, true, {0, 1, 2, 3, 4}, {1, 0}, {0, 1, 2, 3, 4}};
    const std::string v1 = io::format_strip(one);
    CHECK(v1 == "hamstrip-strip 1\nvertices 5\ntriangles 3\nclosed 1\ngeneralized 0 1 2 3 4\nswaps 10\n"
                "gl 0 1 2 3 4\n");
    io::StripSetFile f;
    std::string error;
    REQUIRE(io::parse_strip_set(v1, f, error));
    CHECK(f.version == 1);
    CHECK(f.num_strips() == 1);
    CHECK(f.num_triangles() == 3);
    CHECK(f.strip_closed == std::vector<uint8_t>{1});
    CHECK(f.generalized == one.generalized);
    CHECK(f.swaps == one.swaps);
    // The v1-only reader refuses v2 with one line naming the version.
    io::StripFile only_v1;
    PolygonMesh mesh;
    const StripSet two = strips_of(3, 3, 0, true, mesh);
    CHECK_FALSE(io::parse_strip(io::strip_set_text(view_of(two)), only_v1, error));
    CHECK(error.find("version '2'") != std::string::npos);
}

TEST_CASE("strip file v2: malformed files are refused naming the line", "[io][strip_v2]")
{
    const std::string good = "hamstrip-strip 2\nvertices 6\ntriangles 3\nstrips 2\n"
                             "strip 0 open 2\ngeneralized 0 1 2 3\nswaps 0\n"
                             "strip 1 open 1\ngeneralized 3 4 5\nswaps \n"
                             "gl 0 1 2 3 3 3 4 5\n";
    io::StripSetFile f;
    std::string error;
    REQUIRE(io::parse_strip_set(good, f, error));
    CHECK(f.strip_first == std::vector<uint32_t>{0, 2, 3});
    CHECK(f.strip_line == std::vector<uint64_t>{6, 9});
    CHECK(io::strip_set_text(f.view()) == good);

    auto refused = [&](std::string text, const std::string& line, const std::string& mention)
    {
        INFO(text);
        io::StripSetFile g;
        std::string e;
        CHECK_FALSE(io::parse_strip_set(text, g, e));
        INFO(e);
        CHECK(e.rfind(line + ": ", 0) == 0);
        CHECK(e.find(mention) != std::string::npos);
        CHECK(e.find('\n') == std::string::npos);
        CHECK(g.num_strips() == 0); // nothing half-read is handed back
    };
    auto replaced = [&](const std::string& from, const std::string& to)
    {
        std::string t = good;
        t.replace(t.find(from), from.size(), to);
        return t;
    };
    refused(replaced("swaps 0", "swaps x"), "line 7", "not 0 or 1");
    refused(replaced("swaps 0", "swaps 01"), "line 7", "expected 1");
    refused(replaced("triangles 3", "triangles 4"), "line 3", "the 'triangles' line says 4");
    refused(replaced("strip 0 open 2", "strip 0 open 3"), "line 5", "more than");
    refused(replaced("strip 1 open 1", "strip 1 open 2"), "line 8", "more than");
    refused(replaced("strip 1 open", "strip 2 open"), "line 8", "expected 1");
    refused(replaced("strip 0 open", "strip 0 half"), "line 5", "not open or closed");
    refused(replaced("strips 2", "strips 0"), "line 4", "at least one strip");
    refused(replaced("strips 2", "strips 3"), "line 5", "more than");
    refused(replaced("generalized 3 4 5", "generalized 3 4 6"), "line 9", "out of range");
    refused(replaced("hamstrip-strip 2", "hamstrip-strip 3"), "line 1", "knows 1 and 2");
    refused(good + "strip 2 open 1\n", "line 12", "unexpected text");
    refused(replaced("strips 2", "strips 999999"), "line 4", "999999");
}
