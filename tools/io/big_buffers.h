// Large buffers for the readers and writers, on transparent huge pages, and whole files read into one.
//
// On the machines this runs on, the first touch of fresh memory costs more than parsing it:
// measured on the project's VM, 2.3 ms per MB on 4 KB pages against 0.07 ms per MB on 2 MB pages
// (THP "madvise" mode, so only memory that asks gets huge pages). A 90 MB OBJ read into a plain
// std::string took 300-430 ms; the same read into an advised buffer 8-16 ms. So every buffer
// that grows with the file asks for huge pages before its first byte is written.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace hamstrip::io::detail
{

// Asks the kernel for huge pages on the 2 MB-aligned part of [data, data + bytes). Advice only:
// failures are ignored, and small ranges are left alone.
void advise_huge_pages(const void* data, size_t bytes);

// Gives v capacity for at least n elements, keeping its contents. New storage is advised before
// anything is written to it, which std::vector's own growth would not allow.
template <typename Container> void reserve_huge(Container& v, size_t n)
{
    if (n <= v.capacity()) return;
    Container bigger;
    bigger.reserve(n);
    advise_huge_pages(bigger.data(), bigger.capacity() * sizeof(typename Container::value_type));
    bigger.insert(bigger.end(), v.begin(), v.end());
    v.swap(bigger);
}

// Room for `extra` more elements, doubling (so that appends stay amortised O(1)).
template <typename Container> inline void room_for(Container& v, size_t extra)
{
    if (v.capacity() - v.size() < extra) reserve_huge(v, std::max(v.size() + extra, 2 * v.capacity() + 1024));
}

// A whole file's bytes, uninitialised until read, on huge pages.
struct FileBytes
{
    std::unique_ptr<char[]> data;
    size_t size = 0;

    std::string_view view() const { return {data.get(), size}; }
    void release()
    {
        data.reset();
        size = 0;
    }
};

// Reads the whole of a regular file through one descriptor, so that the size and the bytes are
// of the same file. On failure returns false with error "cannot open for reading (...)",
// "not a regular file", "read error (...)" or "the file changed size while being read".
bool read_file_bytes(const std::string& path, FileBytes& out, std::string& error);

} // namespace hamstrip::io::detail
