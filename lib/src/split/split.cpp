// The Hamiltonian split: PartitionEdges and JoinCycles (paper, sec. 4-5, figures 4 and 7).
//
// The triangles of a split quad mesh, linked across original edges, form disjoint cycles
// (every triangle has exactly two original edges). Each cycle is a set of mesh edges, so a
// union-find over edges holds the cycle partition without ever listing a cycle. A face whose
// two triangles lie in different cycles joins them when its diagonal is flipped (figure 3).
#include "hamstrip/hamstrip.h"
#include "split/union_find.h"

#include <cassert>

namespace hamstrip
{
namespace
{

// PartitionEdges (figure 7): triangle 2f holds halfedges 4f+b and 4f+b+1, triangle 2f+1 the
// other two; joining each triangle's two edges puts every cycle's edges in one set.
detail::IndexUnionFind partition_edges(const QuadMesh& mesh, std::span<const uint8_t> bits)
{
    const uint32_t nf = mesh.num_faces();
    const uint32_t* edge = mesh.edge.data();
    detail::IndexUnionFind cycles(mesh.num_edges());
    for (uint32_t f = 0; f < nf; ++f)
    {
        const uint32_t b = bits[f] & 1u;
        const uint32_t* e = edge + 4 * f;
        cycles.join(e[b], e[b + 1]);
        cycles.join(e[b + 2], e[(b + 3) & 3u]);
    }
    return cycles;
}

} // namespace

uint32_t count_cycles(const QuadMesh& mesh, std::span<const uint8_t> bits)
{
    assert(bits.size() == mesh.num_faces());
    return partition_edges(mesh, bits).sets();
}

SplitStats hamiltonian_split(const QuadMesh& mesh, std::vector<uint8_t>& bits,
                             std::span<const uint32_t> flip_candidates)
{
    assert(bits.size() == mesh.num_faces());
    detail::IndexUnionFind cycles = partition_edges(mesh, bits);
    SplitStats stats;
    stats.cycles_before_join = cycles.sets();

    // JoinCycles (figure 7). The flip turns triangles {e_b, e_b+1}, {e_b+2, e_b+3} into
    // {e_b+1, e_b+2}, {e_b+3, e_b}: the two cycles become one, so one join records it.
    // Flipping a face whose triangles share a cycle would split it, so those are left alone.
    const uint32_t* edge = mesh.edge.data();
    auto visit = [&](uint32_t f) {
        if (cycles.sets() == 1) return false;
        const uint32_t b = bits[f] & 1u;
        const uint32_t* e = edge + 4 * f;
        if (cycles.join(e[b], e[b + 2]))
        {
            bits[f] = uint8_t(b ^ 1u);
            ++stats.flips;
        }
        return true;
    };
    if (flip_candidates.empty())
    {
        for (uint32_t f = 0, nf = mesh.num_faces(); f < nf && visit(f); ++f)
        {
        }
    }
    else
    {
        for (uint32_t f : flip_candidates)
            if (!visit(f)) break;
    }
    stats.cycles_after_join = cycles.sets();
    return stats;
}

} // namespace hamstrip
