// `hier`: a fine-level strip that is valid, keeps most inherited diagonals and stays local
// (paper sec. 9 and figure 16; the layout is the banded comb trees of strategy_bands.cpp,
// paper sec. 6.3 and 7.1, drawn on a level field that nests across levels).
//
// Why the paper's rule cannot be local (docs/subdivision.md): with every inherited diagonal
// kept, each coarse triangle is crossed by exactly two fine strands, and flips restricted to
// the non-inherited children leave one U-turn, so the two strands are the two halves of one
// loop round the whole coarse strip. A local fine strip must flip some inherited children.
// hier chooses which ones with a layout that nests:
//
//   * The comb is drawn on the BFS level field phi of one source vertex, the same vertex on
//     every level. Refinement doubles distances between coarse vertices (nested_field), so a
//     coarse radial diagonal (ends two levels apart: a tooth) splits into two radial fine
//     diagonals, and the coarse spines at levels kW become fine spines at levels 2kW: for an
//     odd W those are spine levels of the same W again. Every fine level is 2-colourable, its
//     red class (colour 0) being the coarse vertices and face points, and every inherited
//     diagonal is red: the red tree of the fine comb can be the coarse comb, refined.
//   * What the fine comb needs in addition is a black spine between every two coarse ones, at
//     the odd levels (2k+1)W, where it crosses coarse teeth: one inherited child per tooth.
//   * So hier needs no preference for the inherited diagonals: it keeps them by drawing the
//     fine comb on the nested field with the coarse width. (A band layout run afresh on each
//     level draws the same comb whenever it picks the same width, since its double sweep from
//     corner 0 ends at the same coarse vertex on every level. hier does not rely on that: the
//     source is fixed once, the field is derived rather than searched, and the width is kept
//     unless another one is clearly better.)
//
// The flip set S is {non-inherited children} + {inherited children whose comb diagonal
// differs}. The comb on a 2-colourable level is a single cycle with no flip (sec. 6.3): cutting
// along a red tree that spans the red class leaves one boundary cycle that every triangle
// touches. nested_comb checks that its tree spans (joins + 1 = red vertices), so JoinCycles
// over S would find nothing to join and is skipped; if the check ever failed, hier would start
// from the inherited diagonals and join over S, then over every face: no broken strip.
//
// The band width starts as the base level's (the best of band_widths_for_cache). Each fine level
// simulates the `cache` candidates for the FIFO, three wider ones and the coarse width, and of
// those within hier_width_tolerance of the fewest misses takes the one that keeps the most
// inherited diagonals. Once the coarse level has more than hier_frozen_width_faces faces its
// width is kept without a simulation.
#include "hamstrip/strategies.h"
#include "hamstrip/subdivision.h"
#include "levels/subdivision_detail.h"
#include "split/union_find.h"

#include <algorithm>
#include <cassert>

