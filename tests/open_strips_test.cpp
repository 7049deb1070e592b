// Strips on meshes with boundary, triangles and n-gons (open_strips.h): properties over
// generated families with fixed seeds, the shared boundary_or_mixed models, and refusals of
// corrupted results by both the core's verify_strips and an independent decoder here.
#include "test_support.h"

#include "../tools/io/mesh_reader.h"

#include <hamstrip/open_strips.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

namespace
{

using hamstrip::PolyMesh;

// ---- generators -------------------------------------------------------------------------------

// An nx x ny grid of quads minus the faces in `holes` (cell index j * nx + i), positions in the
// plane; counter-clockwise faces.
PolyMesh grid(uint32_t nx, uint32_t ny, const std::set<uint32_t>& holes = {})
{
    PolyMesh m;
    for (uint32_t j = 0; j <= ny; ++j)
        for (uint32_t i = 0; i <= nx; ++i)
            m.positions.insert(m.positions.end(), {double(i), double(j), 0.0});
    for (uint32_t j = 0; j < ny; ++j)
        for (uint32_t i = 0; i < nx; ++i)
        {
            if (holes.count(j * nx + i)) continue;
            const uint32_t v = j * (nx + 1) + i;
            m.face_sizes.push_back(4);
            m.indices.insert(m.indices.end(), {v, v + 1, v + nx + 2, v + nx + 1});
        }
    return m;
}

// Rectangular holes [x0, x1) x [y0, y1) in an nx-wide grid.
void add_hole(std::set<uint32_t>& holes, uint32_t nx, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1)
{
    for (uint32_t j = y0; j < y1; ++j)
        for (uint32_t i = x0; i < x1; ++i)
            holes.insert(j * nx + i);
}

// A grid with `count` random rectangular holes, each kept one face away from the others and
// from the border (so no vertex becomes a bow-tie).
PolyMesh grid_with_holes(uint32_t nx, uint32_t ny, uint32_t count, std::mt19937_64& rng)
{
    std::set<uint32_t> holes, blocked;
    for (uint32_t tries = 0; tries < 100 * count && count > 0; ++tries)
    {
        const uint32_t w = 1 + uint32_t(rng() % 3), h = 1 + uint32_t(rng() % 3);
        if (w + 2 > nx || h + 2 > ny) continue;
        const uint32_t x0 = 1 + uint32_t(rng() % (nx - w - 1)), y0 = 1 + uint32_t(rng() % (ny - h - 1));
        bool free = true;
        for (uint32_t j = y0 - 1; j <= y0 + h && free; ++j)
            for (uint32_t i = x0 - 1; i <= x0 + w && free; ++i)
                free = !blocked.count(j * nx + i);
        if (!free) continue;
        add_hole(holes, nx, x0, y0, x0 + w, y0 + h);
        for (uint32_t j = y0 - 1; j <= y0 + h; ++j)
            for (uint32_t i = x0 - 1; i <= x0 + w; ++i)
                blocked.insert(j * nx + i);
        --count;
    }
    return grid(nx, ny, holes);
}

// n around, m along: a tube with two boundary loops.
PolyMesh cylinder(uint32_t n, uint32_t m)
{
    PolyMesh out;
    for (uint32_t j = 0; j <= m; ++j)
        for (uint32_t i = 0; i < n; ++i)
            out.positions.insert(out.positions.end(),
                                 {std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), double(j)});
    for (uint32_t j = 0; j < m; ++j)
        for (uint32_t i = 0; i < n; ++i)
        {
            const uint32_t a = j * n + i, b = j * n + (i + 1) % n;
            out.face_sizes.push_back(4);
            out.indices.insert(out.indices.end(), {a, b, b + n, a + n});
        }
    return out;
}

