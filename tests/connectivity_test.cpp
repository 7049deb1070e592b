// Mesh construction: a negative test for every validation status, and the topology report
// (orientation, Euler characteristic, genus, 2-colourability) on meshes whose answers are known.
#include "test_support.h"

#include <map>
#include <numeric>
#include <sys/mman.h>

using namespace hamstrip;

namespace
{

Diagnostic build(uint32_t nv, std::vector<uint32_t> sizes, std::vector<uint32_t> idx)
{
    QuadMesh m;
    return build_quad_mesh(nv, sizes, idx, m);
}

// The cube: 8 vertices, 6 outward quads.
const std::vector<uint32_t> cube_quads = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6, 3, 0, 4, 7};

} // namespace

TEST_CASE("build_quad_mesh: the cube is valid", "[connectivity]")
{
    QuadMesh m;
    const Diagnostic d = build_quad_mesh(8, cube_quads, m);
    REQUIRE(d.ok());
    CHECK(m.num_faces() == 6);
    CHECK(m.num_edges() == 12);
    for (uint32_t h = 0; h < m.num_halfedges(); ++h)
    {
        CHECK(m.twin[m.twin[h]] == h);
        CHECK(m.twin[h] != h);
        CHECK(m.from(m.twin[h]) == m.to(h)); // consistently oriented
        CHECK(m.edge[h] == m.edge[m.twin[h]]);
    }
}

TEST_CASE("build_quad_mesh: empty", "[connectivity]")
{
    CHECK(build(0, {}, {}).status == Status::empty);
}

TEST_CASE("build_quad_mesh: not a quad names the face and its size", "[connectivity]")
{
    std::vector<uint32_t> sizes(6, 4), idx = cube_quads;
    sizes[3] = 3;
    idx.erase(idx.begin() + 15);
    const Diagnostic d = build(8, sizes, idx);
    CHECK(d.status == Status::not_quad);
    CHECK(d.face == 3);
    CHECK(d.value == 3);
    CHECK(d.message().find("face 3") != std::string::npos);
}

TEST_CASE("build_quad_mesh: index out of range", "[connectivity]")
{
    std::vector<uint32_t> idx = cube_quads;
    idx[9] = 8;
    const Diagnostic d = build(8, std::vector<uint32_t>(6, 4), idx);
    CHECK(d.status == Status::index_out_of_range);
    CHECK(d.face == 2);
    CHECK(d.vertex == 8);
}

TEST_CASE("build_quad_mesh: degenerate face", "[connectivity]")
{
    std::vector<uint32_t> idx = cube_quads;
    idx[6] = idx[4]; // face 1 becomes (4,5,4,7)
    const Diagnostic d = build(8, std::vector<uint32_t>(6, 4), idx);
    CHECK(d.status == Status::degenerate_face);
    CHECK(d.face == 1);
    CHECK(d.vertex == 4);
}

TEST_CASE("build_quad_mesh: non-manifold (fin) edge names the edge and its faces", "[connectivity]")
{
    // The cube plus a fin quad on edge (0,1).
    std::vector<uint32_t> idx = cube_quads;
    idx.insert(idx.end(), {0, 1, 8, 9});
    const Diagnostic d = build(10, std::vector<uint32_t>(7, 4), idx);
    CHECK(d.status == Status::non_manifold_edge);
    CHECK(d.edge_v0 == 0);
    CHECK(d.edge_v1 == 1);
    CHECK(d.value == 3);
    CHECK(d.faces == std::vector<uint32_t>{0, 2, 6});
    CHECK(d.message() == "non-manifold edge (0,1) shared by 3 faces (0, 2, 6)");
}

TEST_CASE("build_quad_mesh: boundary edge", "[connectivity]")
{
    std::vector<uint32_t> idx(cube_quads.begin(), cube_quads.end() - 4); // an open box
    const Diagnostic d = build(8, std::vector<uint32_t>(5, 4), idx);
    CHECK(d.status == Status::boundary_edge);
    CHECK(d.face != invalid_index);
}

