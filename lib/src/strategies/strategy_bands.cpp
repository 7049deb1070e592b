// Banded comb trees: the diagonal choice behind the `cache`, `short` and `default` strategies.
//
// The strip is the contour of the diagonal trees (paper, sec. 6.1 and 6.3: cutting along the
// red tree leaves one boundary cycle, and the strip runs along it). A comb whose teeth are about
// K/2 long makes that contour sweep a band back and forth, one column of triangles up and the
// next one down, so that each vertex is reused before a FIFO cache of K entries forgets it.
//
// The comb is drawn on a breadth-first level field phi from one far vertex. On a 2-colourable
// mesh the colour of a vertex is the parity of its level, and each face has one diagonal whose
// ends differ by two levels (radial) or none (tangential). With W odd:
//   * spines: tangential diagonals on levels that are multiples of W (their parity alternates,
//     so red and black spines alternate, W levels apart);
//   * teeth: radial diagonals, except those crossing a spine level of the other colour;
//   * then, if still needed to connect, tangential diagonals off the spine levels, and last
//     the radial diagonals crossing a spine (the few bridges between bands).
// The keyed spanning forest (figure 10) takes them in that order. On a 2-colourable mesh the
// red tree is built first and the split has zero flips (sec. 6.3); otherwise the forest is one
// tree and JoinCycles runs over the faces it leaves out, S, in level order.
#include "strategies/strategy_bands.h"
#include "support/huge_pages.h"
#include "support/prefetch.h"

#include <algorithm>

namespace hamstrip
{
namespace
{

// Offer order. Spines go first: with teeth first, the cycles that teeth close where they meet
// are cut at arbitrary places and the spines come out broken (measured: 0.709 / 0.633 / 0.594
// against 0.626 / 0.596 / 0.579 at W = 13 over 15 meshes).
enum Class : uint32_t
{
    spine = 0,    // tangential, on a spine level
    tooth = 1,    // radial, inside a band
    side = 2,     // tangential, off the spine levels
    bridge = 3,   // radial, crossing a spine of the other colour
    irregular = 4 // ends one level apart: only where the levels are not a 2-colouring
};
constexpr uint32_t classes = 5;

// Vertex adjacency (CSR) from the edge list: every neighbour once per edge, half the entries of
// a corner star and one indirection less per neighbour. The breadth-first searches are memory
// bound on large meshes, so this is what makes them fast (measured on the 1000 x 1000 torus:
// 25 ms against 90 ms per search over the corner star).
struct Adjacency
{
    std::vector<uint32_t> start, nbr;

