// Large buffers backed by transparent huge pages where the system offers them.
//
// The core's passes over a large mesh touch several arrays of 4 to 16 bytes per face, and some
// of them (the breadth-first searches of the band strategies, the strip walk, the union-finds)
// jump across the whole mesh. With 4 KB pages a 16M-face mesh spans about a million pages, so
// nearly every such access also misses the TLB, and every first touch of a fresh buffer is a
// page fault. Asking for 2 MB pages removes most of both (measured, 4000 x 4000 torus, thread
// CPU time: one breadth-first search 1.0-1.15 s -> 0.70-0.73 s). It is a hint: where the
// kernel has no huge pages to give, or off Linux, nothing changes but the speed.
#pragma once

#include <cstddef>
#include <vector>

namespace hamstrip::detail
{

// Buffers smaller than this stay on ordinary pages: they fit the TLB's reach anyway, and a
// huge page for a small buffer would only inflate its resident size.
inline constexpr size_t huge_page_min_bytes = size_t(4) << 20;

// Asks for huge pages over the whole 2 MB-aligned pages inside [data, data + bytes). Pages
// already touched keep their size; call it on fresh memory, before the first write.
void advise_huge_pages(const void* data, size_t bytes);

// v.reserve(n), with a fresh large allocation advised before anything is written to it.
template <class T>
void reserve_huge(std::vector<T>& v, size_t n)
{
    if (v.capacity() >= n) return;
    v.reserve(n);
    if (n * sizeof(T) >= huge_page_min_bytes) advise_huge_pages(v.data() + v.size(), (n - v.size()) * sizeof(T));
}

// v.resize(n) through reserve_huge.
template <class T>
void resize_huge(std::vector<T>& v, size_t n)
{
    reserve_huge(v, n);
    v.resize(n);
}

// v.assign(n, value) through reserve_huge. Clearing first (which keeps the capacity) means a
// reallocation copies nothing over that assign would overwrite anyway.
template <class T>
void assign_huge(std::vector<T>& v, size_t n, const T& value)
{
    v.clear();
    reserve_huge(v, n);
    v.assign(n, value);
}

} // namespace hamstrip::detail
