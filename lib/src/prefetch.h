// A hint to the memory system, shared by the passes that jump across a large mesh (the band
// strategies' breadth-first searches, the strip walk). It has no effect on results, and it is a
// no-op where the compiler offers no prefetch.
#pragma once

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

} // namespace hamstrip::detail
