// The `cache` strategy: banded comb trees (strategy_bands.cpp) at a few widths around the one
// a FIFO cache of K entries can hold, each simulated under that FIFO, the best one kept.
//
// A column of the comb is reused by the next column only if the cache outlives one trip up
// and down a tooth, so the useful width grows with K; which width is best on a given mesh
// depends on how far its level sets stay regular, hence the measurement rather than a formula.
#include "hamstrip/strategies.h"
#include "strategy_bands.h"

namespace hamstrip
{

std::vector<uint32_t> band_widths_for_cache(uint32_t cache_size)
{
    // Measured over 15 meshes of 2,000 faces or more (docs/strategies.md): the best width per
    // mesh lies in these sets for k = 16, 32 and 64.
    if (cache_size <= 16) return {7, 9, 11};
    if (cache_size <= 32) return {11, 13, 15};
    return {13, 17, 21};
}

StrategyResult cache_strategy(const QuadMesh& mesh, uint32_t cache_size)
{
    // One level field for every width; each layout scored by walking its strip through the
    // FIFO without writing it.
    const detail::BandField field = detail::band_field(mesh);
    detail::BandScratch scratch;
    detail::BestLayout best;
    for (uint32_t w : band_widths_for_cache(cache_size))
        best.offer(mesh, detail::band_choice(mesh, field, w, scratch), "cache", cache_size, scratch.stamp);
    return best.finish(mesh);
}

} // namespace hamstrip