// An s x s x s cube surface, outward faces, without the sides in `removed` (bit 2a + sign for
// axis a: sign 1 is the side at coordinate s).
PolyMesh open_cube(uint32_t s, uint32_t removed)
{
    PolyMesh m;
    const uint32_t w = s + 1;
    std::vector<uint32_t> id(size_t(w) * w * w, hamstrip::invalid_index);
    auto vid = [&](std::array<uint32_t, 3> p)
    {
        uint32_t& v = id[(size_t(p[2]) * w + p[1]) * w + p[0]];
        if (v == hamstrip::invalid_index)
        {
            v = m.num_vertices();
            m.positions.insert(m.positions.end(), {double(p[0]), double(p[1]), double(p[2])});
        }
        return v;
    };
    for (uint32_t a = 0; a < 3; ++a)
        for (uint32_t sign = 0; sign < 2; ++sign)
        {
            if (removed & (1u << (2 * a + sign))) continue;
            const uint32_t u = (a + 1) % 3, v = (a + 2) % 3;
            for (uint32_t j = 0; j < s; ++j)
                for (uint32_t i = 0; i < s; ++i)
                {
                    auto at = [&](uint32_t x, uint32_t y)
                    {
                        std::array<uint32_t, 3> p{};
                        p[a] = sign ? s : 0;
                        p[u] = x;
                        p[v] = y;
                        return vid(p);
                    };
                    std::array<uint32_t, 4> q{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
                    if (!sign) std::reverse(q.begin(), q.end());
                    m.face_sizes.push_back(4);
                    m.indices.insert(m.indices.end(), q.begin(), q.end());
                }
        }
    return m;
}

// A torus with `count` rectangular holes kept apart.
PolyMesh torus_with_holes(uint32_t n, uint32_t mm, uint32_t count, std::mt19937_64& rng)
{
    PolyMesh t = hamstrip::make_torus(n, mm);
    std::set<uint32_t> drop;
    std::set<std::pair<uint32_t, uint32_t>> blocked;
    for (uint32_t tries = 0; tries < 100 * count && count > 0; ++tries)
    {
        const uint32_t w = 1 + uint32_t(rng() % 2), h = 1 + uint32_t(rng() % 2);
        const uint32_t x0 = uint32_t(rng() % n), y0 = uint32_t(rng() % mm);
        bool free = true;
        for (uint32_t j = 0; j < h + 2 && free; ++j)
            for (uint32_t i = 0; i < w + 2 && free; ++i)
                free = !blocked.count({(x0 + n - 1 + i) % n, (y0 + mm - 1 + j) % mm});
        if (!free) continue;
        for (uint32_t j = 0; j < h + 2; ++j)
            for (uint32_t i = 0; i < w + 2; ++i)
                blocked.insert({(x0 + n - 1 + i) % n, (y0 + mm - 1 + j) % mm});
        for (uint32_t j = 0; j < h; ++j)
            for (uint32_t i = 0; i < w; ++i)
                drop.insert(((x0 + i) % n) * mm + (y0 + j) % mm); // make_torus: face i * m + j
        --count;
    }
    PolyMesh out;
    out.positions = t.positions;
    for (uint32_t f = 0; f < t.num_faces(); ++f)
    {
        if (drop.count(f)) continue;
        out.face_sizes.push_back(4);
        out.indices.insert(out.indices.end(), t.indices.begin() + 4 * f, t.indices.begin() + 4 * f + 4);
    }
    return out;
}

std::vector<uint32_t> face_starts(const PolyMesh& m)
{
    std::vector<uint32_t> first(m.num_faces() + 1, 0);
    for (uint32_t f = 0; f < m.num_faces(); ++f)
        first[f + 1] = first[f] + m.face_sizes[f];
    return first;
}

// Splits about `tri_share` of the quads into two triangles, then merges about `ngon_share` of
// the faces with a neighbour into one polygon (a pentagon to a heptagon when the two share just
// one edge and its two vertices). The surface and its boundary stay the same.
PolyMesh mix_faces(const PolyMesh& in, double tri_share, double ngon_share, std::mt19937_64& rng)
{
    PolyMesh m;
    m.positions = in.positions;
    std::vector<uint32_t> first = face_starts(in);
    std::uniform_real_distribution<double> coin(0, 1);
    std::vector<std::vector<uint32_t>> faces;
    for (uint32_t f = 0; f < in.num_faces(); ++f)
    {
        std::vector<uint32_t> v(in.indices.begin() + first[f], in.indices.begin() + first[f + 1]);
        if (v.size() == 4 && coin(rng) < tri_share)
        {
            const uint32_t r = uint32_t(rng() & 1u);
            faces.push_back({v[r], v[r + 1], v[r + 2]});
            faces.push_back({v[r + 2], v[(r + 3) % 4], v[r]});
        }
        else
            faces.push_back(v);
    }
    const size_t target = size_t(ngon_share * double(faces.size()));
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> directed; // (a, b) -> face holding a -> b
    for (uint32_t f = 0; f < faces.size(); ++f)
        for (size_t k = 0; k < faces[f].size(); ++k)
            directed[{faces[f][k], faces[f][(k + 1) % faces[f].size()]}] = f;
    std::vector<uint8_t> gone(faces.size(), 0), merged(faces.size(), 0);
    size_t made = 0;
    for (size_t tries = 0; tries < 20 * faces.size() && made < target; ++tries)
    {
        const uint32_t f = uint32_t(rng() % faces.size());
        if (gone[f] || merged[f]) continue;
        const auto& A = faces[f];
        const size_t k = rng() % A.size();
        const uint32_t p = A[k], q = A[(k + 1) % A.size()];
        auto it = directed.find({q, p});
        if (it == directed.end()) continue;
        const uint32_t g = it->second;
        if (g == f || gone[g] || merged[g]) continue;
        const auto& Bf = faces[g];
        if (A.size() + Bf.size() - 2 > 7) continue;
        uint32_t common = 0;
        for (uint32_t a : A)
            common += uint32_t(std::count(Bf.begin(), Bf.end(), a));
        if (common != 2) continue;
        // A from q round to p, then B's vertices strictly between p and q.
        std::vector<uint32_t> poly;
        for (size_t i = 0; i < A.size(); ++i)
            poly.push_back(A[(k + 1 + i) % A.size()]);
        const size_t pb = size_t(std::find(Bf.begin(), Bf.end(), p) - Bf.begin());
        for (size_t i = 1; i + 1 < Bf.size(); ++i)
            poly.push_back(Bf[(pb + i) % Bf.size()]);
        for (size_t i = 0; i < poly.size(); ++i)
            directed[{poly[i], poly[(i + 1) % poly.size()]}] = f;
        directed.erase({p, q});
        directed.erase({q, p});
        faces[f] = poly;
        gone[g] = merged[f] = 1;
        ++made;
    }
    for (uint32_t f = 0; f < faces.size(); ++f)
        if (!gone[f])
        {
            m.face_sizes.push_back(uint32_t(faces[f].size()));
            m.indices.insert(m.indices.end(), faces[f].begin(), faces[f].end());
        }
    return m;
}

// ---- the independent check ---------------------------------------------------------------------

using Tri = std::array<uint32_t, 3>;

Tri canonical(Tri t) // the rotation starting at the lowest index: keeps the winding
{
    while (t[0] > t[1] || t[0] > t[2])
        t = {t[1], t[2], t[0]};
    return t;
}

// Decodes the GL strip as a GPU would and compares it with the result, and the result with the
// input faces, using only the raw polygon list: "" when all agree.
std::string independent_check(const PolyMesh& mesh, const hamstrip::StripSet& s, bool oriented)
{
    std::vector<Tri> gpu;
    for (size_t i = 0; i + 2 < s.gl.size(); ++i)
    {
        Tri t{s.gl[i], s.gl[i + 1], s.gl[i + 2]};
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
        if (i & 1) std::swap(t[0], t[1]);
        gpu.push_back(t);
    }
    const size_t nt = s.triangle_face.size();
    if (gpu.size() != nt)
        return "GPU decodes " + std::to_string(gpu.size()) + " triangles, result lists " + std::to_string(nt);
    std::multiset<Tri> a, b;
    for (size_t t = 0; t < nt; ++t)
    {
        Tri listed{s.triangles[3 * t], s.triangles[3 * t + 1], s.triangles[3 * t + 2]};
        Tri g = gpu[t];
        if (!oriented)
        {
            std::sort(listed.begin(), listed.end());
            std::sort(g.begin(), g.end());
        }
        a.insert(canonical(listed));
        b.insert(canonical(g));
    }
    if (a != b) return "GPU triangles differ from the result's (as a multiset, with winding)";
    // Against the faces: per face n - 2 triangles of its corners in its winding, area-free:
    // the triangles' directed sides cover each face side once and each diagonal both ways.
    const std::vector<uint32_t> first = face_starts(mesh);
    std::vector<std::vector<size_t>> per_face(mesh.num_faces());
    for (size_t t = 0; t < nt; ++t)
    {
        if (s.triangle_face[t] >= mesh.num_faces()) return "bad face index";
        per_face[s.triangle_face[t]].push_back(t);
    }
    for (uint32_t f = 0; f < mesh.num_faces(); ++f)
    {
        const uint32_t n = mesh.face_sizes[f];
        if (per_face[f].size() != n - 2) return "face " + std::to_string(f) + " has the wrong triangle count";
        std::map<uint32_t, uint32_t> pos;
        for (uint32_t k = 0; k < n; ++k)
            pos[mesh.indices[first[f] + k]] = k;
        std::multiset<std::pair<uint32_t, uint32_t>> sides;
        for (size_t t : per_face[f])
        {
            uint32_t p[3];
            for (int j = 0; j < 3; ++j)
            {
                auto it = pos.find(s.triangles[3 * t + j]);
                if (it == pos.end()) return "triangle off its face";
                p[j] = it->second;
            }
            if ((p[1] + n - p[0]) % n + (p[2] + n - p[1]) % n + (p[0] + n - p[2]) % n != n)
                return "triangle against its face's winding";
            for (int j = 0; j < 3; ++j)
                sides.insert({p[j], p[(j + 1) % 3]});
        }
        for (auto [i, j] : sides)
        {
            if (sides.count({i, j}) != 1) return "a side used twice";
            if (j != (i + 1) % n && sides.count({j, i}) != 1) return "a diagonal on one side only";
        }
        for (uint32_t k = 0; k < n; ++k)
            if (!sides.count({k, (k + 1) % n})) return "a face side uncovered";
    }
    return "";
}

struct Outcome
{
    uint32_t strips = 0, bound = 0, baseline = 0, half_boundary = 0, closed_pieces = 0, pass = 0;
    size_t triangles = 0, gl = 0;
};

// Builds, strips (improved and baseline), and checks everything every result must satisfy.
Outcome strip_and_check(const PolyMesh& mesh)
{
    hamstrip::PolygonMesh pm;
    const hamstrip::Diagnostic d =
        hamstrip::build_polygon_mesh(mesh.num_vertices(), mesh.face_sizes, mesh.indices, pm);
    INFO(d.message());
    REQUIRE(d.ok());
    hamstrip::StripSetOptions opt;
    opt.compare_baseline = true;
    const hamstrip::StripSet s = hamstrip::build_strips(pm, opt);
    hamstrip::StripSetOptions base_opt;
    base_opt.improve = false;
    const hamstrip::StripSet base = hamstrip::build_strips(pm, base_opt);
    for (const hamstrip::StripSet* r : {&s, &base})
    {
        const std::string v = hamstrip::verify_strips(pm, *r);
        INFO("verify_strips: " << v);
        CHECK(v.empty());
        const std::string e = independent_check(mesh, *r, pm.consistently_oriented);
        INFO("independent: " << e);
        CHECK(e.empty());
        CHECK(r->stats.strips == r->num_strips());
        CHECK(r->stats.strips >= r->stats.lower_bound);
    }
    CHECK(s.stats.baseline_computed);
    CHECK(s.stats.strips <= base.stats.strips);
    CHECK(s.stats.baseline_strips == base.stats.strips);
    if (pm.all_quads)
    {
        CHECK(base.stats.strips <= s.stats.half_boundary + s.stats.closed_pieces);
        CHECK(s.stats.strips <= s.stats.half_boundary + s.stats.closed_pieces);
    }
    Outcome o;
    o.strips = s.stats.strips;
    o.bound = s.stats.lower_bound;
    o.baseline = base.stats.strips;
    o.half_boundary = s.stats.half_boundary;
    o.closed_pieces = s.stats.closed_pieces;
    o.pass = s.stats.pass_through_faces;
    o.triangles = s.num_triangles();
    o.gl = s.gl.size();
    return o;
}

struct Tally
{
    uint32_t meshes = 0, at_bound = 0, strips = 0, bound = 0, baseline = 0;
    size_t triangles = 0, gl = 0;
    void add(const Outcome& o)
    {
        ++meshes;
        at_bound += o.strips == o.bound;
        strips += o.strips;
        bound += o.bound;
        baseline += o.baseline;
        triangles += o.triangles;
        gl += o.gl;
    }
    void report(const char* family) const
    {
        std::printf(
            "[open] %-28s meshes %3u  at bound %3u  strips %5u  bound %5u  baseline %6u  gl/tri %.3f\n",
            family, meshes, at_bound, strips, bound, baseline,
            triangles ? double(gl) / double(triangles) : 0.0);
    }
};

// Each mesh as generated and under two scrambled numberings.
void run_family(const char* name, const std::vector<PolyMesh>& meshes, uint64_t seed, Tally& tally)
{
    std::mt19937_64 rng(seed);
    for (size_t i = 0; i < meshes.size(); ++i)
    {
        INFO(name << " mesh " << i);
        const Outcome o = strip_and_check(meshes[i]);
        if (o.strips != o.bound && std::getenv("HAMSTRIP_OPEN_VERBOSE"))
            std::printf("[open]   %s mesh %zu: F %u, strips %u, bound %u, baseline %u\n", name, i,
                        meshes[i].num_faces(), o.strips, o.bound, o.baseline);
        tally.add(o);
        for (int r = 0; r < 2; ++r)
            strip_and_check(test::scrambled(meshes[i], rng, r));
    }
    tally.report(name);
}

} // namespace

