// FIFO vertex-cache simulation (paper, sec. 7): misses and ACMR for a cache of k entries.
//
// A FIFO cache holds the last k vertices that missed. Stamping each vertex with the miss count
// at which it was loaded makes the membership test O(1): v is cached iff it was loaded within
// the last k misses. Hits do not reorder, as in meshoptimizer's analyzeVertexCache with warp
// and primitive-group sizes of 0.
#include "hamstrip/hamstrip.h"

#include <cassert>

namespace hamstrip
{

uint64_t fifo_cache_misses(std::span<const uint32_t> indices, uint32_t num_vertices, uint32_t cache_size)
{
    assert(cache_size > 0);
    std::vector<uint64_t> loaded_at(num_vertices, 0); // 0 = never; else miss number (1-based)
    uint64_t misses = 0;
    for (uint32_t v : indices)
    {
        assert(v < num_vertices);
        const uint64_t at = loaded_at[v];
        if (at == 0 || misses - at >= cache_size)
        {
            ++misses;
            loaded_at[v] = misses;
        }
    }
    return misses;
}

double fifo_acmr(std::span<const uint32_t> triangles, uint32_t num_vertices, uint32_t cache_size)
{
    if (triangles.size() < 3) return 0.0;
    return double(fifo_cache_misses(triangles, num_vertices, cache_size)) / double(triangles.size() / 3);
}

} // namespace hamstrip
