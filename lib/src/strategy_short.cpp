// The `short` strategy: few swaps, so a plain GL_TRIANGLE_STRIP of barely more than one index
// per triangle, while keeping the vertex-cache locality of the band layouts.
//
// In a comb tree the strip zigzags without a swap along every column and swaps only where it
// turns, at the tips and roots of the teeth (a fan around one vertex). Wider bands mean longer
// teeth and fewer turns, but a small cache forgets a long column. So: the widest band layout
// whose ACMR at 16 stays within short_acmr16_limit.
#include "hamstrip/strategies.h"

namespace hamstrip
{

StrategyResult short_strategy(const QuadMesh& mesh)
{
    StrategyResult fallback;
    double fallback_acmr = 1e9;
    Strip strip;
    for (uint32_t w : {21u, 17u, 15u, 13u})
    {
        StrategyResult r = finish_split(mesh, band_diagonals(mesh, {w}), "short");
        if (!extract_strip(mesh, r.bits, strip)) continue; // cannot happen: finish_split joins all
        const double acmr = fifo_acmr(strip.triangles, mesh.num_vertices, 16);
        if (acmr <= short_acmr16_limit) return r;
        if (acmr < fallback_acmr) fallback_acmr = acmr, fallback = std::move(r);
    }
    return fallback;
}

} // namespace hamstrip
