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
    hier,       // nested band layout steered from the inherited diagonals: subdivision_hier.cpp
    fresh,      // ignore the coarse level: split from scratch with the `cache` strategy
    native,     // every fine quad on its own (0,2) diagonal, joined over S = F
};

const char* fine_strategy_name(FineStrategy s);
// Parses a name as written by fine_strategy_name; false if unknown.
bool parse_fine_strategy(const std::string& name, FineStrategy& out);
// parallel, orthogonal, hier, fresh, native.
std::span<const FineStrategy> fine_strategies();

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
    uint32_t steered = 0;             // hier: inherited children set to the band layout's other diagonal
};

// The band layout hier carries down the levels (subdivision_hier.cpp): the banded comb trees
// of strategy_bands.cpp drawn on one BFS level field whose source is the same vertex on every
// level (a coarse vertex keeps its index), so that the fields nest.
struct BandPlan
{
    uint32_t source = invalid_index; // BFS source vertex (the base level's far vertex)
    uint32_t width = 0;              // odd band width W of the last level (the base's, then hier's)
    std::vector<uint32_t> field;     // BFS level of every vertex of the last strip level
};

// Everything a level's split may need besides the meshes.
struct LevelOptions
{
    uint32_t cache_size = 16; // FIFO size that fresh (`cache`) and hier tune their band width for
    BandPlan plan;            // hier's state, set by split_base_level and each hier fine level
};

// Base-level split (level 0 of a quad cage, or level 1 of a non-quad cage). parallel,
// orthogonal, hier and fresh all start from the same split, the band layout (strategies.h) at
// the widths band_widths_for_cache gives, the one with the fewest FIFO misses (the `cache`
// strategy's first step, without its later search and flip pairs), so that their fine levels
// differ only by the rule that carries them down; it also sets
// options.plan: the band layout's far vertex as the source, its level field, the winning width.
// native starts from all-zero bits joined over S = F. Always a single cycle. O(F) (three widths
// tried).
LevelSplit split_base_level(const QuadMesh& mesh, FineStrategy strategy, LevelOptions& options);

// Base-level split from given initial bits, joined over S = F.
LevelSplit split_base_level(const QuadMesh& mesh, std::vector<uint8_t> base);

// Fine level from the coarse bits. fine.num_faces() must be 4 * coarse_bits.size(), with the
// child rule of subdiv.h (child k of coarse face f is fine face 4f + k). fresh reads
// options.cache_size; hier reads and advances options.plan (the coarse level's field must be
// there: split_base_level or the previous hier level put it there). Always returns a single
// cycle: if a restricted S does not suffice it is widened to every face (counted in `widened`).
// O(F) for every strategy: hier builds one comb per candidate width (up to 7 while the coarse
// level has at most 65,536 faces, then 1), fresh three.
LevelSplit split_fine_level(const QuadMesh& fine, std::span<const uint8_t> coarse_bits, FineStrategy strategy,
                            LevelOptions& options);

// The connectivity of a fine level derived from its coarse level's in one pass, instead of
// build_quad_mesh's sort of every edge: child k of coarse face f is fine face 4f + k with the
// rotation of subdiv.h, so each fine halfedge's twin is either inside the same coarse face or a
// half of the coarse twin (the same half or the other one, as the coarse twin runs with or
// against it). Edge ids are numbered in order of their lower halfedge. Every twin pair is
// checked against the corners (same edge, and twin of twin is itself); returns false, leaving
// `out` unspecified, if one is not, so that a caller can fall back to build_quad_mesh.
// fine_corners: 16 * coarse.num_faces() indices. O(F).
bool refine_connectivity(const QuadMesh& coarse, std::vector<uint32_t>&& fine_corners, uint32_t fine_vertices,
                         QuadMesh& out);

// The BFS level field of a fine level from its coarse level's, without a search: Catmull-Clark
// refinement doubles graph distances between coarse vertices, so a coarse vertex gets 2 phi, an
// edge point 2 min + 1 over its edge's ends and a face point 2 min + 2 over its face's corners
// (the minimum runs over the coarse corners, read off the fine children by the child rule).
// Equal to vertex_levels(fine, source) for a coarse source (tests/subdivision_test.cpp). O(F).
std::vector<uint32_t> nested_field(const QuadMesh& fine, std::span<const uint32_t> coarse_field);

// The steering step of hier, exposed for tests: start from the inherited diagonals (parallel
// in the non-inherited children), set every child to `target` where they differ, and join
// over S = {non-inherited children} + {inherited children the target changed}, widening to
// S = F if that is not enough. With target_is_one_cycle the caller has proved the target a
// single cycle (hier: its red tree spans the red class, paper sec. 6.3) and the join is skipped.
LevelSplit steer_inherited(const QuadMesh& fine, std::span<const uint8_t> coarse_bits, std::span<const uint8_t> target,
                           bool target_is_one_cycle = false);

// True when fine child c lies on its parent's diagonal (children d and d+2 of a coarse face
// with bit d), i.e. it inherits the coarse diagonal.
inline bool is_inherited_child(uint32_t c, std::span<const uint8_t> coarse_bits)
{
    return ((c - coarse_bits[c >> 2]) & 1u) == 0;
}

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
