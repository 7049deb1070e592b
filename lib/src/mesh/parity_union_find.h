// Union-find with parity: sets of elements, each with a bit relative to its set's root, for
// systems of constraints "bit(a) xor bit(b) = p". Internal to the core: it solves the vertex
// 2-colouring (paper, sec. 6.2, figure 9: colour(u) != colour(v) across every edge) and the
// face orientation (flip(f) xor flip(g) = whether the twin runs the same way) by reading the
// mesh in memory order, where a breadth-first search would follow its frontier across the
// whole surface and miss the cache at almost every step on a large mesh.
#pragma once

#include "support/huge_pages.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace hamstrip::detail
{

class ParityUnionFind
{
public:
    explicit ParityUnionFind(uint32_t n)
    {
        resize_huge(parent_, n);
        assign_huge(size_, n, 1u);
        assign_huge(bit_, n, uint8_t(0));
        for (uint32_t i = 0; i < n; ++i)
            parent_[i] = i;
    }

    // Root of x's set, and x's bit relative to the root (path halving keeps both exact: a
    // node that skips its parent takes the parent's bit into its own).
    std::pair<uint32_t, uint8_t> find(uint32_t x)
    {
        uint8_t p = 0;
        while (parent_[x] != x)
        {
            const uint32_t q = parent_[x];
            if (parent_[q] != q)
            {
                bit_[x] ^= bit_[q];
                parent_[x] = parent_[q];
            }
            p ^= bit_[x];
            x = parent_[x];
        }
        return {x, p};
    }

    // Adds bit(a) xor bit(b) = parity. Returns false if it contradicts the constraints so far.
    bool relate(uint32_t a, uint32_t b, uint8_t parity)
    {
        auto [ra, pa] = find(a);
        auto [rb, pb] = find(b);
        if (ra == rb) return (pa ^ pb) == parity;
        if (size_[ra] < size_[rb]) std::swap(ra, rb);
        // rb goes under ra with the bit that makes bit(a) xor bit(b) = parity.
        parent_[rb] = ra;
        bit_[rb] = uint8_t(pa ^ pb ^ parity);
        size_[ra] += size_[rb];
        return true;
    }

private:
    std::vector<uint32_t> parent_, size_;
    std::vector<uint8_t> bit_;
};

} // namespace hamstrip::detail
