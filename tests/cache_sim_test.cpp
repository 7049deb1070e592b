// The FIFO cache simulator on orders small enough to count by hand.
#include "test_support.h"

using namespace hamstrip;

TEST_CASE("fifo_cache_misses: hand-counted orders", "[cache]")
{
    // Cache of 3: 0 1 2 miss; 0 hits; 3 misses and evicts 0; 0 misses again (evicts 1);
    // 2 hits (still cached: loaded 3rd-last... 2,3,0 are the last three loaded).
    const std::vector<uint32_t> order = {0, 1, 2, 0, 3, 0, 2};
    CHECK(fifo_cache_misses(order, 4, 3) == 5);
    // A hit does not refresh: in FIFO, 0 is evicted after three further loads even though it
    // was just used. With LRU the second 0 would hit.
    const std::vector<uint32_t> fifo_vs_lru = {0, 1, 0, 2, 3, 0};
    CHECK(fifo_cache_misses(fifo_vs_lru, 4, 3) == 5);
    // Cache of 1: only immediate repeats hit.
    CHECK(fifo_cache_misses(order, 4, 1) == 7);
    // A big cache misses each vertex once.
    CHECK(fifo_cache_misses(order, 4, 64) == 4);
}

TEST_CASE("fifo_acmr: two triangles of a quad", "[cache]")
{
    const std::vector<uint32_t> tris = {0, 1, 2, 2, 3, 0};
    CHECK(fifo_acmr(tris, 4, 16) == Approx(2.0));
    CHECK(fifo_acmr(tris, 4, 2) == Approx(2.5)); // 0 1 2 | 2 hit, 3 miss, 0 evicted -> miss
}