namespace hamstrip
{
namespace
{

// Relative extra FIFO misses a width may cost against the best candidate and still be taken
// because it keeps more inherited diagonals.
constexpr double hier_width_tolerance = 0.015;

// A level whose coarse level has more faces than this keeps the coarse width without
// simulating the others: by then the best width has stopped changing from level to level
// (docs/subdivision.md), and each simulated candidate costs a whole comb, strip and FIFO run.
constexpr uint32_t hier_frozen_width_faces = 1u << 16;

// The offer order of strategy_bands.cpp (class, then distance from the diagonal's own spine)
// for a diagonal whose ends lie on levels pu and pv. Only red diagonals are read (sec. 6.3),
// and on a 2-colourable field their ends share a parity, so the colour phase that
// strategy_bands.cpp puts first is the same for all of them and is left out.
//
// Measured and dropped: offering inherited diagonals first within each (class, distance) tie
// kept 1-6% more of them, but broke spine rings elsewhere: on keenan_oloid4096_quad the pass
// span p75 at level 1 went from 49 to 1977 triangles, and p95 at level 5 from 1611 to 873807.
uint32_t comb_key(uint32_t pu, uint32_t pv, uint32_t w)
{
    enum : uint32_t { spine, tooth, side, bridge, irregular };
    const uint32_t lo = std::min(pu, pv), spread = std::max(pu, pv) - lo;
    uint32_t cls = irregular;
    if (spread == 0)
        cls = lo % w == 0 ? spine : side;
    else if (spread == 2)
        cls = (lo + 1) % w == 0 ? bridge : tooth;
    // Teeth grow outward from their spine one level at a time.
    const uint32_t m = lo % (2 * w), own = (lo & 1u) ? (m + w) % (2 * w) : m;
    const uint32_t from_spine = std::min(own, 2 * w - own);
    return cls * (w + 1) + from_spine;
}

// The comb of width w on the fine level (sec. 6.3, as two_colorable_split builds it): the red
// class is the even levels of phi (coarse vertices and face points), each face's red diagonal
// is offered in key order to a Kruskal over the red vertices, every other face takes its black
// diagonal. A spanning red tree makes that a single cycle with no flip. The keys are below
// 5 (w + 1), so one counting pass orders them, and the colouring comes from phi instead of a
// search. Returns empty if the red diagonals do not span (a field that is not a 2-colouring).
std::vector<uint8_t> nested_comb(const QuadMesh& fine, std::span<const uint32_t> phi, uint32_t w)
{
    const uint32_t nf = fine.num_faces(), nkeys = 5 * (w + 1);
    const uint32_t* corners = fine.corners.data();
    std::vector<uint8_t> bits(nf);
    std::vector<uint32_t> key(nf), start(size_t(nkeys) + 1, 0);
    for (uint32_t f = 0; f < nf; ++f)
    {
        const uint32_t* q = corners + 4 * f;
        const uint32_t b = phi[q[0]] & 1u; // corner 0 on an odd level: the red diagonal is (1,3)
        bits[f] = uint8_t(b ^ 1u);         // black until the red tree takes it
        key[f] = comb_key(phi[q[b]], phi[q[b + 2]], w);
        ++start[key[f] + 1];
    }
    for (uint32_t k = 0; k < nkeys; ++k)
        start[k + 1] += start[k];
    std::vector<uint32_t> order(nf);
    for (uint32_t f = 0; f < nf; ++f)
        order[start[key[f]]++] = f;
    uint32_t red = 0;
    for (uint32_t v = 0; v < fine.num_vertices; ++v)
        red += phi[v] != invalid_index && (phi[v] & 1u) == 0;
    detail::UnionFind trees(fine.num_vertices);
    uint32_t joins = 0;
    for (uint32_t f : order)
    {
        const uint32_t* q = corners + 4 * f;
        const uint32_t b = bits[f] ^ 1u;
        if (trees.join(q[b], q[b + 2])) bits[f] = uint8_t(b), ++joins;
    }
    if (joins + 1 != red) bits.clear();
    return bits;
}

} // namespace

std::vector<uint32_t> nested_field(const QuadMesh& fine, std::span<const uint32_t> coarse_field)
{
    const uint32_t nf = fine.num_faces();
    std::vector<uint32_t> phi(fine.num_vertices, invalid_index);
    const uint32_t* corners = fine.corners.data();
    for (uint32_t f = 0; 4 * f < nf; ++f)
    {
        // Child 4f+k holds coarse corner p_k at its slot k, edge points of p_k p_{k+1} and
        // p_{k-1} p_k at slots k+1 and k+3, and the face point at slot k+2.
        uint32_t p[4], lo = invalid_index;
        for (uint32_t k = 0; k < 4; ++k)
            p[k] = coarse_field[corners[4 * (4 * f + k) + k]], lo = std::min(lo, p[k]);
        for (uint32_t k = 0; k < 4; ++k)
        {
            const uint32_t* q = corners + 4 * (4 * f + k);
            phi[q[k]] = 2 * p[k];
            phi[q[(k + 1) & 3u]] = 2 * std::min(p[k], p[(k + 1) & 3u]) + 1;
            phi[q[(k + 2) & 3u]] = 2 * lo + 2;
        }
    }
    return phi;
}

namespace detail
{

LevelSplit base_band_split(const QuadMesh& mesh, LevelOptions& options)
{
    // The `cache` strategy's first step (strategy_cache.cpp), made here so that its width is
    // known: band_diagonals at each width of band_widths_for_cache, split, simulated, the fewest
    // misses kept. (cache_strategy goes on with a width search and pairs of flips that no
    // nesting survives.) parallel, orthogonal, hier and fresh share this base level; hier nests its field
    // and its width on it.
    LevelSplit out;
    uint64_t best_misses = ~uint64_t(0);
    uint32_t best_width = 0;
    Strip strip;
    for (uint32_t w : band_widths_for_cache(options.cache_size))
    {
        StrategyResult r = finish_split(mesh, band_diagonals(mesh, {w}), "cache");
        if (!extract_strip(mesh, r.bits, strip)) continue; // finish_split always ends with one cycle
        const uint64_t misses = fifo_cache_misses(strip.triangles, mesh.num_vertices, options.cache_size);
        if (misses >= best_misses) continue;
        best_misses = misses, best_width = std::max(3u, w | 1u);
        out.bits = std::move(r.bits);
        out.split = r.split;
        out.flip_candidates = r.flip_candidates;
        out.widened = r.fell_back ? mesh.num_faces() - r.flip_candidates : 0;
    }

    // The band layout's source: the first farthest vertex from corner 0 (strategy_bands.cpp).
    BandPlan& plan = options.plan;
    const std::vector<uint32_t> from0 = vertex_levels(mesh, mesh.corners[0]);
    uint32_t far = mesh.corners[0];
    for (uint32_t v = 0; v < mesh.num_vertices; ++v)
        if (from0[v] != invalid_index && from0[v] > from0[far]) far = v;
    plan.source = far;
    plan.field = vertex_levels(mesh, far);
    plan.width = best_width;
    return out;
}

LevelSplit hier_fine_split(const QuadMesh& fine, std::span<const uint8_t> coarse_bits, BandPlan& plan,
                           uint32_t cache_size)
{
    assert(plan.source < fine.num_vertices && !plan.field.empty() && plan.field.size() <= fine.num_vertices);
    std::vector<uint32_t> phi = nested_field(fine, plan.field);

    // Candidate widths: band_widths_for_cache for the FIFO, the coarse level's, and a
    // few wider ones (fewer spines, so fewer inherited children turned). Each is simulated; of
    // those within hier_width_tolerance of the fewest misses the one keeping the most inherited
    // diagonals wins, the coarse width on a tie (same odd W: the spines nest).
    std::vector<uint8_t> best_bits;
    struct Candidate
    {
        uint32_t width;
        uint64_t misses;
        uint32_t kept;
        std::vector<uint8_t> bits;
    };
    std::vector<Candidate> candidates;
    std::vector<uint32_t> widths = band_widths_for_cache(cache_size);
    const uint32_t widest = widths.back();
    for (uint32_t w : {widest + 2, widest + 6, 2 * widest - 1})
        widths.push_back(w);
    if (plan.width != 0 && fine.num_faces() > 4 * hier_frozen_width_faces)
        widths.assign(1, plan.width); // the coarse level was large: its width, simulated no more
    else if (plan.width != 0 && std::find(widths.begin(), widths.end(), plan.width) == widths.end())
        widths.push_back(plan.width);
    uint64_t best_misses = ~uint64_t(0);
    Strip strip;
    for (uint32_t w : widths)
    {
        w = std::max(3u, w | 1u);
        std::vector<uint8_t> bits = nested_comb(fine, phi, w);
        if (bits.empty()) continue; // not 2-colourable: not a Catmull-Clark level
        uint64_t misses = 0;        // a single candidate needs no simulation
        if (widths.size() > 1)
        {
            if (!extract_strip(fine, bits, strip)) continue;
            misses = fifo_cache_misses(strip.triangles, fine.num_vertices, cache_size);
        }
        best_misses = std::min(best_misses, misses);
        uint32_t kept = 0;
        if (widths.size() > 1)
            for (uint32_t c = 0; c < fine.num_faces(); ++c)
                kept += is_inherited_child(c, coarse_bits) && bits[c] == coarse_bits[c >> 2];
        candidates.push_back({w, misses, kept, std::move(bits)});
    }
    const Candidate* pick = nullptr;
    for (const Candidate& c : candidates)
    {
        if (double(c.misses) > double(best_misses) * (1.0 + hier_width_tolerance)) continue;
        if (!pick || c.kept > pick->kept || (c.kept == pick->kept && c.width == plan.width)) pick = &c;
    }
    uint32_t width = 0;
    if (pick) width = pick->width, best_bits = pick->bits;
    const bool comb = !best_bits.empty(); // a spanning red tree: one cycle (nested_comb)
    if (best_bits.empty())
    {
        // Only a level that is not 2-colourable gets here (never a Catmull-Clark level): the
        // inherited diagonals alone, joined over every face.
        best_bits.resize(fine.num_faces());
        for (uint32_t c = 0; c < fine.num_faces(); ++c)
            best_bits[c] = coarse_bits[c >> 2];
        width = 0;
    }
    LevelSplit out = steer_inherited(fine, coarse_bits, best_bits, comb);
    plan.width = width;
    plan.field = std::move(phi);
    return out;
}

} // namespace detail
} // namespace hamstrip
