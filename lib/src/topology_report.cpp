// Topological facts about a validated quad mesh: orientation, Euler characteristic, genus and
// 2-colourability of the vertex graph (paper, sec. 6.2, figure 9).
#include "hamstrip/hamstrip.h"

#include <algorithm>
#include <numeric>

namespace hamstrip
{

std::vector<uint8_t> consistent_orientation(const QuadMesh& mesh)
{
    // BFS over faces: a twin running the same direction means the neighbour must be reversed
    // relative to this face. A contradiction proves the surface non-orientable.
    const uint32_t nf = mesh.num_faces();
    std::vector<uint8_t> flip(nf, 0), seen(nf, 0);
    std::vector<uint32_t> queue;
    queue.reserve(nf);
    seen[0] = 1;
    queue.push_back(0);
    for (size_t qi = 0; qi < queue.size(); ++qi)
    {
        const uint32_t f = queue[qi];
        for (uint32_t h = 4 * f; h < 4 * f + 4; ++h)
        {
            const uint32_t g = mesh.twin[h] >> 2;
            const uint8_t want = uint8_t(flip[f] ^ (mesh.twin_same_direction(h) ? 1u : 0u));
            if (!seen[g])
            {
                seen[g] = 1;
                flip[g] = want;
                queue.push_back(g);
            }
            else if (flip[g] != want)
                return {};
        }
    }
    return flip;
}

std::vector<uint8_t> two_coloring(const QuadMesh& mesh)
{
    // Figure 9: colour by BFS depth parity, then look for an edge with equal colours. Every
    // mesh edge is a face side, so walking the face sides of each vertex's faces suffices;
    // a vertex-to-halfedge table keeps it linear.
    const uint32_t nv = mesh.num_vertices, nh = mesh.num_halfedges();
    std::vector<uint32_t> start(size_t(nv) + 1, 0), out(nh);
    for (uint32_t h = 0; h < nh; ++h)
        ++start[mesh.corners[h] + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    {
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (uint32_t h = 0; h < nh; ++h)
            out[fill[mesh.corners[h]]++] = h;
    }
    std::vector<uint8_t> colour(nv, 2); // 2 = unvisited (also stays 2 for unused vertices)
    std::vector<uint32_t> queue;
    queue.reserve(nv);
    for (uint32_t root = 0; root < nv; ++root)
    {
        if (colour[root] != 2 || start[root] == start[root + 1]) continue;
        colour[root] = 0;
        queue.assign(1, root);
        for (size_t qi = 0; qi < queue.size(); ++qi)
        {
            const uint32_t v = queue[qi];
            for (uint32_t i = start[v]; i < start[v + 1]; ++i)
            {
                const uint32_t h = out[i];
                // Both face sides at this corner: the outgoing one and the incoming one.
                const uint32_t nbrs[2] = {mesh.to(h), mesh.corners[(h & ~3u) | ((h + 3) & 3u)]};
                for (uint32_t w : nbrs)
                {
                    if (colour[w] == 2)
                    {
                        colour[w] = uint8_t(colour[v] ^ 1u);
                        queue.push_back(w);
                    }
                    else if (colour[w] == colour[v])
                        return {};
                }
            }
        }
    }
    for (auto& c : colour)
        if (c == 2) c = 0;
    return colour;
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