TEST_CASE("open strips: grids with holes, cylinders, open cubes and tori with holes", "[open]")
{
    std::mt19937_64 rng(16);
    for (double tri : {0.0, 0.05, 0.15, 0.3})
    {
        std::vector<PolyMesh> grids, cylinders, cubes, tori;
        for (uint32_t i = 0; i < 6; ++i)
        {
            PolyMesh g =
                grid_with_holes(4 + uint32_t(rng() % 12), 3 + uint32_t(rng() % 12), uint32_t(rng() % 4), rng);
            PolyMesh c = cylinder(3 + uint32_t(rng() % 10), 1 + uint32_t(rng() % 8));
            PolyMesh k =
                open_cube(1 + uint32_t(rng() % 4), 1u << (rng() % 6) | (i > 2 ? 1u << (rng() % 6) : 0u));
            PolyMesh t = torus_with_holes(6 + uint32_t(rng() % 8), 6 + uint32_t(rng() % 8),
                                          1 + uint32_t(rng() % 3), rng);
            for (PolyMesh* m : {&g, &c, &k, &t})
                if (tri > 0) *m = mix_faces(*m, tri, 0.0, rng);
            grids.push_back(g);
            cylinders.push_back(c);
            cubes.push_back(k);
            tori.push_back(t);
        }
        const std::string suffix = tri > 0 ? " + " + std::to_string(int(tri * 100)) + "% tri" : " (quads)";
        Tally a, b, c, d;
        run_family(("grid+holes" + suffix).c_str(), grids, 1, a);
        run_family(("cylinder" + suffix).c_str(), cylinders, 2, b);
        run_family(("open cube" + suffix).c_str(), cubes, 3, c);
        run_family(("torus+holes" + suffix).c_str(), tori, 4, d);
    }
}

