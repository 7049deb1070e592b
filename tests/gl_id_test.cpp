// The id-image test: a real GL (OSMesa's llvmpipe) draws the same level twice, once from the GL
// strip as GL_TRIANGLE_STRIP and once from the plain triangle list, every triangle in the colour
// of its id, with the depth test on and back faces culled. Identical images, with identical
// sets of visible ids, show that the strip is exactly the mesh as GL decodes it, windings
// included: a triangle wound the wrong way would be culled and uncover what lies behind it.
#include "level_support.h"
#include "test_support.h"

#include <io/mesh_reader.h>
#include <render/gl_draw.h>

#include <set>

// Third-party one-time state that is never freed, which the sanitizer build (scripts/sanitize.sh,
// detect_leaks=1) would report as leaks of ours: Mesa's OSMesa keeps a few hundred bytes of
// global state, and OpenMesh 9.0's log streams allocate their console targets (48 bytes in 3
// objects, in libOpenMeshCore) and never delete them. Only these libraries are suppressed.
extern "C" const char* __lsan_default_suppressions()
{
    return "leak:libOSMesa.so\nleak:libLLVM\nleak:libgallium\nleak:libOpenMeshCore.so\n";
}
// Without this LSan lists the suppressions it used on stderr, breaking the one-line errors.
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }

namespace
{

namespace render = hamstrip::render;

hamstrip::PolyMesh model(const std::string& name)
{
    const hamstrip::io::ReadResult r = hamstrip::io::read_mesh(std::string(HAMSTRIP_SOURCE_DIR) + "/models/" + name);
    INFO(r.message);
    REQUIRE(r.ok);
    return r.mesh;
}

// The reference: every face's two triangles for its diagonal bit, ids 2f and 2f+1, in face
// order, straight from the quads (not from the strip).
void reference_list(const hamstrip::QuadMesh& mesh, const std::vector<uint8_t>& bits, std::vector<uint32_t>& tris,
                    std::vector<uint32_t>& ids)
{
    tris.clear();
    ids.clear();
    for (uint32_t f = 0; f < mesh.num_faces(); ++f)
    {
        uint32_t a[3], b[3];
        hamstrip::face_triangles(mesh, f, bits[f], a, b);
        tris.insert(tris.end(), a, a + 3);
        tris.insert(tris.end(), b, b + 3);
        ids.push_back(2 * f);
        ids.push_back(2 * f + 1);
    }
}

std::set<uint32_t> visible(const render::IdImage& img)
{
    std::set<uint32_t> s;
    for (uint32_t id : img.ids)
        if (id != 0) s.insert(id - 1);
    return s;
}

size_t differing_pixels(const render::IdImage& a, const render::IdImage& b)
{
    REQUIRE(a.ids.size() == b.ids.size());
    size_t n = 0;
    for (size_t i = 0; i < a.ids.size(); ++i)
        n += a.ids[i] != b.ids[i];
    return n;
}

std::vector<float> as_float(const std::vector<double>& p)
{
    return std::vector<float>(p.begin(), p.end());
}

// Two opposite fixed views of the level, so that most triangles are seen in one of them.
std::vector<render::View> views(const std::vector<float>& pos)
{
    std::array<float, 3> lo, hi;
    render::bounds(pos, lo, hi);
    render::View front = render::frame_box(lo, hi, 1.0f);
    render::View back = front;
    for (size_t d = 0; d < 3; ++d)
        back.eye[d] = 2 * front.center[d] - front.eye[d];
    return {front, back};
}

constexpr int size = 320;

} // namespace

TEST_CASE("gl id image: GL_TRIANGLE_STRIP of the GL strip draws exactly the triangle list, culled and depth-tested",
          "[gl]")
{
    INFO("GL renderer: " << render::gl_renderer());
    REQUIRE_FALSE(render::gl_renderer().empty());
    struct Case
    {
        std::string model;
        uint32_t levels;
        hamstrip::FineStrategy fine;
    };
    const std::vector<Case> cases = {
        {"cage_cube.obj", 4, hamstrip::FineStrategy::parallel},
        {"cage_cube.obj", 3, hamstrip::FineStrategy::orthogonal},
        {"cage_icosahedron.obj", 3, hamstrip::FineStrategy::parallel},
        {"cage_pentagonal_prism.obj", 3, hamstrip::FineStrategy::orthogonal},
        {"cage_tetrahedron.obj", 2, hamstrip::FineStrategy::parallel},
        {"genus3.obj", 1, hamstrip::FineStrategy::orthogonal},
        {"torus_24x32.obj", 0, hamstrip::FineStrategy::parallel},
        {"cube_l3.obj", 0, hamstrip::FineStrategy::parallel},
    };
    size_t levels_checked = 0;
    for (const Case& c : cases)
    {
        INFO(c.model);
        for (const hamstrip::subdiv::StripLevel& level : test::strip_levels(model(c.model), c.levels, c.fine))
        {
            INFO(c.model << " level " << level.level << " (" << hamstrip::fine_strategy_name(c.fine) << ")");
            const hamstrip::subdiv::LevelStrip& l = level.strips[0];
            REQUIRE(hamstrip::analyze_mesh(level.quads).consistently_oriented);
            const std::vector<float> pos = as_float(level.mesh.positions);
            std::vector<uint32_t> list, list_ids;
            reference_list(level.quads, l.split.bits, list, list_ids);
            const size_t T = list_ids.size();
            REQUIRE(l.strip.num_triangles() == T);
            std::set<uint32_t> seen;
            for (const render::View& v : views(pos))
            {
                render::IdImage from_strip, from_list;
                REQUIRE(render::draw_ids(pos, l.strip.gl, render::Primitive::triangle_strip, l.strip.triangle_ids, v,
                                         size, size, true, from_strip) == "");
                REQUIRE(render::draw_ids(pos, list, render::Primitive::triangles, list_ids, v, size, size, true,
                                         from_list) == "");
                CHECK(differing_pixels(from_strip, from_list) == 0);
                const std::set<uint32_t> a = visible(from_strip), b = visible(from_list);
                CHECK(a == b);
                // Not vacuous: a good share of the surface is on screen in each view.
                CHECK(a.size() * 5 >= std::min<size_t>(T, 4000));
                seen.insert(a.begin(), a.end());
            }
            // Between the two views, most triangles were compared.
            CHECK(seen.size() * 2 >= std::min<size_t>(T, 8000));
            ++levels_checked;
        }
    }
    CHECK(levels_checked == 5 + 4 + 3 + 3 + 2 + 2 + 1 + 1);
}

