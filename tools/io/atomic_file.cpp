// Atomic file output (see atomic_file.h): an O_TMPFILE file linked in at commit on Linux, a
// hidden mkstemp file renamed over the target elsewhere, and the signal-safe list of named
// temporaries that SIGINT/SIGTERM handlers remove.
#include "atomic_file.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <mutex>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace hamstrip::io
{
namespace
{

namespace fs = std::filesystem;

// Chunks below this are gathered; the flush size matches what one large write(2) costs.
constexpr size_t buffer_bytes = size_t(1) << 20;

std::string reason(int err)
{
    return std::strerror(err);
}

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
            if (errno == EINTR) continue;
            err = errno;
            return false;
        }
        s.remove_prefix(size_t(n));
    }
    return true;
}

// The named temporaries in flight, readable from a signal handler: fixed slots of fixed-size
// names (no allocation, no pointer a handler could find freed), each claimed with one atomic
// step. 64 is far more than the files one process writes at once.
constexpr int temp_slot_count = 64;
enum SlotState : int
{
    slot_free = 0,
    slot_filling = 1,
    slot_held = 2
};
struct TempSlot
{
    std::atomic<int> state{slot_free};
    char name[PATH_MAX];
};
TempSlot temp_slots[temp_slot_count];

// Claims a slot for name; -1 when none is free or the name is longer than any path the kernel takes.
int hold_temp(const std::string& name)
{
    if (name.size() >= PATH_MAX) return -1;
    for (int i = 0; i < temp_slot_count; ++i)
    {
        int expected = slot_free;
        if (temp_slots[i].state.compare_exchange_strong(expected, slot_filling))
        {
            std::memcpy(temp_slots[i].name, name.c_str(), name.size() + 1);
            temp_slots[i].state.store(slot_held, std::memory_order_release);
            return i;
        }
    }
    return -1;
}

void release_temp(int slot)
{
    if (slot >= 0) temp_slots[slot].state.store(slot_free, std::memory_order_release);
}

// The handler for programs that have none: remove the temporaries, then die of the signal as
// the default action would (the signal is blocked while this runs, so raise() takes effect on
// return).
void remove_temporaries_and_die(int sig)
{
    remove_temporaries_in_flight();
    struct sigaction dfl
    {
    };
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, nullptr);
    raise(sig);
}

// Installs remove_temporaries_and_die for SIGINT and SIGTERM where they have their default
// action; a handler the program set is left alone (it is expected to call
// remove_temporaries_in_flight itself, as the hamstrip CLI does).
void cover_default_signals()
{
    static std::once_flag once;
    std::call_once(once,
                   []
                   {
                       for (int sig : {SIGINT, SIGTERM})
                       {
                           struct sigaction old
                           {
                           };
                           if (sigaction(sig, nullptr, &old) != 0 || (old.sa_flags & SA_SIGINFO) ||
                               old.sa_handler != SIG_DFL)
                               continue;
                           struct sigaction sa
                           {
                           };
                           sa.sa_handler = remove_temporaries_and_die;
                           sigemptyset(&sa.sa_mask);
                           sigaddset(&sa.sa_mask, SIGINT);
                           sigaddset(&sa.sa_mask, SIGTERM);
                           sigaction(sig, &sa, nullptr);
                       }
                   });
}

// Whether to write through an unnamed O_TMPFILE file: it needs a file descriptor to be linkable
// into a directory through /proc/self/fd (linkat with AT_SYMLINK_FOLLOW, what naming it takes for
// an unprivileged process). HAMSTRIP_NO_O_TMPFILE=1 forces the named fallback, so that the tests
// cover it on file systems that have O_TMPFILE (docs/formats.md).
bool use_unnamed_files()
{
    static const bool proc = ::access("/proc/self/fd", X_OK) == 0;
    const char* off = std::getenv("HAMSTRIP_NO_O_TMPFILE");
    return proc && !(off && std::strcmp(off, "1") == 0);
}

