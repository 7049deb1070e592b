// hamstrip strategies API: the diagonal graph (paper, sec. 6) and the named diagonal-choice
// strategies (paper, sec. 7 and our own cache-aware ones) that feed the Hamiltonian split.
//
// Vocabulary (paper, sec. 6):
//   * The diagonal graph has the mesh vertices as nodes and both diagonals of every face as
//     edges: diagonal d = 2f + b is (v_b, v_{b+2}) of face f, b as in hamstrip.h.
//   * D is the subgraph of the F diagonals that the bits chose. A single triangle cycle cuts D
//     into at most two connected components (sec. 6.1); two exactly when the vertex graph is
//     2-colourable (sec. 6.2).
//   * A spanning forest of the diagonal graph using at most one diagonal per face (figure 10)
//     has V - C edges, C = 1 + two_colourable, and leaves out |S| = C + F - V faces. V counts
//     the vertices referenced by a face. Flipping only faces of S always suffices to join the
//     cycles (sec. 6.3); on a 2-colourable mesh no flip is needed at all.
//
// Every strategy ends the same way: hamiltonian_split over the flip candidates the strategy
// proves sufficient, and, should they ever fail to join every cycle, over all faces (S = F),
// which always succeeds. The fallback is reported, never hidden.
#pragma once

