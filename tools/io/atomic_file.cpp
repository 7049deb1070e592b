// Atomic file output (see atomic_file.h): mkstemp in the target directory, write, rename(2).
#include "atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace hamstrip::io
{
namespace
{

namespace fs = std::filesystem;

std::string reason(int err) { return std::strerror(err); }

// The process umask, read without changing it for longer than two calls.
mode_t current_umask()
{
    mode_t m = umask(0);
    umask(m);
    return m;
}

// write(2) until done, retrying short writes and EINTR.
bool write_all(int fd, std::string_view s, int& err)
{
    while (!s.empty())
    {
        ssize_t n = ::write(fd, s.data(), s.size());
        if (n < 0)
        {
            if (errno == EINTR)
                continue;
            err = errno;
            return false;
        }
        s.remove_prefix(size_t(n));
    }
    return true;
}

} // namespace

bool same_file_as_input(const std::string& path, std::span<const std::string> inputs, std::string& error)
{
    std::error_code ec;
    if (!fs::exists(path, ec))
        return false; // a file that does not exist yet cannot be an input
    for (const std::string& in : inputs)
    {
        if (in.empty())
            continue;
        std::error_code ec2;
        if (fs::equivalent(path, in, ec2) && !ec2)
        {
            error = path + ": refusing to overwrite the input file " + in;
            return true;
        }
    }
    return false;
}

bool write_file_atomic(const std::string& path, std::string_view content, std::string& error,
                       std::span<const std::string> inputs, AtomicWriteOptions options)
{
    if (path.empty())
    {
        error = "empty output path";
        return false;
    }
    if (same_file_as_input(path, inputs, error))
        return false;

    const fs::path target(path);
    std::error_code ec;
    if (fs::is_directory(target, ec))
    {
        error = path + ": is a directory";
        return false;
    }
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const fs::file_status dst = fs::status(dir, ec);
    if (!fs::exists(dst))
    {
        error = path + ": directory '" + dir.string() + "' does not exist";
        return false;
    }
    if (!fs::is_directory(dst))
    {
        error = path + ": '" + dir.string() + "' is not a directory";
        return false;
    }

    // The temporary lives in the same directory (rename is atomic only within a file system) and
    // is hidden, so a crash leaves at most a ".NAME.tmp-XXXXXX" behind, never a truncated NAME.
    std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    int fd = ::mkstemp(name.data());
    if (fd < 0)
    {
        int err = errno;
        if (err == EACCES || err == EPERM || err == EROFS)
            error = path + ": cannot create files in '" + dir.string() + "' (" + reason(err) + ")";
        else
            error = path + ": cannot create a temporary file in '" + dir.string() + "' (" + reason(err) + ")";
        return false;
    }
    const std::string tmp(name.data());
    auto give_up = [&](const std::string& what, int err) {
        ::close(fd);
        ::unlink(tmp.c_str());
        error = path + ": " + what + " (" + reason(err) + ")";
        return false;
    };

    struct stat old{};
    mode_t mode = (::stat(path.c_str(), &old) == 0) ? (old.st_mode & 07777) : (0666 & ~current_umask());
    if (::fchmod(fd, mode) != 0)
        return give_up("cannot set permissions", errno);
    int err = 0;
    if (!write_all(fd, content, err))
        return give_up("write failed", err);
    if (options.sync && ::fsync(fd) != 0)
        return give_up("fsync failed", errno);
    if (::close(fd) != 0)
    {
        err = errno;
        ::unlink(tmp.c_str());
        error = path + ": write failed (" + reason(err) + ")";
        return false;
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0)
    {
        err = errno;
        ::unlink(tmp.c_str());
        error = path + ": cannot replace the file (" + reason(err) + ")";
        return false;
    }
    if (options.sync)
    {
        int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
        if (dfd >= 0)
        {
            ::fsync(dfd); // best effort: the data itself is already durable
            ::close(dfd);
        }
    }
    return true;
}

} // namespace hamstrip::io