// "DIR/.NAME.tmp-XXXXXX" with six fresh letters or digits (the fallback's and a replacing
// commit's hidden name, the pattern the mkstemp writer always used).
std::string hidden_name(const fs::path& dir, const fs::path& target)
{
    static std::atomic<uint64_t> counter{0};
    uint64_t x = (uint64_t(::getpid()) << 40) ^ counter.fetch_add(1) ^
                 uint64_t(std::chrono::steady_clock::now().time_since_epoch().count());
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull; // splitmix64's finaliser
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    x ^= x >> 31;
    static const char digits[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    std::string suffix(6, 'x');
    for (char& c : suffix)
    {
        c = digits[x % 62];
        x /= 62;
    }
    return (dir / ("." + target.filename().string() + ".tmp-" + suffix)).string();
}

std::string cannot_create(const std::string& path, const fs::path& dir, int err)
{
    if (err == EACCES || err == EPERM || err == EROFS)
        return path + ": cannot create files in '" + dir.string() + "' (" + reason(err) + ")";
    return path + ": cannot create a temporary file in '" + dir.string() + "' (" + reason(err) + ")";
}

// Threads inside an InterruptsDeferred section. A signal is delivered to a thread that does not
// block it, so with other threads (OSMesa's llvmpipe workers) a handler can run while the writing
// thread names a file; it waits for that step to end, so it never sees the file half-recorded.
std::atomic<int> naming_threads{0};

} // namespace

int remove_temporaries_in_flight() noexcept
{
    // Bounded (2 s): a thread that stopped inside the section must not keep the process alive.
    for (int waited = 0; naming_threads.load() > 0 && waited < 2000; ++waited)
    {
        const timespec ms{0, 1000000};
        nanosleep(&ms, nullptr);
    }
    int removed = 0;
    for (TempSlot& s : temp_slots)
        if (s.state.load(std::memory_order_acquire) == slot_held && ::unlink(s.name) == 0) ++removed;
    return removed;
}

InterruptsDeferred::InterruptsDeferred() noexcept
{
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, &previous_);
    naming_threads.fetch_add(1);
}

InterruptsDeferred::~InterruptsDeferred()
{
    naming_threads.fetch_sub(1);
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

bool same_file_as_input(const std::string& path, std::span<const std::string> inputs, std::string& error)
{
    std::error_code ec;
    if (!fs::exists(path, ec)) return false; // a file that does not exist yet cannot be an input
    for (const std::string& in : inputs)
    {
        if (in.empty()) continue;
        std::error_code ec2;
        if (fs::equivalent(path, in, ec2) && !ec2)
        {
            error = path + ": refusing to overwrite the input file " + in;
            return true;
        }
    }
    return false;
}

bool AtomicFile::open(const std::string& path, std::string& error, std::span<const std::string> inputs,
                      AtomicWriteOptions options)
{
    abandon();
    if (path.empty())
    {
        error = "empty output path";
        return false;
    }
    if (same_file_as_input(path, inputs, error)) return false;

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

    const mode_t new_mode = 0666 & ~current_umask();
    struct stat old
    {
    };
    const mode_t mode = (::stat(path.c_str(), &old) == 0) ? mode_t(old.st_mode & 07777) : new_mode;
    int fd = -1;
#ifdef O_TMPFILE
    // An unnamed file in the target's directory (same file system, so linkat can name it): it
    // has no name until commit, so nothing can outlive the process, SIGKILL included.
    if (use_unnamed_files())
    {
        fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, new_mode);
        const int err = errno;
        if (fd < 0 && err != EOPNOTSUPP && err != EISDIR && err != EINVAL)
        {
            error = cannot_create(path, dir, err);
            return false;
        }
    }
#endif
    if (fd < 0)
    {
        // The fallback for file systems without O_TMPFILE: a hidden named temporary, created and
        // entered in the signal-safe list as one step so that SIGINT/SIGTERM handlers remove it.
        cover_default_signals();
        std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
        std::vector<char> name(tmpl.begin(), tmpl.end());
        name.push_back('\0');
        InterruptsDeferred hold;
        fd = ::mkostemp(name.data(), O_CLOEXEC);
        if (fd < 0)
        {
            error = cannot_create(path, dir, errno);
            return false;
        }
        temp_ = name.data();
        temp_slot_ = hold_temp(temp_);
        if (temp_slot_ < 0)
        {
            ::close(fd);
            ::unlink(temp_.c_str());
            error = path + ": cannot create a temporary file in '" + dir.string() +
                    "' (too many files being written)";
            return false;
        }
    }
    fd_ = fd;
    path_ = path;
    dir_ = dir.string();
    options_ = options;
    if (::fchmod(fd_, mode) != 0) return fail("cannot set permissions", errno, error);
    return true;
}

