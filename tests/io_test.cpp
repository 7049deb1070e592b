// Tests of tools/io: the guarded mesh reader (every bad-input case names the file and the
// element), the OBJ writer, the .strip format and atomic file output.
#include <io/atomic_file.h>
#include <io/mesh_reader.h>
#include <io/obj_writer.h>
#include <io/strip_file.h>

#include <hamstrip/shapes.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <sys/resource.h>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using hamstrip::PolyMesh;
using hamstrip::io::read_mesh;
using hamstrip::io::ReadResult;

namespace
{

// A fresh directory under the system temp dir, removed with everything in it.
class TempDir
{
public:
    TempDir()
    {
        std::string tmpl = (fs::temp_directory_path() / "hamstrip_io_test_XXXXXX").string();
        REQUIRE(::mkdtemp(tmpl.data()) != nullptr);
        path_ = tmpl;
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
        for (const auto& e : fs::recursive_directory_iterator(path_, ec))
            fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    std::string file(const std::string& name) const { return (path_ / name).string(); }
    // Writes bytes to NAME in the directory and returns its path.
    std::string write(const std::string& name, const std::string& bytes) const
    {
        const std::string p = file(name);
        std::ofstream out(p, std::ios::binary);
        out.write(bytes.data(), std::streamsize(bytes.size()));
        REQUIRE(out.good());
        return p;
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

std::string slurp(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The read must fail with "PATH: ..." containing every fragment.
void require_error(const std::string& path, std::initializer_list<const char*> fragments)
{
    const ReadResult r = read_mesh(path);
    INFO("message: " << r.message);
    REQUIRE_FALSE(r.ok);
    CHECK(r.message.rfind(path + ": ", 0) == 0);
    CHECK(r.message.find('\n') == std::string::npos);
    for (const char* f : fragments)
        CHECK(r.message.find(f) != std::string::npos);
    CHECK(r.mesh.num_faces() == 0);
}

PolyMesh require_read(const std::string& path)
{
    ReadResult r = read_mesh(path);
    INFO("message: " << r.message);
    REQUIRE(r.ok);
    return std::move(r.mesh);
}

// Positions rounded to float, as OpenMesh's text readers deliver them.
PolyMesh float_rounded(PolyMesh m)
{
    for (double& x : m.positions)
        x = double(float(x));
    return m;
}

std::string le32(uint32_t v)
{
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i)
        s[size_t(i)] = char((v >> (8 * i)) & 0xff);
    return s;
}
std::string lef(float f)
{
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return le32(u);
}

// The unit cube [-1,1]^3 as text in several formats, all with the same 8 vertices and 6 quads.
const char* const cube_obj = "v -1 -1 -1\nv 1 -1 -1\nv -1 1 -1\nv 1 1 -1\nv -1 -1 1\nv 1 -1 1\nv -1 1 1\nv 1 1 1\n"
                             "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
const uint32_t cube_faces[24] = {0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5};
const double cube_positions[24] = {-1, -1, -1, 1, -1, -1, -1, 1, -1, 1, 1, -1, -1, -1, 1, 1, -1, 1, -1, 1, 1, 1, 1, 1};

std::string cube_off()
{
    std::string s = "OFF\n8 6 12\n";
    for (int v = 0; v < 8; ++v)
        s += std::to_string(int(cube_positions[3 * v])) + " " + std::to_string(int(cube_positions[3 * v + 1])) + " " +
             std::to_string(int(cube_positions[3 * v + 2])) + "\n";
    for (int f = 0; f < 6; ++f)
        s += "4 " + std::to_string(cube_faces[4 * f]) + " " + std::to_string(cube_faces[4 * f + 1]) + " " +
             std::to_string(cube_faces[4 * f + 2]) + " " + std::to_string(cube_faces[4 * f + 3]) + "\n";
    return s;
}

std::string ply_header(const char* format, uint64_t nv, uint64_t nf)
{
    return std::string("ply\nformat ") + format + " 1.0\ncomment made by io_test\nelement vertex " + std::to_string(nv) +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(nf) +
           "\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string cube_ply_ascii()
{
    std::string s = ply_header("ascii", 8, 6);
    for (int v = 0; v < 8; ++v)
        s += std::to_string(int(cube_positions[3 * v])) + " " + std::to_string(int(cube_positions[3 * v + 1])) + " " +
             std::to_string(int(cube_positions[3 * v + 2])) + "\n";
    for (int f = 0; f < 6; ++f)
        s += "4 " + std::to_string(cube_faces[4 * f]) + " " + std::to_string(cube_faces[4 * f + 1]) + " " +
             std::to_string(cube_faces[4 * f + 2]) + " " + std::to_string(cube_faces[4 * f + 3]) + "\n";
    return s;
}

std::string cube_ply_binary(float first_x = -1.0f, int32_t last_index = 5)
{
    std::string s = ply_header("binary_little_endian", 8, 6);
    for (int v = 0; v < 24; ++v)
        s += lef(v == 0 ? first_x : float(cube_positions[v]));
    for (int f = 0; f < 6; ++f)
    {
        s += char(4);
        for (int j = 0; j < 4; ++j)
            s += le32(uint32_t(f == 5 && j == 3 ? last_index : int32_t(cube_faces[4 * f + j])));
    }
    return s;
}

// The cube written by OpenMesh 9.0's OM writer (format 2.2, halfedge topology), from cube_obj.
const unsigned char cube_om[] = {
    0x4f, 0x4d, 0x50, 0x42, 0x08, 0x00, 0x00, 0x00, 0x06, 0x00, 0x00, 0x00, 0x0c, 0x00, 0x00, 0x00,
    0x00, 0x16, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00,
    0x80, 0x3f, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00,
    0x80, 0x3f, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x80, 0x3f, 0x00, 0x00,
    0x80, 0xbf, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00, 0x80, 0x3f, 0x00, 0x00,
    0x80, 0x3f, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x80, 0xbf, 0x00, 0x00,
    0x80, 0x3f, 0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x80, 0x3f, 0x00, 0x00,
    0x80, 0x3f, 0xf8, 0x16, 0x02, 0x02, 0x00, 0x13, 0x00, 0x04, 0x04, 0x03, 0x00, 0x14, 0x02, 0x03,
    0x06, 0x01, 0x00, 0x17, 0x03, 0x05, 0x00, 0x00, 0x00, 0x10, 0x01, 0x02, 0x0a, 0x05, 0x01, 0x12,
    0x04, 0x02, 0x0c, 0x07, 0x01, 0x11, 0x05, 0x05, 0x0e, 0x06, 0x01, 0x16, 0x07, 0x03, 0x08, 0x04,
    0x01, 0x15, 0x06, 0x04, 0x09, 0x05, 0x02, 0x05, 0x01, 0x05, 0x07, 0x00, 0x02, 0x0f, 0x04, 0x04,
    0x0d, 0x06, 0x03, 0x01, 0x02, 0x04, 0x03, 0x03, 0x03, 0x0b, 0x07, 0x05, 0xe0, 0x06, 0x13, 0x05,
    0x01, 0x17, 0x0f, 0x11, 0x15, 0x0b, 0xe8, 0x06, 0x06, 0x0e, 0x12, 0x03, 0x01, 0x11, 0x1c, 0x00
};

void check_cube(const PolyMesh& m)
{
    REQUIRE(m.num_vertices() == 8);
    REQUIRE(m.num_faces() == 6);
    CHECK(m.face_sizes == std::vector<uint32_t>(6, 4));
    CHECK(m.indices == std::vector<uint32_t>(std::begin(cube_faces), std::end(cube_faces)));
    CHECK(m.positions == std::vector<double>(std::begin(cube_positions), std::end(cube_positions)));
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Reading: every format, exact topology
// ---------------------------------------------------------------------------------------------

TEST_CASE("read_mesh: the same cube from OBJ, OFF, PLY (ASCII and binary) and OM", "[io]")
{
    TempDir dir;
    check_cube(require_read(dir.write("cube.obj", cube_obj)));
    check_cube(require_read(dir.write("CUBE.OBJ", cube_obj))); // extensions are case-insensitive
    check_cube(require_read(dir.write("cube.off", cube_off())));
    check_cube(require_read(dir.write("cube.ply", cube_ply_ascii())));
    check_cube(require_read(dir.write("cube_bin.ply", cube_ply_binary())));
    check_cube(require_read(dir.write("cube.om", std::string(reinterpret_cast<const char*>(cube_om), sizeof cube_om))));
}

TEST_CASE("read_mesh: OBJ relative indices, texture/normal references and CRLF lines", "[io]")
{
    TempDir dir;
    const PolyMesh m = require_read(dir.write(
        "rel.obj", "# a comment\r\nv 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nvt 0 0\r\nf -3/1 -2/1 -1/1 # tail\r\n"
                   "v 0 1 0\r\nf 1//1 3//1 4//1\r\n"));
    CHECK(m.num_vertices() == 4);
    CHECK(m.face_sizes == std::vector<uint32_t>{3, 3});
    CHECK(m.indices == std::vector<uint32_t>{0, 1, 2, 0, 2, 3});
}

TEST_CASE("read_mesh: non-orientable and non-manifold meshes arrive exactly as in the file", "[io]")
{
    TempDir dir;
    // OpenMesh's own mesh type refuses faces of a Klein bottle; the raw importer must not.
    const PolyMesh klein = hamstrip::make_klein(12, 8);
    const PolyMesh back = require_read(dir.write("klein.obj", hamstrip::io::obj_text(klein)));
    CHECK(back.indices == klein.indices);
    CHECK(back.face_sizes == klein.face_sizes);
    CHECK(back.positions == klein.positions); // OBJ positions arrive exact (mesh_reader.h)

    // Three quads on the edge (0,1), and a face repeating a vertex in OFF: kept for the core to judge.
    const PolyMesh fan = require_read(dir.write(
        "fan.off", "OFF\n6 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n1 1 1\n4 0 1 2 5\n4 1 0 3 5\n4 0 1 4 5\n"));
    CHECK(fan.indices == std::vector<uint32_t>{0, 1, 2, 5, 1, 0, 3, 5, 0, 1, 4, 5});
    const PolyMesh rep = require_read(dir.write("rep.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 1 2\n"));
    CHECK(rep.indices == std::vector<uint32_t>{0, 1, 1, 2});
}

TEST_CASE("read_mesh: STL corners are merged into shared vertices", "[io]")
{
    TempDir dir;
    const std::string ascii = "solid tet\n"
                              "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
                              "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
                              "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
                              "facet normal -1 0 0\nouter loop\nvertex 0 1 0\nvertex 0 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
                              "endsolid tet\n";
    const PolyMesh a = require_read(dir.write("tet.stl", ascii));
    CHECK(a.num_vertices() == 4);
    CHECK(a.num_faces() == 4);
    std::string bin(80, ' ');
    bin += le32(4);
    const float tris[4][9] = {{0, 0, 0, 0, 1, 0, 1, 0, 0}, {0, 0, 0, 1, 0, 0, 0, 0, 1}, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 1, 0, 0, 0, 0, 0, 0, 1}};
    for (const auto& t : tris)
    {
        bin += lef(0) + lef(0) + lef(0);
        for (float x : t)
            bin += lef(x);
        bin += std::string(2, '\0');
    }
    const PolyMesh b = require_read(dir.write("tet_bin.stl", bin));
    CHECK(b.indices == a.indices);
    CHECK(b.positions == a.positions);
}

// ---------------------------------------------------------------------------------------------
// Reading: bad input, one clear line naming the file and the element
// ---------------------------------------------------------------------------------------------

TEST_CASE("read_mesh: missing, directory, unreadable, empty, unknown extension", "[io]")
{
    TempDir dir;
    require_error(dir.file("nothing.obj"), {"no such file"});
    fs::create_directory(dir.file("folder.obj"));
    require_error(dir.file("folder.obj"), {"is a directory"});
    require_error(dir.write("empty.obj", ""), {"empty file"});
    require_error(dir.write("mesh.xyz", cube_obj), {"unknown extension '.xyz'"});
    require_error(dir.write("mesh", cube_obj), {"no file extension"});

    const std::string locked = dir.write("locked.obj", cube_obj);
    fs::permissions(locked, fs::perms::none);
    if (::access(locked.c_str(), R_OK) == 0)
        WARN("running with permission to read a mode-000 file (root?): unreadable-file case not exercised");
    else
        require_error(locked, {"cannot open for reading", "Permission denied"});
}

TEST_CASE("read_mesh: binary garbage under every extension", "[io]")
{
    TempDir dir;
    std::string garbage;
    uint32_t x = 12345;
    for (int i = 0; i < 4096; ++i)
    {
        x = x * 1664525u + 1013904223u;
        garbage += char(x >> 24);
    }
    garbage[7] = '\0';
    require_error(dir.write("g.obj", garbage), {"binary data", "not a text file"});
    require_error(dir.write("g.off", garbage), {"not an OFF file"});
    require_error(dir.write("g.ply", garbage), {"not a PLY file"});
    require_error(dir.write("g.stl", garbage), {"not an STL file"});
    require_error(dir.write("g.om", garbage), {"not an OpenMesh OM file"});
    require_error(dir.write("text.obj", "hello\nworld\n"), {"no faces"});
}

TEST_CASE("read_mesh: truncated OBJ, OFF and PLY", "[io]")
{
    TempDir dir;
    require_error(dir.write("t1.obj", "v 0 0 0\nv 1 0 0\nv 1 1"), {"line 3", "vertex 3 has fewer than 3 coordinates"});
    require_error(dir.write("t2.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2"), {"line 4", "face with 2 vertices"});
    const std::string off = cube_off();
    require_error(dir.write("t.off", off.substr(0, off.size() - 5)), {"file ends inside face 5 of 6"});
    require_error(dir.write("tv.off", off.substr(0, 40)), {"file ends inside vertex"});
    const std::string ply = cube_ply_ascii();
    require_error(dir.write("t.ply", ply.substr(0, ply.size() - 5)), {"file ends inside face 5"});
    const std::string bin = cube_ply_binary();
    require_error(dir.write("tb.ply", bin.substr(0, bin.size() - 3)), {"file ends inside face 5 of 6"});
    require_error(dir.write("th.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), {"no end_header"});
}

TEST_CASE("read_mesh: NaN and infinite coordinates name the vertex", "[io]")
{
    TempDir dir;
    require_error(dir.write("n.obj", "v 0 0 0\nv nan 0 0\nv 1 1 0\nf 1 2 3\n"),
                  {"line 2", "vertex 2", "non-finite coordinate 'nan'"});
    require_error(dir.write("i.obj", "v 0 0 0\nv 1 0 0\nv 1 -inf 0\nf 1 2 3\n"), {"line 3", "vertex 3", "'-inf'"});
    // OBJ positions are doubles now: beyond float range is fine, beyond double range is not.
    CHECK(require_read(dir.write("f.obj", "v 0 0 1e39\nv 1 0 0\nv 1 1 0\nf 1 2 3\n")).positions[2] == 1e39);
    require_error(dir.write("big.obj", "v 0 0 1e309\nv 1 0 0\nv 1 1 0\nf 1 2 3\n"), {"line 1", "out of double range"});
    require_error(dir.write("n.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n"), {"line 4", "vertex 1", "'inf'"});
    std::string ply = cube_ply_ascii();
    ply.replace(ply.find("\n1 -1 -1\n"), 9, "\n1 nan -1\n");
    require_error(dir.write("n.ply", ply), {"vertex 1", "property y", "'nan'"});
    require_error(dir.write("nb.ply", cube_ply_binary(std::nanf(""))), {"vertex 0", "property x is not finite"});
    require_error(dir.write("n.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex NaN 1 0\nvertex 1 0 0\n"
                                     "endloop\nendfacet\nendsolid s\n"),
                  {"line 5", "facet 0", "'NaN'"});
}

TEST_CASE("read_mesh: faces with one or two vertices", "[io]")
{
    TempDir dir;
    const std::string v = "v 0 0 0\nv 1 0 0\nv 1 1 0\n";
    require_error(dir.write("f1.obj", v + "f 1 2 3\nf 2\n"), {"line 5", "face with 1 vertex"});
    require_error(dir.write("f2.obj", v + "f 1 2\nf 1 2 3\n"), {"line 4", "face with 2 vertices"});
    require_error(dir.write("f0.obj", v + "f\n"), {"line 4", "face with 0 vertices"});
    require_error(dir.write("f2.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n2 0 1\n"), {"line 7", "face 1 has 2 vertices"});
    std::string ply = ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n1 1 0\n1 2\n";
    require_error(dir.write("f1.ply", ply), {"face 0", "has 1 vertex"});
}

TEST_CASE("read_mesh: negative, out-of-range and 2^31 vertex indices", "[io]")
{
    TempDir dir;
    const std::string v = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
    // OBJ: OpenMesh resolves negative indices as relative (kept: it is the OBJ rule) but would
    // pass one that points before the first vertex, drop a reference beyond int range from its
    // face, and drop a repeated vertex: all refused here with the line.
    require_error(dir.write("neg.obj", v + "f 1 2 -9 4\n"), {"line 5", "relative vertex reference -9 points before"});
    require_error(dir.write("zero.obj", v + "f 0 1 2\n"), {"line 5", "vertex reference 0"});
    require_error(dir.write("far.obj", v + "f 1 2 9\n"), {"line 5", "refers to vertex 9", "has 4 vertices"});
    require_error(dir.write("big.obj", v + "f 1 2 2147483648 3\n"), {"line 5", "vertex 2147483648", "has 4 vertices"});
    require_error(dir.write("huge.obj", v + "f 1 2 3 99999999999999999999999\n"), {"line 5", "99999999999999999999999"});
    require_error(dir.write("rep.obj", v + "f 1 2 2 3\n"), {"line 5", "repeats vertex 2"});
    require_error(dir.write("junk.obj", v + "f 1 2.5 3\n"), {"line 5", "bad vertex reference '2.5'"});
    require_error(dir.write("hash.obj", v + "f 1 2 3 # 4\n"), {"line 5", "after '#'"});

    const std::string off = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
    require_error(dir.write("neg.off", off + "4 0 1 -1 3\n"), {"line 7", "face 0 refers to vertex -1", "has 4 vertices"});
    require_error(dir.write("far.off", off + "4 0 1 4 3\n"), {"line 7", "refers to vertex 4"});
    require_error(dir.write("big.off", off + "3 0 1 2147483648\n"), {"line 7", "refers to vertex 2147483648"});

    const std::string ply = ply_header("ascii", 4, 1) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
    require_error(dir.write("neg.ply", ply + "4 0 1 -2 3\n"), {"face 0", "refers to vertex -2"});
    require_error(dir.write("big.ply", ply + "3 0 1 2147483648\n"), {"face 0", "refers to vertex 2147483648"});
    require_error(dir.write("negb.ply", cube_ply_binary(-1.0f, -7)), {"face 5 of 6 refers to vertex -7", "has 8 vertices"});
    require_error(dir.write("farb.ply", cube_ply_binary(-1.0f, 8)), {"face 5 of 6 refers to vertex 8"});
}

// Peak resident memory of this process so far, in MiB.
static double peak_rss_mib()
{
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;
}

TEST_CASE("read_mesh: headers declaring a billion elements are refused without allocating them", "[io]")
{
    TempDir dir;
    const double before = peak_rss_mib();
    require_error(dir.write("b.off", "OFF\n1000000000 1000000000 0\n0 0 0\n"), {"1000000000 vertices", "more than the"});
    require_error(dir.write("b.ply", ply_header("ascii", 1000000000, 1000000000) + "0 0 0\n"),
                  {"1000000000 vertex elements", "bytes after the header"});
    require_error(dir.write("bb.ply", ply_header("binary_little_endian", 1000000000, 1) + std::string(64, '\0')),
                  {"1000000000 vertex elements"});
    require_error(dir.write("bf.ply", ply_header("ascii", 3, 4000000000u) + "0 0 0\n1 0 0\n1 1 0\n"),
                  {"4000000000 face elements"});
    std::string stl(80, ' ');
    stl += le32(1000000000) + std::string(100, '\0');
    require_error(dir.write("b.stl", stl), {"1000000000 triangles", "needs 50000000084 bytes"});
    std::string om(reinterpret_cast<const char*>(cube_om), sizeof cube_om);
    om.replace(4, 4, le32(1000000000));
    require_error(dir.write("b.om", om), {"1000000000 vertices"});
    // Trusting any of these headers would allocate gigabytes; the peak must not move by much.
    CHECK(peak_rss_mib() - before < 256.0);
}

TEST_CASE("read_mesh: OFF and PLY details OpenMesh would misread", "[io]")
{
    TempDir dir;
    require_error(dir.write("c.off", "OFF\n# made by hand\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n"),
                  {"line 2", "comment"});
    require_error(dir.write("one.off", "OFF 3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n"), {"line 1", "next line"});
    require_error(dir.write("col.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2 255 0 0\n"), {"line 6", "COFF"});
    const PolyMesh coff = require_read(dir.write("ok.off", "COFF\n3 1 0\n0 0 0 1 2 3 4\n1 0 0 1 2 3 4\n1 1 0 1 2 3 4\n3 0 1 2 255 0 0\n"));
    CHECK(coff.indices == std::vector<uint32_t>{0, 1, 2});
    require_error(dir.write("nolist.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                          "property float z\nelement face 1\nproperty int foo\nend_header\n0 0 0\n1 0 0\n1 1 0\n7\n"),
                  {"no vertex_indices list"});
    require_error(dir.write("type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty quaternion x\nend_header\n"),
                  {"line 4", "unknown property type 'quaternion'"});
}

TEST_CASE("read_mesh: files that would hang or abort OpenMesh's readers are refused first", "[io]")
{
    // Each of these, handed to OpenMesh 9.0 unguarded, aborts the process on an assertion, spins
    // in its PLY header loop, or prints to the console: the guard must catch them.
    TempDir dir;
    std::string om(reinterpret_cast<const char*>(cube_om), sizeof cube_om);
    REQUIRE(uint8_t(om[16]) == 0x00);
    REQUIRE(uint8_t(om[17]) == 0x16); // vertex positions, float, 3 components
    std::string om2d = om;
    om2d[17] = char(0x0e); // 2 components
    require_error(dir.write("dim.om", om2d), {"OM chunk at byte 16", "positions with 2 components"});
    require_error(dir.write("cut.om", om.substr(0, 190)), {"OM chunk at byte", "the file ends inside it"});
    std::string omv = om;
    omv[3] = char(0x63); // version 3.3
    require_error(dir.write("ver.om", omv), {"OM format version 3.3"});

    std::string ply = cube_ply_ascii();
    ply.replace(ply.find("1.0"), 3, "1e391");
    require_error(dir.write("ver.ply", ply), {"line 2", "bad format line"});
    require_error(dir.write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"), {"no end_header"});
    require_error(dir.write("count.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n"),
                  {"99999999999 vertex elements"});
    std::string bin = cube_ply_binary();
    std::string commented = bin;
    commented.insert(commented.find("end_header"), "comment just before the end\n");
    require_error(dir.write("comment.ply", commented), {"end_header not alone"});
    std::string listed = cube_ply_ascii();
    listed.insert(listed.find("element face"), "property list uchar float weights\n");
    require_error(dir.write("list.ply", listed), {"property weights of element vertex", "a list OpenMesh reads as a single value"});
    std::string before = cube_ply_ascii();
    before.insert(before.find("property list uchar int vertex_indices"), "property uchar flags\n");
    require_error(dir.write("before.ply", before), {"property vertex_indices of element face", "after other face properties"});
    std::string idx32 = cube_ply_ascii();
    idx32.replace(idx32.find("list uchar int"), 14, "list int32 int");
    require_error(dir.write("int32.ply", idx32), {"list count type 'int32'"});
    std::string intx = cube_ply_binary();
    intx.replace(intx.find("property float x"), 16, "property int x");
    require_error(dir.write("intx.ply", intx), {"property x of element vertex", "integer type in binary PLY"});

    require_error(dir.write("col.off", "COFF\n3 1 0\n0 0 0 1 2 3 4 5\n1 0 0 1 2 3\n0 1 0 1 2 3\n3 0 1 2\n"),
                  {"line 3", "vertex 0: more than 4 colour values"});
}

TEST_CASE("read_mesh: an OBJ material library must be a regular file", "[io]")
{
    // OpenMesh opens "mtllib" files itself and reads them to the end: /dev/zero would never end.
    TempDir dir;
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
    require_error(dir.write("zero.obj", "mtllib ../../../../../../../../../../dev/zero\n" + tri),
                  {"line 1", "mtllib '../../../../../../../../../../dev/zero' is not a regular file"});
    fs::create_directory(dir.file("lib.mtl"));
    require_error(dir.write("dir.obj", "# materials\nmtllib lib.mtl \n" + tri), {"line 2", "mtllib 'lib.mtl'"});
    dir.write("red.mtl", "newmtl red\nKd 1 0 0\n");
    CHECK(require_read(dir.write("red.obj", "mtllib red.mtl\n" + tri)).num_faces() == 1);
    CHECK(require_read(dir.write("gone.obj", "mtllib missing.mtl\n" + tri)).num_faces() == 1); // a warning only
}

TEST_CASE("read_mesh: a 250k-quad OBJ round-trips exactly", "[io]")
{
    // Speed is measured by the benchmark, never by a timed test; this checks that a large file
    // (where the guard's pre-scan and OpenMesh's parser must agree on every line) comes back whole.
    TempDir dir;
    const PolyMesh torus = float_rounded(hamstrip::make_torus(500, 500));
    const std::string path = dir.file("t.obj");
    std::string error;
    REQUIRE(hamstrip::io::write_file_atomic(path, hamstrip::io::obj_text(torus), error));
    const PolyMesh back = require_read(path);
    CHECK(back.indices == torus.indices);
    CHECK(back.face_sizes == torus.face_sizes);
    CHECK(back.positions == torus.positions);
}

// ---------------------------------------------------------------------------------------------
// OBJ writer
// ---------------------------------------------------------------------------------------------

TEST_CASE("obj_text: exact text, shortest round-trip numbers, triangles or polygons", "[io]")
{
    const std::vector<double> p = {0, 0.1, -2.5, 1e-7, 3, 0.30000000000000004};
    const std::vector<uint32_t> tri = {0, 1, 0};
    CHECK(hamstrip::io::obj_text(p, {}, tri, 3) == "v 0 0.1 -2.5\nv 1e-07 3 0.30000000000000004\nf 1 2 1\n");
    const std::vector<uint32_t> sizes = {3, 4};
    const std::vector<uint32_t> idx = {0, 1, 0, 1, 0, 1, 0};
    CHECK(hamstrip::io::obj_text(p, sizes, idx, 0, "made by\nhamstrip") ==
          "# made by\n# hamstrip\nv 0 0.1 -2.5\nv 1e-07 3 0.30000000000000004\nf 1 2 1\nf 2 1 2 1\n");
    const std::vector<uint32_t> quads = {0, 1, 0, 1};
    CHECK(hamstrip::io::obj_text(p, {}, quads, 4) == "v 0 0.1 -2.5\nv 1e-07 3 0.30000000000000004\nf 1 2 1 2\n");
    std::ostringstream s;
    CHECK(hamstrip::io::write_obj(s, p, sizes, idx, 0, "made by\nhamstrip"));
    CHECK(s.str() == hamstrip::io::obj_text(p, sizes, idx, 0, "made by\nhamstrip"));
}

TEST_CASE("obj_text: write then read gives the same mesh", "[io]")
{
    TempDir dir;
    std::string error;
    for (const PolyMesh& mesh : {hamstrip::make_torus(12, 7), hamstrip::make_cube(3), hamstrip::make_genus(2, 2),
                                 hamstrip::make_klein(9, 6), hamstrip::refine_catmull_clark(hamstrip::make_genus(1, 1))})
    {
        const std::string path = dir.file("m.obj");
        // Positions come back identical, float-representable or not (shortest round-trip text).
        REQUIRE(hamstrip::io::write_file_atomic(path, hamstrip::io::obj_text(float_rounded(mesh)), error));
        const PolyMesh exact = require_read(path);
        CHECK(exact.positions == float_rounded(mesh).positions);
        CHECK(exact.face_sizes == mesh.face_sizes);
        CHECK(exact.indices == mesh.indices);
        REQUIRE(hamstrip::io::write_file_atomic(path, hamstrip::io::obj_text(mesh), error));
        CHECK(require_read(path).positions == mesh.positions);
    }
    // Mixed polygon sizes survive too.
    PolyMesh prism;
    prism.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1};
    prism.face_sizes = {3, 3, 4, 4, 4};
    prism.indices = {0, 2, 1, 3, 4, 5, 0, 1, 4, 3, 1, 2, 5, 4, 2, 0, 3, 5};
    const PolyMesh back = require_read(dir.write("prism.obj", hamstrip::io::obj_text(prism)));
    CHECK(back.positions == prism.positions);
    CHECK(back.face_sizes == prism.face_sizes);
    CHECK(back.indices == prism.indices);
}

// ---------------------------------------------------------------------------------------------
// The .strip format
// ---------------------------------------------------------------------------------------------

TEST_CASE("format_strip: the documented layout, and parse_strip reads it back", "[io]")
{
    hamstrip::io::StripFile s;
    s.num_vertices = 5;
    s.closed = true;
    s.generalized = {0, 1, 2, 3, 4};
    s.swaps = {1, 0};
    s.gl = {0, 1, 0, 2, 3, 4};
    const std::string text = hamstrip::io::format_strip(s);
    CHECK(text == "hamstrip-strip 1\nvertices 5\ntriangles 3\nclosed 1\ngeneralized 0 1 2 3 4\nswaps 10\n"
                  "gl 0 1 0 2 3 4\n");
    hamstrip::io::StripFile back;
    std::string error;
    REQUIRE(hamstrip::io::parse_strip(text, back, error));
    CHECK(back == s);
    CHECK(back.num_triangles() == 3);

    // One triangle: the swaps line is "swaps " with an empty string; an empty GL form is "gl".
    hamstrip::io::StripFile one;
    one.num_vertices = 3;
    one.generalized = {2, 0, 1};
    const std::string t1 = hamstrip::io::format_strip(one);
    CHECK(t1 == "hamstrip-strip 1\nvertices 3\ntriangles 1\nclosed 0\ngeneralized 2 0 1\nswaps \ngl\n");
    REQUIRE(hamstrip::io::parse_strip(t1, back, error));
    CHECK(back == one);
    // Windows line ends and a missing final newline are accepted.
    REQUIRE(hamstrip::io::parse_strip("hamstrip-strip 1\r\nvertices 3\r\ntriangles 1\r\nclosed 0\r\ngeneralized 2 0 1\r\n"
                                      "swaps\r\ngl 2 0 1",
                                      back, error));
    CHECK(back.gl == std::vector<uint32_t>{2, 0, 1});
}

TEST_CASE("format_strip: large strips round-trip through a file", "[io]")
{
    TempDir dir;
    hamstrip::io::StripFile s;
    s.num_vertices = 1000000;
    s.closed = true;
    uint32_t x = 7;
    for (int i = 0; i < 200002; ++i)
    {
        x = x * 1664525u + 1013904223u;
        s.generalized.push_back(x % s.num_vertices);
        if (i >= 3)
            s.swaps.push_back(uint8_t((x >> 20) & 1));
        s.gl.push_back(x % 977);
    }
    const std::string path = dir.file("big.strip");
    std::string error;
    REQUIRE(hamstrip::io::write_file_atomic(path, hamstrip::io::format_strip(s), error));
    hamstrip::io::StripFile back;
    REQUIRE(hamstrip::io::read_strip_file(path, back, error));
    CHECK(back == s);
}

TEST_CASE("parse_strip: errors name the line; huge counts cost nothing", "[io]")
{
    const std::string good_tail = "closed 1\ngeneralized 0 1 2 3\nswaps 1\ngl 0 1 2 0 3\n";
    auto error_of = [](const std::string& text) {
        hamstrip::io::StripFile f;
        std::string e;
        CHECK_FALSE(hamstrip::io::parse_strip(text, f, e));
        CHECK(f.generalized.empty());
        return e;
    };
    std::string ok_text = "hamstrip-strip 1\nvertices 4\ntriangles 2\n" + good_tail;
    hamstrip::io::StripFile f;
    std::string e;
    REQUIRE(hamstrip::io::parse_strip(ok_text, f, e));

    CHECK(error_of("") == "line 0: empty file, expected 'hamstrip-strip 1'");
    CHECK(error_of("\x7f" "ELF\x01\x02garbage\n").rfind("line 1: not a .strip file", 0) == 0);
    CHECK(error_of("hamstrip-strip 2\n") == "line 1: unsupported .strip version '2' (this reader knows 1)");
    CHECK(error_of("hamstrip-strip 1\nvertices x\n") == "line 2: bad vertices value 'x'");
    CHECK(error_of("hamstrip-strip 1\nvertices 4\n") == "line 2: file ends before the 'triangles' line");
    CHECK(error_of("hamstrip-strip 1\nvertices 4\ntriangles 0\n" + good_tail) == "line 3: a strip has at least one triangle");
    CHECK(error_of("hamstrip-strip 1\nvertices 4\ntriangles 2\nclosed 2\n").rfind("line 4: bad closed value", 0) == 0);
    CHECK(error_of("hamstrip-strip 1\nvertices 4\ntriangles 3\n" + good_tail) == "line 5: generalized has 4 indices, expected 5");
    CHECK(error_of("hamstrip-strip 1\nvertices 3\ntriangles 2\n" + good_tail) ==
          "line 5: generalized entry 3: index 3 out of range (3 vertices)");
    CHECK(error_of("hamstrip-strip 1\nvertices 4\ntriangles 2\nclosed 1\ngeneralized 0 1 -2 3\n") ==
          "line 5: generalized entry 2: '-2' is not an index");
    CHECK(error_of("hamstrip-strip 1\nvertices 4\ntriangles 2\nclosed 1\ngeneralized 0 1 2 3\nswaps 2\n") ==
          "line 6: swap 1 is '2', not 0 or 1");
    CHECK(error_of("hamstrip-strip 1\nvertices 4\ntriangles 2\nclosed 1\ngeneralized 0 1 2 3\nswaps 10\n") ==
          "line 6: swaps has 2 bits, expected 1");
    CHECK(error_of("hamstrip-strip 1\nvertices 4\ntriangles 2\nclosed 1\ngeneralized 0 1 2 3\nswaps 1\ngl 0 9\n") ==
          "line 7: gl entry 1: index 9 out of range (4 vertices)");
    CHECK(error_of(ok_text + "more\n") == "line 8: unexpected text after the 'gl' line");
    CHECK(error_of("hamstrip-strip 1\nvertices 4\ntriangles 2\ngeneralized 0 1 2 3\n") ==
          "line 4: expected 'closed', found 'generalized'");

    const double before = peak_rss_mib();
    CHECK(error_of("hamstrip-strip 1\nvertices 4\ntriangles 5000000000\n" + good_tail) ==
          "line 3: bad triangles value '5000000000'");
    CHECK(error_of("hamstrip-strip 1\nvertices 4\ntriangles 4000000000\n" + good_tail) ==
          "line 5: generalized has 4 indices, expected 4000000002");
    CHECK(error_of("hamstrip-strip 1\nvertices 99999999999999999999\n") ==
          "line 2: bad vertices value '99999999999999999999'");
    CHECK(peak_rss_mib() - before < 256.0); // the declared counts were never allocated
}

TEST_CASE("read_strip_file: file errors carry the path", "[io]")
{
    TempDir dir;
    hamstrip::io::StripFile f;
    std::string e;
    CHECK_FALSE(hamstrip::io::read_strip_file(dir.file("none.strip"), f, e));
    CHECK(e == dir.file("none.strip") + ": no such file");
    CHECK_FALSE(hamstrip::io::read_strip_file(dir.path().string(), f, e));
    CHECK(e == dir.path().string() + ": is a directory, not a .strip file");
    const std::string bad = dir.write("bad.strip", "hamstrip-strip 1\nvertices 4\ntriangles two\n");
    CHECK_FALSE(hamstrip::io::read_strip_file(bad, f, e));
    CHECK(e == bad + ": line 3: bad triangles value 'two'");
}

// ---------------------------------------------------------------------------------------------
// Atomic output
// ---------------------------------------------------------------------------------------------

TEST_CASE("write_file_atomic: writes, replaces, and leaves no temporary behind", "[io]")
{
    TempDir dir;
    const std::string path = dir.file("out.txt");
    std::string error;
    REQUIRE(hamstrip::io::write_file_atomic(path, "first", error));
    CHECK(slurp(path) == "first");
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    REQUIRE(hamstrip::io::write_file_atomic(path, "second", error, {}, {.sync = true}));
    CHECK(slurp(path) == "second");
    CHECK((fs::status(path).permissions() & fs::perms::all) ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
    REQUIRE(hamstrip::io::write_file_atomic(path, "", error));
    CHECK(slurp(path).empty());
    CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()) == 1);
}

TEST_CASE("write_file_atomic: refuses an output that is one of the inputs", "[io]")
{
    TempDir dir;
    const std::string in = dir.write("mesh.obj", cube_obj);
    fs::create_directory(dir.file("sub"));
    std::string error;
    const std::vector<std::string> inputs = {dir.file("other.obj"), in};
    CHECK_FALSE(hamstrip::io::write_file_atomic(in, "x", error, inputs));
    CHECK(error == in + ": refusing to overwrite the input file " + in);
    // Other spellings of the same file.
    const std::string dotted = (dir.path() / "sub" / ".." / "mesh.obj").string();
    CHECK_FALSE(hamstrip::io::write_file_atomic(dotted, "x", error, inputs));
    CHECK(error.find("refusing to overwrite the input file") != std::string::npos);
    fs::create_symlink(in, dir.file("link.obj"));
    CHECK_FALSE(hamstrip::io::write_file_atomic(dir.file("link.obj"), "x", error, inputs));
    fs::create_hard_link(in, dir.file("hard.obj"));
    CHECK_FALSE(hamstrip::io::write_file_atomic(dir.file("hard.obj"), "x", error, inputs));
    CHECK(slurp(in) == cube_obj);
    // A different file is fine.
    CHECK(hamstrip::io::write_file_atomic(dir.file("out.obj"), "x", error, inputs));
}

TEST_CASE("write_file_atomic: missing or read-only directory, one clear line, no file", "[io]")
{
    TempDir dir;
    std::string error;
    const std::string missing = dir.file("no/such/dir/out.obj");
    CHECK_FALSE(hamstrip::io::write_file_atomic(missing, "x", error));
    CHECK(error == missing + ": directory '" + dir.file("no/such/dir") + "' does not exist");
    const std::string under_file = dir.write("plain", "x") + "/out.obj";
    CHECK_FALSE(hamstrip::io::write_file_atomic(under_file, "x", error));
    CHECK(error == under_file + ": '" + dir.file("plain") + "' is not a directory");
    CHECK_FALSE(hamstrip::io::write_file_atomic(dir.path().string(), "x", error));
    CHECK(error == dir.path().string() + ": is a directory");
    CHECK_FALSE(hamstrip::io::write_file_atomic("", "x", error));

    fs::create_directory(dir.file("ro"));
    const std::string old = dir.write("ro/old.obj", "old");
    fs::permissions(dir.file("ro"), fs::perms::owner_read | fs::perms::owner_exec);
    if (::access(dir.file("ro").c_str(), W_OK) == 0)
        WARN("running with permission to write a read-only directory (root?): read-only case not exercised");
    else
    {
        CHECK_FALSE(hamstrip::io::write_file_atomic(dir.file("ro/new.obj"), "x", error));
        CHECK(error == dir.file("ro/new.obj") + ": cannot create files in '" + dir.file("ro") + "' (Permission denied)");
        CHECK_FALSE(hamstrip::io::write_file_atomic(old, "new", error));
        CHECK(slurp(old) == "old");
        CHECK(std::distance(fs::directory_iterator(dir.file("ro")), fs::directory_iterator()) == 1);
    }
    // A read-only file system refuses root too.
    if (fs::is_directory("/proc/self"))
    {
        CHECK_FALSE(hamstrip::io::write_file_atomic("/proc/self/hamstrip_test.obj", "x", error));
        CHECK(error.rfind("/proc/self/hamstrip_test.obj: cannot create", 0) == 0);
    }
}

#include <sys/stat.h> // umask, for the new-file permission test below

namespace
{

// Names in a directory, hidden ones included, in directory order (the tests expect one or none).
std::vector<std::string> listing(const fs::path& dir)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    return names;
}

// Sets HAMSTRIP_NO_O_TMPFILE=1 (the named fallback) while it lives.
struct NamedFallback
{
    NamedFallback() { ::setenv("HAMSTRIP_NO_O_TMPFILE", "1", 1); }
    ~NamedFallback() { ::unsetenv("HAMSTRIP_NO_O_TMPFILE"); }
};

} // namespace

TEST_CASE("AtomicFile: streamed chunks appear under the name only at commit", "[io]")
{
    TempDir dir;
    const std::string path = dir.file("level-5.obj");
    std::string expected, error;
    hamstrip::io::AtomicFile file;
    REQUIRE(file.open(path, error));
    for (int i = 0; i < 3000; ++i) // small chunks, gathered into large writes
    {
        const std::string line = "v " + std::to_string(i) + " 0 0\n";
        REQUIRE(file.write(line, error));
        expected += line;
    }
    const std::string big(3u << 20, 'x'); // a chunk over the gathering size goes straight through
    REQUIRE(file.write(big, error));
    REQUIRE(file.write("end\n", error));
    expected += big + "end\n";
    // On a file system with O_TMPFILE the data has no name at all while it is written.
    if (file.unnamed())
        CHECK(listing(dir.path()).empty());
    else
        WARN("no O_TMPFILE here: the named fallback was used");
    CHECK_FALSE(fs::exists(path));
    REQUIRE(file.commit(error));
    CHECK(slurp(path) == expected);
    CHECK(listing(dir.path()) == std::vector<std::string>{"level-5.obj"});

    // Replacing keeps the old file's permissions and leaves no hidden link name behind.
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    hamstrip::io::AtomicFile again;
    REQUIRE(again.open(path, error));
    REQUIRE(again.write("new\n", error));
    CHECK(slurp(path) == expected); // the old file stays until the commit
    REQUIRE(again.commit(error));
    CHECK(slurp(path) == "new\n");
    CHECK((fs::status(path).permissions() & fs::perms::all) ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
    CHECK(listing(dir.path()) == std::vector<std::string>{"level-5.obj"});
}

TEST_CASE("AtomicFile: a new file gets 0666 less the umask", "[io]")
{
    TempDir dir;
    std::string error;
    const mode_t old = ::umask(027);
    const bool ok = hamstrip::io::write_file_atomic(dir.file("new.obj"), "x", error);
    ::umask(old);
    REQUIRE(ok);
    CHECK((fs::status(dir.file("new.obj")).permissions() & fs::perms::all) ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read));
}

TEST_CASE("AtomicFile: abandoning or destroying an open file leaves the old one and nothing else", "[io]")
{
    TempDir dir;
    const std::string path = dir.write("out.strip", "old");
    std::string error;
    {
        hamstrip::io::AtomicFile file;
        REQUIRE(file.open(path, error));
        REQUIRE(file.write("partial", error));
        file.abandon();
        CHECK_FALSE(file.is_open());
        CHECK_FALSE(file.write("more", error));
        CHECK(error == path + ": write failed (the file is not open)");
        CHECK_FALSE(file.commit(error));
        CHECK(error == path + ": cannot replace the file (it is not open)");
    }
    {
        hamstrip::io::AtomicFile file;
        REQUIRE(file.open(path, error));
        REQUIRE(file.write("partial", error));
    } // destroyed uncommitted
    CHECK(slurp(path) == "old");
    CHECK(listing(dir.path()) == std::vector<std::string>{"out.strip"});
    // open() checks what write_file_atomic checks, with the same messages.
    hamstrip::io::AtomicFile file;
    const std::string inputs[1] = {path};
    CHECK_FALSE(file.open(path, error, inputs));
    CHECK(error == path + ": refusing to overwrite the input file " + path);
    CHECK_FALSE(file.open(dir.file("no/out.obj"), error));
    CHECK(error == dir.file("no/out.obj") + ": directory '" + dir.file("no") + "' does not exist");
}

TEST_CASE("AtomicFile: the named fallback is listed for signal handlers and removed by them", "[io]")
{
    NamedFallback fallback;
    TempDir dir;
    const std::string path = dir.file("out.obj");
    std::string error;
    hamstrip::io::AtomicFile file;
    REQUIRE(file.open(path, error));
    CHECK_FALSE(file.unnamed());
    REQUIRE(file.write("data", error));
    const std::vector<std::string> during = listing(dir.path());
    REQUIRE(during.size() == 1);
    CHECK(during[0].rfind(".out.obj.tmp-", 0) == 0);
    // What a SIGINT/SIGTERM handler calls: the temporary goes, and the abandon after it is harmless.
    CHECK(hamstrip::io::remove_temporaries_in_flight() == 1);
    CHECK(listing(dir.path()).empty());
    CHECK(hamstrip::io::remove_temporaries_in_flight() == 0);
    file.abandon();
    // A complete write through the fallback, over an existing file, leaves only the file.
    REQUIRE(hamstrip::io::write_file_atomic(path, "first", error));
    REQUIRE(hamstrip::io::write_file_atomic(path, "second", error, {}, {.sync = true}));
    CHECK(slurp(path) == "second");
    CHECK(listing(dir.path()) == std::vector<std::string>{"out.obj"});
}