TEST_CASE("build_quad_mesh: bow-tie vertex", "[connectivity]")
{
    // Two cubes sharing only vertex 0: every edge has two faces, but vertex 0 has two fans.
    std::vector<uint32_t> idx = cube_quads;
    for (uint32_t v : cube_quads)
        idx.push_back(v == 0 ? 0 : v + 7);
    const Diagnostic d = build(15, std::vector<uint32_t>(12, 4), idx);
    CHECK(d.status == Status::non_manifold_vertex);
    CHECK(d.vertex == 0);
    CHECK(d.value == 2);
}

TEST_CASE("build_quad_mesh: a bow-tie of three fans counts them", "[connectivity]")
{
    // Three cubes sharing only vertex 0; the lowest vertex with several fans is reported.
    std::vector<uint32_t> idx = cube_quads;
    for (uint32_t copy = 1; copy <= 2; ++copy)
        for (uint32_t v : cube_quads)
            idx.push_back(v == 0 ? 0 : v + 7 * copy);
    const Diagnostic d = build(22, std::vector<uint32_t>(18, 4), idx);
    CHECK(d.status == Status::non_manifold_vertex);
    CHECK(d.vertex == 0);
    CHECK(d.value == 3);
}

TEST_CASE("build_quad_mesh: rebuilding into the same QuadMesh equals a fresh build", "[connectivity]")
{
    // The builder reuses the buffers `out` holds as scratch space: meshes of growing and
    // shrinking sizes, a failure in between (which must leave `out` empty) and a rebuild from
    // the mesh's own corner array must all give exactly what a fresh QuadMesh gets.
    // The 520 x 521 torus takes the large-buffer path (huge pages, lib/src/support/huge_pages.h) both
    // when it grows the buffers and when the next, small mesh reuses them.
    const std::vector<PolyMesh> meshes = {make_torus(12, 7), make_cube(3),       make_torus(3, 3),
                                          make_klein(8, 6),  make_torus(520, 521), make_genus(3),
                                          make_cube(1),      make_torus(40, 30)};
    QuadMesh reused;
    for (size_t i = 0; i < meshes.size(); ++i)
    {
        const PolyMesh& p = meshes[i];
        QuadMesh fresh;
        REQUIRE(build_quad_mesh(p.num_vertices(), p.face_sizes, p.indices, fresh).ok());
        REQUIRE(build_quad_mesh(p.num_vertices(), p.face_sizes, p.indices, reused).ok());
        CHECK(reused.num_vertices == fresh.num_vertices);
        CHECK(reused.corners == fresh.corners);
        CHECK(reused.twin == fresh.twin);
        CHECK(reused.edge == fresh.edge);
        CHECK(reused.edge_halfedge == fresh.edge_halfedge);
        if (i % 2 == 0)
        {
            // From its own corners: the input aliases the storage being reused.
            REQUIRE(build_quad_mesh(reused.num_vertices, std::span<const uint32_t>(reused.corners), reused).ok());
            CHECK(reused.twin == fresh.twin);
            CHECK(reused.corners == fresh.corners);
        }
        else
        {
            std::vector<uint32_t> boundary(p.indices.begin(), p.indices.end() - 4); // one face short
            const Diagnostic d = build_quad_mesh(p.num_vertices(), std::move(boundary), reused);
            CHECK(d.status == Status::boundary_edge);
            CHECK(reused.num_faces() == 0);
            CHECK(reused.twin.empty());
            CHECK(reused.edge.empty());
        }
    }
}

TEST_CASE("build_quad_mesh: two components", "[connectivity]")
{
    std::vector<uint32_t> idx = cube_quads;
    for (uint32_t v : cube_quads)
        idx.push_back(v + 8);
    const Diagnostic d = build(16, std::vector<uint32_t>(12, 4), idx);
    CHECK(d.status == Status::disconnected);
    CHECK(d.value == 2);
    CHECK(d.face == 6);
}

