// Tests of hamstrip::subdiv::refine_uniform: OpenSubdiv's level numbering, re-derived from the output arrays.
//
// The refiner asserts its numbering rules through OpenSubdiv's own queries. These tests check the
// same rules a second way, from the flat arrays it returns, knowing nothing of OpenSubdiv: the
// child vertices of an edge are found by the edge's vertex pair, and level positions are
// recomputed with the textbook Catmull-Clark averages.
#include <hamstrip/hamstrip.h>
#include <hamstrip/shapes.h>
#include <hamstrip/subdiv.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

using hamstrip::PolyMesh;
using hamstrip::subdiv::Hierarchy;
using hamstrip::subdiv::Level;
using hamstrip::subdiv::refine_uniform;
using hamstrip::subdiv::RefineOptions;

namespace
{

// ---------------------------------------------------------------------------------------------
// Cages
// ---------------------------------------------------------------------------------------------

PolyMesh cube_cage()
{
    PolyMesh m;
    m.positions = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1};
    m.face_sizes = {4, 4, 4, 4, 4, 4};
    m.indices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6, 3, 0, 4, 7};
    return m;
}

PolyMesh tetrahedron_cage()
{
    PolyMesh m;
    m.positions = {1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
    m.face_sizes = {3, 3, 3, 3};
    m.indices = {0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    return m;
}

// Pentagonal prism: two pentagons (bottom 0..4, top 5..9) and five quads.
PolyMesh pentagonal_prism_cage()
{
    PolyMesh m;
    for (uint32_t z = 0; z < 2; ++z)
        for (uint32_t i = 0; i < 5; ++i)
        {
            const double a = 2.0 * 3.141592653589793 * i / 5.0;
            m.positions.insert(m.positions.end(), {std::cos(a), std::sin(a), z ? 1.0 : -1.0});
        }
    m.face_sizes = {5, 5};
    m.indices = {4, 3, 2, 1, 0, 5, 6, 7, 8, 9};
    for (uint32_t i = 0; i < 5; ++i)
    {
        const uint32_t j = (i + 1) % 5;
        m.face_sizes.push_back(4);
        m.indices.insert(m.indices.end(), {i, j, j + 5, i + 5});
    }
    return m;
}

// n x m Klein bottle grid: non-orientable, so some edge is always traversed twice the same way.
PolyMesh klein_cage(uint32_t n, uint32_t m)
{
    PolyMesh k;
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j)
            k.positions.insert(k.positions.end(), {double(i), double(j), double((i * j) % 3)});
    // Crossing the seam i = n-1 -> 0 reflects j.
    auto vertex = [&](uint32_t i, uint32_t j) { return i == n ? 0 * m + (m - j % m) % m : i * m + j % m; };
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j)
        {
            k.face_sizes.push_back(4);
            k.indices.insert(k.indices.end(),
                             {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
        }
    return k;
}

// A bipyramid whose two apexes have 70000 faces each: valid topology that OpenSubdiv refuses
// (its local indices are 16-bit), after seconds of work; refine_uniform refuses it up front.
PolyMesh high_valence_bipyramid()
{
    PolyMesh c;
    const uint32_t n = 70000;
    for (uint32_t i = 0; i < n; ++i)
    {
        const double a = 2.0 * 3.141592653589793 * i / n;
        c.positions.insert(c.positions.end(), {std::cos(a), std::sin(a), 0});
    }
    c.positions.insert(c.positions.end(), {0, 0, 1, 0, 0, -1});
    for (uint32_t i = 0; i < n; ++i)
    {
        const uint32_t j = (i + 1) % n;
        c.face_sizes.insert(c.face_sizes.end(), {3, 3});
        c.indices.insert(c.indices.end(), {n, i, j, n + 1, j, i});
    }
    return c;
}

uint32_t sum_of_sizes(const PolyMesh& m)
{
    uint32_t s = 0;
    for (uint32_t n : m.face_sizes)
        s += n;
    return s;
}

bool all_quads(const PolyMesh& m)
{
    return std::all_of(m.face_sizes.begin(), m.face_sizes.end(), [](uint32_t n) { return n == 4; });
}

// Tiny OBJ reader for the regression shapes: `v x y z` and `f a b c ...` (1-based, `a/t/n`
// allowed), everything else ignored.
bool read_obj(const std::filesystem::path& path, PolyMesh& m)
{
    std::ifstream in(path);
    if (!in) return false;
    std::string line;
    while (std::getline(in, line))
    {
        std::istringstream s(line);
        std::string tag;
        s >> tag;
        if (tag == "v")
        {
            double x = 0, y = 0, z = 0;
            s >> x >> y >> z;
            m.positions.insert(m.positions.end(), {x, y, z});
        }
        else if (tag == "f")
        {
            uint32_t n = 0;
            std::string token;
            while (s >> token)
            {
                const long i = std::stol(token.substr(0, token.find('/')));
                m.indices.push_back(uint32_t(i - 1));
                ++n;
            }
            m.face_sizes.push_back(n);
        }
    }
    return true;
}

// ---------------------------------------------------------------------------------------------
// Independent checks of a hierarchy
// ---------------------------------------------------------------------------------------------

uint64_t edge_key(uint32_t a, uint32_t b)
{
    if (a > b) std::swap(a, b);
    return (uint64_t(a) << 32) | b;
}

std::vector<uint32_t> sizes_of(const Level& l)
{
    return l.all_quads() ? std::vector<uint32_t>(l.num_faces(), 4u) : l.face_sizes;
}

// The child-face rule and vertex numbering between parent level P and child level C, from the
// arrays alone; when `smooth`, also C's positions from P's by the Catmull-Clark averages of a
// closed manifold mesh without creases. Returns "" or the first failure.
std::string check_step(const Level& P, const Level& C, bool smooth)
{
    const std::vector<uint32_t> sizes = sizes_of(P);
    const uint32_t nv = P.num_vertices, nf = uint32_t(sizes.size());
    uint64_t corners = 0;
    for (uint32_t n : sizes)
        corners += n;
    if (!C.all_quads()) return "level " + std::to_string(C.level) + " is not all quads";
    if (C.num_faces() != corners) return "face count " + std::to_string(C.num_faces());
    if (C.indices.size() != 4 * size_t(C.num_faces())) return "index count";
    if (C.positions.size() != 3 * size_t(C.num_vertices)) return "position count";
    if (P.all_quads() != (C.parent_face.empty() && C.child_slot.empty()))
        return "parent map stored iff the parent level has non-quads";

    std::unordered_map<uint64_t, uint32_t> edge_child; // parent edge -> its child vertex
    std::vector<uint32_t> edge_faces;                  // per child edge vertex, faces seen
    uint32_t offset = 0;
    for (uint32_t f = 0, base = 0; f < nf; base += sizes[f], ++f)
    {
        const uint32_t n = sizes[f];
        const uint32_t* p = P.indices.data() + base;
        uint32_t q[64][4]; // unrotated quadrants (V_k, E_k, F, E_{k-1}); test faces are small
        if (n > 64) return "test limit: face too large";
        for (uint32_t k = 0; k < n; ++k)
        {
            const uint32_t c = offset + k;
            if (C.parent(c) != f || C.slot(c) != k)
                return "face " + std::to_string(c) + " has parent " + std::to_string(C.parent(c)) + " slot " +
                       std::to_string(C.slot(c)) + ", expected " + std::to_string(f) + " slot " +
                       std::to_string(k);
            if (P.all_quads() && (c >> 2 != f || (c & 3) != k)) return "c != 4f + k";
            const uint32_t rotation = n == 4 ? k : 0;
            for (uint32_t j = 0; j < 4; ++j)
                q[k][j] = C.indices[4 * size_t(c) + ((j + rotation) & 3)];
        }
        for (uint32_t k = 0; k < n; ++k)
        {
            const std::string where = "child " + std::to_string(k) + " of face " + std::to_string(f) +
                                      " on level " + std::to_string(C.level) + ": ";
            if (q[k][0] != p[k]) return where + "V_k is not the parent corner (vertex prefix)";
            if (q[k][2] != nv + f) return where + "F is not V + f";
            if (q[k][1] != q[(k + 1) % n][3]) return where + "E_k differs from the next child's E_{k-1}";
            const uint32_t e = q[k][1];
            if (e < nv + nf || e >= C.num_vertices) return where + "E_k out of the edge range";
            const auto [it, added] = edge_child.emplace(edge_key(p[k], p[(k + 1) % n]), e);
            if (!added && it->second != e) return where + "the edge's two faces disagree on E";
        }
        offset += n;
    }
    // Edge children are exactly the indices nV + nF .. V_child - 1, one per parent edge.
    if (uint64_t(nv) + nf + edge_child.size() != C.num_vertices) return "vertex count != V + F + E";
    std::vector<bool> seen(C.num_vertices, false);
    for (const auto& [key, e] : edge_child)
    {
        if (seen[e]) return "two edges share child vertex " + std::to_string(e);
        seen[e] = true;
    }
    if (!smooth) return {};

    // Catmull-Clark averages, written out.
    const double* pp = P.positions.data();
    const double* cp = C.positions.data();
    std::vector<double> expected(C.positions.size(), 0.0);
    std::vector<double> valence(nv, 0.0), face_sum(3 * size_t(nv), 0.0), edge_sum(3 * size_t(nv), 0.0);
    for (uint32_t f = 0, base = 0; f < nf; base += sizes[f], ++f)
    {
        const uint32_t n = sizes[f];
        double* fp = &expected[3 * size_t(nv + f)];
        for (uint32_t k = 0; k < n; ++k)
            for (size_t x = 0; x < 3; ++x)
                fp[x] += pp[3 * size_t(P.indices[base + k]) + x] / n;
        for (uint32_t k = 0; k < n; ++k)
        {
            const uint32_t v = P.indices[base + k];
            valence[v] += 1; // faces around v = edges around v on a closed manifold
            for (size_t x = 0; x < 3; ++x)
                face_sum[3 * size_t(v) + x] += fp[x];
        }
    }
    for (uint32_t f = 0, base = 0; f < nf; base += sizes[f], ++f)
    {
        const uint32_t n = sizes[f];
        for (uint32_t k = 0; k < n; ++k)
        {
            const uint32_t a = P.indices[base + k], b = P.indices[base + (k + 1) % n];
            const uint32_t e = edge_child.at(edge_key(a, b));
            // Each edge is visited once from each of its two faces: add this face's half.
            for (size_t x = 0; x < 3; ++x)
            {
                expected[3 * size_t(e) + x] += (pp[3 * size_t(a) + x] + pp[3 * size_t(b) + x]) / 8 +
                                               expected[3 * size_t(nv + f) + x] / 4;
                // Sum of edge midpoints around a and b, each edge counted from both faces.
                const double mid = (pp[3 * size_t(a) + x] + pp[3 * size_t(b) + x]) / 4;
                edge_sum[3 * size_t(a) + x] += mid;
                edge_sum[3 * size_t(b) + x] += mid;
            }
        }
    }
    for (uint32_t v = 0; v < nv; ++v)
        for (size_t x = 0; x < 3; ++x)
        {
            const double n = valence[v];
            const double s = pp[3 * size_t(v) + x];
            // v' = (Q + 2R + (n-3) S) / n; a vertex no face uses stays where it is.
            expected[3 * size_t(v) + x] =
                n == 0
                    ? s
                    : (face_sum[3 * size_t(v) + x] / n + 2 * edge_sum[3 * size_t(v) + x] / n + (n - 3) * s) /
                          n;
        }
    double scale = 1;
    for (double x : P.positions)
        scale = std::max(scale, std::abs(x));
    for (size_t i = 0; i < expected.size(); ++i)
        if (std::abs(expected[i] - cp[i]) > 1e-12 * scale)
            return "level " + std::to_string(C.level) + " vertex " + std::to_string(i / 3) + " is at " +
                   std::to_string(cp[i]) + " in axis " + std::to_string(i % 3) + ", Catmull-Clark gives " +
                   std::to_string(expected[i]);
    return {};
}

// Everything a successful hierarchy of `cage` must satisfy.
void check_hierarchy(const PolyMesh& cage, const RefineOptions& options, const Hierarchy& h, bool smooth)
{
    REQUIRE(h.levels.size() == options.levels + 1);
    const Level& l0 = h.levels[0];
    CHECK(l0.level == 0);
    CHECK(l0.num_vertices == cage.num_vertices());
    CHECK(l0.indices == cage.indices);
    CHECK(l0.positions == cage.positions);
    CHECK(l0.all_quads() == all_quads(cage));
    if (!l0.all_quads()) CHECK(l0.face_sizes == cage.face_sizes);
    CHECK(l0.parent_face.empty());
    CHECK(h.refine_ms >= 0);
    CHECK(h.interpolate_ms >= 0);

    for (uint32_t l = 1; l <= options.levels; ++l)
    {
        const Level& fine = h.levels[l];
        INFO("level " << l);
        CHECK(fine.level == l);
        // The face count, from the cage alone.
        const uint64_t expected = all_quads(cage) ? uint64_t(cage.num_faces()) << (2 * l)
                                                  : uint64_t(sum_of_sizes(cage)) << (2 * (l - 1));
        CHECK(fine.num_faces() == expected);
        CHECK(hamstrip::subdiv::refined_face_count(cage.face_sizes, l) == expected);
        CHECK(fine.num_vertices > h.levels[l - 1].num_vertices);
        CHECK(check_step(h.levels[l - 1], fine, smooth) == "");
        // A refined closed level is a valid closed quad mesh in its own right.
        CHECK(hamstrip::validate_polygon_mesh(fine.num_vertices, sizes_of(fine), fine.indices).message() ==
              hamstrip::Diagnostic{}.message());
    }
    for (const Level& l : h.levels)
    {
        if (!options.limit_positions)
        {
            CHECK(l.limit_positions.empty());
            continue;
        }
        REQUIRE(l.limit_positions.size() == l.positions.size());
        // One buffer serves all levels: each level's limits are a prefix of the finest level's.
        CHECK(std::equal(l.limit_positions.begin(), l.limit_positions.end(),
                         h.levels.back().limit_positions.begin()));
        for (double x : l.limit_positions)
            REQUIRE(std::isfinite(x));
    }
}

// Faces around each vertex of a cage.
std::vector<uint32_t> cage_valences(const PolyMesh& cage)
{
    std::vector<uint32_t> valence(cage.num_vertices(), 0);
    for (uint32_t v : cage.indices)
        ++valence[v];
    return valence;
}

// The limit position of a coarse vertex does not depend on the level it is computed from:
// compare hierarchies refined to 0 .. max_level levels, each computing Limit on its own last
// level. Returns the largest difference at the cage's valence-2 vertices, which are left out:
// OpenSubdiv gives a vertex with two faces a corner limit mask (Sdc::Scheme<SCHEME_CATMARK>::
// assignSmoothLimitMask) although it refines it with the smooth rule, so its "limit" moves as
// the level rises.
double check_limits_agree(const PolyMesh& cage, uint32_t max_level)
{
    RefineOptions o;
    o.limit_positions = true;
    std::vector<Hierarchy> hs(max_level + 1);
    for (uint32_t l = 0; l <= max_level; ++l)
    {
        o.levels = l;
        REQUIRE(refine_uniform(cage, o, hs[l]) == "");
    }
    const std::vector<uint32_t> valence = cage_valences(cage);
    double scale = 1;
    for (double x : cage.positions)
        scale = std::max(scale, std::abs(x));
    double valence2 = 0;
    for (uint32_t l = 0; l < max_level; ++l)
    {
        // Level l's own vertices, as computed from levels l and max_level.
        const std::vector<double>& coarse = hs[l].levels.back().limit_positions;
        const std::vector<double>& fine = hs[max_level].levels.back().limit_positions;
        REQUIRE(coarse.size() <= fine.size());
        double worst = 0;
        for (size_t i = 0; i < coarse.size(); ++i)
        {
            const double d = std::abs(coarse[i] - fine[i]);
            if (i / 3 < valence.size() && valence[i / 3] == 2)
                valence2 = std::max(valence2, d);
            else
                worst = std::max(worst, d);
        }
        INFO("limit from level " << l << " vs " << max_level);
        CHECK(worst <= 1e-9 * scale);
    }
    // A coarse vertex's limit position is not its cage position: the comparison is not void.
    CHECK(hs[0].levels[0].limit_positions != cage.positions);
    return valence2;
}

void refine_and_check(const PolyMesh& cage, uint32_t levels, bool limits, bool smooth = true)
{
    RefineOptions o;
    o.levels = levels;
    o.limit_positions = limits;
    Hierarchy h;
    REQUIRE(refine_uniform(cage, o, h) == "");
    check_hierarchy(cage, o, h, smooth);
}

std::string refine_error(const PolyMesh& cage, RefineOptions o = {})
{
    Hierarchy h;
    std::string e = refine_uniform(cage, o, h);
    CHECK(h.levels.empty());
    CHECK(e.find('\n') == std::string::npos);
    return e;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Good cages
// ---------------------------------------------------------------------------------------------

TEST_CASE("refine_uniform: cube", "[subdiv]")
{
    refine_and_check(cube_cage(), 4, false);
    refine_and_check(cube_cage(), 3, true);
    check_limits_agree(cube_cage(), 3);
}

TEST_CASE("refine_uniform: tetrahedron (triangles)", "[subdiv]")
{
    refine_and_check(tetrahedron_cage(), 4, false);
    refine_and_check(tetrahedron_cage(), 3, true);
    check_limits_agree(tetrahedron_cage(), 3);
}

TEST_CASE("refine_uniform: pentagonal prism (pentagons and quads)", "[subdiv]")
{
    refine_and_check(pentagonal_prism_cage(), 4, false);
    refine_and_check(pentagonal_prism_cage(), 3, true);
    check_limits_agree(pentagonal_prism_cage(), 3);

    // Level 1 of a non-quad cage stores its parent map explicitly.
    RefineOptions o;
    o.levels = 2;
    Hierarchy h;
    REQUIRE(refine_uniform(pentagonal_prism_cage(), o, h) == "");
    const Level& l1 = h.levels[1];
    REQUIRE(l1.parent_face.size() == 30);
    CHECK(l1.parent(0) == 0);
    CHECK(l1.slot(4) == 4);
    CHECK(l1.parent(5) == 1);
    CHECK(l1.parent(10) == 2);
    CHECK(l1.slot(13) == 3);
    CHECK(h.levels[2].parent_face.empty());
    CHECK(h.levels[2].parent(117) == 29);
    CHECK(h.levels[2].slot(117) == 1);
}

TEST_CASE("refine_uniform: level 0 is the cage", "[subdiv]")
{
    RefineOptions o;
    o.levels = 0;
    o.limit_positions = true;
    Hierarchy h;
    REQUIRE(refine_uniform(cube_cage(), o, h) == "");
    check_hierarchy(cube_cage(), o, h, true);
}

TEST_CASE("refine_uniform: an unused vertex is carried along", "[subdiv]")
{
    PolyMesh cage = cube_cage();
    cage.positions.insert(cage.positions.end(), {5, 5, 5});
    RefineOptions o;
    o.levels = 3;
    o.limit_positions = true;
    Hierarchy h;
    REQUIRE(refine_uniform(cage, o, h) == "");
    check_hierarchy(cage, o, h, true);
    for (const Level& l : h.levels)
    {
        CHECK(l.positions[24] == 5);
        CHECK(l.limit_positions[24] == 5);
    }
}

TEST_CASE("refine_uniform: both boundary rules agree on a closed cage", "[subdiv]")
{
    RefineOptions a, b;
    a.boundary = hamstrip::subdiv::BoundaryRule::edge_only;
    b.boundary = hamstrip::subdiv::BoundaryRule::edge_and_corner;
    a.limit_positions = b.limit_positions = true;
    Hierarchy ha, hb;
    REQUIRE(refine_uniform(pentagonal_prism_cage(), a, ha) == "");
    REQUIRE(refine_uniform(pentagonal_prism_cage(), b, hb) == "");
    CHECK(ha.levels.back().indices == hb.levels.back().indices);
    CHECK(ha.levels.back().positions == hb.levels.back().positions);
    CHECK(ha.levels.back().limit_positions == hb.levels.back().limit_positions);
}

TEST_CASE("refine_uniform: concurrent calls", "[subdiv]")
{
    // Separate refiners, each thread getting its own result and its own error.
    RefineOptions o;
    o.levels = 4;
    o.limit_positions = true;
    Hierarchy reference;
    REQUIRE(refine_uniform(cube_cage(), o, reference) == "");
    const PolyMesh refused = high_valence_bipyramid();
    std::vector<Hierarchy> results(4);
    std::vector<std::string> errors(8);
    std::vector<std::thread> threads;
    for (size_t t = 0; t < 4; ++t)
        threads.emplace_back(
            [&, t]
            {
                errors[t] = refine_uniform(cube_cage(), o, results[t]);
                Hierarchy h;
                errors[4 + t] = refine_uniform(refused, RefineOptions{}, h);
            });
    for (std::thread& t : threads)
        t.join();
    for (size_t t = 0; t < 4; ++t)
    {
        CHECK(errors[t] == "");
        CHECK_THAT(errors[4 + t], Catch::Contains("65535"));
        CHECK(results[t].levels.back().positions == reference.levels.back().positions);
        CHECK(results[t].levels.back().limit_positions == reference.levels.back().limit_positions);
    }
}

// ---------------------------------------------------------------------------------------------
// Non-manifold to OpenSubdiv: refused by default, refined on request
// ---------------------------------------------------------------------------------------------

TEST_CASE("refine_uniform: inconsistent winding", "[subdiv]")
{
    PolyMesh cage = cube_cage();
    std::reverse(cage.indices.begin() + 4, cage.indices.begin() + 8); // flip face 1
    const std::string e = refine_error(cage);
    CHECK_THAT(e, Catch::Contains("non-manifold") && Catch::Contains("allow_non_manifold"));

    RefineOptions o;
    o.levels = 3;
    o.limit_positions = true;
    o.allow_non_manifold = true;
    Hierarchy h;
    REQUIRE(refine_uniform(cage, o, h) == "");
    check_hierarchy(cage, o, h, false); // sharpened edges: connectivity only
}

TEST_CASE("refine_uniform: Klein bottle (non-orientable)", "[subdiv]")
{
    const PolyMesh cage = klein_cage(6, 4);
    REQUIRE(hamstrip::validate_polygon_mesh(cage.num_vertices(), cage.face_sizes, cage.indices).ok());
    CHECK_THAT(refine_error(cage), Catch::Contains("non-orientable"));

    RefineOptions o;
    o.levels = 3;
    o.allow_non_manifold = true;
    Hierarchy h;
    REQUIRE(refine_uniform(cage, o, h) == "");
    check_hierarchy(cage, o, h, false);
}

// ---------------------------------------------------------------------------------------------
// Refused requests and bad cages: an error, never a crash, never OpenSubdiv output
// ---------------------------------------------------------------------------------------------

TEST_CASE("refine_uniform: level count out of OpenSubdiv's 4-bit range", "[subdiv]")
{
    RefineOptions o;
    o.max_faces = std::numeric_limits<uint64_t>::max();
    for (uint32_t levels : {16u, 17u, 32u, 1000u})
    {
        o.levels = levels;
        CHECK_THAT(refine_error(tetrahedron_cage(), o), Catch::Contains("4 bits"));
    }
    o.levels = 15; // in range, but 4 * 4^14 faces are beyond OpenSubdiv's int indices
    CHECK_THAT(refine_error(tetrahedron_cage(), o), Catch::Contains("int indices"));
}

TEST_CASE("refine_uniform: face-count guard", "[subdiv]")
{
    RefineOptions o;
    o.levels = 4;
    o.max_faces = uint64_t{6} * 256 - 1; // level 4 of the cube has 6 * 4^4 faces
    CHECK_THAT(refine_error(cube_cage(), o), Catch::Contains("max_faces"));
    o.max_faces = uint64_t{6} * 256;
    Hierarchy h;
    CHECK(refine_uniform(cube_cage(), o, h) == "");
    o.max_faces = RefineOptions{}.max_faces; // 50M: 6 * 4^12 = 100M cube faces are refused
    o.levels = 12;
    CHECK_THAT(refine_error(cube_cage(), o), Catch::Contains("max_faces"));

    CHECK(hamstrip::subdiv::refined_face_count({4, 4, 4}, 0) == 3);
    CHECK(hamstrip::subdiv::refined_face_count({3, 5}, 1) == 8);
    CHECK(hamstrip::subdiv::refined_face_count({3, 5}, 3) == 128);
    CHECK(hamstrip::subdiv::refined_face_count({4}, 15) == uint64_t(1) << 30);
    CHECK(hamstrip::subdiv::refined_face_count(std::vector<uint32_t>(4, 0xffffffffu), 15) ==
          (uint64_t(0xffffffffu) * 4) << 28);
    CHECK(hamstrip::subdiv::refined_face_count({0xffffffffu}, 40) == std::numeric_limits<uint64_t>::max());
}

TEST_CASE("refine_uniform: bad cages", "[subdiv]")
{
    SECTION("negative index")
    {
        PolyMesh c = cube_cage();
        c.indices[5] = uint32_t(-1);
        CHECK_THAT(refine_error(c), Catch::StartsWith("invalid cage"));
    }
    SECTION("index out of range")
    {
        PolyMesh c = cube_cage();
        c.indices[23] = 8;
        CHECK_THAT(refine_error(c), Catch::StartsWith("invalid cage"));
    }
    SECTION("fin: an edge shared by three faces")
    {
        PolyMesh c = cube_cage();
        c.positions.insert(c.positions.end(), {0, -2, -2, 0, -2, 0});
        c.face_sizes.push_back(4);
        c.indices.insert(c.indices.end(), {0, 1, 8, 9}); // a third face on edge (0,1)
        CHECK_THAT(refine_error(c), Catch::StartsWith("invalid cage"));
    }
    SECTION("open cage")
    {
        PolyMesh c = cube_cage();
        c.face_sizes.pop_back();
        c.indices.resize(20);
        CHECK_THAT(refine_error(c), Catch::StartsWith("invalid cage"));
    }
    SECTION("two components")
    {
        PolyMesh c = cube_cage();
        const PolyMesh d = tetrahedron_cage();
        for (uint32_t i : d.indices)
            c.indices.push_back(i + 8);
        c.face_sizes.insert(c.face_sizes.end(), d.face_sizes.begin(), d.face_sizes.end());
        c.positions.insert(c.positions.end(), d.positions.begin(), d.positions.end());
        CHECK_THAT(refine_error(c), Catch::StartsWith("invalid cage"));
    }
    SECTION("repeated vertex in a face")
    {
        PolyMesh c = cube_cage();
        c.indices[1] = c.indices[0];
        CHECK_THAT(refine_error(c), Catch::StartsWith("invalid cage"));
    }
    SECTION("two-sided face")
    {
        PolyMesh c = cube_cage();
        c.face_sizes = {2, 2};
        c.indices = {0, 1, 1, 0};
        CHECK_THAT(refine_error(c), Catch::StartsWith("invalid cage"));
    }
    SECTION("no faces")
    {
        PolyMesh c = cube_cage();
        c.face_sizes.clear();
        c.indices.clear();
        CHECK_THAT(refine_error(c), Catch::StartsWith("invalid cage"));
    }
    SECTION("face sizes do not match the index count")
    {
        PolyMesh c = cube_cage();
        c.indices.push_back(0);
        CHECK_THAT(refine_error(c), Catch::Contains("face sizes add up to 24"));
        c.indices.resize(20);
        CHECK_THAT(refine_error(c), Catch::Contains("face sizes add up to 24"));
        c = cube_cage();
        c.face_sizes[2] = 0xffffffffu; // would overflow a 32-bit sum
        CHECK(refine_error(c) != "");
    }
    SECTION("positions not a multiple of 3")
    {
        PolyMesh c = cube_cage();
        c.positions.pop_back();
        CHECK_THAT(refine_error(c), Catch::Contains("multiple of 3"));
    }
    SECTION("non-finite position")
    {
        PolyMesh c = cube_cage();
        c.positions[7] = std::numeric_limits<double>::quiet_NaN();
        CHECK_THAT(refine_error(c), Catch::Contains("vertex 2 has a non-finite"));
        c.positions[7] = std::numeric_limits<double>::infinity();
        CHECK_THAT(refine_error(c), Catch::Contains("vertex 2 has a non-finite"));
    }
    SECTION("face larger than OpenSubdiv's 16-bit limit")
    {
        // A closed "pillow" of two 70000-gons: valid topology, too large for OpenSubdiv.
        PolyMesh c;
        const uint32_t n = 70000;
        for (uint32_t i = 0; i < n; ++i)
            c.positions.insert(c.positions.end(), {double(i), 0, 0});
        c.face_sizes = {n, n};
        for (uint32_t i = 0; i < n; ++i)
            c.indices.push_back(i);
        for (uint32_t i = n; i-- > 0;)
            c.indices.push_back(i);
        CHECK_THAT(refine_error(c), Catch::Contains("65535"));
    }
    SECTION("vertex valence over OpenSubdiv's 16-bit limit")
    {
        RefineOptions o;
        o.levels = 1;
        CHECK_THAT(refine_error(high_valence_bipyramid(), o),
                   Catch::Contains("vertex 70000 is on more than 65535 faces"));
    }
}

// ---------------------------------------------------------------------------------------------
// Limit positions
// ---------------------------------------------------------------------------------------------

TEST_CASE("refine_uniform: limit positions at a valence-2 vertex depend on the level", "[subdiv]")
{
    // OpenSubdiv's catmark_gregory_test8: vertex 1 lies on two pentagons only. OpenSubdiv
    // refines it with the smooth rule but takes its limit with the corner mask, so the limit
    // computed from level 1 and from level 3 differ; every other vertex agrees. Should a future
    // OpenSubdiv change this, the last check fails and the note in subdiv.h can go.
    PolyMesh cage;
    cage.positions = {-1,  .5, .5,  0,   1, 1,   1,   .5, .5,  -1, .5, -.5, 1, .5,
                      -.5, -1, -.5, -.5, 1, -.5, -.5, -1, -.5, .5, 1,  -.5, .5};
    cage.face_sizes = {5, 4, 4, 5, 4, 4};
    cage.indices = {3, 0, 1, 2, 4, 5, 3, 4, 6, 7, 5, 6, 8, 1, 0, 7, 8, 2, 2, 8, 6, 4, 7, 0, 3, 5};
    REQUIRE(cage_valences(cage)[1] == 2);
    refine_and_check(cage, 3, true);
    CHECK(check_limits_agree(cage, 3) > 1e-3);
}

// ---------------------------------------------------------------------------------------------
// OpenSubdiv's own regression shapes
// ---------------------------------------------------------------------------------------------

TEST_CASE("refine_uniform: OpenSubdiv regression shapes", "[subdiv]")
{
    const std::filesystem::path dir = std::filesystem::path(HAMSTRIP_SHARED_MODELS) / "osd_regression";
    if (!std::filesystem::is_directory(dir))
    {
        WARN("skipping the OpenSubdiv regression shapes: " << dir.string() << " is absent");
        return;
    }
    // The closed, connected shapes (../shared/models/README.md); every other one has a boundary
    // or several components and must be refused.
    const std::set<std::string> closed = {"bilinear_cube",
                                          "catmark_chaikin0",
                                          "catmark_chaikin1",
                                          "catmark_cube",
                                          "catmark_cube_corner0",
                                          "catmark_cube_corner1",
                                          "catmark_cube_corner2",
                                          "catmark_cube_corner3",
                                          "catmark_cube_corner4",
                                          "catmark_cube_creases0",
                                          "catmark_cube_creases1",
                                          "catmark_cube_creases2",
                                          "catmark_gregory_test8",
                                          "catmark_hole_test1",
                                          "catmark_lefthanded",
                                          "catmark_pyramid",
                                          "catmark_pyramid_creases0",
                                          "catmark_pyramid_creases1",
                                          "catmark_pyramid_creases2",
                                          "catmark_righthanded",
                                          "catmark_smoothtris0",
                                          "catmark_smoothtris1",
                                          "catmark_toroidal_tet",
                                          "catmark_torus",
                                          "catmark_torus_creases0",
                                          "catmark_torus_creases1",
                                          "loop_chaikin0",
                                          "loop_chaikin1",
                                          "loop_cube",
                                          "loop_cube_asymmetric",
                                          "loop_cube_creases0",
                                          "loop_cube_creases1",
                                          "loop_icosahedron",
                                          "loop_tetrahedron",
                                          "loop_toroidal_tet"};

    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path().extension() == ".obj") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    CHECK(files.size() >= 100);

    size_t refined = 0;
    for (const std::filesystem::path& file : files)
    {
        const std::string name = file.stem().string();
        INFO(name);
        PolyMesh cage;
        REQUIRE(read_obj(file, cage));
        RefineOptions o;
        o.levels = 3;
        o.limit_positions = true;
        Hierarchy h;
        const std::string e = refine_uniform(cage, o, h);
        if (!closed.count(name))
        {
            CHECK_THAT(e, Catch::StartsWith("invalid cage"));
            continue;
        }
        REQUIRE(e == "");
        check_hierarchy(cage, o, h, true);
        if (cage.num_faces() <= 100) check_limits_agree(cage, 3);
        ++refined;
    }
    CHECK(refined == closed.size());
}
