// Tests of the shape generators (shapes.h), checked by topology code of their own, independent
// of the core: Euler characteristic, edges in exactly two faces, orientation, 2-colouring.
#include <hamstrip/hamstrip.h>
#include <hamstrip/shapes.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <queue>
#include <string>
#include <tuple>
#include <vector>

using hamstrip::PolyMesh;

namespace
{

// Facts about a polygon mesh computed from its index arrays alone.
struct Topology
{
    std::string problem;   // first manifold violation, empty if none
    int64_t euler = 0;     // V - E + F
    size_t edges = 0;
    bool oriented = false; // every directed edge appears exactly once
    bool orientable = false;
    bool connected = false;
    bool bipartite = false;
};

Topology topology(const PolyMesh& m)
{
    Topology t;
    const uint32_t nv = m.num_vertices();
    // Halfedges (lo, hi, from-is-lo, face).
    std::vector<std::tuple<uint32_t, uint32_t, bool, uint32_t>> he;
    size_t k = 0;
    for (uint32_t f = 0; f < m.num_faces(); ++f)
    {
        const uint32_t n = m.face_sizes[f];
        for (uint32_t i = 0; i < n; ++i)
        {
            const uint32_t a = m.indices[k + i], b = m.indices[k + (i + 1) % n];
            if (a >= nv || b >= nv)
            {
                t.problem = "face " + std::to_string(f) + " has an index out of range";
                return t;
            }
            for (uint32_t j = i + 1; j < n; ++j)
                if (m.indices[k + j] == a && t.problem.empty())
                    t.problem = "face " + std::to_string(f) + " repeats vertex " + std::to_string(a);
            he.emplace_back(std::min(a, b), std::max(a, b), a < b, f);
        }
        k += n;
    }
    if (k != m.indices.size())
    {
        t.problem = "face sizes do not add up to the index count";
        return t;
    }
    std::sort(he.begin(), he.end());
    // Face adjacency with a "same direction" flag, for orientability and connectivity.
    std::vector<std::vector<std::pair<uint32_t, bool>>> adj(m.num_faces());
    t.oriented = true;
    for (size_t i = 0; i < he.size();)
    {
        size_t j = i;
        while (j < he.size() && std::get<0>(he[j]) == std::get<0>(he[i]) && std::get<1>(he[j]) == std::get<1>(he[i]))
            ++j;
        ++t.edges;
        if (j - i != 2 && t.problem.empty())
            t.problem = "edge (" + std::to_string(std::get<0>(he[i])) + "," + std::to_string(std::get<1>(he[i])) +
                        ") is in " + std::to_string(j - i) + " faces";
        if (j - i == 2)
        {
            const bool same = std::get<2>(he[i]) == std::get<2>(he[i + 1]);
            if (same)
                t.oriented = false;
            adj[std::get<3>(he[i])].push_back({std::get<3>(he[i + 1]), same});
            adj[std::get<3>(he[i + 1])].push_back({std::get<3>(he[i]), same});
        }
        i = j;
    }
    std::vector<bool> used(nv, false);
    for (uint32_t v : m.indices)
        used[v] = true;
    if (std::find(used.begin(), used.end(), false) != used.end() && t.problem.empty())
        t.problem = "a vertex is not used by any face";
    t.euler = int64_t(nv) - int64_t(t.edges) + int64_t(m.num_faces());

    // Orientability: flip faces by BFS so that neighbours run their shared edge oppositely.
    std::vector<int> flip(m.num_faces(), -1);
    t.orientable = true;
    size_t reached = 0;
    if (m.num_faces() > 0)
    {
        std::queue<uint32_t> q;
        flip[0] = 0;
        q.push(0);
        while (!q.empty())
        {
            const uint32_t f = q.front();
            q.pop();
            ++reached;
            for (auto [g, same] : adj[f])
            {
                const int want = flip[f] ^ (same ? 1 : 0);
                if (flip[g] < 0)
                {
                    flip[g] = want;
                    q.push(g);
                }
                else if (flip[g] != want)
                    t.orientable = false;
            }
        }
    }
    t.connected = reached == m.num_faces();

    // Vertex 2-colouring by BFS over the edges.
    std::vector<std::vector<uint32_t>> vadj(nv);
    for (size_t i = 0; i < he.size(); ++i)
        if (i == 0 || std::get<0>(he[i]) != std::get<0>(he[i - 1]) || std::get<1>(he[i]) != std::get<1>(he[i - 1]))
        {
            vadj[std::get<0>(he[i])].push_back(std::get<1>(he[i]));
            vadj[std::get<1>(he[i])].push_back(std::get<0>(he[i]));
        }
    std::vector<int> colour(nv, -1);
    t.bipartite = true;
    for (uint32_t s = 0; s < nv; ++s)
    {
        if (colour[s] >= 0)
            continue;
        colour[s] = 0;
        std::queue<uint32_t> q;
        q.push(s);
        while (!q.empty())
        {
            const uint32_t v = q.front();
            q.pop();
            for (uint32_t w : vadj[v])
            {
                if (colour[w] < 0)
                {
                    colour[w] = colour[v] ^ 1;
                    q.push(w);
                }
                else if (colour[w] == colour[v])
                    t.bipartite = false;
            }
        }
    }
    return t;
}

std::array<double, 3> position(const PolyMesh& m, uint32_t v)
{
    return {m.positions[3 * size_t(v)], m.positions[3 * size_t(v) + 1], m.positions[3 * size_t(v) + 2]};
}

// Enclosed volume by the divergence theorem (faces fanned from their first corner): positive when
// a closed, consistently oriented surface has its faces counter-clockwise seen from outside.
double signed_volume(const PolyMesh& m)
{
    double vol = 0;
    size_t k = 0;
    for (uint32_t f = 0; f < m.num_faces(); ++f)
    {
        const uint32_t n = m.face_sizes[f];
        const auto a = position(m, m.indices[k]);
        for (uint32_t i = 1; i + 1 < n; ++i)
        {
            const auto b = position(m, m.indices[k + i]), c = position(m, m.indices[k + i + 1]);
            vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                    a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
        }
        k += n;
    }
    return vol;
}

// The unit cube [-1,1]^3 with outward counter-clockwise quads.
PolyMesh unit_cube()
{
    PolyMesh m;
    for (int i = 0; i < 8; ++i)
        m.positions.insert(m.positions.end(), {i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
    m.indices = {0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5};
    m.face_sizes.assign(6, 4);
    return m;
}

void require_closed_manifold(const PolyMesh& m, const Topology& t)
{
    INFO(t.problem);
    REQUIRE(t.problem.empty());
    CHECK(t.connected);
    CHECK(std::all_of(m.face_sizes.begin(), m.face_sizes.end(), [](uint32_t s) { return s == 4; }));
    CHECK(std::all_of(m.positions.begin(), m.positions.end(), [](double x) { return std::isfinite(x); }));
}

} // namespace

TEST_CASE("make_torus: closed, oriented outward, Euler 0, 2-colourable iff both sides even", "[shapes]")
{
    for (auto [n, m] : {std::pair{3u, 3u}, {4u, 6u}, {5u, 7u}, {16u, 8u}, {3u, 4u}, {6u, 5u}, {40u, 30u}})
    {
        INFO("torus " << n << " x " << m);
        const PolyMesh mesh = hamstrip::make_torus(n, m);
        CHECK(mesh.num_vertices() == n * m);
        CHECK(mesh.num_faces() == n * m);
        const Topology t = topology(mesh);
        require_closed_manifold(mesh, t);
        CHECK(t.euler == 0);
        CHECK(t.oriented);
        CHECK(signed_volume(mesh) > 0);
        CHECK(t.bipartite == (n % 2 == 0 && m % 2 == 0));
    }
}

TEST_CASE("make_cube: V = 6*4^L + 2, F = 6*4^L, sphere of outward quads", "[shapes]")
{
    for (uint32_t level = 0; level <= 5; ++level)
    {
        INFO("level " << level);
        const PolyMesh mesh = hamstrip::make_cube(level);
        const uint32_t f = 6u << (2 * level);
        CHECK(mesh.num_faces() == f);
        CHECK(mesh.num_vertices() == f + 2);
        const Topology t = topology(mesh);
        require_closed_manifold(mesh, t);
        CHECK(t.euler == 2);
        CHECK(t.oriented);
        CHECK(t.bipartite); // Catmull-Clark levels always are: vertex and face points vs edge points
        for (uint32_t v = 0; v < mesh.num_vertices(); ++v)
        {
            const auto p = position(mesh, v);
            REQUIRE(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) == Approx(1.0).epsilon(1e-12));
        }
        // Convex: each face's normal points away from the centre.
        for (uint32_t q = 0; q < mesh.num_faces(); ++q)
        {
            const auto a = position(mesh, mesh.indices[4 * q]), b = position(mesh, mesh.indices[4 * q + 1]),
                       c = position(mesh, mesh.indices[4 * q + 2]);
            const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            const double nrm[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
            REQUIRE(nrm[0] * a[0] + nrm[1] * a[1] + nrm[2] * a[2] > 0);
        }
    }
}

TEST_CASE("make_cube: levels 7 and 8 have the right counts", "[shapes]")
{
    for (uint32_t level : {7u, 8u})
    {
        const PolyMesh mesh = hamstrip::make_cube(level);
        INFO("level " << level);
        CHECK(mesh.num_faces() == 6u << (2 * level));
        CHECK(mesh.num_vertices() == (6u << (2 * level)) + 2);
    }
    const Topology t = topology(hamstrip::make_cube(7));
    CHECK(t.problem.empty());
    CHECK(t.euler == 2);
    CHECK(t.oriented);
}

TEST_CASE("make_klein: closed manifold, non-orientable, Euler 0", "[shapes]")
{
    for (auto [n, m] : {std::pair{3u, 3u}, {4u, 4u}, {6u, 8u}, {5u, 7u}, {10u, 3u}, {3u, 10u}, {4u, 5u}, {5u, 4u}})
    {
        INFO("Klein bottle " << n << " x " << m);
        const PolyMesh mesh = hamstrip::make_klein(n, m);
        CHECK(mesh.num_vertices() == n * m);
        CHECK(mesh.num_faces() == n * m);
        const Topology t = topology(mesh);
        require_closed_manifold(mesh, t);
        CHECK(t.euler == 0);
        CHECK_FALSE(t.orientable);
        CHECK_FALSE(t.oriented);
        // (i, j) coloured (i + j) mod 2 survives the twisted seam (n-1, j) ~ (0, -j) exactly when
        // both sides are even.
        CHECK(t.bipartite == (n % 2 == 0 && m % 2 == 0));
    }
}

TEST_CASE("make_genus: closed surface of genus g, chi = 2 - 2g, oriented outward, 2-colourable", "[shapes]")
{
    for (uint32_t g = 0; g <= 4; ++g)
        for (uint32_t r = 1; r <= 3; ++r)
        {
            INFO("genus " << g << ", refine " << r);
            const PolyMesh mesh = hamstrip::make_genus(g, r);
            // Exposed voxel faces: top and bottom of 5g+3 voxels, outer walls 4g+8, tunnel walls 4g.
            CHECK(mesh.num_faces() == r * r * (18 * g + 14));
            const Topology t = topology(mesh);
            require_closed_manifold(mesh, t);
            CHECK(t.euler == 2 - 2 * int64_t(g));
            CHECK(t.oriented);
            CHECK(signed_volume(mesh) == Approx(double(5 * g + 3))); // unit voxels
            CHECK(t.bipartite); // cuberille: lattice parity
        }
}

TEST_CASE("refine_catmull_clark: counts, orientation and Euler characteristic are kept", "[shapes]")
{
    const PolyMesh cube = unit_cube();
    const PolyMesh c1 = hamstrip::refine_catmull_clark(cube);
    CHECK(c1.num_vertices() == 8 + 12 + 6);
    CHECK(c1.num_faces() == 24);
    const PolyMesh c2 = hamstrip::refine_catmull_clark(c1);
    CHECK(c2.num_vertices() == hamstrip::make_cube(2).num_vertices());
    CHECK(c2.num_faces() == hamstrip::make_cube(2).num_faces());
    for (const PolyMesh* m : {&c1, &c2})
    {
        const Topology t = topology(*m);
        require_closed_manifold(*m, t);
        CHECK(t.euler == 2);
        CHECK(t.oriented);
        CHECK(signed_volume(*m) > 0);
        CHECK(t.bipartite);
    }

    // A triangular prism: two triangles and three quads, all outward.
    PolyMesh prism;
    prism.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1};
    prism.face_sizes = {3, 3, 4, 4, 4};
    prism.indices = {0, 2, 1, 3, 4, 5, 0, 1, 4, 3, 1, 2, 5, 4, 2, 0, 3, 5};
    REQUIRE(topology(prism).oriented);
    REQUIRE(signed_volume(prism) > 0);
    const PolyMesh p1 = hamstrip::refine_catmull_clark(prism);
    CHECK(p1.num_vertices() == 6 + 9 + 5);
    CHECK(p1.num_faces() == 3 + 3 + 12);
    const Topology tp = topology(p1);
    require_closed_manifold(p1, tp);
    CHECK(tp.euler == 2);
    CHECK(tp.oriented);
    CHECK(signed_volume(p1) > 0);

    const PolyMesh klein = hamstrip::refine_catmull_clark(hamstrip::make_klein(5, 4));
    const Topology tk = topology(klein);
    require_closed_manifold(klein, tk);
    CHECK(tk.euler == 0);
    CHECK_FALSE(tk.orientable);

    const PolyMesh torus = hamstrip::refine_catmull_clark(hamstrip::make_torus(3, 5));
    const Topology tt = topology(torus);
    require_closed_manifold(torus, tt);
    CHECK(torus.num_faces() == 60);
    CHECK(tt.euler == 0);
    CHECK(tt.oriented);
}

TEST_CASE("refine_catmull_clark: the averaging rules on the cube", "[shapes]")
{
    const PolyMesh cube = unit_cube();
    const PolyMesh c1 = hamstrip::refine_catmull_clark(cube);
    // Vertex 7 is the corner (1,1,1): Q = (1/3,1/3,1/3), R = (2/3,2/3,2/3), n = 3:
    // (Q + 2R + 0 P) / 3 = (5/9, 5/9, 5/9).
    for (double x : position(c1, 7))
        CHECK(x == Approx(5.0 / 9.0));
    // The child of corner k of a face is (corner, edge point, face point, edge point).
    const uint32_t q = 4 * 5; // face 5 = (1,3,7,5), the +X face; its first child quad starts at 1
    CHECK(c1.indices[4 * q] == 1);
    const auto face_point = position(c1, c1.indices[4 * q + 2]);
    CHECK(face_point[0] == Approx(1.0));
    CHECK(face_point[1] == Approx(0.0).margin(1e-15));
    CHECK(face_point[2] == Approx(0.0).margin(1e-15));
    // Edge (1,3) runs from (1,-1,-1) to (1,1,-1) between the +X and -Z faces:
    // (a + b + (1,0,0) + (0,0,-1)) / 4 = (3/4, 0, -3/4).
    const auto edge_point = position(c1, c1.indices[4 * q + 1]);
    CHECK(edge_point[0] == Approx(0.75));
    CHECK(edge_point[1] == Approx(0.0).margin(1e-15));
    CHECK(edge_point[2] == Approx(-0.75));
}

TEST_CASE("refine_catmull_clark: an open quad uses midpoints and the boundary rule", "[shapes]")
{
    PolyMesh quad;
    quad.positions = {0, 0, 0, 4, 0, 0, 4, 4, 0, 0, 4, 0};
    quad.face_sizes = {4};
    quad.indices = {0, 1, 2, 3};
    const PolyMesh r = hamstrip::refine_catmull_clark(quad);
    CHECK(r.num_vertices() == 9);
    CHECK(r.num_faces() == 4);
    // Corner 0 with boundary neighbours (4,0,0) and (0,4,0): ((4,0,0) + (0,4,0) + 6 (0,0,0)) / 8.
    CHECK(position(r, 0)[0] == Approx(0.5));
    CHECK(position(r, 0)[1] == Approx(0.5));
    // The first child quad is (v0, midpoint of (v0,v1), centre, midpoint of (v3,v0)).
    CHECK(position(r, r.indices[1]) == std::array<double, 3>{2, 0, 0});
    CHECK(position(r, r.indices[2]) == std::array<double, 3>{2, 2, 0});
    CHECK(position(r, r.indices[3]) == std::array<double, 3>{0, 2, 0});
}

TEST_CASE("shapes: deterministic and accepted by the core with the expected topology", "[shapes]")
{
    CHECK(hamstrip::make_cube(3).indices == hamstrip::make_cube(3).indices);
    CHECK(hamstrip::make_cube(3).positions == hamstrip::make_cube(3).positions);
    CHECK(hamstrip::make_genus(2, 2).indices == hamstrip::make_genus(2, 2).indices);
    CHECK(hamstrip::make_klein(6, 4).positions == hamstrip::make_klein(6, 4).positions);

    struct Case
    {
        const char* name;
        PolyMesh mesh;
        bool orientable;
        int64_t genus;
        bool two_colorable;
    };
    const Case cases[] = {
        {"torus 8x6", hamstrip::make_torus(8, 6), true, 1, true},
        {"torus 7x6", hamstrip::make_torus(7, 6), true, 1, false},
        {"cube 3", hamstrip::make_cube(3), true, 0, true},
        {"Klein 6x4", hamstrip::make_klein(6, 4), false, -1, true},
        {"Klein 5x4", hamstrip::make_klein(5, 4), false, -1, false},
        {"genus 3", hamstrip::make_genus(3, 2), true, 3, true},
    };
    for (const Case& c : cases)
    {
        INFO(c.name);
        hamstrip::QuadMesh q;
        const hamstrip::Diagnostic d = hamstrip::build_quad_mesh(c.mesh.num_vertices(), c.mesh.face_sizes, c.mesh.indices, q);
        INFO(d.message());
        REQUIRE(d.ok());
        const hamstrip::MeshReport r = hamstrip::analyze_mesh(q);
        CHECK(r.orientable == c.orientable);
        CHECK(r.consistently_oriented == c.orientable);
        CHECK(r.genus == c.genus);
        CHECK(r.two_colorable == c.two_colorable);
    }
}
