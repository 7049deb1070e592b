// keep_freed_memory (heap_policy.h): two mallopt settings on glibc.
#include "heap_policy.h"

#include <cstdlib> // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace hamstrip::cli
{

void keep_freed_memory()
{
#if defined(__GLIBC__)
    ::mallopt(M_MMAP_MAX, 0);       // no block of its own mapping, which free would unmap...
    ::mallopt(M_TRIM_THRESHOLD, -1); // ...and no trimming of the heap's top
#endif
}

} // namespace hamstrip::cli
