// Hints to the memory system, shared by the passes that jump across a large mesh (the band
// strategies' breadth-first searches, the strip walks). They have no effect on results, and
// they are no-ops where the compiler offers no prefetch.
#pragma once

#include <cstdint>

namespace hamstrip::detail
{

inline void prefetch(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
    __builtin_prefetch(p);
#else
    (void)p;
#endif
}

// For a walk over the triangle cycle that has entered a quad by halfedge h: fetches the twin
// and corner lines of the face across h's opposite edge (h ^ 2), the face a cycle crossing the
// quad straight on reaches and one that fills the surface comes back to soon (strip.cpp says
// what it gains). twin[h ^ 2] lies in the line the walk is loading anyway.
inline void prefetch_face_ahead(const uint32_t* twin, const uint32_t* corners, uint32_t h)
{
    const uint32_t ahead = twin[h ^ 2u] & ~3u;
    prefetch(twin + ahead);
    prefetch(corners + ahead);
}

} // namespace hamstrip::detail
