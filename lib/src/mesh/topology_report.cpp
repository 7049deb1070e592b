// Topological facts about a validated quad mesh: orientation, Euler characteristic, genus and
// 2-colourability of the vertex graph (paper, sec. 6.2, figure 9).
#include "hamstrip/hamstrip.h"
#include "mesh/parity_union_find.h"

#include <algorithm>

namespace hamstrip
{

namespace
{

// The bits of a solved parity system, normalised per set so that its lowest element has bit 0:
// the answer a breadth-first search from that element would give. An element no constraint
// names is a set of its own and gets 0.
std::vector<uint8_t> normalised_bits(detail::ParityUnionFind& sets, uint32_t n)
{
    std::vector<uint8_t> out(n, 0), root_bit(n, 2); // 2: the set's lowest element not seen yet
    for (uint32_t x = 0; x < n; ++x)
    {
        const auto [root, bit] = sets.find(x);
        if (root_bit[root] == 2) root_bit[root] = bit;
        out[x] = uint8_t(bit ^ root_bit[root]);
    }
    return out;
}

} // namespace

std::vector<uint8_t> consistent_orientation(const QuadMesh& mesh)
{
    // Across each edge, the two faces need opposite flips exactly when the twin runs the same
    // way. A parity union-find over the edges in memory order solves that system; a
    // contradiction proves the surface non-orientable. The flips are relative to face 0.
    const uint32_t nf = mesh.num_faces();
    detail::ParityUnionFind flips(nf);
    for (uint32_t h : mesh.edge_halfedge)
        if (!flips.relate(h >> 2, mesh.twin[h] >> 2, mesh.twin_same_direction(h) ? 1u : 0u)) return {};
    return normalised_bits(flips, nf);
}

std::vector<uint8_t> two_coloring(const QuadMesh& mesh)
{
    // Figure 9 colours by BFS depth parity and then looks for an edge with equal colours. The
    // constraints "the ends of an edge differ" give the same colouring through a parity
    // union-find over the edges in memory order (a contradiction is an odd cycle), without the
    // search's frontier, which on a large mesh misses the cache at almost every vertex
    // (measured on the 1000 x 1000 torus: 190-245 ms for the search, 37-50 ms for this). The
    // colouring of a connected graph is unique up to a swap: the lowest used vertex gets 0, as
    // the search from it would give; unreferenced vertices, on no edge, get 0.
    const uint32_t nv = mesh.num_vertices;
    detail::ParityUnionFind colours(nv);
    for (uint32_t h : mesh.edge_halfedge)
        if (!colours.relate(mesh.from(h), mesh.to(h), 1)) return {};
    return normalised_bits(colours, nv);
}

MeshReport analyze_mesh(const QuadMesh& mesh)
{
    MeshReport r;
    r.vertices = mesh.num_vertices;
    r.faces = mesh.num_faces();
    r.edges = mesh.num_edges();
    std::vector<uint8_t> used(mesh.num_vertices, 0);
    for (uint32_t v : mesh.corners)
        used[v] = 1;
    r.used_vertices = uint32_t(std::count(used.begin(), used.end(), uint8_t(1)));
    r.euler = int64_t(r.used_vertices) - int64_t(r.edges) + int64_t(r.faces);
    r.consistently_oriented = true;
    for (uint32_t h = 0; h < mesh.num_halfedges() && r.consistently_oriented; ++h)
        r.consistently_oriented = !mesh.twin_same_direction(h);
    r.orientable = r.consistently_oriented || !consistent_orientation(mesh).empty();
    r.genus = r.orientable ? (2 - r.euler) / 2 : -1;
    r.two_colorable = !two_coloring(mesh).empty();
    r.components = 1;
    return r;
}

} // namespace hamstrip
