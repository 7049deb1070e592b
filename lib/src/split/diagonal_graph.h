// Internal entry points of the diagonal graph (diagonal_graph.cpp) for the strategies that
// already know the mesh's colouring and their key order: no second colouring, no second sort.
#pragma once

#include "hamstrip/strategies.h"

#include <cstdint>
#include <span>
#include <vector>

namespace hamstrip::detail
{

// Reusable buffers of the forest builders, so that a strategy trying several layouts of one
// mesh allocates (and page-faults) once.
struct ForestScratch
{
    std::vector<uint32_t> order, tmp, count;
};

// Diagonal (or face) indices 0..n-1 in increasing key order, stable. Keys below 2^16 take one
// counting pass (the second pass of the radix sort would be the identity). O(n + max key).
void sorted_by_key(std::span<const uint32_t> keys, ForestScratch& scratch, std::vector<uint32_t>& out);

// The sec. 6.3 construction from a known 2-colouring, building only the red tree: red_bit[f]
// is the face's diagonal whose ends are red (colour 0), red_key[f] its key. Every face keeps
// its red diagonal where that diagonal is in the red spanning tree (Kruskal in key order, ties
// by face index) and takes its black diagonal elsewhere. The black diagonals then always form
// the second tree (sec. 6.3), so they need not be built: the bits equal those of
// two_colorable_split with the same keys. Returns false, leaving bits unspecified, should the
// red diagonals not connect the red vertices (never on a closed connected 2-colourable mesh).
// O(F).
bool red_tree_split(const QuadMesh& mesh, std::span<const uint8_t> red_bit, std::span<const uint32_t> red_key,
                    uint32_t red_vertices, ForestScratch& scratch, std::vector<uint8_t>& bits);

// spanning_forest for a known C (`want`) and number of unreferenced vertices. O(F).
DiagonalForest keyed_forest(const QuadMesh& mesh, std::span<const uint32_t> keys, uint32_t want,
                            uint32_t unused, ForestScratch& scratch);

} // namespace hamstrip::detail
