// Polygon connectivity with boundary and several pieces (build_polygon_mesh) and the strip
// lower bound from the bridges of the face-adjacency graph (strip_lower_bound).
//
// The checks follow build_quad_mesh's (connectivity.cpp) in kind and order, less the two that a
// mesh with boundary passes: boundary_edge and disconnected (the paper's sec. 2.2 restriction).
#include "hamstrip/open_strips.h"
#include "mesh/face_checks.h"
#include "split/union_find.h"
#include "support/huge_pages.h"

#include <algorithm>
#include <numeric>

namespace hamstrip
{
namespace
{

Diagnostic make(Status s)
{
    Diagnostic d;
    d.status = s;
    return d;
}

// Face sizes, index range and repeated vertices, in face order (build_quad_mesh's own checks,
// face_checks.h); fills `first`, the offset of each face's corners.
Diagnostic check_faces(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                       std::span<const uint32_t> indices, std::vector<uint32_t>& first)
{
    if (face_sizes.empty()) return make(Status::empty);
    if (indices.size() >= size_t(invalid_index) / 2 || face_sizes.size() >= size_t(invalid_index) / 4)
    {
        Diagnostic d = make(Status::too_large);
        d.value = uint32_t(std::min<size_t>(indices.size(), invalid_index));
        return d;
    }
    if (Diagnostic d = detail::check_face_list(num_vertices, face_sizes, indices, false); !d.ok()) return d;
    detail::assign_huge(first, face_sizes.size() + 1, 0u);
    for (size_t f = 0; f < face_sizes.size(); ++f)
        first[f + 1] = first[f] + face_sizes[f];
    return {};
}

// Pairs halfedges into edges: a counting sort on the lower endpoint, then each bucket sorted by
// the other endpoint (a bucket holds about half a vertex's valence: insertion sort, std::sort at
// poles). Fills twin (invalid_index on a boundary); reports the non-manifold edge with the
// lowest halfedge. Scratch: V + 1 bucket ends and an H bucket, on huge pages when large.
Diagnostic match_edges(PolygonMesh& m)
{
    const uint32_t nh = m.num_halfedges(), nv = m.num_vertices;
    std::vector<uint32_t> end, bucket;
    detail::assign_huge(end, size_t(nv) + 1, 0u);
    detail::resize_huge(bucket, nh);
    for (uint32_t h = 0; h < nh; ++h)
        ++end[std::min(m.from(h), m.to(h)) + 1];
    for (uint32_t v = 0; v < nv; ++v)
        end[v + 1] += end[v];
    // end[v] is now the first slot of v; filling moves it to the first slot of v + 1.
    for (uint32_t h = 0; h < nh; ++h)
        bucket[end[std::min(m.from(h), m.to(h))]++] = h;
    detail::assign_huge(m.twin, nh, invalid_index);
    uint32_t worst_h = invalid_index;
    std::vector<uint64_t> pole;
    uint64_t local[64];
    for (uint32_t v = 0, b = 0; v < nv; b = end[v++])
    {
        const uint32_t n = end[v] - b;
        if (n < 2) continue;
        uint64_t* keys = local;
        if (n > 64)
        {
            pole.resize(n);
            keys = pole.data();
        }
        for (uint32_t i = 0; i < n; ++i)
        {
            const uint32_t h = bucket[b + i];
            keys[i] = (uint64_t(m.from(h) ^ m.to(h) ^ v) << 32) | h;
        }
        if (n > 32)
            std::sort(keys, keys + n);
        else
            for (uint32_t i = 1; i < n; ++i)
            {
                const uint64_t x = keys[i];
                uint32_t j = i;
                for (; j > 0 && keys[j - 1] > x; --j)
                    keys[j] = keys[j - 1];
                keys[j] = x;
            }
        for (uint32_t g = 0; g < n;)
        {
            uint32_t ge = g + 1;
            while (ge < n && (keys[ge] >> 32) == (keys[g] >> 32))
                ++ge;
            if (ge - g == 2)
            {
                const uint32_t h0 = uint32_t(keys[g]), h1 = uint32_t(keys[g + 1]);
                m.twin[h0] = h1;
                m.twin[h1] = h0;
            }
            else if (ge - g > 2)
                worst_h = std::min(worst_h, uint32_t(keys[g]));
            g = ge;
        }
    }
    if (worst_h == invalid_index) return {};
    Diagnostic d = make(Status::non_manifold_edge);
    d.edge_v0 = std::min(m.from(worst_h), m.to(worst_h));
    d.edge_v1 = std::max(m.from(worst_h), m.to(worst_h));
    for (uint32_t i = d.edge_v0 ? end[d.edge_v0 - 1] : 0; i < end[d.edge_v0]; ++i)
        if (std::max(m.from(bucket[i]), m.to(bucket[i])) == d.edge_v1)
        {
            ++d.value;
            d.faces.push_back(m.face_of[bucket[i]]);
        }
    std::sort(d.faces.begin(), d.faces.end());
    if (d.faces.size() > 8) d.faces.resize(8);
    d.face = d.faces.front();
    return d;
}

uint32_t prev_of(const PolygonMesh& m, uint32_t h)
{
    const uint32_t f = m.face_of[h];
    return h == m.first[f] ? m.first[f + 1] - 1 : h - 1;
}

// Walks the fan of corners around v = from(c0), crossing the interior edges at v, both ways
// from c0 until a boundary (or all the way round); returns how many corners it met. Corner c
// is the corner at from(c); its halfedges at v are c and prev(c). Either twin direction.
template <class Visit> uint32_t walk_fan(const PolygonMesh& m, uint32_t c0, Visit&& visit)
{
    const uint32_t v = m.from(c0);
    uint32_t n = 1;
    visit(c0);
    for (int way = 0; way < 2; ++way)
    {
        uint32_t out = way == 0 ? c0 : prev_of(m, c0);
        for (;;)
        {
            const uint32_t t = m.twin[out];
            if (t == invalid_index) break;
            const bool starts_at_v = m.from(t) == v;
            const uint32_t c = starts_at_v ? t : m.next(t);
            if (c == c0) return n; // closed fan: all the way round
            visit(c);
            ++n;
            out = starts_at_v ? prev_of(m, t) : c;
            if (n > m.num_halfedges()) return n; // guards only against a broken twin table
        }
    }
    return n;
}

// Bow-tie check: the corners at each vertex, linked across interior edges, must form a single
// fan (open at a boundary vertex). One fan walk per vertex covers every corner exactly when no
// vertex has a second fan, so the clean case needs one bit per vertex.
Diagnostic check_fans(const PolygonMesh& m)
{
    const uint32_t nh = m.num_halfedges();
    std::vector<uint64_t> walked((size_t(m.num_vertices) + 63) / 64, 0);
    uint64_t covered = 0;
    for (uint32_t c0 = 0; c0 < nh; ++c0)
    {
        const uint32_t v = m.from(c0);
        uint64_t& word = walked[v >> 6];
        const uint64_t bit = uint64_t(1) << (v & 63);
        if (word & bit) continue;
        word |= bit;
        covered += walk_fan(m, c0, [](uint32_t) {});
    }
    if (covered == nh) return {};
    // Error path only: count the fans of every vertex, report the lowest with two or more.
    std::vector<uint8_t> seen(nh, 0);
    std::vector<uint32_t> fans(m.num_vertices, 0);
    for (uint32_t c0 = 0; c0 < nh; ++c0)
    {
        if (seen[c0]) continue;
        ++fans[m.from(c0)];
        walk_fan(m, c0, [&seen](uint32_t c) { seen[c] = 1; });
    }
    for (uint32_t v = 0; v < m.num_vertices; ++v)
        if (fans[v] > 1)
        {
            Diagnostic d = make(Status::non_manifold_vertex);
            d.vertex = v;
            d.value = std::min(fans[v], 255u);
            return d;
        }
    return {};
}

} // namespace

Diagnostic build_polygon_mesh(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                              std::span<const uint32_t> indices, PolygonMesh& out)
{
    out = PolygonMesh{};
    PolygonMesh m;
    m.num_vertices = num_vertices;
    Diagnostic d = check_faces(num_vertices, face_sizes, indices, m.first);
    if (!d.ok()) return d;
    const uint32_t nf = uint32_t(face_sizes.size());
    detail::reserve_huge(m.corners, indices.size());
    m.corners.assign(indices.begin(), indices.end());
    detail::resize_huge(m.face_of, indices.size());
    m.all_quads = true;
    for (uint32_t f = 0; f < nf; ++f)
    {
        std::fill(m.face_of.begin() + m.first[f], m.face_of.begin() + m.first[f + 1], f);
        m.all_quads = m.all_quads && m.face_size(f) == 4;
    }
    d = match_edges(m);
    if (!d.ok()) return d;
    d = check_fans(m);
    if (!d.ok()) return d;
    // Pieces and the facts the strips report.
    detail::UnionFind parts(nf);
    m.consistently_oriented = true;
    for (uint32_t h = 0; h < m.num_halfedges(); ++h)
    {
        const uint32_t t = m.twin[h];
        if (t == invalid_index)
        {
            ++m.boundary_edges;
            continue;
        }
        if (m.from(t) == m.from(h)) m.consistently_oriented = false;
        if (t > h) parts.join(m.face_of[h], m.face_of[t]);
    }
    // Pieces numbered by their lowest face: a root's number is set when its first face comes up,
    // and faces are visited in order, so piece[root] is already final when a later face reads it.
    detail::assign_huge(m.piece, nf, invalid_index);
    for (uint32_t f = 0; f < nf; ++f)
    {
        const uint32_t r = parts.find(f);
        if (m.piece[r] == invalid_index) m.piece[r] = m.num_pieces++;
        m.piece[f] = m.piece[r];
    }
    out = std::move(m);
    return {};
}

namespace
{

// strip_lower_bound's search; face_of(h) is h >> 2 on an all-quad mesh (no table to load).
template <class FaceOf> uint32_t lower_bound_with(const PolygonMesh& m, FaceOf face_of)
{
    // Iterative Tarjan/Hopcroft: disc and low per face; the tree edge into w is a bridge when
    // low[w] > disc[parent]. Parallel edges (two faces sharing two edges) are no bridges: only
    // the exact halfedge a face was entered by is skipped, not the parent face. The stack holds
    // each open face's next halfedge, so the search needs no cursor per face.
    const uint32_t nf = m.num_faces();
    std::vector<uint32_t> disc, low, entry;
    detail::assign_huge(disc, nf, invalid_index);
    detail::resize_huge(low, nf);
    detail::resize_huge(entry, nf);
    std::vector<uint8_t> bridge; // per face: its entry edge is a bridge
    detail::assign_huge(bridge, nf, uint8_t(0));
    std::vector<std::pair<uint32_t, uint32_t>> stack; // (face, next halfedge); as deep as F
    detail::reserve_huge(stack, nf);
    uint32_t timer = 0;
    for (uint32_t root = 0; root < nf; ++root)
    {
        if (disc[root] != invalid_index) continue;
        disc[root] = low[root] = timer++;
        entry[root] = invalid_index;
        stack.push_back({root, m.first[root]});
        while (!stack.empty())
        {
            auto& [v, cursor] = stack.back();
            if (cursor < m.first[v + 1])
            {
                const uint32_t h = cursor++;
                const uint32_t t = m.twin[h];
                if (t == invalid_index || h == entry[v]) continue;
                const uint32_t w = face_of(t);
                if (disc[w] == invalid_index)
                {
                    disc[w] = low[w] = timer++;
                    entry[w] = t;
                    stack.push_back({w, m.first[w]});
                }
                else
                    low[v] = std::min(low[v], disc[w]);
                continue;
            }
            const uint32_t done = v;
            stack.pop_back();
            if (stack.empty()) break;
            const uint32_t p = stack.back().first;
            low[p] = std::min(low[p], low[done]);
            bridge[done] = uint8_t(low[done] > disc[p]);
        }
    }
    // The 2-edge-connected blocks are the depth-first tree cut at its bridges: in discovery
    // order each face joins its parent's block unless its entry is a bridge (or it is a root).
    // A leaf block meets exactly one bridge. `low` becomes the discovery order, `disc` the
    // block of each face, then the bridges at each block's top face.
    std::vector<uint32_t>& order = low;
    for (uint32_t f = 0; f < nf; ++f)
        order[disc[f]] = f;
    std::vector<uint32_t>& block = disc;
    for (uint32_t i = 0; i < nf; ++i)
    {
        const uint32_t f = order[i];
        block[f] = entry[f] == invalid_index || bridge[f] ? f : block[face_of(m.twin[entry[f]])];
    }
    std::vector<uint32_t>& bridges_at = order;
    std::fill(bridges_at.begin(), bridges_at.end(), 0u);
    for (uint32_t f = 0; f < nf; ++f)
        if (bridge[f])
        {
            ++bridges_at[f]; // f tops its own block
            ++bridges_at[block[face_of(m.twin[entry[f]])]];
        }
    std::vector<uint32_t> leaves(m.num_pieces, 0);
    for (uint32_t f = 0; f < nf; ++f)
        if (block[f] == f && bridges_at[f] == 1) ++leaves[m.piece[f]];
    uint32_t bound = 0;
    for (uint32_t p = 0; p < m.num_pieces; ++p)
        bound += std::max(1u, (leaves[p] + 1) / 2);
    return bound;
}

} // namespace

uint32_t strip_lower_bound(const PolygonMesh& m)
{
    if (m.all_quads) return lower_bound_with(m, [](uint32_t h) { return h >> 2; });
    return lower_bound_with(m, [&m](uint32_t h) { return m.face_of[h]; });
}

} // namespace hamstrip
