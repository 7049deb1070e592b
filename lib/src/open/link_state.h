// The face modes and edge links that define a set of strips on a PolygonMesh; internal to the
// core, shared by the construction (open_strips.cpp) and the strip walk (open_extract.cpp).
#pragma once

#include "hamstrip/open_strips.h"

#include <cstdint>
#include <vector>

namespace hamstrip::detail
{

// used[h] (= used[twin[h]]) when the strips link the two faces of h's edge across it; u[f] the
// number of used edges of face f. A Taubin quad (taubin[f], paper sec. 4-5) is split on diagonal
// diag[f] (0: (v0,v2), 1: (v1,v3)) and its triangles are not linked to each other: triangle 0
// holds local edges diag, diag+1, triangle 1 the other two. Every other face is pass-through:
// its triangles form one path inside the face (a zig-zag), the used edges (at most two) on its
// two end triangles.
struct LinkState
{
    std::vector<uint8_t> used;   // H
    std::vector<uint32_t> u;     // F
    std::vector<uint8_t> taubin; // F
    std::vector<uint8_t> diag;   // F
};

// Walks the strips the state defines and writes them, with the joined GL strip, into `out`
// (everything but out.stats, of which it fills strips, closed_strips and the pass-through
// counts). Preconditions: every pass-through face uses at most two edges, a Taubin face is a
// quad, and no triangle has more than two links (the construction's invariants). O(F + H).
void extract_strips(const PolygonMesh& mesh, const LinkState& state, StripSet& out);

} // namespace hamstrip::detail
