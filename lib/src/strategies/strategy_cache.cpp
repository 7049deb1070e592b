// The `cache` strategy: banded comb trees (strategy_bands.cpp) at the widths a FIFO cache of K
// entries can use, each simulated under that FIFO, the best one kept.
//
// A column of the comb is reused by the next column only if the cache outlives one trip up
// and down a tooth, so the useful width grows with K; which width is best on a given mesh
// depends on how far its level sets stay regular, hence the measurement rather than a formula.
#include "hamstrip/strategies.h"
#include "strategies/strategy_bands.h"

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

namespace
{

// The local improvement pass (issue 3's suggestion): flipping a face whose two triangles lie on
// the one cycle splits it in two (paper, sec. 5, figure 3, read backwards), and flipping a
// nearby face whose triangles then lie on different cycles joins them again, so a pair of
// flips moves between single strips that differ in two faces. The strip reorders globally when
// it is cut and rejoined, so each pair is scored by walking the whole strip (exact FIFO
// misses); a pair that does not give one cycle scores ~0 and is undone. First improvement,
// deterministic (fixed-seed xorshift), stopped after `trials` pairs. Returns the pairs kept.
uint32_t improve_by_flip_pairs(const QuadMesh& mesh, std::vector<uint8_t>& bits, uint32_t cache_size,
                               std::vector<uint32_t>& stamp, uint32_t trials)
{
    const uint32_t nf = mesh.num_faces();
    uint64_t misses = detail::strip_fifo_misses(mesh, bits, cache_size, stamp);
    uint64_t state = 0x9e3779b97f4a7c15ull;
    auto next = [&]
    {
        state ^= state << 13, state ^= state >> 7, state ^= state << 17;
        return state;
    };
    uint32_t kept = 0;
    for (uint32_t t = 0; t < trials; ++t)
    {
        const uint64_t r = next();
        const uint32_t f = uint32_t(r % nf);
        // The partner: one to three steps across edges, so that the two flips stay local.
        uint32_t g = f;
        for (uint32_t step = 0, steps = 1 + uint32_t((r >> 32) % 3); step < steps; ++step)
            g = mesh.twin[4 * g + ((r >> (40 + 2 * step)) & 3u)] >> 2;
        if (g == f) continue;
        bits[f] ^= 1u, bits[g] ^= 1u;
        const uint64_t m = detail::strip_fifo_misses(mesh, bits, cache_size, stamp);
        if (m < misses)
            misses = m, ++kept;
        else
            bits[f] ^= 1u, bits[g] ^= 1u;
    }
    return kept;
}

} // namespace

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
    StrategyResult result = best.finish(mesh);

    // Pairs of flips, within a work budget of improve_budget_triangles walked triangles, and only
    // where that allows at least improve_min_trials pairs (small meshes: on large ones a few
    // hundred pairs cannot move the average, and the bounded budget keeps `cache` O(F)).
    const uint64_t nt = 2 * uint64_t(mesh.num_faces());
    const uint64_t trials = std::min<uint64_t>(improve_max_trials, improve_budget_triangles / nt);
    if (trials >= improve_min_trials && result.split.cycles_after_join == 1)
    {
        const std::vector<uint8_t> before = result.bits;
        result.improved_pairs =
            improve_by_flip_pairs(mesh, result.bits, cache_size, scratch.stamp, uint32_t(trials));
        if (result.improved_pairs != 0)
        {
            // The kept pairs were each checked to give one cycle; the split checks it again.
            std::vector<uint8_t> check = result.bits;
            const SplitStats again = hamiltonian_split(mesh, check);
            if (again.cycles_before_join != 1 || check != result.bits)
                result.bits = before, result.improved_pairs = 0;
        }
    }
    return result;
}

} // namespace hamstrip
