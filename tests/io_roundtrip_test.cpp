// Property tests of the file round trips: read_mesh(obj_text(mesh)) is the mesh bit for bit
// (positions and texture coordinates as doubles, extreme and subnormal ones included), and
// parse_strip(format_strip(strip)) is the strip; the block-streamed texts equal the whole ones.
#include "cli_support.h"

#include <io/mesh_reader.h>
#include <io/obj_writer.h>
#include <io/strip_file.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <random>

using clitest::TempDir;
using hamstrip::PolyMesh;

namespace
{

// A double drawn to reach the corners of the format as well as everyday values: any finite bit
// pattern (so subnormals, huge exponents, -0), the extremes themselves, short decimals, integers.
double draw_double(std::mt19937_64& rng)
{
    static const double specials[] = {0.0,
                                      -0.0,
                                      DBL_MAX,
                                      -DBL_MAX,
                                      DBL_MIN,
                                      -DBL_MIN,
                                      DBL_TRUE_MIN,
                                      -DBL_TRUE_MIN,
                                      DBL_EPSILON,
                                      0.1,
                                      1e-7,
                                      1e22,
                                      0.30000000000000004,
                                      double(FLT_MAX) * 2,
                                      123456789012345678.0};
    switch (rng() % 5)
    {
    case 0:
        while (true)
        {
            const uint64_t bits = rng();
            double d;
            std::memcpy(&d, &bits, sizeof d);
            if (std::isfinite(d)) return d;
        }
    case 1:
        return specials[rng() % (sizeof specials / sizeof specials[0])];
    case 2:
        return std::uniform_real_distribution<double>(-2, 2)(rng);
    case 3:
        return double(int64_t(rng() % 2001) - 1000) / 8; // exact short decimals
    default:
        return std::ldexp(std::uniform_real_distribution<double>(0.5, 1)(rng), int(rng() % 2099) - 1074);
    }
}

struct Sample
{
    PolyMesh mesh;
    std::vector<double> uvs;
    std::vector<uint32_t> uv_indices;
};

// Random polygons of 3-8 distinct vertices over 8-40 vertices (some unused), half of the meshes
// with texture coordinates, some of their corners without one.
Sample draw_mesh(std::mt19937_64& rng)
{
    Sample s;
    const uint32_t nv = 8 + uint32_t(rng() % 33), nf = 1 + uint32_t(rng() % 20);
    for (uint32_t i = 0; i < 3 * nv; ++i)
        s.mesh.positions.push_back(draw_double(rng));
    std::vector<uint32_t> order(nv);
    for (uint32_t f = 0; f < nf; ++f)
    {
        const uint32_t n = 3 + uint32_t(rng() % 6);
        std::iota(order.begin(), order.end(), 0u);
        std::shuffle(order.begin(), order.end(), rng);
        s.mesh.face_sizes.push_back(n);
        s.mesh.indices.insert(s.mesh.indices.end(), order.begin(), order.begin() + n);
    }
    if (rng() % 2)
    {
        const uint32_t nt = 1 + uint32_t(rng() % 30);
        for (uint32_t i = 0; i < 2 * nt; ++i)
            s.uvs.push_back(draw_double(rng));
        if (rng() % 4) // else: "vt" lines that no face names
        {
            const bool gaps = rng() % 3 == 0;
            for (size_t k = 0; k < s.mesh.indices.size(); ++k)
                s.uv_indices.push_back(gaps && rng() % 4 == 0 ? hamstrip::io::no_uv : uint32_t(rng() % nt));
            s.uv_indices[rng() % s.uv_indices.size()] = uint32_t(rng() % nt); // at least one named
        }
    }
    return s;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b)
{
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

hamstrip::io::ObjContent content_of(const Sample& s, std::string_view comment = {})
{
    return {s.mesh.positions, s.mesh.face_sizes, s.mesh.indices, 0, comment, s.uvs, s.uv_indices};
}

std::string streamed(const hamstrip::io::ObjContent& c)
{
    std::string out;
    const hamstrip::io::TextSink sink = [&out](std::string_view block)
    {
        out.append(block);
        return true;
    };
    REQUIRE(hamstrip::io::stream_obj_text(sink, c));
    return out;
}

} // namespace

TEST_CASE("io round trip: 10,000 random polygon meshes come back from OBJ bit for bit", "[io][roundtrip]")
{
    TempDir dir;
    std::mt19937_64 rng(18);
    size_t with_uvs = 0, subnormal = 0, extreme = 0, negative_zero = 0;
    for (int i = 0; i < 10000; ++i)
    {
        const Sample s = draw_mesh(rng);
        // A new name each time: ext4 flushes a file rewritten in place on close (auto_da_alloc),
        // which made the loop wait on the disk for half a minute.
        const std::string path = (dir / ("m" + std::to_string(i) + ".obj")).string();
        clitest::write_text(path, hamstrip::io::obj_text(content_of(s)));
        const hamstrip::io::ReadResult r = hamstrip::io::read_mesh(path);
        std::remove(path.c_str());
        INFO("mesh " << i << ": " << r.message);
        REQUIRE(r.ok);
        REQUIRE(same_bits(r.mesh.positions, s.mesh.positions));
        REQUIRE(r.mesh.face_sizes == s.mesh.face_sizes);
        REQUIRE(r.mesh.indices == s.mesh.indices);
        REQUIRE(same_bits(r.uvs, s.uvs));
        REQUIRE(r.uv_indices == s.uv_indices);
        with_uvs += !s.uv_indices.empty();
        for (double x : s.mesh.positions)
        {
            subnormal += std::fpclassify(x) == FP_SUBNORMAL;
            extreme += std::fabs(x) > double(FLT_MAX);
            negative_zero += x == 0 && std::signbit(x);
        }
    }
    // The draw reached what the test is about.
    CHECK(with_uvs > 3000);
    CHECK(subnormal > 1000);
    CHECK(extreme > 1000);
    CHECK(negative_zero > 100);
}

TEST_CASE("io round trip: streamed, appended and whole OBJ texts are the same bytes", "[io][roundtrip]")
{
    std::mt19937_64 rng(7);
    for (int i = 0; i < 200; ++i)
    {
        const Sample s = draw_mesh(rng);
        const std::string whole = hamstrip::io::obj_text(content_of(s, "a\ncomment"));
        CHECK(streamed(content_of(s, "a\ncomment")) == whole);
        std::string appended = "prefix";
        hamstrip::io::append_obj_text(appended, content_of(s, "a\ncomment"));
        CHECK(appended == "prefix" + whole);
    }
    // Larger than one block, and one polygon larger than a room() request.
    PolyMesh big = hamstrip::make_torus(300, 200);
    big.face_sizes.push_back(5000);
    for (uint32_t v = 0; v < 5000; ++v)
        big.indices.push_back(v);
    const hamstrip::io::ObjContent c{big.positions, big.face_sizes, big.indices};
    const std::string whole = hamstrip::io::obj_text(c);
    CHECK(whole.size() > 4 * hamstrip::io::detail::TextWriter::block_size);
    CHECK(streamed(c) == whole);
    CHECK(whole == hamstrip::io::obj_text(big));
    // A sink that refuses stops the writer.
    size_t blocks = 0;
    const hamstrip::io::TextSink refusing = [&blocks](std::string_view) { return ++blocks < 2; };
    CHECK_FALSE(hamstrip::io::stream_obj_text(refusing, c));
    CHECK(blocks == 2);
}

TEST_CASE("io round trip: 10,000 random strips come back from the .strip text", "[io][roundtrip]")
{
    std::mt19937_64 rng(5);
    for (int i = 0; i < 10000; ++i)
    {
        hamstrip::io::StripFile s;
        s.num_vertices = i % 3 == 0 ? 0xffffffffu : 1 + uint32_t(rng() % 100000);
        s.closed = rng() % 2;
        const size_t t = 1 + rng() % (i % 100 == 0 ? 20000 : 40);
        for (size_t k = 0; k < t + 2; ++k)
            s.generalized.push_back(uint32_t(rng() % s.num_vertices));
        for (size_t k = 0; k + 1 < t; ++k)
            s.swaps.push_back(uint8_t(rng() % 2));
        for (size_t k = 0, m = rng() % (2 * t + 3); k < m; ++k)
            s.gl.push_back(uint32_t(rng() % s.num_vertices));
        const std::string text = hamstrip::io::format_strip(s);
        hamstrip::io::StripFile back;
        std::string error;
        const bool parsed = hamstrip::io::parse_strip(text, back, error);
        INFO("strip " << i << ": " << error);
        REQUIRE(parsed);
        REQUIRE(back == s);
        REQUIRE(hamstrip::io::strip_text(s.view()) == text);
        std::string blocks;
        REQUIRE(hamstrip::io::stream_strip_text(
            [&blocks](std::string_view b)
            {
                blocks.append(b);
                return true;
            },
            s.view()));
        REQUIRE(blocks == text);
    }
}
