// Disjoint-set forest (Tarjan's union-find) with path halving and union by size.
// Internal to the core: the split (paper, fig. 7) partitions mesh edges into triangle cycles.
#pragma once

#include "huge_pages.h"

#include <cstdint>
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

} // namespace hamstrip::detail
