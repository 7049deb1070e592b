// One-pass twin matching for all-quad index arrays (see quad_edge_match.h for why).
#include "mesh/quad_edge_match.h"

#include <algorithm>

namespace hamstrip::detail
{
namespace
{

// state[v]: bits 0-2 count v's open slots, bit 3 says some of v's halfedges overflowed, and
// bits 4-7 mark the slots whose edge already has both halfedges.
constexpr uint8_t overflowed = 8;
constexpr uint32_t matched_shift = 4;

// The endpoint of halfedge h other than v; both corners lie in h's own face.
uint32_t other_end(const uint32_t* corners, uint32_t h, uint32_t v)
{
    return corners[h] ^ corners[(h & ~3u) | ((h + 1) & 3u)] ^ v;
}

// Pairs the halfedges of every vertex that overflowed: its slots (both halfedges of a matched
// slot, so a third one is caught) and its overflow entries, sorted by other endpoint. Returns
// the number of edges found beyond those already matched in the slots, or -1 when an edge does
// not have exactly two halfedges.
int64_t match_overflow(const uint32_t* corners, uint32_t* twin, const uint32_t* slots, const uint8_t* state,
                       std::vector<uint64_t>& overflow)
{
    std::sort(overflow.begin(), overflow.end());
    std::vector<uint64_t> keys;
    int64_t added = 0;
    for (size_t i = 0; i < overflow.size();)
    {
        const uint32_t v = uint32_t(overflow[i] >> 32);
        keys.clear();
        const uint32_t* s = slots + size_t(quad_match_slots) * v;
        for (uint32_t k = 0; k < quad_match_slots; ++k)
        {
            const uint64_t o = uint64_t(other_end(corners, s[k], v)) << 32;
            keys.push_back(o | s[k]);
            if ((state[v] >> (matched_shift + k)) & 1u)
            {
                keys.push_back(o | twin[s[k]]);
                --added;
            }
        }
        for (; i < overflow.size() && uint32_t(overflow[i] >> 32) == v; ++i)
        {
            const uint32_t h = uint32_t(overflow[i]);
            keys.push_back((uint64_t(other_end(corners, h, v)) << 32) | h);
        }
        std::sort(keys.begin(), keys.end());
        for (size_t g = 0; g < keys.size(); g += 2)
        {
            if (g + 1 == keys.size() || (keys[g] >> 32) != (keys[g + 1] >> 32) ||
                (g + 2 < keys.size() && (keys[g + 2] >> 32) == (keys[g] >> 32)))
                return -1;
            const uint32_t h0 = uint32_t(keys[g]), h1 = uint32_t(keys[g + 1]);
            twin[h0] = h1;
            twin[h1] = h0;
            ++added;
        }
    }
    return added;
}

} // namespace

QuadMatchResult match_quad_edges(uint32_t num_vertices, std::span<const uint32_t> quads, uint32_t* twin,
                                 uint32_t* slots, uint8_t* state, UnionFind& parts)
{
    std::fill(state, state + num_vertices, uint8_t(0));
    const uint32_t* corners = quads.data();
    const uint32_t nf = uint32_t(quads.size() / 4);
    std::vector<uint64_t> overflow;
    uint64_t pairs = 0;
    uint32_t root = 0; // the union-find root of the current face's component
    bool ok = true;

    // Halfedge h runs from a to b. Its edge is looked for among the slots of its lower
    // endpoint; a slot holds the edge's first halfedge, which gives the other endpoint back.
    auto add = [&](uint32_t h, uint32_t a, uint32_t b) {
        const uint32_t v = std::min(a, b), o = a ^ b ^ v;
        uint32_t* s = slots + size_t(quad_match_slots) * v;
        const uint8_t st = state[v];
        const uint32_t n = st & 7u;
        for (uint32_t k = 0; k < n; ++k)
        {
            const uint32_t e = s[k];
            if (other_end(corners, e, v) != o) continue;
            if ((st >> (matched_shift + k)) & 1u)
            {
                ok = false; // a third halfedge on one edge
                return;
            }
            state[v] = uint8_t(st | (1u << (matched_shift + k)));
            twin[e] = h;
            twin[h] = e;
            ++pairs;
            // e lies in an earlier face (a quad without a repeated vertex has no two halfedges
            // on one edge), so this is the join check_connected makes at h, in the same order.
            if (const uint32_t r = parts.find(e >> 2); r != root) root = parts.link(root, r);
            return;
        }
        if (n < quad_match_slots)
        {
            s[n] = h;
            state[v] = uint8_t(st + 1);
            return;
        }
        overflow.push_back((uint64_t(v) << 32) | h);
        state[v] = uint8_t(st | overflowed);
    };

    const uint32_t* q = corners;
    for (uint32_t f = 0; f < nf && ok; ++f, q += 4)
    {
        const uint32_t a = q[0], b = q[1], c = q[2], d = q[3];
        if (quad_is_bad(a, b, c, d, num_vertices)) return {};
        root = f;
        add(4 * f, a, b);
        add(4 * f + 1, b, c);
        add(4 * f + 2, c, d);
        add(4 * f + 3, d, a);
    }
    if (!ok) return {};
    QuadMatchResult result;
    result.faces_joined = overflow.empty();
    if (!overflow.empty())
    {
        const int64_t added = match_overflow(corners, twin, slots, state, overflow);
        if (added < 0) return {};
        pairs += uint64_t(added);
    }
    // Every halfedge paired means no edge was left with one (a boundary).
    result.clean = 2 * pairs == quads.size();
    return result;
}

} // namespace hamstrip::detail
