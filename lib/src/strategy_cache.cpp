// The `cache` strategy: banded comb trees (strategy_bands.cpp) at a few widths around the one
// a FIFO cache of K entries can hold, each simulated under that FIFO, the best one kept.
//
// A column of the comb is reused by the next column only if the cache outlives one trip up
// and down a tooth, so the useful width grows with K; which width is best on a given mesh
// depends on how far its level sets stay regular, hence the measurement rather than a formula.
#include "hamstrip/strategies.h"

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
    StrategyResult best;
    uint64_t best_misses = ~uint64_t(0);
    Strip strip;
    for (uint32_t w : band_widths_for_cache(cache_size))
    {
        StrategyResult r = finish_split(mesh, band_diagonals(mesh, {w}), "cache");
        if (!extract_strip(mesh, r.bits, strip)) continue; // cannot happen: finish_split joins all
        const uint64_t misses = fifo_cache_misses(strip.triangles, mesh.num_vertices, cache_size);
        if (misses < best_misses) best_misses = misses, best = std::move(r);
    }
    return best;
}

} // namespace hamstrip
