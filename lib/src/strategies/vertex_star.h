// Vertex-to-corner table (CSR) for a quad mesh: the corners 4f+k around each vertex, for the
// breadth-first fields and traversals of the strategies. Internal to the core.
#pragma once

#include "hamstrip/hamstrip.h"

#include <numeric>
#include <span>
#include <vector>

namespace hamstrip::detail
{

struct VertexStar
{
    std::vector<uint32_t> start;  // V+1 offsets into corner
    std::vector<uint32_t> corner; // 4F corners (halfedge ids), grouped by vertex

    explicit VertexStar(const QuadMesh& mesh)
    {
        const uint32_t nv = mesh.num_vertices, nh = mesh.num_halfedges();
        start.assign(size_t(nv) + 1, 0);
        corner.resize(nh);
        for (uint32_t h = 0; h < nh; ++h)
            ++start[mesh.corners[h] + 1];
        std::partial_sum(start.begin(), start.end(), start.begin());
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (uint32_t h = 0; h < nh; ++h)
            corner[fill[mesh.corners[h]]++] = h;
    }
};

// Multi-source breadth-first distance in the vertex graph (mesh edges); invalid_index where
// unreached. Every edge is a side of a corner, so both sides of each corner cover them all.
inline std::vector<uint32_t> bfs_levels(const QuadMesh& mesh, const VertexStar& star, std::span<const uint32_t> sources)
{
    std::vector<uint32_t> level(mesh.num_vertices, invalid_index);
    std::vector<uint32_t> queue;
    queue.reserve(mesh.num_vertices);
    for (uint32_t s : sources)
        if (level[s] == invalid_index) level[s] = 0, queue.push_back(s);
    for (size_t qi = 0; qi < queue.size(); ++qi)
    {
        const uint32_t v = queue[qi];
        for (uint32_t i = star.start[v]; i < star.start[v + 1]; ++i)
        {
            const uint32_t h = star.corner[i];
            const uint32_t nbrs[2] = {mesh.to(h), mesh.corners[(h & ~3u) | ((h + 3) & 3u)]};
            for (uint32_t w : nbrs)
                if (level[w] == invalid_index) level[w] = level[v] + 1, queue.push_back(w);
        }
    }
    return level;
}

} // namespace hamstrip::detail