TEST_CASE("gl id image: the comparison sees a strip with the wrong winding or the wrong triangle", "[gl]")
{
    const std::vector<hamstrip::subdiv::StripLevel> chain =
        test::strip_levels(model("cage_cube.obj"), 2, hamstrip::FineStrategy::parallel);
    const hamstrip::subdiv::LevelStrip& l = chain.back().strips[0];
    const std::vector<float> pos = as_float(chain.back().mesh.positions);
    std::vector<uint32_t> list, list_ids;
    reference_list(chain.back().quads, l.split.bits, list, list_ids);
    const render::View v = views(pos)[0];
    render::IdImage ref;
    REQUIRE(render::draw_ids(pos, list, render::Primitive::triangles, list_ids, v, size, size, true, ref) == "");

    SECTION("every triangle reversed: one index in front flips GL's parity, so culling removes the front")
    {
        std::vector<uint32_t> gl = l.strip.gl;
        gl.insert(gl.begin(), gl[0]); // (g0, g0, g1) is degenerate; then every triangle is odd-shifted
        render::IdImage img;
        REQUIRE(render::draw_ids(pos, gl, render::Primitive::triangle_strip, l.strip.triangle_ids, v, size, size, true,
                                 img) == "");
        CHECK(differing_pixels(img, ref) > size_t(size) * size / 20);
        // Without culling the same strip covers the same pixels with the same triangles.
        render::IdImage unculled_strip, unculled_list;
        REQUIRE(render::draw_ids(pos, gl, render::Primitive::triangle_strip, l.strip.triangle_ids, v, size, size,
                                 false, unculled_strip) == "");
        REQUIRE(render::draw_ids(pos, list, render::Primitive::triangles, list_ids, v, size, size, false,
                                 unculled_list) == "");
        CHECK(differing_pixels(unculled_strip, unculled_list) == 0);
    }
    SECTION("two triangles' labels exchanged")
    {
        std::vector<uint32_t> ids = l.strip.triangle_ids;
        // Exchange labels of the first triangle that is visible with one far along the strip.
        const std::set<uint32_t> vis = visible(ref);
        size_t i = 0;
        while (!vis.count(ids[i]))
            ++i;
        std::swap(ids[i], ids[(i + ids.size() / 2) % ids.size()]);
        render::IdImage img;
        REQUIRE(render::draw_ids(pos, l.strip.gl, render::Primitive::triangle_strip, ids, v, size, size, true, img) == "");
        CHECK(differing_pixels(img, ref) > 0);
    }
}

TEST_CASE("gl id image: a non-orientable Klein bottle, strip and list agree with culling off", "[gl]")
{
    // No orientation exists, so winding cannot be checked; depth-tested coverage still can.
    hamstrip::QuadMesh mesh = test::quad_mesh(model("klein_12x18.obj"));
    std::vector<uint8_t> bits = hamstrip::random_diagonals(mesh.num_faces(), 7);
    REQUIRE(hamstrip::hamiltonian_split(mesh, bits).cycles_after_join == 1);
    hamstrip::Strip strip;
    REQUIRE(hamstrip::extract_strip(mesh, bits, strip));
    const std::vector<float> pos = as_float(model("klein_12x18.obj").positions);
    std::vector<uint32_t> list, list_ids;
    reference_list(mesh, bits, list, list_ids);
    for (const render::View& v : views(pos))
    {
        render::IdImage a, b;
        REQUIRE(render::draw_ids(pos, strip.gl, render::Primitive::triangle_strip, strip.triangle_ids, v, size, size,
                                 false, a) == "");
        REQUIRE(render::draw_ids(pos, list, render::Primitive::triangles, list_ids, v, size, size, false, b) == "");
        CHECK(differing_pixels(a, b) == 0);
        CHECK(visible(a) == visible(b));
        CHECK(visible(a).size() * 5 >= list_ids.size());
    }
}
