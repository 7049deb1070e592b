// Disjoint-set forests. Internal to the core.
//   * UnionFind: Tarjan's, with path halving and union by size: near-constant amortised cost
//     (inverse Ackermann) on any sequence of operations. The mesh checks, the spanning forests
//     and the subdivision use it.
//   * IndexUnionFind: Rem's algorithm with splicing, for the split (paper, fig. 7), which
//     partitions mesh edges into triangle cycles and then joins the cycles.
#pragma once

#include "support/huge_pages.h"

#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace hamstrip::detail
{

class UnionFind
{
public:
    explicit UnionFind(uint32_t n) { assign_huge(parent_, n, int32_t(-1)); }

    // Root of x's set. Path halving keeps the amortised cost near-constant.
    uint32_t find(uint32_t x)
    {
        while (parent_[x] >= 0)
        {
            const int32_t p = parent_[x];
            if (parent_[uint32_t(p)] >= 0) parent_[x] = parent_[uint32_t(p)];
            x = uint32_t(p);
        }
        return x;
    }

    // Joins the sets of a and b; returns false if they were already one set.
    bool join(uint32_t a, uint32_t b)
    {
        a = find(a);
        b = find(b);
        if (a == b) return false;
        link(a, b);
        return true;
    }

    // Joins two distinct roots and returns the root of the union.
    uint32_t link(uint32_t a, uint32_t b)
    {
        // Roots store minus the set size: attach the smaller tree under the larger.
        if (parent_[a] > parent_[b]) std::swap(a, b);
        parent_[a] += parent_[b];
        parent_[b] = int32_t(a);
        --sets_delta_;
        return a;
    }

    // Number of sets: n plus the (negative) number of successful joins.
    uint32_t sets() const { return uint32_t(int64_t(parent_.size()) + sets_delta_); }

private:
    std::vector<int32_t> parent_; // parent index, or -(size) at a root
    int64_t sets_delta_ = 0;
};

// Rem's union-find with splicing (Dijkstra, "A Discipline of Programming", 1976; compared
// with the alternatives by Patwary, Blair and Manne, 2010). A parent always has a lower index
// than its child, so the root is the lowest index of its set, and a join walks up from both
// elements at once, always from the one with the higher parent: if the two are in one set the
// walks meet below the root and stop there, and on the way each node passed is spliced under
// the other side's higher parent, which shortens both paths.
//
// Why the split uses it: JoinCycles asks "same cycle?" once per face and the answer is mostly
// yes, which this answers without reaching the roots; and the edges are numbered in face
// order, so linking by index keeps the roots at the start of the array, where the sweep in
// face order has been. Measured against UnionFind, thread CPU time per triangle of the paper's
// split (random diagonals + PartitionEdges + JoinCycles) on n x n tori: 7.9 -> 3.6 ns
// (n = 100), 13.6 -> 11.8 ns (n = 1000), 15.3 -> 14.1 ns (n = 4000); the sets, and so the
// flips, are the same. The price is the bound: linking by index gives O(log n) amortised per
// operation in the worst case (Tarjan and van Leeuwen, 1984) instead of the inverse Ackermann
// of union by size, and the gain needs the mesh's faces in a coherent order (as files and
// subdivision give them): with the faces of the 1000 x 1000 torus shuffled, PartitionEdges +
// JoinCycles take 26.3 ns/tri against 25.1 with UnionFind (both in one process). The one-pass
// edge matcher's face components, tried with it too, gained 5 % of connectivity on the torus
// in order and nothing measurable on shuffled faces, so they keep UnionFind and its bound.
// On meshes in coherent order the split's time per triangle is flat from 1M to 16M faces
// (docs/scale.md).
class IndexUnionFind
{
public:
    explicit IndexUnionFind(uint32_t n) : sets_(n)
    {
        resize_huge(parent_, n);
        std::iota(parent_.begin(), parent_.end(), 0u);
    }

    // Joins the sets of a and b; returns false if they were already one set.
    bool join(uint32_t a, uint32_t b)
    {
        uint32_t* p = parent_.data();
        while (p[a] != p[b])
        {
            if (p[a] < p[b]) std::swap(a, b);
            // Now p[a] > p[b] >= the root of b's set. A root a is the lowest index of its set,
            // so the sets differ: link it. Otherwise splice a under p[b] and go on up from a's
            // old parent; either way a's set ends up joined to b's.
            const uint32_t up = p[a];
            p[a] = p[b];
            if (up == a)
            {
                --sets_;
                return true;
            }
            a = up;
        }
        return false;
    }

    uint32_t sets() const { return sets_; }

private:
    std::vector<uint32_t> parent_; // parent index; a root is its own parent
    uint32_t sets_;
};

} // namespace hamstrip::detail