TEST_CASE("open strips: non-orientable Klein bottles with a hole", "[open]")
{
    std::mt19937_64 rng(17);
    std::vector<PolyMesh> meshes;
    for (uint32_t i = 0; i < 4; ++i)
    {
        const PolyMesh k = hamstrip::make_klein(6 + 2 * i, 5 + i);
        PolyMesh m;
        m.positions = k.positions;
        m.face_sizes.assign(k.face_sizes.begin() + 1, k.face_sizes.end());
        m.indices.assign(k.indices.begin() + 4, k.indices.end());
        meshes.push_back(i % 2 ? mix_faces(m, 0.15, 0.05, rng) : m);
    }
    Tally t;
    run_family("klein - 1 face", meshes, 7, t);
}

TEST_CASE("open strips: pentagons to heptagons and the hard mix", "[open]")
{
    std::mt19937_64 rng(1616);
    std::vector<PolyMesh> some, hard;
    for (uint32_t i = 0; i < 6; ++i)
    {
        some.push_back(mix_faces(grid_with_holes(10, 9, 2, rng), 0.1, 0.1, rng));
        hard.push_back(mix_faces(torus_with_holes(12, 10, 2, rng), 0.25, 0.2, rng));
    }
    size_t tris = 0, ngons = 0, faces = 0;
    for (const PolyMesh& m : hard)
        for (uint32_t n : m.face_sizes)
            tris += n == 3, ngons += n > 4, ++faces;
    std::printf("[open] hard mix: %.0f%% triangles, %.0f%% n-gons\n", 100.0 * double(tris) / double(faces),
                100.0 * double(ngons) / double(faces));
    Tally a, b;
    run_family("grid n-gons", some, 5, a);
    run_family("hard mix", hard, 6, b);
}

