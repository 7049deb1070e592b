// Strips on Catmull-Clark levels (paper, sec. 9, figure 16): fine diagonals inherited from the
// coarse level, cycles rejoined by flipping a restricted set of faces, and the pass-span metric.
//
// Why the paper's construction is valid but not local (docs/subdivision.md): a coarse
// triangle holds exactly one non-inherited child. With the parallel diagonal both fine strands
// pass straight through it; with the orthogonal one the fine strip turns back (a U-turn) at both
// of the coarse triangle's marching edges. Flipping only non-inherited children therefore ends
// with exactly one U-turn, and a strip with one U-turn runs once round the coarse strip on one
// strand and back on the other: every coarse triangle is passed twice, about T/2 apart.
#include "hamstrip/strategies.h"
#include "hamstrip/subdivision.h"
#include "levels/subdivision_detail.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace hamstrip
{

const char* fine_strategy_name(FineStrategy s)
{
    switch (s)
    {
    case FineStrategy::parallel: return "parallel";
    case FineStrategy::orthogonal: return "orthogonal";
    case FineStrategy::hier: return "hier";
    case FineStrategy::fresh: return "fresh";
    case FineStrategy::native: return "native";
    }
    return "unknown";
}

std::span<const FineStrategy> fine_strategies()
{
    static constexpr FineStrategy all[] = {FineStrategy::parallel, FineStrategy::orthogonal, FineStrategy::hier,
                                           FineStrategy::fresh, FineStrategy::native};
    return all;
}

bool parse_fine_strategy(const std::string& name, FineStrategy& out)
{
    for (FineStrategy s : fine_strategies())
        if (name == fine_strategy_name(s))
        {
            out = s;
            return true;
        }
    return false;
}

namespace
{

// Slot of child c relative to its parent's diagonal: 0 and 2 lie on the coarse diagonal
// (inherited), 1 and 3 do not.
inline uint32_t relative_slot(uint32_t c, std::span<const uint8_t> coarse_bits)
{
    return ((c & 3u) - coarse_bits[c >> 2]) & 3u;
}

void count_inheritance(LevelSplit& out, std::span<const uint8_t> coarse_bits)
{
    const uint32_t nf = uint32_t(out.bits.size());
    out.inherited = out.inherited_kept = out.u_turns = 0;
    for (uint32_t c = 0; c < nf; ++c)
    {
        const uint8_t d = coarse_bits[c >> 2];
        if (is_inherited_child(c, coarse_bits))
        {
            ++out.inherited;
            out.inherited_kept += out.bits[c] == d;
        }
        else
            out.u_turns += out.bits[c] != d;
    }
}

} // namespace

namespace detail
{

// JoinCycles over S, widened to every face if S does not suffice (never a broken strip).
void join_restricted(const QuadMesh& mesh, LevelSplit& out, std::span<const uint32_t> S)
{
    out.flip_candidates = uint32_t(S.size());
    if (S.empty())
    {
        // hamiltonian_split reads an empty S as S = F: only a mesh that is one cycle already
        // may skip the join.
        out.split.cycles_before_join = out.split.cycles_after_join = count_cycles(mesh, out.bits);
        out.split.flips = 0;
    }
    else
        out.split = hamiltonian_split(mesh, out.bits, S);
    if (out.split.cycles_after_join > 1)
    {
        const SplitStats more = hamiltonian_split(mesh, out.bits);
        out.widened = mesh.num_faces() - out.flip_candidates;
        out.split.flips += more.flips;
        out.split.cycles_after_join = more.cycles_after_join;
    }
}

} // namespace detail

LevelSplit split_base_level(const QuadMesh& mesh, std::vector<uint8_t> base)
{
    assert(base.size() == mesh.num_faces());
    LevelSplit out;
    out.bits = std::move(base);
    out.flip_candidates = mesh.num_faces();
    out.split = hamiltonian_split(mesh, out.bits);
    return out;
}

LevelSplit split_base_level(const QuadMesh& mesh, FineStrategy strategy, LevelOptions& options)
{
    if (strategy == FineStrategy::native) return split_base_level(mesh, std::vector<uint8_t>(mesh.num_faces(), 0));
    return detail::base_band_split(mesh, options);
}

LevelSplit split_fine_level(const QuadMesh& fine, std::span<const uint8_t> coarse_bits, FineStrategy strategy,
                            LevelOptions& options)
{
    const uint32_t nf = fine.num_faces();
    assert(nf == 4 * coarse_bits.size());
    LevelSplit out;
    switch (strategy)
    {
    case FineStrategy::parallel:
    case FineStrategy::orthogonal:
    {
        // Sec. 9: inherited children keep d; the others take d (parallel) or 1-d (orthogonal).
        // Only the non-inherited children may flip: each coarse triangle holds exactly one.
        const uint8_t other = strategy == FineStrategy::orthogonal ? 1 : 0;
        out.bits.resize(nf);
        std::vector<uint32_t> S;
        S.reserve(nf / 2);
        for (uint32_t c = 0; c < nf; ++c)
        {
            const uint8_t d = coarse_bits[c >> 2];
            const bool inherited = is_inherited_child(c, coarse_bits);
            out.bits[c] = inherited ? d : uint8_t(d ^ other);
            if (!inherited) S.push_back(c);
        }
        detail::join_restricted(fine, out, S);
        break;
    }
    case FineStrategy::native:
        out.bits.assign(nf, 0);
        out.flip_candidates = nf;
        out.split = hamiltonian_split(fine, out.bits);
        break;
    case FineStrategy::fresh:
    {
        StrategyResult r = cache_strategy(fine, options.cache_size);
        out.bits = std::move(r.bits);
        out.split = r.split;
        out.flip_candidates = r.flip_candidates;
        out.widened = r.fell_back ? nf - r.flip_candidates : 0;
        break;
    }
    case FineStrategy::hier:
        // steer_inherited has counted the inheritance already.
        return detail::hier_fine_split(fine, coarse_bits, options.plan, options.cache_size);
    }
    count_inheritance(out, coarse_bits);
    return out;
}

LevelSplit steer_inherited(const QuadMesh& fine, std::span<const uint8_t> coarse_bits, std::span<const uint8_t> target,
                           bool target_is_one_cycle)
{
    const uint32_t nf = fine.num_faces();
    assert(nf == 4 * coarse_bits.size() && target.size() == nf);
    LevelSplit out;
    out.bits.assign(target.begin(), target.end());
    std::vector<uint32_t> S;
    if (!target_is_one_cycle) S.reserve(nf / 2 + nf / 8);
    uint32_t candidates = 0;
    for (uint32_t c = 0; c < nf; ++c)
    {
        const uint8_t d = coarse_bits[c >> 2];
        const bool inherited = is_inherited_child(c, coarse_bits), changed = target[c] != d;
        if (!inherited || changed)
        {
            ++candidates;
            if (!target_is_one_cycle) S.push_back(c);
        }
        out.steered += inherited && changed;
        out.inherited += inherited;
        out.inherited_kept += inherited && !changed;
        out.u_turns += !inherited && changed;
    }
    if (target_is_one_cycle)
    {
        // Proved by the caller: JoinCycles over S would find one cycle and flip nothing.
        out.flip_candidates = candidates;
        out.split = {1, 0, 1};
    }
    else
        detail::join_restricted(fine, out, S); // flips only faces of S, then widens if it must
    if (out.split.flips != 0) count_inheritance(out, coarse_bits);
    return out;
}

bool refine_connectivity(const QuadMesh& coarse, std::vector<uint32_t>&& fine_corners, uint32_t fine_vertices,
                         QuadMesh& out)
{
    const uint32_t ncf = coarse.num_faces();
    if (fine_corners.size() != 16 * size_t(ncf)) return false;
    out.num_vertices = fine_vertices;
    out.corners = std::move(fine_corners);
    const uint32_t nh = 16 * ncf;
    out.twin.resize(nh);
    uint32_t* twin = out.twin.data();
    // Child k of coarse face f holds, at its slots k, k+1, k+2, k+3: p_k, the edge point of
    // p_k p_{k+1}, the face point, the edge point of p_{k-1} p_k (subdivision.h). Its halfedge
    // at slot k is the first half of coarse halfedge 4f+k; the halfedge at slot k of child
    // k+1 is its second half.
    auto half = [](uint32_t f, uint32_t k, uint32_t which) {
        const uint32_t child = 4 * f + ((k + which) & 3u);
        return 4 * child + k;
    };
    for (uint32_t f = 0; f < ncf; ++f)
        for (uint32_t k = 0; k < 4; ++k)
        {
            // Interior: child k's (E_k -> F) at slot k+1 and child k+1's (F -> E_k) at slot k+3.
            const uint32_t a = 4 * (4 * f + k) + ((k + 1) & 3u), b = 4 * (4 * f + ((k + 1) & 3u)) + ((k + 3) & 3u);
            twin[a] = b, twin[b] = a;
            // Outer: the halves of coarse halfedge h = 4f+k against those of its twin.
            const uint32_t h = 4 * f + k, t = coarse.twin[h], g = t >> 2, m = t & 3u;
            const bool same = coarse.twin_same_direction(h);
            twin[half(f, k, 0)] = half(g, m, same ? 0 : 1);
            twin[half(f, k, 1)] = half(g, m, same ? 1 : 0);
        }
    out.edge.resize(nh);
    out.edge_halfedge.clear();
    out.edge_halfedge.reserve(nh / 2);
    for (uint32_t h = 0; h < nh; ++h)
    {
        const uint32_t t = twin[h];
        if (t >= nh || twin[t] != h || t == h) return false;
        // The twin must lie on the same edge: its ends are h's ends, in either order.
        const uint32_t u = out.from(h), v = out.to(h), tu = out.from(t), tv = out.to(t);
        if (!((u == tv && v == tu) || (u == tu && v == tv)) || u == v) return false;
        if (h < t)
        {
            out.edge[h] = uint32_t(out.edge_halfedge.size());
            out.edge_halfedge.push_back(h);
        }
        else
            out.edge[h] = out.edge[t];
    }
    return true;
}

uint32_t coarse_triangle_of(uint32_t fine_triangle, std::span<const uint8_t> coarse_bits,
                            std::span<const uint8_t> fine_bits)
{
    (void)fine_bits; // the assignment depends on the fine bit only through the convention below
    const uint32_t c = fine_triangle >> 1, f = c >> 2;
    switch (relative_slot(c, coarse_bits))
    {
    case 1: return 2 * f;     // child d+1 lies in coarse triangle 0 (it holds corner p_{d+1})
    case 3: return 2 * f + 1; // child d+3 lies in coarse triangle 1
    default:
        // Children d and d+2 are cut by the coarse diagonal: with the inherited bit, fine triangle
        // t lies in coarse triangle t (both children; see the rotation rule in subdivision.h).
        return 2 * f + (fine_triangle & 1u);
    }
}

PassSpan pass_span(const Strip& fine_strip, std::span<const uint8_t> coarse_bits, std::span<const uint8_t> fine_bits)
{
    const uint32_t T = fine_strip.num_triangles();
    const uint32_t nct = uint32_t(coarse_bits.size() * 2);
    assert(T == 4 * nct);
    // Each coarse triangle holds exactly 4 fine triangles (1 + 1 + 2 children halves).
    std::vector<uint32_t> pos(size_t(4) * nct), fill(nct, 0);
    for (uint32_t i = 0; i < T; ++i)
    {
        const uint32_t ct = coarse_triangle_of(fine_strip.triangle_ids[i], coarse_bits, fine_bits);
        pos[4 * size_t(ct) + fill[ct]++] = i; // positions arrive in increasing order
    }
    std::vector<uint32_t> spans(nct);
    for (uint32_t ct = 0; ct < nct; ++ct)
    {
        const uint32_t* p = pos.data() + 4 * size_t(ct);
        // The shortest cyclic window holding all four: the cycle minus its largest gap.
        uint32_t gap = T - p[3] + p[0];
        for (int j = 0; j < 3; ++j)
            gap = std::max(gap, p[j + 1] - p[j]);
        spans[ct] = T - gap;
    }
    std::sort(spans.begin(), spans.end());
    auto pct = [&](double q) {
        const size_t i = size_t(std::ceil(q * double(spans.size()))) - 1;
        return double(spans[std::min(i, spans.size() - 1)]);
    };
    PassSpan s;
    s.median = pct(0.5);
    s.p75 = pct(0.75);
    s.p95 = pct(0.95);
    s.max = double(spans.back());
    return s;
}

} // namespace hamstrip
