// The "diagonal across the traversal" strategy (paper, sec. 7.1, strategy 2).
//
// The paper does not say what "across" means. Our reading: the traversal sweeps rings of
// breadth-first level around its start, so "across the traversal" is the diagonal crossing
// those rings, the one whose ends differ most in level (radial). Equal differences (both
// diagonals inside one ring, or irregular corners) take the diagonal through the corner
// reached first. As for valence, a diagonal is taken only while D stays a forest, and faces
// where both diagonals would close a cycle form the flip set S.
#include "hamstrip/strategies.h"
#include "split/union_find.h"

namespace hamstrip
{

DiagonalChoice spiral_diagonals(const QuadMesh& mesh, Traversal traversal)
{
    const uint32_t nf = mesh.num_faces();
    DiagonalChoice out;
    out.bits.assign(nf, 0);
    out.candidates_are_all_faces = false;
    const std::vector<uint32_t> order = face_order(mesh, traversal);
    const std::vector<uint32_t> level = vertex_levels(mesh, mesh.corners[4 * order[0]]);
    detail::UnionFind forest(mesh.num_vertices);
    auto spread = [&](uint32_t a, uint32_t b) { return level[a] > level[b] ? level[a] - level[b] : level[b] - level[a]; };
    for (uint32_t f : order)
    {
        const uint32_t* c = mesh.corners.data() + 4 * f;
        const bool keeps[2] = {forest.find(c[0]) != forest.find(c[2]), forest.find(c[1]) != forest.find(c[3])};
        uint32_t across = 0;
        const uint32_t s0 = spread(c[0], c[2]), s1 = spread(c[1], c[3]);
        if (s1 > s0)
            across = 1;
        else if (s1 == s0)
        {
            uint32_t first = 0;
            for (uint32_t k = 1; k < 4; ++k)
                if (level[c[k]] < level[c[first]]) first = k;
            across = first & 1u;
        }
        if (!keeps[0] && !keeps[1])
        {
            out.bits[f] = uint8_t(across);
            out.flip_candidates.push_back(f);
            continue;
        }
        const uint32_t b = keeps[across] ? across : across ^ 1u;
        out.bits[f] = uint8_t(b);
        forest.join(c[b], c[b + 2]);
    }
    return out;
}

} // namespace hamstrip
