// StripHierarchy: refine one level, build its connectivity, split and strip it per strategy
// (strip_hierarchy.h).
#include <hamstrip/strip_hierarchy.h>

#include <algorithm>
#include <chrono>
#include <utility>

namespace hamstrip::subdiv
{
namespace
{

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

bool all_quads(const PolyMesh& m)
{
    return std::all_of(m.face_sizes.begin(), m.face_sizes.end(), [](uint32_t n) { return n == 4; });
}

std::string level_prefix(uint32_t level)
{
    return "level " + std::to_string(level) + ": ";
}

StripStats strip_stats(const LevelStrip& s, const LevelOptions& plan)
{
    StripStats t;
    const Strip& strip = s.strip;
    t.triangles = strip.num_triangles();
    t.swaps = strip.num_swaps();
    t.cycles_before_join = s.split.split.cycles_before_join;
    t.flips = s.split.split.flips;
    t.flip_candidates = s.split.flip_candidates;
    t.widened = s.split.widened;
    t.inherited = s.split.inherited;
    t.inherited_kept = s.split.inherited_kept;
    t.u_turns = s.split.u_turns;
    t.acmr16 = fifo_acmr(strip.triangles, strip.num_vertices, 16);
    t.acmr32 = fifo_acmr(strip.triangles, strip.num_vertices, 32);
    t.acmr64 = fifo_acmr(strip.triangles, strip.num_vertices, 64);
    t.gl_indices_per_triangle = double(strip.gl.size()) / double(t.triangles);
    t.swaps_per_triangle = double(t.swaps) / double(t.triangles);
    if (s.strategy == FineStrategy::hier)
    {
        t.band_source = plan.plan.source;
        t.band_width = plan.plan.width;
    }
    return t;
}

} // namespace

StripHierarchy::StripHierarchy(PolyMesh cage, HierarchyOptions options) : options_(std::move(options))
{
    current_.mesh = std::move(cage);
    if (options_.strips && options_.strategies.empty())
    {
        fail(HierarchyError::bad_options, "no fine strategy given");
        return;
    }
    if (options_.levels > 15)
    {
        // OpenSubdiv keeps the level in a 4-bit field: 16 silently becomes 0.
        fail(HierarchyError::bad_options,
             "at most 15 levels (asked for " + std::to_string(options_.levels) + ")");
        return;
    }
    const PolyMesh& m = current_.mesh;
    if (const Diagnostic d = validate_polygon_mesh(m.num_vertices(), m.face_sizes, m.indices); !d.ok())
    {
        fail(HierarchyError::invalid_cage, d.message());
        return;
    }
    const uint64_t last_faces = refined_face_count(m.face_sizes, options_.levels);
    if (last_faces > options_.max_faces)
    {
        fail(HierarchyError::too_large, "level " + std::to_string(options_.levels) + " would have " +
                                            std::to_string(last_faces) + " faces, over the limit of " +
                                            std::to_string(options_.max_faces));
        return;
    }
    coarse_bits_.resize(options_.strategies.size());
    plans_.resize(options_.strategies.size());
    for (LevelOptions& p : plans_)
        p.cache_size = options_.cache_size;
}

bool StripHierarchy::fail(HierarchyError e, std::string message)
{
    error_ = e;
    message_ = std::move(message);
    return false;
}

bool StripHierarchy::next()
{
    if (!ok() || next_level_ > options_.levels) return false;
    current_.level = next_level_;
    current_.refine_ms = current_.refine_total_ms = current_.connectivity_ms = current_.limit_ms = 0;
    if (started_ && !refine_next()) return false;
    started_ = true;
    if (!strip_level()) return false;
    if (options_.limit_positions)
    {
        // The level's own limit positions, from the level taken as a cage: Catmull-Clark is
        // stationary, so they agree with a finer level's for the same vertex index.
        const Clock::time_point t = Clock::now();
        RefineOptions ro;
        ro.levels = 0;
        ro.limit_positions = true;
        ro.boundary = options_.boundary;
        ro.allow_non_manifold = options_.allow_non_manifold;
        Hierarchy h;
        if (std::string p = refine_uniform(current_.mesh, ro, h); !p.empty())
            return fail(current_.level == 0 ? HierarchyError::invalid_cage : HierarchyError::internal,
                        level_prefix(current_.level) + "limit positions: " + p);
        current_.limit_positions = std::move(h.levels[0].limit_positions);
        current_.limit_ms = ms_since(t);
    }
    ++next_level_;
    return true;
}

bool StripHierarchy::refine_next()
{
    const Clock::time_point t = Clock::now();
    RefineOptions ro;
    ro.levels = 1; // one level from the previous one (the file comment of strip_hierarchy.h)
    ro.max_faces = options_.max_faces;
    ro.boundary = options_.boundary;
    ro.allow_non_manifold = options_.allow_non_manifold;
    Hierarchy h;
    if (std::string e = refine_uniform(current_.mesh, ro, h); !e.empty())
        // On level 1 OpenSubdiv judged the cage itself; later a refusal is a broken invariant.
        return fail(current_.level == 1 ? HierarchyError::invalid_cage : HierarchyError::internal,
                    level_prefix(current_.level) + e);
    current_.refine_ms = h.refine_ms + h.interpolate_ms;
    Level& l = h.levels[1];
    current_.mesh = PolyMesh{std::move(l.positions), std::vector<uint32_t>(l.indices.size() / 4, 4),
                             std::move(l.indices)};
    current_.limit_positions.clear();
    current_.refine_total_ms = ms_since(t);
    return true;
}

bool StripHierarchy::strip_level()
{
    const uint32_t L = current_.level;
    const PolyMesh& cage = current_.mesh;
    if (!options_.strips || !all_quads(cage))
    {
        current_.quads = QuadMesh{};
        current_.strips.clear();
        return true;
    }
    // From the coarse level's connectivity in one pass where there is one (subdivision.h),
    // else (the base level, or should its check ever fail) by sorting the edges.
    Clock::time_point t = Clock::now();
    QuadMesh quads;
    if (current_.quads.num_faces() == 0 ||
        !refine_connectivity(current_.quads, std::vector<uint32_t>(cage.indices), cage.num_vertices(), quads))
        if (const Diagnostic d = build_quad_mesh(cage.num_vertices(), cage.face_sizes, cage.indices, quads);
            !d.ok())
            return fail(L == 0 ? HierarchyError::invalid_cage : HierarchyError::internal,
                        level_prefix(L) + d.message());
    current_.quads = std::move(quads);
    current_.connectivity_ms = ms_since(t);

    current_.strips.resize(options_.strategies.size());
    for (size_t i = 0; i < options_.strategies.size(); ++i)
    {
        LevelStrip& s = current_.strips[i];
        s.strategy = options_.strategies[i];
        const char* name = fine_strategy_name(s.strategy);
        t = Clock::now();
        const bool base = coarse_bits_[i].empty();
        s.split = base ? split_base_level(current_.quads, s.strategy, plans_[i])
                       : split_fine_level(current_.quads, coarse_bits_[i], s.strategy, plans_[i]);
        if (s.split.split.cycles_after_join != 1)
            return fail(HierarchyError::internal, level_prefix(L) + name + " left " +
                                                      std::to_string(s.split.split.cycles_after_join) +
                                                      " cycles");
        s.strip = Strip{};
        if (!extract_strip(current_.quads, s.split.bits, s.strip))
            return fail(HierarchyError::internal, level_prefix(L) + name + " bits are not a single cycle");
        const double strip_ms = ms_since(t);
        if (options_.verify)
            if (std::string p = verify_strip(current_.quads, s.strip.generalized, s.strip.swaps, s.strip.gl,
                                             s.strip.closed);
                !p.empty())
                return fail(HierarchyError::internal, level_prefix(L) + p);
        s.stats = strip_stats(s, plans_[i]);
        s.stats.strip_ms = strip_ms;
        if (!base)
        {
            s.stats.has_pass_span = true;
            s.stats.pass_span = pass_span(s.strip, coarse_bits_[i], s.split.bits);
        }
    }
    for (size_t i = 0; i < options_.strategies.size(); ++i)
        coarse_bits_[i] = current_.strips[i].split.bits;
    return true;
}

HierarchyError build_strip_hierarchy(PolyMesh cage, const HierarchyOptions& options,
                                     std::vector<StripLevel>& out, std::string& message)
{
    out.clear();
    StripHierarchy h(std::move(cage), options);
    while (h.next())
        out.push_back(h.level()); // a copy: the hierarchy builds the next level from its own
    message = h.message();
    return h.error();
}

} // namespace hamstrip::subdiv