TEST_CASE("build_quad_mesh: too large for 32-bit indices", "[connectivity]")
{
    // 2^32 face corners cannot be indexed by uint32_t halfedges. The array is a lazily mapped,
    // never-touched region (MAP_NORESERVE): the size check must refuse it before reading it.
    const size_t n = size_t(1) << 32;
    void* p = ::mmap(nullptr, n * sizeof(uint32_t), PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    REQUIRE(p != MAP_FAILED);
    const std::span<const uint32_t> huge(static_cast<const uint32_t*>(p), n);
    CHECK(validate_polygon_mesh(8, huge.first(n / 4), huge).status == Status::too_large);
    QuadMesh m;
    CHECK(build_quad_mesh(8, huge.first(n / 4), huge, m).status != Status::ok);
    ::munmap(p, n * sizeof(uint32_t));
}

TEST_CASE("validate_polygon_mesh: accepts mixed cages, refuses what quads refuse", "[connectivity]")
{
    // A square pyramid: one quad and four triangles.
    const std::vector<uint32_t> sizes = {4, 3, 3, 3, 3};
    const std::vector<uint32_t> idx = {0, 3, 2, 1, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
    CHECK(validate_polygon_mesh(5, sizes, idx).ok());
    CHECK(build(5, sizes, idx).status == Status::not_quad);
    const std::vector<uint32_t> open(idx.begin(), idx.end() - 3), open_sizes = {4, 3, 3, 3};
    CHECK(validate_polygon_mesh(5, open_sizes, open).status == Status::boundary_edge);
    const std::vector<uint32_t> two_gon(idx.begin(), idx.end() - 1), two_gon_sizes = {4, 3, 3, 3, 2};
    const Diagnostic d = validate_polygon_mesh(5, two_gon_sizes, two_gon);
    CHECK(d.status == Status::degenerate_face);
    CHECK(d.face == 4);
}

TEST_CASE("analyze_mesh: tori, Klein bottles, cubes and genus-g surfaces", "[connectivity]")
{
    SECTION("4 x 4 torus is 2-colourable, 3 x 3 is not (paper, sec. 6.2)")
    {
        const MeshReport a = analyze_mesh(test::quad_mesh(make_torus(4, 4)));
        CHECK(a.two_colorable);
        CHECK(a.euler == 0);
        CHECK(a.genus == 1);
        CHECK(a.orientable);
        CHECK(a.consistently_oriented);
        const MeshReport b = analyze_mesh(test::quad_mesh(make_torus(3, 3)));
        CHECK_FALSE(b.two_colorable);
        const MeshReport c = analyze_mesh(test::quad_mesh(make_torus(4, 5)));
        CHECK_FALSE(c.two_colorable);
    }
    SECTION("Klein bottle is not orientable and has no genus")
    {
        const MeshReport k = analyze_mesh(test::quad_mesh(make_klein(5, 6)));
        CHECK_FALSE(k.orientable);
        CHECK_FALSE(k.consistently_oriented);
        CHECK(k.genus == -1);
        CHECK(k.euler == 0);
    }
    SECTION("cube levels are spheres and 2-colourable (Catmull-Clark meshes are)")
    {
        for (uint32_t l = 0; l <= 4; ++l)
        {
            const MeshReport r = analyze_mesh(test::quad_mesh(make_cube(l)));
            CHECK(r.euler == 2);
            CHECK(r.genus == 0);
            CHECK(r.two_colorable);
        }
    }
    SECTION("a reversed face keeps the mesh orientable but not consistently oriented")
    {
        PolyMesh t = make_torus(5, 5);
        std::reverse(t.indices.begin(), t.indices.begin() + 4);
        const MeshReport r = analyze_mesh(test::quad_mesh(t));
        CHECK(r.orientable);
        CHECK_FALSE(r.consistently_oriented);
        CHECK(!consistent_orientation(test::quad_mesh(t)).empty());
    }
}

namespace
{

// Figure 9 as the paper states it, kept independent of the library: colour by breadth-first
// depth parity from the lowest used vertex, over an adjacency built from the face list; empty
// when an edge joins equal colours.
std::vector<uint8_t> bfs_colouring(const QuadMesh& m)
{
    std::vector<std::vector<uint32_t>> nbr(m.num_vertices);
    for (uint32_t h = 0; h < m.num_halfedges(); ++h)
        nbr[m.from(h)].push_back(m.to(h)), nbr[m.to(h)].push_back(m.from(h));
    std::vector<uint8_t> colour(m.num_vertices, 2);
    for (uint32_t root = 0; root < m.num_vertices; ++root)
    {
        if (colour[root] != 2 || nbr[root].empty()) continue;
        colour[root] = 0;
        std::vector<uint32_t> queue = {root};
        for (size_t i = 0; i < queue.size(); ++i)
            for (uint32_t w : nbr[queue[i]])
                if (colour[w] == 2)
                    colour[w] = uint8_t(colour[queue[i]] ^ 1u), queue.push_back(w);
                else if (colour[w] == colour[queue[i]])
                    return {};
    }
    for (uint8_t& c : colour)
        c = c == 2 ? 0 : c;
    return colour;
}

// Face flips by breadth-first search from face 0; empty when the surface is not orientable.
std::vector<uint8_t> bfs_orientation(const QuadMesh& m)
{
    std::vector<uint8_t> flip(m.num_faces(), 2);
    flip[0] = 0;
    std::vector<uint32_t> queue = {0};
    for (size_t i = 0; i < queue.size(); ++i)
        for (uint32_t k = 0; k < 4; ++k)
        {
            const uint32_t h = 4 * queue[i] + k, g = m.twin[h] >> 2;
            const uint8_t want = uint8_t(flip[queue[i]] ^ (m.from(m.twin[h]) == m.from(h) ? 1u : 0u));
            if (flip[g] == 2)
                flip[g] = want, queue.push_back(g);
            else if (flip[g] != want)
                return {};
        }
    return flip;
}

// Vertex relabelling, face order, corner rotation and, with probability 1/2 per face, reversal.
PolyMesh shuffled(const PolyMesh& in, std::mt19937_64& rng)
{
    const uint32_t nv = in.num_vertices(), nf = in.num_faces();
    std::vector<uint32_t> perm(nv), order(nf);
    std::iota(perm.begin(), perm.end(), 0u);
    std::shuffle(perm.begin(), perm.end(), rng);
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), rng);
    PolyMesh out;
    out.positions.assign(3 * size_t(nv), 0.0);
    for (uint32_t f : order)
    {
        const uint32_t r = uint32_t(rng() % 4), rev = uint32_t(rng() & 1u);
        out.face_sizes.push_back(4);
        for (uint32_t k = 0; k < 4; ++k)
            out.indices.push_back(perm[in.indices[4 * f + (rev ? 4 - k + r : k + r) % 4]]);
    }
    return out;
}

} // namespace

