// The `cache` strategy: banded comb trees (strategy_bands.cpp) at the widths a FIFO cache of K
// entries can use, each simulated under that FIFO, the best one kept.
//
// A column of the comb is reused by the next column only if the cache outlives one trip up
// and down a tooth, so the useful width grows with K; which width is best on a given mesh
// depends on how far its level sets stay regular, hence the measurement rather than a formula.
#include "hamstrip/strategies.h"
#include "strategy_bands.h"

#include <algorithm>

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

std::vector<uint32_t> cache_width_grid(uint32_t cache_size)
{
    // Measured (docs/strategies.md, 15 meshes of 2,000 faces or more, every odd width 7-63):
    // the best width per mesh lies in 7-13 at k = 16, in 7-29 at k = 32 and in 7-57 at k = 64;
    // the regular meshes want the wide end, the irregular real ones the narrow end.
    if (cache_size <= 16) return {7, 9, 11, 13};
    if (cache_size <= 32) return {9, 15, 21, 29};
    return {9, 17, 29, 45};
}

StrategyResult cache_strategy(const QuadMesh& mesh, uint32_t cache_size)
{
    // One level field for every width; each layout scored by walking its strip through the
    // FIFO without writing it. The grid is searched, then (k > 16, where it is coarse) the two
    // midpoints between the best width and its neighbours; the misses change smoothly with the
    // width, so this finds the grid's best region at a fraction of a full scan.
    const detail::BandField field = detail::band_field(mesh);
    detail::BandScratch scratch;
    detail::BestLayout best;
    const std::vector<uint32_t> grid = cache_width_grid(cache_size);
    std::vector<uint32_t> tried;
    uint64_t best_misses = ~uint64_t(0);
    uint32_t best_width = grid[0];
    auto offer = [&](uint32_t w)
    {
        w = std::max(3u, w | 1u);
        if (std::find(tried.begin(), tried.end(), w) != tried.end()) return;
        tried.push_back(w);
        const uint64_t misses = best.offer(mesh, detail::band_choice(mesh, field, w, scratch), "cache",
                                           cache_size, scratch.stamp, detail::score_prefix_triangles);
        if (misses < best_misses) best_misses = misses, best_width = w;
    };
    for (uint32_t w : grid)
        offer(w);
    if (cache_size > 16)
    {
        const size_t i = size_t(std::find(grid.begin(), grid.end(), best_width) - grid.begin());
        const uint32_t below = i > 0 ? grid[i - 1] : 7,
                       above = i + 1 < grid.size() ? grid[i + 1] : 2 * best_width - below;
        offer((best_width + below) / 2);
        offer((best_width + above) / 2);
    }
    return best.finish(mesh);
}

} // namespace hamstrip
