// The diagonal graph of a quad mesh (paper, sec. 6): components of the chosen diagonals D,
// spanning forests with at most one diagonal per face (figure 10), the set S they leave out,
// and the 2-colourable construction of sec. 6.3 that needs no flip at all.
#include "split/diagonal_graph.h"
#include "hamstrip/strategies.h"
#include "split/union_find.h"

#include <algorithm>
#include <cassert>

namespace hamstrip
{
namespace
{

uint32_t diagonal_end(const QuadMesh& mesh, uint32_t d, uint32_t which)
{
    const uint32_t f = d >> 1, b = d & 1u;
    return mesh.corners[4 * f + ((b + 2 * which) & 3u)];
}

std::vector<uint8_t> used_vertices(const QuadMesh& mesh)
{
    std::vector<uint8_t> used(mesh.num_vertices, 0);
    for (uint32_t v : mesh.corners)
        used[v] = 1;
    return used;
}

// Kruskal with the one-diagonal-per-face rule (figure 10), over diagonals in `order`
// (diagonals of faces already holding one are skipped). Returns the number of joins.
uint32_t greedy_forest(const QuadMesh& mesh, std::span<const uint32_t> order, DiagonalForest& out,
                       detail::UnionFind& trees)
{
    const uint32_t* corners = mesh.corners.data();
    uint8_t* in_forest = out.in_forest.data();
    uint8_t* bits = out.bits.data();
    uint32_t joins = 0;
    for (uint32_t d : order)
    {
        const uint32_t f = d >> 1, b = d & 1u;
        if (in_forest[f]) continue;
        if (trees.join(corners[4 * f + b], corners[4 * f + b + 2]))
        {
            in_forest[f] = 1;
            bits[f] = uint8_t(b);
            ++joins;
        }
    }
    return joins;
}

} // namespace

uint32_t used_vertex_count(const QuadMesh& mesh)
{
    const std::vector<uint8_t> used = used_vertices(mesh);
    return uint32_t(std::count(used.begin(), used.end(), uint8_t(1)));
}

uint32_t diagonal_components(const QuadMesh& mesh, std::span<const uint8_t> bits)
{
    assert(bits.size() == mesh.num_faces());
    detail::UnionFind uf(mesh.num_vertices);
    for (uint32_t f = 0, nf = mesh.num_faces(); f < nf; ++f)
    {
        const uint32_t d = 2 * f + (bits[f] & 1u);
        uf.join(diagonal_end(mesh, d, 0), diagonal_end(mesh, d, 1));
    }
    // Unreferenced vertices are singleton sets that are not part of D.
    return uf.sets() - (mesh.num_vertices - used_vertex_count(mesh));
}

uint32_t min_flip_set_size(const QuadMesh& mesh)
{
    const uint32_t c = two_coloring(mesh).empty() ? 1u : 2u;
    // F >= V - C always: D of any Hamiltonian split is C trees plus F - V + C extra edges.
    return c + mesh.num_faces() - used_vertex_count(mesh);
}

void detail::sorted_by_key(std::span<const uint32_t> keys, ForestScratch& scratch, std::vector<uint32_t>& out)
{
    // Stable LSD radix sort, 16 bits a pass; one pass when every key fits in 16 bits.
    const size_t n = keys.size();
    uint32_t max_key = 0;
    for (uint32_t k : keys)
        max_key = std::max(max_key, k);
    detail::resize_huge(out, n);
    for (uint32_t i = 0; i < n; ++i)
        out[i] = i;
    detail::resize_huge(scratch.tmp, n);
    for (uint32_t shift = 0; shift < 32 && (shift == 0 || (max_key >> shift) != 0); shift += 16)
    {
        const uint32_t buckets = std::min(max_key >> shift, 0xffffu) + 2;
        scratch.count.assign(buckets, 0u);
        uint32_t* count = scratch.count.data();
        for (uint32_t i : out)
            ++count[((keys[i] >> shift) & 0xffffu) + 1];
        for (uint32_t k = 1; k < buckets; ++k)
            count[k] += count[k - 1];
        uint32_t* to = scratch.tmp.data();
        for (uint32_t i : out)
            to[count[(keys[i] >> shift) & 0xffffu]++] = i;
        out.swap(scratch.tmp);
    }
}

DiagonalForest detail::keyed_forest(const QuadMesh& mesh, std::span<const uint32_t> keys, uint32_t want,
                                    uint32_t unused, ForestScratch& scratch)
{
    const uint32_t nf = mesh.num_faces(), nd = 2 * nf;
    assert(keys.empty() || keys.size() == nd);
    DiagonalForest out;
    detail::assign_huge(out.bits, nf, uint8_t(0));
    detail::assign_huge(out.in_forest, nf, uint8_t(0));

    std::vector<uint32_t>& order = scratch.order;
    if (keys.empty())
    {
        detail::resize_huge(order, nd);
        for (uint32_t d = 0; d < nd; ++d)
            order[d] = d;
    }
    else
        sorted_by_key(keys, scratch, order);

    detail::UnionFind sets(mesh.num_vertices);
    uint32_t trees = mesh.num_vertices - unused - greedy_forest(mesh, order, out, sets);

    if (trees > want)
    {
        // Greedy is not guaranteed to reach C trees: taking one diagonal of a face forbids the
        // other, which a later join may have needed (this is matroid intersection, not plain
        // Kruskal). Repair from a split known to be Hamiltonian: its D has exactly C components
        // with one diagonal per face (sec. 6.1), so a spanning forest of D, offered in the same
        // key order, has C trees. Only the faces JoinCycles flipped differ from the greedy bits.
        std::vector<uint8_t> bits = out.bits;
        for (uint32_t f = 0; f < nf; ++f)
            if (!out.in_forest[f])
                bits[f] = keys.empty() ? 1 : uint8_t(keys[2 * f + 1] >= keys[2 * f] ? 1 : 0);
        hamiltonian_split(mesh, bits);
        std::vector<uint32_t> in_d;
        in_d.reserve(nf);
        for (uint32_t d : order)
            if ((d & 1u) == bits[d >> 1]) in_d.push_back(d);
        std::fill(out.in_forest.begin(), out.in_forest.end(), uint8_t(0));
        detail::UnionFind fresh(mesh.num_vertices);
        trees = mesh.num_vertices - unused - greedy_forest(mesh, in_d, out, fresh);
    }
    out.trees = trees;

    for (uint32_t f = 0; f < nf; ++f)
        if (!out.in_forest[f])
        {
            out.left_out.push_back(f);
            out.bits[f] = keys.empty() ? 1 : uint8_t(keys[2 * f + 1] >= keys[2 * f] ? 1 : 0);
        }
    return out;
}

bool detail::red_tree_split(const QuadMesh& mesh, std::span<const uint8_t> red_bit,
                            std::span<const uint32_t> red_key, uint32_t red_vertices, ForestScratch& scratch,
                            std::vector<uint8_t>& bits)
{
    const uint32_t nf = mesh.num_faces();
    assert(red_bit.size() == nf && red_key.size() == nf);
    const uint32_t* corners = mesh.corners.data();
    // Kruskal reads the diagonals' ends in key order. Gathering them from the corner array in
    // that order is one cache miss per face on a large mesh (a key class is spread over the
    // whole surface), so the counting sort carries the ends along with the face: the loop
    // below then streams. Large keys take the radix sort and gather.
    uint32_t max_key = 0;
    for (uint32_t k : red_key)
        max_key = std::max(max_key, k);
    std::vector<uint32_t>& order = scratch.order;
    std::vector<uint32_t>& ends = scratch.tmp;
    detail::resize_huge(order, nf);
    detail::resize_huge(ends, 2 * size_t(nf));
    if (max_key < 0xffffu)
    {
        scratch.count.assign(size_t(max_key) + 2, 0u);
        uint32_t* count = scratch.count.data();
        for (uint32_t f = 0; f < nf; ++f)
            ++count[red_key[f] + 1];
        for (uint32_t k = 1; k <= max_key + 1; ++k)
            count[k] += count[k - 1];
        for (uint32_t f = 0; f < nf; ++f)
        {
            const uint32_t i = count[red_key[f]]++, b = red_bit[f];
            order[i] = f;
            ends[2 * size_t(i)] = corners[4 * f + b];
            ends[2 * size_t(i) + 1] = corners[4 * f + b + 2];
        }
    }
    else
    {
        std::vector<uint32_t> sorted;
        sorted_by_key(red_key, scratch, sorted);
        ends.resize(2 * size_t(nf)); // sorted_by_key used tmp as its buffer
        for (uint32_t i = 0; i < nf; ++i)
        {
            const uint32_t f = sorted[i], b = red_bit[f];
            order[i] = f;
            ends[2 * size_t(i)] = corners[4 * f + b];
            ends[2 * size_t(i) + 1] = corners[4 * f + b + 2];
        }
    }
    detail::UnionFind red(mesh.num_vertices);
    detail::resize_huge(bits, nf);
    uint8_t* out = bits.data();
    // Every face starts on its black diagonal; faces whose red diagonal joins two red trees
    // take it instead. Each face has exactly one red diagonal, so no face is offered twice.
    for (uint32_t f = 0; f < nf; ++f)
        out[f] = uint8_t(red_bit[f] ^ 1u);
    uint32_t joins = 0;
    for (uint32_t i = 0; i < nf; ++i)
        if (red.join(ends[2 * size_t(i)], ends[2 * size_t(i) + 1]))
        {
            const uint32_t f = order[i];
            out[f] = red_bit[f];
            ++joins;
        }
    return joins + 1 == red_vertices;
}

DiagonalForest spanning_forest(const QuadMesh& mesh, std::span<const uint32_t> keys)
{
    detail::ForestScratch scratch;
    return detail::keyed_forest(mesh, keys, two_coloring(mesh).empty() ? 1u : 2u,
                                mesh.num_vertices - used_vertex_count(mesh), scratch);
}

std::vector<uint8_t> two_colorable_split(const QuadMesh& mesh, std::span<const uint32_t> keys)
{
    const std::vector<uint8_t> colour = two_coloring(mesh);
    if (colour.empty()) return {};
    const uint32_t nf = mesh.num_faces();
    // Sec. 6.3: every face has one red (colour 0) and one black diagonal. Offering all red
    // diagonals before any black one builds a red spanning tree first; any red spanning tree
    // leaves, in the other faces, black diagonals that connect all black vertices, so the
    // black tree always completes and the forest has exactly two trees. Faces of S then take
    // their black diagonal: cutting along the red tree leaves one boundary cycle that every
    // triangle touches, so the split is one cycle with no flip.
    std::vector<uint8_t> red_bit(nf);
    std::vector<uint32_t> red_key(nf);
    for (uint32_t f = 0; f < nf; ++f)
    {
        const uint32_t b = colour[mesh.corners[4 * f]]; // corner 0 black: the red diagonal is b = 1
        red_bit[f] = uint8_t(b);
        red_key[f] = keys.empty() ? 2 * f + b : keys[2 * f + b];
    }
    const std::vector<uint8_t> used = used_vertices(mesh);
    uint32_t red_vertices = 0;
    for (uint32_t v = 0; v < mesh.num_vertices; ++v)
        red_vertices += used[v] & (colour[v] ^ 1u);
    detail::ForestScratch scratch;
    std::vector<uint8_t> bits;
    if (detail::red_tree_split(mesh, red_bit, red_key, red_vertices, scratch, bits)) return bits;

    // Not reached on a closed connected mesh; the general forest (both phases, with its repair)
    // stays correct regardless.
    std::vector<uint32_t> phased(2 * size_t(nf));
    for (uint32_t d = 0; d < 2 * nf; ++d)
    {
        const uint32_t black = colour[diagonal_end(mesh, d, 0)];
        const uint32_t base = keys.empty() ? d : keys[d];
        phased[d] = (black << 31) | (base & 0x7fffffffu);
    }
    DiagonalForest forest =
        detail::keyed_forest(mesh, phased, 2, mesh.num_vertices - used_vertex_count(mesh), scratch);
    // keyed_forest gives a left-out face its larger-keyed diagonal, which is the black one.
    return std::move(forest.bits);
}

} // namespace hamstrip