TEST_CASE("two_coloring and consistent_orientation equal a breadth-first search (figure 9)", "[connectivity]")
{
    std::vector<std::pair<std::string, PolyMesh>> meshes;
    for (uint32_t n = 3; n <= 9; ++n)
        for (uint32_t m = 3; m <= 9; m += 3)
            meshes.emplace_back("torus " + std::to_string(n) + "x" + std::to_string(m), make_torus(n, m));
    for (uint32_t n : {4u, 5u, 6u})
        meshes.emplace_back("klein " + std::to_string(n) + "x7", make_klein(n, 7));
    for (uint32_t l = 0; l <= 3; ++l)
        meshes.emplace_back("cube " + std::to_string(l), make_cube(l));
    for (uint32_t g : {2u, 3u})
        meshes.emplace_back("genus " + std::to_string(g), make_genus(g));
    // Unreferenced vertices (kept by build_quad_mesh) get colour 0 and are not the lowest vertex
    // whose colour is fixed: vertex 0 and one past the end unused.
    for (uint32_t n : {4u, 5u})
    {
        PolyMesh t = make_torus(n, 6);
        for (uint32_t& i : t.indices)
            ++i;
        t.positions.insert(t.positions.end(), 6, 0.0);
        meshes.emplace_back("torus " + std::to_string(n) + "x6 with unused vertices", std::move(t));
    }
    std::mt19937_64 rng(20261216);
    size_t colourable = 0, orientable = 0, checked = 0;
    for (const auto& [name, poly] : meshes)
        for (int trial = 0; trial < 4; ++trial)
        {
            INFO(name << ", trial " << trial);
            const QuadMesh m = test::quad_mesh(trial == 0 ? poly : shuffled(poly, rng));
            const std::vector<uint8_t> colour = two_coloring(m);
            CHECK(colour == bfs_colouring(m));
            for (uint32_t h = 0; h < m.num_halfedges() && !colour.empty(); ++h)
                REQUIRE(colour[m.from(h)] != colour[m.to(h)]);
            const std::vector<uint8_t> flip = consistent_orientation(m);
            CHECK(flip == bfs_orientation(m));
            // The flips make every edge run opposite ways in its two faces.
            for (uint32_t h = 0; h < m.num_halfedges() && !flip.empty(); ++h)
                REQUIRE((m.twin_same_direction(h) ? 1 : 0) == (flip[h >> 2] ^ flip[m.twin[h] >> 2]));
            colourable += !colour.empty();
            orientable += !flip.empty();
            ++checked;
        }
    // Both answers occur, so neither branch goes untested.
    CHECK(colourable > 0);
    CHECK(colourable < checked);
    CHECK(orientable > 0);
    CHECK(orientable < checked);
}