bool AtomicFile::fail(const std::string& what, int err, std::string& error)
{
    error = path_ + ": " + what + " (" + reason(err) + ")";
    abandon();
    return false;
}

bool AtomicFile::flush(std::string& error)
{
    int err = 0;
    if (!buffer_.empty() && !write_all(fd_, buffer_, err)) return fail("write failed", err, error);
    buffer_.clear();
    return true;
}

bool AtomicFile::write(std::string_view chunk, std::string& error)
{
    if (fd_ < 0)
    {
        error =
            (path_.empty() ? std::string("atomic file") : path_) + ": write failed (the file is not open)";
        return false;
    }
    if (chunk.size() >= buffer_bytes)
    {
        int err = 0;
        if (!flush(error)) return false;
        if (!write_all(fd_, chunk, err)) return fail("write failed", err, error);
        return true;
    }
    if (buffer_.size() + chunk.size() > buffer_bytes && !flush(error)) return false;
    if (buffer_.capacity() < buffer_bytes) buffer_.reserve(buffer_bytes);
    buffer_.append(chunk);
    return true;
}

bool AtomicFile::commit(std::string& error)
{
    if (fd_ < 0)
    {
        error = (path_.empty() ? std::string("atomic file") : path_) +
                ": cannot replace the file (it is not open)";
        return false;
    }
    if (!flush(error)) return false;
    if (options_.sync && ::fsync(fd_) != 0) return fail("fsync failed", errno, error);
    {
        InterruptsDeferred hold; // the naming below is one step for a SIGINT/SIGTERM handler
        if (temp_slot_ >= 0)
        {
            // Named fallback: close (a late write error shows here), then rename over the target.
            const int fd = fd_;
            fd_ = -1;
            if (::close(fd) != 0) return fail("write failed", errno, error);
            if (::rename(temp_.c_str(), path_.c_str()) != 0)
                return fail("cannot replace the file", errno, error);
            release_temp(temp_slot_);
            temp_slot_ = -1;
        }
        else
        {
            // Unnamed: link it in. linkat refuses an existing name, so a replacement links to a
            // hidden name first and renames that over the target; the hidden name is in the
            // signal-safe list for those two calls.
            const std::string proc = "/proc/self/fd/" + std::to_string(fd_);
            if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, path_.c_str(), AT_SYMLINK_FOLLOW) != 0)
            {
                if (errno != EEXIST) return fail("cannot replace the file", errno, error);
                int slot = -1, err = EEXIST;
                std::string hidden;
                for (int attempt = 0; attempt < 100 && err == EEXIST; ++attempt)
                {
                    hidden = hidden_name(dir_, path_);
                    slot = hold_temp(hidden);
                    if (slot < 0) return fail("cannot replace the file", EMFILE, error);
                    err = ::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, hidden.c_str(), AT_SYMLINK_FOLLOW) == 0
                              ? 0
                              : errno;
                    if (err != 0) release_temp(slot);
                }
                if (err != 0) return fail("cannot replace the file", err, error);
                if (::rename(hidden.c_str(), path_.c_str()) != 0)
                {
                    err = errno;
                    ::unlink(hidden.c_str());
                    release_temp(slot);
                    return fail("cannot replace the file", err, error);
                }
                release_temp(slot);
            }
            const int fd = fd_;
            fd_ = -1;
            if (::close(fd) != 0)
            {
                const int err = errno;
                ::unlink(path_.c_str()); // the data may be incomplete: leave no file, as documented
                return fail("write failed", err, error);
            }
        }
    }
    if (options_.sync)
    {
        int dfd = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (dfd >= 0)
        {
            ::fsync(dfd); // best effort: the data itself is already durable
            ::close(dfd);
        }
    }
    buffer_.clear();
    return true;
}

void AtomicFile::abandon() noexcept
{
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (temp_slot_ >= 0)
    {
        ::unlink(temp_.c_str());
        release_temp(temp_slot_);
        temp_slot_ = -1;
    }
    buffer_.clear();
}

bool write_file_atomic(const std::string& path, std::string_view content, std::string& error,
                       std::span<const std::string> inputs, AtomicWriteOptions options)
{
    AtomicFile file;
    return file.open(path, error, inputs, options) && file.write(content, error) && file.commit(error);
}

} // namespace hamstrip::io