TEST_CASE("open strips: shared boundary_or_mixed models", "[open]")
{
    for (const auto& path : test::shared_models("boundary_or_mixed"))
    {
        const hamstrip::io::ReadResult r = hamstrip::io::read_mesh(path.string());
        INFO(path.string() << ": " << r.message);
        REQUIRE(r.ok);
        const Outcome o = strip_and_check(r.mesh);
        std::printf(
            "[open] %-34s F %5u  B %4u  strips %4u  bound %3u  baseline %4u  pass-through %4u  gl/tri %.3f\n",
            path.filename().string().c_str(), r.mesh.num_faces(), 2 * o.half_boundary, o.strips, o.bound,
            o.baseline, o.pass, double(o.gl) / double(o.triangles));
    }
}

namespace
{

// A small mixed mesh (quads, triangles, n-gons, holes) and its strips, for the corruptions.
struct Subject
{
    PolyMesh mesh;
    hamstrip::PolygonMesh pm;
    hamstrip::StripSet strips;
};

Subject subject()
{
    std::mt19937_64 rng(99);
    Subject s;
    s.mesh = mix_faces(grid_with_holes(9, 8, 2, rng), 0.2, 0.1, rng);
    REQUIRE(
        hamstrip::build_polygon_mesh(s.mesh.num_vertices(), s.mesh.face_sizes, s.mesh.indices, s.pm).ok());
    s.strips = hamstrip::build_strips(s.pm);
    REQUIRE(hamstrip::verify_strips(s.pm, s.strips).empty());
    REQUIRE(independent_check(s.mesh, s.strips, true).empty());
    return s;
}

// Both checkers on a corrupted copy: the core must refuse; `independent` says whether the test's
// own decoder (which reads only the triangles, faces and GL) must refuse too.
void refused(const Subject& s, const hamstrip::StripSet& bad, bool independent)
{
    const std::string v = hamstrip::verify_strips(s.pm, bad);
    INFO("verify_strips said: " << v);
    CHECK(!v.empty());
    if (independent) CHECK(!independent_check(s.mesh, bad, true).empty());
}

} // namespace