namespace
{

// A closed quad "bipyramid": apex T and bottom apex B over a ring r_0 .. r_{2k-1}, with faces
// (T, r_2i, r_2i+1, r_2i+2) and (B, r_2i+2, r_2i+1, r_2i). Apex T has valence k. With T as
// vertex 0 it is the lower endpoint of all k of its edges, more than build_quad_mesh's
// one-pass matcher keeps per vertex (lib/src/mesh/quad_edge_match.h), so its overflow path runs.
PolyMesh bipyramid(uint32_t k, bool apex_first)
{
    const uint32_t ring = 2 * k;
    const uint32_t top = apex_first ? 0 : ring, bottom = apex_first ? 1 : ring + 1, r0 = apex_first ? 2 : 0;
    auto r = [&](uint32_t i) { return r0 + i % ring; };
    PolyMesh m;
    m.positions.assign(3 * size_t(ring + 2), 0.0);
    for (uint32_t i = 0; i < k; ++i)
    {
        const uint32_t a = r(2 * i), b = r(2 * i + 1), c = r(2 * i + 2);
        m.indices.insert(m.indices.end(), {top, a, b, c, bottom, c, b, a});
        m.face_sizes.insert(m.face_sizes.end(), {4, 4});
    }
    return m;
}

// The twins and edge numbering build_quad_mesh must produce, from a map of vertex pairs.
struct ExpectedEdges
{
    bool manifold = true; // every edge has exactly two halfedges
    std::vector<uint32_t> twin, edge, edge_halfedge;
};

ExpectedEdges expected_edges(const PolyMesh& p)
{
    const uint32_t nh = uint32_t(p.indices.size());
    std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> by_pair;
    for (uint32_t h = 0; h < nh; ++h)
    {
        const uint32_t a = p.indices[h], b = p.indices[(h & ~3u) | ((h + 1) & 3u)];
        by_pair[{std::min(a, b), std::max(a, b)}].push_back(h);
    }
    ExpectedEdges e;
    e.twin.assign(nh, invalid_index);
    e.edge.assign(nh, invalid_index);
    for (const auto& [pair, hs] : by_pair)
    {
        if (hs.size() != 2)
        {
            e.manifold = false;
            continue;
        }
        e.twin[hs[0]] = hs[1];
        e.twin[hs[1]] = hs[0];
    }
    for (uint32_t h = 0; h < nh; ++h)
        if (e.twin[h] != invalid_index && e.twin[h] > h)
        {
            e.edge[h] = e.edge[e.twin[h]] = uint32_t(e.edge_halfedge.size());
            e.edge_halfedge.push_back(h);
        }
    return e;
}

PolyMesh with_faces(const PolyMesh& p, std::vector<uint32_t> indices)
{
    PolyMesh out;
    out.positions = p.positions;
    out.indices = std::move(indices);
    out.face_sizes.assign(out.indices.size() / 4, 4);
    return out;
}

// Broken copies of a good mesh, one per later check: a missing face (boundary), a duplicated
// face (non-manifold edges), two disjoint copies (disconnected), and two copies glued at one
// vertex (a bow-tie, which is reported before the components).
std::vector<PolyMesh> broken_variants(const PolyMesh& p)
{
    std::vector<PolyMesh> out;
    out.push_back(with_faces(p, std::vector<uint32_t>(p.indices.begin() + 4, p.indices.end())));
    std::vector<uint32_t> dup = p.indices;
    dup.insert(dup.end(), p.indices.begin(), p.indices.begin() + 4);
    out.push_back(with_faces(p, dup));
    for (bool glue : {false, true})
    {
        const uint32_t nv = p.num_vertices();
        std::vector<uint32_t> two = p.indices;
        for (uint32_t v : p.indices)
            two.push_back(glue && v == p.indices[0] ? v : v + nv);
        PolyMesh q = with_faces(p, two);
        q.positions.resize(2 * p.positions.size(), 0.0);
        out.push_back(q);
    }
    return out;
}

} // namespace

