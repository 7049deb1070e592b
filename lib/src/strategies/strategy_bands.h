// Internal pieces of the band strategies (strategy_bands.cpp), shared by `bands`, `cache` and
// `short`: the level field is computed once per mesh and reused by every band width tried, and
// candidate layouts are scored without building a Strip.
#pragma once

#include "hamstrip/strategies.h"
#include "split/diagonal_graph.h"

#include <cstdint>
#include <span>
#include <vector>

namespace hamstrip::detail
{

// What every band width of one mesh shares: the breadth-first level field phi from a far
// vertex, and the 2-colouring it implies. Any BFS level field of a connected graph is a
// 2-colouring by parity exactly when no edge joins two vertices of equal level, so the mesh
// needs no separate colouring pass (paper, fig. 9).
struct BandField
{
    std::vector<uint32_t> phi; // V: level, invalid_index for unreferenced vertices
    bool two_colourable = false;
    uint32_t red_parity = 0; // red (colour 0 of two_coloring) = phi parity of the first used vertex
    uint32_t used_vertices = 0;
    uint32_t red_vertices = 0; // used vertices of colour 0 (when two_colourable)
};

// source: the vertex phi starts from; invalid_index for a double sweep from corner 0.
BandField band_field(const QuadMesh& mesh, uint32_t source = invalid_index);

// Buffers reused across the widths a strategy tries.
struct BandScratch
{
    ForestScratch forest;
    std::vector<uint8_t> red_bit;
    std::vector<uint32_t> keys;
    std::vector<uint32_t> level_keys;
    std::vector<uint32_t> stamp;
};

// band_diagonals(mesh, {width}) on a precomputed field: the same bits and flip candidates.
DiagonalChoice band_choice(const QuadMesh& mesh, const BandField& field, uint32_t width,
                           BandScratch& scratch);

// FIFO misses (cache of cache_size entries, as fifo_cache_misses) of the triangle list that
// extract_strip would write for bits, walked without writing it; ~0 when the bits do not
// define one cycle over every triangle. With max_triangles below 2F, only the strip's first
// max_triangles triangles are walked and scored, and whether the bits form one cycle is not
// checked. O(min(F, max_triangles)), no allocation once stamp has V entries.
uint64_t strip_fifo_misses(const QuadMesh& mesh, std::span<const uint8_t> bits, uint32_t cache_size,
                           std::vector<uint32_t>& stamp, uint32_t max_triangles = invalid_index);

// How much of each candidate strip the strategies that compare layouts score: the strip's first
// 2^18 triangles. Misses are local along the strip and a band layout is the same everywhere on
// the mesh, so on larger meshes a prefix ranks the layouts as the whole strip does, at a bounded
// cost; the winner is still split, checked and reported in full.
inline constexpr uint32_t score_prefix_triangles = 1u << 18;

// Keeps the layout with the fewest FIFO misses among those offered. A layout that needs no flip
// (every 2-colourable one, sec. 6.3) is scored on its own bits and split only if it wins, so
// the split runs once, as the check of the winner; others are split first, since their strip
// exists only after JoinCycles, and the winner's own split is the one reported.
class BestLayout
{
  public:
    // Returns the layout's misses (~0 when it is not one cycle yet, which loses), over at most
    // max_triangles of its strip (strip_fifo_misses).
    uint64_t offer(const QuadMesh& mesh, DiagonalChoice choice, const char* name, uint32_t cache_size,
                   std::vector<uint32_t>& stamp, uint32_t max_triangles = invalid_index);
    StrategyResult finish(const QuadMesh& mesh);

  private:
    bool have_ = false, split_ = false;
    uint64_t misses_ = ~uint64_t(0);
    const char* name_ = "";
    DiagonalChoice choice_;
    StrategyResult result_;
};

} // namespace hamstrip::detail
