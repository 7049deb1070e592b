// One-pass twin matching for all-quad index arrays: the fast path of build_quad_mesh.
//
// The general checks in connectivity.cpp group the halfedges by their lower endpoint with a
// counting sort (a counting pass, a prefix sum, a scatter) and then sort each group: four
// passes over the halfedges. On a clean mesh the same pairing falls out of a single pass:
// each vertex keeps a few slots for the edges whose lower endpoint it is, a halfedge looks
// for its edge among them, and either pairs with it or opens a new slot. A vertex that is the
// lower endpoint of more edges than it has slots (a pole) sends the rest to a small overflow
// list, sorted and matched at the end, so no mesh falls off the fast path for its valences.
//
// It only vouches for clean meshes. Anything else (a bad face, an edge with one or three
// halfedges) makes it return false, and the caller runs the general checks, which name the
// first problem in their documented order; so there is one place that words each diagnostic.
#pragma once

#include "split/union_find.h"

#include <cstdint>
#include <span>
#include <vector>

namespace hamstrip::detail
{

// True when a quad (a, b, c, d) has an index out of range or a repeated vertex: one OR of
// flags and six comparisons, so that a clean face costs no branch. The same test gates both
// the one-pass matcher and connectivity.cpp's general per-face checks.
inline bool quad_is_bad(uint32_t a, uint32_t b, uint32_t c, uint32_t d, uint32_t num_vertices)
{
    return (a >= num_vertices) | (b >= num_vertices) | (c >= num_vertices) | (d >= num_vertices) | (a == b) |
           (a == c) | (a == d) | (b == c) | (b == d) | (c == d);
}

// Slots per vertex. A vertex is the lower endpoint of about half its edges, so 4 covers every
// vertex of valence 4 however the vertices are numbered, and most of valence 5 to 8.
inline constexpr uint32_t quad_match_slots = 4;

struct QuadMatchResult
{
    bool clean = false;        // every face checked out and every edge has exactly two halfedges
    bool faces_joined = false; // `parts` holds the dual graph's components (no overflow happened)
};

// Fills twin[h] for every halfedge of the all-quad array `quads` (halfedge 4f+k runs from
// corner k to corner k+1 of face f). `slots` holds quad_match_slots * num_vertices entries
// and `state` num_vertices bytes, both scratch whose contents need no initialisation.
// On a clean result with faces_joined, `parts` (a union-find over faces, fresh) has joined
// the faces across every edge exactly as connectivity.cpp's check_connected would.
QuadMatchResult match_quad_edges(uint32_t num_vertices, std::span<const uint32_t> quads, uint32_t* twin,
                                 uint32_t* slots, uint8_t* state, UnionFind& parts);

} // namespace hamstrip::detail
