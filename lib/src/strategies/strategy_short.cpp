// The `short` strategy: few swaps, so a plain GL_TRIANGLE_STRIP of barely more than one index
// per triangle, while keeping the vertex-cache locality of the band layouts.
//
// In a comb tree the strip zigzags without a swap along every column and swaps only where it
// turns, at the tips and roots of the teeth (a fan around one vertex). Wider bands mean longer
// teeth and fewer turns, but a small cache forgets a long column. So: the widest band layout
// whose ACMR at 16 stays within short_acmr16_limit.
#include "hamstrip/strategies.h"
#include "strategies/strategy_bands.h"

namespace hamstrip
{

StrategyResult short_strategy(const QuadMesh& mesh)
{
    const detail::BandField field = detail::band_field(mesh);
    detail::BandScratch scratch;
    const uint64_t limit = uint64_t(short_acmr16_limit * 2.0 * mesh.num_faces()); // misses at ACMR16 <= limit
    detail::BestLayout lowest;
    // Widest first: the first layout within the limit is the shortest strip that keeps it, and
    // it is also the fewest misses so far (every earlier one was above the limit).
    for (uint32_t w : {21u, 17u, 15u, 13u})
        if (lowest.offer(mesh, detail::band_choice(mesh, field, w, scratch), "short", 16, scratch.stamp) <=
            limit)
            break;
    return lowest.finish(mesh);
}

} // namespace hamstrip