TEST_CASE("open strips: corrupted results are refused", "[open]")
{
    const Subject s = subject();
    const hamstrip::StripSet& good = s.strips;
    REQUIRE(good.num_triangles() > 20);

    SECTION("decoding: a swap bit or a generalized vertex changed")
    {
        hamstrip::StripSet a = good, b = good;
        a.swaps[a.swaps.size() / 2] ^= 1u;
        refused(s, a, false);
        b.generalized[b.generalized.size() / 3] = b.generalized[b.generalized.size() / 3 + 5];
        refused(s, b, false);
    }
    SECTION("winding: a listed triangle reversed, or a GL join's parity index removed")
    {
        hamstrip::StripSet a = good;
        std::swap(a.triangles[3 * 7], a.triangles[3 * 7 + 1]);
        refused(s, a, true);
        // Drop the first index of the GL strip: every later triangle changes parity.
        hamstrip::StripSet b = good;
        b.gl.erase(b.gl.begin());
        refused(s, b, true);
    }
    SECTION("faces: a triangle given to another face, or a triangle missing")
    {
        hamstrip::StripSet a = good;
        a.triangle_face[3] = (a.triangle_face[3] + 1) % s.pm.num_faces();
        refused(s, a, true);
        hamstrip::StripSet b = good;
        b.triangles.resize(b.triangles.size() - 3);
        b.triangle_face.pop_back();
        b.generalized.pop_back();
        b.swaps.pop_back();
        --b.strip_first.back();
        refused(s, b, true);
    }
    SECTION("GL: an index replaced, or the GL strip of another result")
    {
        hamstrip::StripSet a = good;
        a.gl[a.gl.size() / 2] = (a.gl[a.gl.size() / 2] + 1) % s.pm.num_vertices;
        refused(s, a, true);
        hamstrip::StripSet b = good;
        std::reverse(b.gl.begin(), b.gl.end());
        refused(s, b, false);
    }
    SECTION("strip boundaries: a triangle moved to the next strip, or one strip cut in two")
    {
        hamstrip::StripSet a = good;
        if (a.num_strips() > 1)
            --a.strip_first[1];
        else
            a.strip_first.back() -= 1; // the last triangle outside every strip
        refused(s, a, false);
        hamstrip::StripSet b = good;
        b.strip_first.insert(b.strip_first.begin() + 1, 2);
        b.strip_closed.push_back(0);
        refused(s, b, false);
    }
    SECTION("closing: an open strip whose ends do not meet marked closed, on a row and a band")
    {
        for (uint32_t rows : {1u, 2u})
        {
            const PolyMesh g = grid(7, rows);
            hamstrip::PolygonMesh pm;
            REQUIRE(hamstrip::build_polygon_mesh(g.num_vertices(), g.face_sizes, g.indices, pm).ok());
            hamstrip::StripSet r = hamstrip::build_strips(pm);
            REQUIRE(hamstrip::verify_strips(pm, r).empty());
            REQUIRE(r.num_strips() == 1);
            REQUIRE(r.strip_closed[0] == 0);
            r.strip_closed[0] = 1;
            CHECK(!hamstrip::verify_strips(pm, r).empty());
        }
    }
}