#include "hamstrip/hamstrip.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hamstrip
{

// ---------------------------------------------------------------------------------------------
// The diagonal graph (diagonal_graph.cpp): paper sec. 6, figures 9 and 10
// ---------------------------------------------------------------------------------------------

// Number of vertices referenced by at least one face (the V of the paper's counts). O(F).
uint32_t used_vertex_count(const QuadMesh& mesh);

// Connected components of D, the graph of the chosen diagonals over the used vertices.
// bits: one per face. O(F) (union-find over vertices).
uint32_t diagonal_components(const QuadMesh& mesh, std::span<const uint8_t> bits);

// C + F - V with C = 1 + (vertex graph 2-colourable): the size of the set S that figure 10
// leaves out, and the most flips any split built on such a forest needs. O(F).
uint32_t min_flip_set_size(const QuadMesh& mesh);

// A spanning forest of the diagonal graph with at most one diagonal per face (figure 10).
struct DiagonalForest
{
    std::vector<uint8_t> bits;      // F: the forest's diagonal for forest faces; for faces in
                                    // left_out, the diagonal the builder preferred (see below)
    std::vector<uint8_t> in_forest; // F: 1 when the face's diagonal is a forest edge
    std::vector<uint32_t> left_out; // S: faces with no diagonal in the forest, in face order
    uint32_t trees = 0;             // connected components of the forest over the used vertices
};

// Greedy spanning forest (figure 10): diagonals are offered in increasing `keys[2f+b]` order
// (ties by diagonal index; empty keys = diagonal index order, i.e. face order, b = 0 first);
// each is taken when its face has no forest diagonal yet and it joins two trees. A left-out
// face's bit is its diagonal with the larger key (b = 1 when keys are empty).
// Greedy can in principle end with more than C trees; spanning_forest then repairs the forest
// (see diagonal_graph.cpp) so that trees == C always holds on return.
// Preconditions: keys empty or of size 2F. O(F) time and memory (two-pass radix sort).
DiagonalForest spanning_forest(const QuadMesh& mesh, std::span<const uint32_t> keys = {});

// The 2-colourable construction of sec. 6.3: red and black spanning trees, every face of S
// split along its black diagonal. Defines a single cycle with zero flips. `keys` orders the
// red diagonals as in spanning_forest (empty = index order). Returns an empty vector when the
// mesh is not 2-colourable. O(F).
std::vector<uint8_t> two_colorable_split(const QuadMesh& mesh, std::span<const uint32_t> keys = {});

// ---------------------------------------------------------------------------------------------
// Face traversals (strategy_traversal.cpp): paper sec. 7.1
// ---------------------------------------------------------------------------------------------

enum class Traversal : uint8_t
{
    spiral, // breadth-first over faces, each face's neighbours in rotation order: rings
    input,  // the faces in the order the file gives them
};

// Faces in traversal order (every face once), starting at face `start` for spiral. O(F).
std::vector<uint32_t> face_order(const QuadMesh& mesh, Traversal traversal, uint32_t start = 0);

// Breadth-first distance in the vertex graph (mesh edges) from `source`; invalid_index for
// vertices no face references. O(V + F).
std::vector<uint32_t> vertex_levels(const QuadMesh& mesh, uint32_t source);

// ---------------------------------------------------------------------------------------------
// Strategies (strategy_*.cpp)
// ---------------------------------------------------------------------------------------------

// What a strategy proposes before the split: initial bits and the flip candidates that it
// proves sufficient (empty = S = F, the safe choice).
struct DiagonalChoice
{
    std::vector<uint8_t> bits;
    std::vector<uint32_t> flip_candidates;
    bool candidates_are_all_faces = true; // flip_candidates empty means S = F
};

// Parameters of the band strategies (strategy_bands.cpp): see docs/strategies.md.
struct BandOptions
{
    uint32_t width = 11; // W: band half-width in BFS levels, odd (an even W is made odd)
    // Source vertex of the BFS level field; invalid_index: the lowest-numbered vertex of the
    // last level of a search from corner 0 (a double sweep). A caller drawing nested fields on
    // subdivision levels passes the same vertex on every level.
    uint32_t source = invalid_index;
};

// Paper sec. 7.1, strategy 1, restricted to diagonals keeping D a forest: in traversal order,
// each face takes the forest-keeping diagonal whose ends have the largest forest valence so
// far; faces where neither keeps a forest form S. O(F).
DiagonalChoice valence_diagonals(const QuadMesh& mesh, Traversal traversal);

// Paper sec. 7.1, strategy 2, under our reading of "the diagonal across the traversal": the
// diagonal crossing the traversal's rings (largest difference of BFS level from the start),
// kept only while D stays a forest; S as for valence. O(F).
DiagonalChoice spiral_diagonals(const QuadMesh& mesh, Traversal traversal);

// Banded comb trees (ours): bands of BFS level of half-width W, spines along the levels that are
// multiples of W, radial teeth elsewhere, built by the keyed spanning forest; the strip sweeps
// each band back and forth. Zero flips on 2-colourable meshes; S of figure 10 otherwise. O(F).
DiagonalChoice band_diagonals(const QuadMesh& mesh, const BandOptions& options);

// Candidate band widths for a FIFO cache of `cache_size` entries, widest last: three widths
// around the one a FIFO of that size holds (the subdivision pipeline's set). O(1).
std::vector<uint32_t> band_widths_for_cache(uint32_t cache_size);

// The grid the `cache` strategy searches for a FIFO of `cache_size` entries, widest last; for
// cache_size > 16 it then tries the midpoints around the grid's best width. O(1).
std::vector<uint32_t> cache_width_grid(uint32_t cache_size);

struct StrategyResult;

// `cache` (strategy_cache.cpp): band_diagonals over cache_width_grid(cache_size) and, above 16,
// two refining widths, each simulated under a FIFO of cache_size on one shared level field (on
// meshes of more than 2^18 triangles, over each strip's first 2^18); the fewest misses wins.
// O(F) (four to six layouts). Then, on meshes small enough that improve_budget_triangles allows
// improve_min_trials pairs, the local improvement by pairs of flips (strategy_cache.cpp), at
// most improve_max_trials pairs, each scored by a walk of the whole strip: O(budget).
inline constexpr uint64_t improve_budget_triangles = uint64_t(1) << 26;
inline constexpr uint64_t improve_min_trials = 256, improve_max_trials = 8192;
StrategyResult cache_strategy(const QuadMesh& mesh, uint32_t cache_size);

// `short` (strategy_short.cpp): the widest band layout (fewest swaps, so the shortest plain GL
// strip) whose ACMR at a FIFO of 16 stays within short_acmr16_limit; the lowest-ACMR candidate
// if none does. O(F) (at most four runs).
inline constexpr double short_acmr16_limit = 0.65;
StrategyResult short_strategy(const QuadMesh& mesh);

// The named strategies; the names are a public interface (docs/cli.md).
struct StrategyOptions
{
    std::string name = "default"; // one of strategy_names()
    uint64_t seed = 1;             // random
    uint32_t cache_size = 16;      // cache
    Traversal traversal = Traversal::spiral; // valence, spiral
};

struct StrategyResult
{
    std::string name;              // the strategy actually run ("default" resolved to "bands")
    std::vector<uint8_t> bits;     // a single Hamiltonian cycle
    SplitStats split;              // of the final hamiltonian_split (flips include fallback)
    uint32_t flip_candidates = 0;  // |S| the strategy proposed (F when it proposed S = F)
    uint32_t min_flip_set = 0;     // C + F - V (add_diagonal_statistics; 0 until then)
    uint32_t components = 0;       // components of D after the split (add_diagonal_statistics)
    bool fell_back = false;        // S did not suffice; JoinCycles then ran over every face
    uint32_t improved_pairs = 0;   // cache: pairs of flips the local improvement pass kept (each
                                   // changes two faces after the split; not counted in split.flips)
};

// "default", "random", "valence", "spiral", "bands", "cache", "short" (in that order).
// "default" runs "bands", the best strategy that does not depend on the cache size.
const std::vector<std::string>& strategy_names();
bool is_strategy(std::string_view name);
// The strategy "default" stands for.
const char* default_strategy();

// Runs the named strategy and the split. Precondition: is_strategy(options.name).
// O(F) for every strategy.
StrategyResult run_strategy(const QuadMesh& mesh, const StrategyOptions& options);

// The single-mesh job as one call: run_strategy, then the strip walk (extract_strip), with the
// checks every caller needs. Returns "" with `out` filled, else the invariant that failed (a
// bug: every strategy ends with JoinCycles over a flip set that suffices, S = F at worst).
// The times are wall clock, for reports. O(F).
struct MeshStrip
{
    StrategyResult chosen;
    Strip strip;
    double split_ms = 0, strip_ms = 0;
};
[[nodiscard]] std::string strip_mesh(const QuadMesh& mesh, const StrategyOptions& options, MeshStrip& out);

// Splits with the choice's candidates, then over all faces if cycles remain. O(F).
StrategyResult finish_split(const QuadMesh& mesh, DiagonalChoice choice, std::string name);

// Fills r.components (C, D's components after the split) and r.min_flip_set (C + F - V): the
// sec. 6 statistics, measured, not taken from the theorem. O(F), a union-find over vertices:
// about as much as the split itself, so run_strategy leaves it to callers that report them.
void add_diagonal_statistics(const QuadMesh& mesh, StrategyResult& r);

} // namespace hamstrip
