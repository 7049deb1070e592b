// hamstrip strips across Catmull-Clark levels: the diagonal inheritance of paper sec. 9
// (figure 16) and the per-level metrics that show whether a fine strip stays local.
//
// Everything here is index arithmetic over the uniform-refinement layout, so it needs no
// OpenSubdiv: on a quad level, child k of coarse face f is fine face 4f+k, rotated so that the
// child at parent corner p_k has that corner's child vertex at slot k (subdiv.h checks this at
// run time). With that rotation a child's local diagonal bit means the same direction as its
// parent's:
//   * the parent diagonal d passes through children d and d+2, which inherit bit d;
//   * in children d+1 and d+3 the geometrically parallel diagonal also has bit d, the
//     orthogonal one 1-d.
// Coarse triangle 0 of f (bit d) holds child d+1 whole and one half of children d and d+2;
// coarse triangle 1 holds child d+3 and the other halves.
#pragma once

#include <hamstrip/hamstrip.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hamstrip
{

// How a fine level's diagonals are chosen from the coarse level's.
enum class FineStrategy : uint8_t
{
    parallel,   // every child takes the coarse bit d (figure 16A), join by flipping non-inherited children
    orthogonal, // non-inherited children take 1-d (U-turns), join by flipping non-inherited children
    hier,       // local and coherent: see subdivision_hier.cpp and docs/subdivision.md
    fresh,      // ignore the coarse level: split from scratch with the base strategy
    native,     // every fine quad on its own (0,2) diagonal, joined over S = F
};

const char* fine_strategy_name(FineStrategy s);
// Parses a name as written by fine_strategy_name; false if unknown.
bool parse_fine_strategy(const std::string& name, FineStrategy& out);

// The diagonals of one level and how they came about.
struct LevelSplit
{
    std::vector<uint8_t> bits;        // one per face of the level
    SplitStats split;                 // cycles before joining, flips
    uint32_t flip_candidates = 0;     // |S| given to JoinCycles
    uint32_t widened = 0;             // faces added to S because the restricted S did not suffice
    uint32_t inherited = 0;           // children on a coarse diagonal (2 per coarse face); 0 on a base level
    uint32_t inherited_kept = 0;      // of those, how many keep the coarse bit
    uint32_t u_turns = 0;             // non-inherited children whose bit is orthogonal (1-d)
};

// Base-level split (level 0 of a quad cage, or level 1 of a non-quad cage): the strategy's own
// diagonals joined over S = F. `base` is the diagonal choice to start from (one bit per face).
LevelSplit split_base_level(const QuadMesh& mesh, std::vector<uint8_t> base);

// Fine level from the coarse bits. fine.num_faces() must be 4 * coarse_bits.size().
// `base` is used by fresh (as the whole choice) and by hier (as the fine-level target that the
// inherited diagonals are steered towards); it may be empty for the other strategies.
// Always returns a single cycle: if a restricted S does not suffice it is widened (counted).
LevelSplit split_fine_level(const QuadMesh& fine, std::span<const uint8_t> coarse_bits, FineStrategy strategy,
                            std::span<const uint8_t> base = {});

// For every coarse triangle (2f + t), the positions of its fine triangles along the fine strip.
// The pass span of a coarse triangle is the shortest cyclic window of the fine strip holding all
// of its fine triangles. Fine triangles of a flipped inherited child are assigned by index
// (fine triangle t to coarse triangle t), since they straddle the coarse diagonal.
struct PassSpan
{
    double median = 0, p75 = 0, p95 = 0, max = 0;
};
PassSpan pass_span(const Strip& fine_strip, std::span<const uint8_t> coarse_bits, std::span<const uint8_t> fine_bits);

// The coarse triangle (2f + t) that fine triangle `fine_triangle` of the level below belongs to.
uint32_t coarse_triangle_of(uint32_t fine_triangle, std::span<const uint8_t> coarse_bits,
                            std::span<const uint8_t> fine_bits);

} // namespace hamstrip