TEST_CASE("open strips: triangulations and links are checked", "[open]")
{
    // One quad and one triangle sharing edge (1,2): quad (0,1,2,3)... a triangle (1,4,2).
    PolyMesh m;
    m.positions.assign(15, 0.0);
    m.face_sizes = {4, 3};
    m.indices = {0, 1, 2, 3, 2, 1, 4};
    hamstrip::PolygonMesh pm;
    REQUIRE(hamstrip::build_polygon_mesh(5, m.face_sizes, m.indices, pm).ok());
    const hamstrip::StripSet good = hamstrip::build_strips(pm);
    REQUIRE(hamstrip::verify_strips(pm, good).empty());
    CHECK(good.num_strips() == 1);
    auto strip_of = [&](std::vector<std::vector<uint32_t>> tris, std::vector<uint32_t> faces)
    {
        // Each triangle a strip of its own (no windows to check): only the faces' triangulation.
        hamstrip::StripSet s;
        s.num_vertices = 5;
        s.strip_first = {0};
        for (size_t t = 0; t < tris.size(); ++t)
        {
            s.triangles.insert(s.triangles.end(), tris[t].begin(), tris[t].end());
            s.generalized.insert(s.generalized.end(), tris[t].begin(), tris[t].end());
            s.triangle_face.push_back(faces[t]);
            s.strip_closed.push_back(0);
            s.strip_first.push_back(uint32_t(t + 1));
            // Joined as the library joins: the last index and the next first repeated, each
            // strip starting at an even position.
            if (!s.gl.empty())
            {
                s.gl.push_back(s.gl.back());
                s.gl.push_back(tris[t][0]);
                if (s.gl.size() % 2) s.gl.push_back(tris[t][0]);
            }
            s.gl.insert(s.gl.end(), tris[t].begin(), tris[t].end());
        }
        return s;
    };
    // The same three triangles, each alone: a valid cover.
    const hamstrip::StripSet alone = strip_of({{0, 1, 2}, {2, 3, 0}, {2, 1, 4}}, {0, 0, 1});
    CHECK(hamstrip::verify_strips(pm, alone).empty());
    // Overlap: both halves of the quad on different diagonals; and a triangle left uncovered.
    CHECK(!hamstrip::verify_strips(pm, strip_of({{0, 1, 2}, {1, 2, 3}, {2, 1, 4}}, {0, 0, 1})).empty());
    CHECK(!hamstrip::verify_strips(pm, strip_of({{0, 1, 2}, {0, 1, 2}, {2, 1, 4}}, {0, 0, 1})).empty());
    // Links: (0,1,2) then (2,1,4) as one strip, window (1,2), both claimed by the quad: the
    // window is the quad's side, not a diagonal; and the same with the true faces but (2,1,4)
    // claimed by the quad's other half's place (window off the mesh edge between the faces).
    hamstrip::StripSet joined;
    joined.num_vertices = 5;
    joined.strip_first = {0, 2};
    joined.strip_closed = {0};
    joined.triangles = {0, 1, 2, 2, 1, 4};
    joined.triangle_face = {0, 1};
    joined.generalized = {0, 1, 2, 4};
    joined.swaps = {0};
    // Glue the lone half (2,3,0) on as a second strip so the cover is complete.
    joined.strip_first.push_back(3);
    joined.strip_closed.push_back(0);
    joined.triangles.insert(joined.triangles.end(), {2, 3, 0});
    joined.triangle_face.push_back(0);
    joined.generalized.insert(joined.generalized.end(), {2, 3, 0});
    joined.gl = {0, 1, 2, 4, 4, 2, 2, 3, 0};
    const std::string ok = hamstrip::verify_strips(pm, joined);
    INFO(ok);
    CHECK(ok.empty()); // (0,1,2) and (2,1,4) do share mesh edge (1,2) between faces 0 and 1
    hamstrip::StripSet inside = joined;
    inside.triangle_face[1] = 0;
    CHECK(!hamstrip::verify_strips(pm, inside).empty());
    hamstrip::StripSet off = joined;
    off.generalized[0] = 3; // window (3,1)... triangle (3,1,2) is no longer listed one
    CHECK(!hamstrip::verify_strips(pm, off).empty());
}

