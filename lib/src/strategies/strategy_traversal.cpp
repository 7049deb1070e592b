// Face traversals and vertex level fields for the diagonal strategies (paper, sec. 7.1: "the
// traversal of faces in spiraling fashion ... and in random order, i.e. in the order the faces
// appear in the input file").
#include "hamstrip/strategies.h"
#include "strategies/vertex_star.h"

#include <cassert>

namespace hamstrip
{

std::vector<uint32_t> face_order(const QuadMesh& mesh, Traversal traversal, uint32_t start)
{
    const uint32_t nf = mesh.num_faces();
    std::vector<uint32_t> order;
    order.reserve(nf);
    if (traversal == Traversal::input)
    {
        for (uint32_t f = 0; f < nf; ++f)
            order.push_back(f);
        return order;
    }
    assert(start < nf);
    // Breadth-first over the dual graph; each face lists its neighbours in rotation order from
    // the side it was entered by, so consecutive faces of one BFS ring are neighbours and the
    // order winds around the start face ring after ring, like a P-mesh connectivity coder.
    std::vector<uint32_t> entry(nf, invalid_index);
    entry[start] = 4 * start;
    order.push_back(start);
    for (size_t qi = 0; qi < order.size(); ++qi)
    {
        const uint32_t f = order[qi], k0 = entry[f] & 3u;
        for (uint32_t i = 1; i <= 4; ++i)
        {
            const uint32_t h = 4 * f + ((k0 + i) & 3u);
            const uint32_t t = mesh.twin[h], g = t >> 2;
            if (entry[g] != invalid_index) continue;
            entry[g] = t;
            order.push_back(g);
        }
    }
    return order;
}

std::vector<uint32_t> vertex_levels(const QuadMesh& mesh, uint32_t source)
{
    return detail::bfs_levels(mesh, detail::VertexStar(mesh), std::span<const uint32_t>(&source, 1));
}

} // namespace hamstrip