TEST_CASE("build_quad_mesh: twins and edge ids equal an edge map; diagnostics equal the general checks",
          "[connectivity]")
{
    // build_quad_mesh matches the edges of all-quad input in one pass and leaves anything it
    // cannot vouch for to the general checks that validate_polygon_mesh runs. On good meshes the
    // twins and the edge numbering must equal an independent map of vertex pairs; on broken
    // ones the diagnostic must equal validate_polygon_mesh's field for field. The meshes cover
    // ordered and shuffled numberings and poles of valence 3 to 40, on either end of the
    // vertex numbering (the matcher's overflow path).
    std::vector<std::pair<std::string, PolyMesh>> meshes = {
        {"torus 7x5", make_torus(7, 5)}, {"klein 6x7", make_klein(6, 7)}, {"cube 2", make_cube(2)},
        {"genus 3", make_genus(3)},      {"torus 3x3", make_torus(3, 3)}};
    for (uint32_t k : {3u, 4u, 5u, 9u, 40u})
        for (bool first : {true, false})
            meshes.emplace_back("bipyramid " + std::to_string(k) + (first ? " apex first" : " apex last"),
                                bipyramid(k, first));
    std::mt19937_64 rng(20261217);
    const size_t originals = meshes.size();
    for (size_t i = 0; i < originals; ++i)
        for (int t = 0; t < 3; ++t)
            meshes.emplace_back(meshes[i].first + " shuffled " + std::to_string(t), shuffled(meshes[i].second, rng));
    size_t broken = 0;
    for (const auto& [name, p] : meshes)
    {
        INFO(name);
        const ExpectedEdges e = expected_edges(p);
        REQUIRE(e.manifold);
        QuadMesh m;
        REQUIRE(build_quad_mesh(p.num_vertices(), p.face_sizes, p.indices, m).ok());
        CHECK(m.twin == e.twin);
        CHECK(m.edge == e.edge);
        CHECK(m.edge_halfedge == e.edge_halfedge);
        // Far more vertices than any closed quad mesh of this size uses: the general checks
        // build it, with the same result.
        QuadMesh sparse;
        REQUIRE(build_quad_mesh(8 * p.num_vertices() + 64, p.face_sizes, p.indices, sparse).ok());
        CHECK(sparse.twin == e.twin);
        CHECK(sparse.edge == e.edge);
        CHECK(sparse.edge_halfedge == e.edge_halfedge);
        for (const PolyMesh& b : broken_variants(p))
        {
            const Diagnostic general = validate_polygon_mesh(b.num_vertices(), b.face_sizes, b.indices);
            const Diagnostic d = build(b.num_vertices(), b.face_sizes, b.indices);
            REQUIRE_FALSE(general.ok());
            CHECK(d.status == general.status);
            CHECK(d.message() == general.message());
            CHECK(d.face == general.face);
            CHECK(d.vertex == general.vertex);
            CHECK(d.edge_v0 == general.edge_v0);
            CHECK(d.edge_v1 == general.edge_v1);
            CHECK(d.value == general.value);
            CHECK(d.faces == general.faces);
            ++broken;
        }
    }
    CHECK(broken == 4 * meshes.size());
}
