// Huge-page advice and whole-file reads (see big_buffers.h).
#include "big_buffers.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hamstrip::io::detail
{

void advise_huge_pages(const void* data, size_t bytes)
{
    constexpr uintptr_t huge = uintptr_t(2) << 20;
    const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + huge - 1) & ~(huge - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(huge - 1);
    if (data && end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

bool read_file_bytes(const std::string& path, FileBytes& out, std::string& error)
{
    out.release();
    int fd;
    do
        fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    while (fd < 0 && errno == EINTR);
    if (fd < 0)
    {
        error = std::string("cannot open for reading (") + std::strerror(errno) + ")";
        return false;
    }
    struct stat st
    {
    };
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
    {
        ::close(fd);
        error = "not a regular file";
        return false;
    }
    const size_t size = size_t(st.st_size);
    // new char[] leaves the bytes uninitialised, so the advice comes before the first touch.
    out.data.reset(new char[size + 1]);
    advise_huge_pages(out.data.get(), size + 1);
    size_t got = 0;
    while (got < size)
    {
        const ssize_t n = ::read(fd, out.data.get() + got, size - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0)
        {
            const int err = errno;
            ::close(fd);
            out.release();
            error = std::string("read error (") + std::strerror(err) + ")";
            return false;
        }
        if (n == 0) break;
        got += size_t(n);
    }
    ::close(fd);
    if (got != size)
    {
        out.release();
        error = "the file changed size while being read";
        return false;
    }
    out.data[size] = '\0'; // a guard byte past the end; never part of view()
    out.size = size;
    return true;
}

} // namespace hamstrip::io::detail
