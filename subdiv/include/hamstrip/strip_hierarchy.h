// hamstrip::subdiv::StripHierarchy: the per-level pipeline as a library call. A polygon cage
// goes in; each Catmull-Clark level comes out in turn with its quads, positions (and optionally
// limit positions) and, per fine strategy, the diagonal bits, the strip and its statistics.
//
// This is hamstrip's main job (paper sec. 9, docs/subdivision.md): the CLI's `subdiv`, `render`
// and glTF LOD export are thin callers of it, and so can a renderer or an asset pipeline be.
//
// Levels are refined one at a time, each from the previous one taken as OpenSubdiv's cage, so
// that only two levels are ever held and each level's refine time is measured on its own.
// Catmull-Clark is stationary and refine_uniform() checks the child rule on every step, so the
// levels are the ones a single multi-level refine gives, with the same faces in the same order
// and rotation, up to the numbering of the edge points from level 2 on (each step numbers them
// in the order of its own cage's edges; tests/strip_hierarchy_test.cpp). A caller that consumes the levels as
// they come (next(), then level()) can write and drop a 16M-face level before the next one is
// built; build_strip_hierarchy() collects them all.
//
// Bad input never exits or throws through this API: it comes back as error() and message(),
// the one line the CLI prints after the file name.
#pragma once

#include <hamstrip/hamstrip.h>
#include <hamstrip/subdiv.h>
#include <hamstrip/subdivision.h>

#include <cstdint>
#include <string>
#include <vector>

namespace hamstrip::subdiv
{

struct HierarchyOptions
{
    uint32_t levels = 3;                                      // strips on levels 0..levels (at most 15)
    std::vector<FineStrategy> strategies{FineStrategy::hier}; // one strip per strategy and level
    uint32_t cache_size = 16;                                 // FIFO size fresh and hier tune their bands for
    BoundaryRule boundary = BoundaryRule::edge_and_corner;    // OpenSubdiv's rule at boundary vertices
    bool verify = false;          // also check every strip with verify_strip (an internal error if it fails)
    bool strips = true;           // false: refine and time the levels only, no strips
    bool limit_positions = false; // each level's own limit positions (StripLevel::limit_positions)
    uint64_t max_faces = 50'000'000; // refuse, before refining, a last level with more faces
    bool allow_non_manifold = false; // refine cages whose windings disagree (RefineOptions)
};

// Plain statistics of one strategy's strip on one level (docs/formats.md, `subdiv --json`).
struct StripStats
{
    uint32_t triangles = 0, swaps = 0;
    uint32_t cycles_before_join = 0, flips = 0, flip_candidates = 0, widened = 0;
    uint32_t inherited = 0, inherited_kept = 0, u_turns = 0;
    bool has_pass_span = false; // false on the base level, which has no coarse level
    PassSpan pass_span;
    double acmr16 = 0, acmr32 = 0, acmr64 = 0;
    double gl_indices_per_triangle = 0, swaps_per_triangle = 0;
    uint32_t band_source = invalid_index, band_width = 0; // hier: its band plan on this level
    double strip_ms = 0;                                  // split + strip walk, wall clock
};

// One strategy on one level.
struct LevelStrip
{
    FineStrategy strategy = FineStrategy::hier;
    LevelSplit split; // the diagonal bits and how they came about
    Strip strip;
    StripStats stats;
};

struct StripLevel
{
    uint32_t level = 0;
    PolyMesh mesh;  // positions, face sizes, indices: the cage on level 0, OpenSubdiv's below
    QuadMesh quads; // the level's connectivity; empty when it has no strips
    std::vector<double> limit_positions; // 3V with HierarchyOptions::limit_positions, else empty
    // One per HierarchyOptions::strategies, in that order. Empty on a level that is not all
    // quads (level 0 of a cage with triangles or n-gons) and when options.strips is false.
    std::vector<LevelStrip> strips;
    double refine_ms = 0;       // OpenSubdiv: Create + RefineUniform + Interpolate (0 on level 0)
    double refine_total_ms = 0; // the same with hamstrip's numbering checks and copies
    double connectivity_ms = 0; // QuadMesh of the level
    double limit_ms = 0;        // limit positions (0 unless asked for)
};

enum class HierarchyError : uint8_t
{
    none,
    invalid_cage, // the cage is not accepted (the CLI's exit 3): named element, or OpenSubdiv's reason
    too_large,    // the last level would exceed max_faces (exit 7)
    bad_options,  // no strategy, or more than 15 levels (exit 1)
    internal,     // an invariant failed on a refined level: a bug (exit 6)
};

class StripHierarchy
{
  public:
    // Validates the cage and the options (no refinement yet); see error().
    StripHierarchy(PolyMesh cage, HierarchyOptions options);

    // Builds the next level: level 0 on the first call. Returns false once levels 0..levels
    // are done, or on failure (error() is then set and level() is unspecified).
    bool next();

    // The level the last next() built. mesh, quads and each strip's split.bits are what the
    // next level is built from: read them, copy them, but leave them; the strips' Strip and the
    // limit positions may be moved out.
    StripLevel& level() { return current_; }
    const StripLevel& level() const { return current_; }

    bool ok() const { return error_ == HierarchyError::none; }
    HierarchyError error() const { return error_; }
    // One line, without the file name: "non-manifold edge (12,40) shared by 3 faces (...)",
    // "level 3: ...", "level 12 would have 25165824 faces, over the limit of 1000".
    const std::string& message() const { return message_; }
    const HierarchyOptions& options() const { return options_; }

  private:
    bool fail(HierarchyError e, std::string message);
    bool refine_next();
    bool strip_level();

    HierarchyOptions options_;
    StripLevel current_;
    std::vector<std::vector<uint8_t>> coarse_bits_; // per strategy: the last strip level's bits
    std::vector<LevelOptions> plans_;               // per strategy: hier's band plan, the cache size
    uint32_t next_level_ = 0;
    bool started_ = false;
    HierarchyError error_ = HierarchyError::none;
    std::string message_;
};

// Every level at once, coarse to fine. Returns HierarchyError::none with `out` filled, or the
// error with `message` set and `out` holding the levels built before it.
HierarchyError build_strip_hierarchy(PolyMesh cage, const HierarchyOptions& options,
                                     std::vector<StripLevel>& out, std::string& message);

} // namespace hamstrip::subdiv