TEST_CASE("open strips: input checks name the first offending element", "[open]")
{
    hamstrip::PolygonMesh pm;
    const std::vector<uint32_t> sizes3 = {3, 3, 3};
    // Non-manifold edge (0,1) on three triangles.
    const std::vector<uint32_t> fin = {0, 1, 2, 1, 0, 3, 0, 1, 4};
    hamstrip::Diagnostic d = hamstrip::build_polygon_mesh(5, sizes3, fin, pm);
    CHECK(d.status == hamstrip::Status::non_manifold_edge);
    CHECK(d.value == 3);
    // Bow-tie at vertex 0: two triangles meeting only there.
    const std::vector<uint32_t> sizes2 = {3, 3};
    const std::vector<uint32_t> bowtie = {0, 1, 2, 0, 3, 4};
    d = hamstrip::build_polygon_mesh(5, sizes2, bowtie, pm);
    CHECK(d.status == hamstrip::Status::non_manifold_vertex);
    CHECK(d.vertex == 0);
    // Repeated vertex, index out of range, a face of two vertices.
    const std::vector<uint32_t> rep = {0, 1, 0, 2, 3, 4};
    d = hamstrip::build_polygon_mesh(5, sizes3.size() == 3 ? std::vector<uint32_t>{3, 3} : sizes2, rep, pm);
    CHECK(d.status == hamstrip::Status::degenerate_face);
    CHECK(d.face == 0);
    const std::vector<uint32_t> out = {0, 1, 2, 0, 2, 9};
    d = hamstrip::build_polygon_mesh(5, sizes2, out, pm);
    CHECK(d.status == hamstrip::Status::index_out_of_range);
    CHECK(d.face == 1);
    CHECK(d.vertex == 9);
    // Boundary and two pieces are valid now: two separate triangles give two strips.
    const std::vector<uint32_t> two = {0, 1, 2, 3, 4, 5};
    d = hamstrip::build_polygon_mesh(6, sizes2, two, pm);
    REQUIRE(d.ok());
    CHECK(pm.num_pieces == 2);
    CHECK(pm.boundary_edges == 6);
    const hamstrip::StripSet s = hamstrip::build_strips(pm);
    CHECK(hamstrip::verify_strips(pm, s).empty());
    CHECK(s.stats.strips == 2);
    CHECK(s.stats.lower_bound == 2);
}

TEST_CASE("open strips: a closed all-quad mesh takes the existing path unchanged", "[open]")
{
    const PolyMesh torus = hamstrip::make_torus(12, 9);
    hamstrip::PolygonMesh pm;
    REQUIRE(hamstrip::build_polygon_mesh(torus.num_vertices(), torus.face_sizes, torus.indices, pm).ok());
    REQUIRE(pm.closed_quad());
    const hamstrip::StripSet s = hamstrip::build_strips(pm);
    CHECK(s.stats.closed_quad_path);
    CHECK(hamstrip::verify_strips(pm, s).empty());
    const hamstrip::QuadMesh q = test::quad_mesh(torus);
    hamstrip::MeshStrip ms;
    REQUIRE(hamstrip::strip_mesh(q, hamstrip::StrategyOptions{}, ms).empty());
    CHECK(s.generalized == ms.strip.generalized);
    CHECK(s.swaps == ms.strip.swaps);
    CHECK(s.gl == ms.strip.gl);
    CHECK(s.num_strips() == 1);
    CHECK(s.strip_closed[0] == 1);
}

TEST_CASE("open strips: timing on a 1000 x 1000 grid (not a timed test)", "[.][open-speed]")
{
    {
        // The machine's yardstick: the closed path (existing code) on the 1000 x 1000 torus.
        const PolyMesh t = hamstrip::make_torus(1000, 1000);
        const auto t0 = std::chrono::steady_clock::now();
        hamstrip::PolygonMesh pm;
        REQUIRE(hamstrip::build_polygon_mesh(t.num_vertices(), t.face_sizes, t.indices, pm).ok());
        const hamstrip::StripSet s = hamstrip::build_strips(pm);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        std::printf("[open-speed] 1000^2 torus (closed path): %.1f ms, %.2f M tri/s\n", ms,
                    double(s.num_triangles()) / ms / 1e3);
    }
    const PolyMesh g = grid(1000, 1000);
    for (int rep = 0; rep < 3; ++rep)
    {
        const auto t0 = std::chrono::steady_clock::now();
        hamstrip::PolygonMesh pm;
        REQUIRE(hamstrip::build_polygon_mesh(g.num_vertices(), g.face_sizes, g.indices, pm).ok());
        const auto t1 = std::chrono::steady_clock::now();
        const hamstrip::StripSet s = hamstrip::build_strips(pm);
        const auto t2 = std::chrono::steady_clock::now();
        const double a = std::chrono::duration<double, std::milli>(t1 - t0).count();
        const double b = std::chrono::duration<double, std::milli>(t2 - t1).count();
        std::printf("[open-speed] 1000^2 grid: connectivity %.1f ms, strips %.1f ms, %.2f M tri/s, strips %u "
                    "bound %u, "
                    "gl/tri %.3f\n",
                    a, b, double(s.num_triangles()) / (a + b) / 1e3, s.stats.strips, s.stats.lower_bound,
                    double(s.gl.size()) / double(s.num_triangles()));
    }
}
