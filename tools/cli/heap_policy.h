// How the CLI's process treats the memory it frees (glibc's malloc; elsewhere nothing changes).
#pragma once

namespace hamstrip::cli
{

// From now on, every block comes from the heap and freed memory is never given back to the
// kernel, so later allocations reuse pages the process already owns instead of faulting in new
// ones. The one-shot commands set it before they run: their loader frees more than the core
// needs next, and on the virtual machines these tools run on a new 4 KB page costs about
// 3 ms per MB (measured on this project's build host), more than the algorithms that write it.
// `bench` leaves malloc as a program linking the library would have it; `scale` sets this at
// the point where its warm repetitions begin.
void keep_freed_memory();

} // namespace hamstrip::cli