    explicit Adjacency(const QuadMesh& mesh)
    {
        const uint32_t nv = mesh.num_vertices, ne = mesh.num_edges();
        const uint32_t* corners = mesh.corners.data();
        const uint32_t* eh = mesh.edge_halfedge.data();
        detail::assign_huge(start, size_t(nv) + 2, 0u);
        detail::resize_huge(nbr, 2 * size_t(ne));
        uint32_t* count = start.data() + 2;
        for (uint32_t e = 0; e < ne; ++e)
        {
            const uint32_t h = eh[e];
            ++count[corners[h]];
            ++count[mesh.to(h)];
        }
        for (uint32_t v = 0; v < nv; ++v)
            start[v + 2] += start[v + 1];
        uint32_t* fill = start.data() + 1; // fill[v] runs from start[v] to start[v + 1]
        uint32_t* out = nbr.data();
        for (uint32_t e = 0; e < ne; ++e)
        {
            const uint32_t h = eh[e], u = corners[h], w = mesh.to(h);
            out[fill[u]++] = w;
            out[fill[w]++] = u;
        }
        start.pop_back();
    }
};

// A breadth-first search from `source`, in `queue` (V entries) level after level; the visited
// mark is a bitmap, and `level`, where given, receives each reached vertex's level. Returns the
// position in the queue where the last level starts; `reached` receives its end.
//
// Why a bitmap: on a large mesh the search runs far from memory order and every vertex misses
// the cache. The prefetches below cover the dependent chain start[v] -> nbr[start[v]], and what
// was left was the level array's line for each neighbour. A bitmap is 1/32 of that array (2 MB
// at 16 M vertices), so it mostly stays in the caches, and levels are only written, never read.
// Measured, thread CPU time of band_field, best of interleaved runs in one process: 1000 x 1000
// torus 25.4 -> 21.9 ms, 4000 x 4000 torus 1060 -> 928 ms, gargoyle at level 5 (4.2 M vertices)
// 207 -> 177 ms, bob at level 5 245 -> 213 ms.
size_t bfs(const Adjacency& adj, uint32_t source, std::vector<uint64_t>& seen, uint32_t* level,
           std::vector<uint32_t>& queue, size_t& reached)
{
    const uint32_t* start = adj.start.data();
    const uint32_t* nbr = adj.nbr.data();
    seen.assign((adj.start.size() - 1 + 63) / 64, 0);
    uint64_t* mark = seen.data();
    uint32_t* q = queue.data();
    size_t tail = 0, level_end = 1, last_level = 0;
    uint32_t l = 0;
    mark[source >> 6] |= uint64_t(1) << (source & 63u);
    if (level) level[source] = 0;
    q[tail++] = source;
    for (size_t qi = 0; qi < tail; ++qi)
    {
        // Loading each link of the chain a fixed distance ahead overlaps the misses (measured,
        // thread CPU time per search: 1000 x 1000 torus 75 -> 33 ms, 4000 x 4000 torus 3.3 ->
        // 1.2 s, before the bitmap).
        if (qi + 32 < tail) detail::prefetch(start + q[qi + 32]);
        if (qi + 16 < tail) detail::prefetch(nbr + start[q[qi + 16]]);
        if (qi == level_end) last_level = level_end, level_end = tail, ++l; // level l starts
        const uint32_t v = q[qi];
        for (uint32_t i = start[v], e = start[v + 1]; i < e; ++i)
        {
            const uint32_t w = nbr[i];
            const uint64_t bit = uint64_t(1) << (w & 63u);
            if (mark[w >> 6] & bit) continue;
            mark[w >> 6] |= bit;
            if (level) level[w] = l + 1;
            q[tail++] = w;
        }
    }
    reached = tail;
    return last_level;
}

} // namespace

namespace detail
{

// Levels from a far vertex: a double sweep, so that level sets are long. (A long shortest path
// as the source, giving tube-shaped levels, measured worse: 0.673 against 0.660 at k = 16.)
BandField band_field(const QuadMesh& mesh, uint32_t source)
{
    const uint32_t nv = mesh.num_vertices;
    const Adjacency adj(mesh);
    BandField field;
    assign_huge(field.phi, nv, invalid_index);
    std::vector<uint32_t> queue;
    resize_huge(queue, nv);
    std::vector<uint64_t> seen;
    size_t reached = 0;
    // A source outside the mesh, or one no face references, would leave phi undefined.
    uint32_t far = source < nv && adj.start[source] != adj.start[source + 1] ? source : invalid_index;
    if (far == invalid_index)
    {
        // The first sweep starts at corner 0 and needs no levels; the second starts at the
        // lowest-numbered vertex of its last level.
        const size_t last = bfs(adj, mesh.corners[0], seen, nullptr, queue, reached);
        far =
            *std::min_element(queue.begin() + std::ptrdiff_t(last), queue.begin() + std::ptrdiff_t(reached));
    }
    bfs(adj, far, seen, field.phi.data(), queue, reached);
    // A level field is a 2-colouring by parity exactly when no edge joins two equal levels, and
    // every edge is a side of a face: one pass in face order, where phi's reads are local.
    const uint32_t* phi = field.phi.data();
    const uint32_t* c = mesh.corners.data();
    bool equal = false;
    for (size_t h = 0, n = mesh.corners.size(); h < n; h += 4)
    {
        const uint32_t p0 = phi[c[h]], p1 = phi[c[h + 1]], p2 = phi[c[h + 2]], p3 = phi[c[h + 3]];
        equal |= p0 != invalid_index && ((p0 == p1) | (p1 == p2) | (p2 == p3) | (p3 == p0));
    }
    field.two_colourable = !equal;
    uint32_t first_used = invalid_index;
    for (uint32_t v = 0; v < nv; ++v)
        if (field.phi[v] != invalid_index)
        {
            if (first_used == invalid_index) first_used = v, field.red_parity = field.phi[v] & 1u;
            ++field.used_vertices;
            field.red_vertices += ((field.phi[v] ^ field.red_parity) & 1u) ^ 1u;
        }
    return field;
}

DiagonalChoice band_choice(const QuadMesh& mesh, const BandField& field, uint32_t width, BandScratch& scratch)
{
    const uint32_t nf = mesh.num_faces();
    const uint32_t w = std::max(3u, width | 1u);
    const uint32_t* phi = field.phi.data();
    const uint32_t* corners = mesh.corners.data();

    // The offer order, as a small key: (phase, class, distance from the own spine), so that one
    // counting pass sorts it. Within a class, diagonals nearer their own colour's spine come
    // first, so teeth grow outward from the spine one level at a time and a vertex that two
    // teeth could reach joins the one nearer the spine (measured: 0.709 -> 0.626 at k = 16 for
    // W = 13).
    auto level_key = [w](uint32_t lo, uint32_t spread)
    {
        uint32_t cls = irregular, phase = 2;
        if (spread == 0)
            cls = lo % w == 0 ? spine : side, phase = lo & 1u;
        else if (spread == 2)
            cls = (lo + 1) % w == 0 ? bridge : tooth, phase = lo & 1u;
        const uint32_t m = lo % (2 * w), own = (lo & 1u) ? (m + w) % (2 * w) : m;
        const uint32_t from_spine = std::min(own, 2 * w - own); // <= w
        return (phase * classes + cls) * (w + 1) + from_spine;
    };
    // The key depends only on the lower level and the spread (0, 1 or 2: BFS levels of a face's
    // corners differ by at most 2), so it is tabulated per level: no division per diagonal.
    uint32_t levels = 0;
    for (uint32_t p : field.phi)
        if (p != invalid_index) levels = std::max(levels, p + 1);
    std::vector<uint32_t>& table = scratch.level_keys;
    table.resize(3 * size_t(levels));
    for (uint32_t lo = 0; lo < levels; ++lo)
        for (uint32_t spread = 0; spread < 3; ++spread)
            table[3 * lo + spread] = level_key(lo, spread);
    auto key = [&](uint32_t pu, uint32_t pv)
    {
        const uint32_t lo = std::min(pu, pv);
        return table[3 * lo + (std::max(pu, pv) - lo)];
    };

    DiagonalChoice out;
    out.candidates_are_all_faces = false;
    if (field.two_colourable)
    {
        // Sec. 6.3: only the red diagonals need ordering (all red ones share one phase), and
        // the split needs no flip, so S is not searched at all.
        resize_huge(scratch.red_bit, nf);
        resize_huge(scratch.keys, nf);
        for (uint32_t f = 0; f < nf; ++f)
        {
            const uint32_t* c = corners + 4 * f;
            const uint32_t b = ((phi[c[0]] ^ field.red_parity) & 1u); // corner 0 black: red is b = 1
            scratch.red_bit[f] = uint8_t(b);
            scratch.keys[f] = key(phi[c[b]], phi[c[b + 2]]);
        }
        if (red_tree_split(mesh, scratch.red_bit, scratch.keys, field.red_vertices, scratch.forest, out.bits))
            return out;
        // Not reached on a closed connected mesh; the general path below stays correct.
    }

    resize_huge(scratch.keys, 2 * size_t(nf));
    for (uint32_t d = 0; d < 2 * nf; ++d)
    {
        const uint32_t f = d >> 1, b = d & 1u;
        scratch.keys[d] = key(phi[corners[4 * f + b]], phi[corners[4 * f + b + 2]]);
    }
    DiagonalForest forest = keyed_forest(mesh, scratch.keys, field.two_colourable ? 2u : 1u,
                                         mesh.num_vertices - field.used_vertices, scratch.forest);
    out.bits = std::move(forest.bits);
    // JoinCycles in level order joins neighbouring cycles first, so each join is local.
    out.flip_candidates = std::move(forest.left_out);
    auto face_level = [&](uint32_t f) { return phi[corners[4 * f]]; };
    std::stable_sort(out.flip_candidates.begin(), out.flip_candidates.end(),
                     [&](uint32_t a, uint32_t b) { return face_level(a) < face_level(b); });
    return out;
}

uint64_t strip_fifo_misses(const QuadMesh& mesh, std::span<const uint8_t> bits, uint32_t cache_size,
                           std::vector<uint32_t>& stamp, uint32_t max_triangles)
{
    const uint32_t nf = mesh.num_faces(), nt = 2 * nf;
    const bool whole = max_triangles >= nt;
    if (6 * uint64_t(nf) >= invalid_index)
    {
        // Miss counts could overflow 32-bit stamps: score through the strip itself.
        Strip strip;
        if (!extract_strip(mesh, bits, strip)) return ~uint64_t(0);
        return fifo_cache_misses(strip.triangles, mesh.num_vertices, cache_size);
    }
    stamp.assign(mesh.num_vertices, 0); // 0 = never loaded; else the (1-based) miss that loaded it
    uint32_t* at = stamp.data();
    const uint32_t* corners = mesh.corners.data();
    const uint32_t* twin = mesh.twin.data();
    const uint8_t* bit = bits.data();
    uint32_t misses = 0;
    auto load = [&](uint32_t v)
    {
        if (at[v] == 0 || misses - at[v] >= cache_size) at[v] = ++misses;
    };
    // The walk of extract_strip (strip.cpp): start at face 0's slot-0 edge, enter each triangle
    // across one original edge and leave across the other; its vertices in quad winding.
    const uint32_t h_start = bit[0] & 1u;
    uint32_t h = h_start;
    const uint32_t walk = whole ? nt : max_triangles;
    for (uint32_t t = 0; t < walk; ++t)
    {
        const uint32_t f = h >> 2, bf = bit[f] & 1u, l = (h - bf) & 3u;
        const uint32_t base = bf + 2 * (l >> 1);
        const uint32_t* c = corners + 4 * f;
        detail::prefetch_face_ahead(twin, corners, h); // as extract_strip does
        load(c[base & 3u]);
        load(c[(base + 1) & 3u]);
        load(c[(base + 2) & 3u]);
        h = twin[4 * f + (((l ^ 1u) + bf) & 3u)];
        if (h == h_start && t + 1 < nt) return ~uint64_t(0); // closed early: several cycles
    }
    return !whole || h == h_start ? misses : ~uint64_t(0);
}

uint64_t BestLayout::offer(const QuadMesh& mesh, DiagonalChoice choice, const char* name, uint32_t cache_size,
                           std::vector<uint32_t>& stamp, uint32_t max_triangles)
{
    const bool unsplit = !choice.candidates_are_all_faces && choice.flip_candidates.empty();
    StrategyResult r;
    if (!unsplit) r = finish_split(mesh, std::move(choice), name);
    const uint64_t misses =
        strip_fifo_misses(mesh, unsplit ? choice.bits : r.bits, cache_size, stamp, max_triangles);
    if (!have_ || misses < misses_)
    {
        have_ = true, split_ = !unsplit, misses_ = misses, name_ = name;
        if (unsplit)
            choice_ = std::move(choice);
        else
            result_ = std::move(r);
    }
    return misses;
}

StrategyResult BestLayout::finish(const QuadMesh& mesh)
{
    return split_ ? std::move(result_) : finish_split(mesh, std::move(choice_), name_);
}

} // namespace detail

DiagonalChoice band_diagonals(const QuadMesh& mesh, const BandOptions& options)
{
    detail::BandScratch scratch;
    return detail::band_choice(mesh, detail::band_field(mesh, options.source), options.width, scratch);
}

} // namespace hamstrip
