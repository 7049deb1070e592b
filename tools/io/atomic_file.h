// Atomic file output: the bytes go to a temporary file in the target's directory that gets the
// target's name only when it is complete.
//
// Readers of the target see either the old file or the complete new one, never a partial write,
// and a failure leaves no file behind (the temporary goes; the old target, if any, stays). On
// Linux the temporary is unnamed (O_TMPFILE), so not even a killed process leaves one; where the
// file system cannot make unnamed files it is a hidden ".NAME.tmp-XXXXXX" that SIGINT and SIGTERM
// remove (docs/formats.md).
// The output may not be one of the inputs: an output path that resolves to the same file as an
// input (std::filesystem::equivalent, so links and "./a/../a" spellings count) is refused before
// anything is written.
#pragma once

#include <csignal>
#include <span>
#include <string>
#include <string_view>

namespace hamstrip::io
{

struct AtomicWriteOptions
{
    bool sync = false; // fsync the file and its directory before returning (durable, slower)
};

// Writes content to path atomically. Returns false with error set to one line "PATH: problem",
// e.g. "out/a.obj: directory 'out' does not exist" or "a.obj: refusing to overwrite the input file".
// The new file gets the old target's permissions, or 0666 less the umask for a new file.
bool write_file_atomic(const std::string& path, std::string_view content, std::string& error,
                       std::span<const std::string> inputs = {}, AtomicWriteOptions options = {});

// The same write in pieces, for files too large to build in memory first: open, write chunks,
// then commit (the file appears under its name) or abandon (nothing appears). Destroying an
// uncommitted file abandons it. Every failure abandons the file and sets error as above.
class AtomicFile
{
  public:
    AtomicFile() = default;
    ~AtomicFile() { abandon(); }
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // Checks path as write_file_atomic does and creates the temporary file.
    bool open(const std::string& path, std::string& error, std::span<const std::string> inputs = {},
              AtomicWriteOptions options = {});
    // Appends a chunk. Small chunks are gathered into 1 MiB writes; large ones go straight through.
    bool write(std::string_view chunk, std::string& error);
    // Gives the complete file its name, replacing an old file of that name in one step.
    bool commit(std::string& error);
    void abandon() noexcept;

    bool is_open() const { return fd_ >= 0; }
    const std::string& path() const { return path_; }
    // True while the temporary has no name at all (O_TMPFILE); false for the named fallback.
    bool unnamed() const { return is_open() && temp_slot_ < 0; }

  private:
    bool flush(std::string& error);
    bool fail(const std::string& what, int err, std::string& error);

    int fd_ = -1;
    int temp_slot_ = -1; // the named temporary's entry in the signal-safe list, -1 if unnamed
    std::string path_, dir_, temp_;
    std::string buffer_;
    AtomicWriteOptions options_;
};

// Just the refusal test: error set and true when path resolves to the same file as an input.
bool same_file_as_input(const std::string& path, std::span<const std::string> inputs, std::string& error);

// Async-signal-safe, for a program's own SIGINT/SIGTERM handler: unlinks the named temporary
// files of the writes in flight (fallback temporaries, and the hidden name a replacing commit
// holds for two system calls), after waiting (2 s at most) for any other thread to leave its
// InterruptsDeferred section, so that the caller then sees every file named and recorded or not
// named. Returns how many it removed. When a named temporary is created and SIGINT or SIGTERM
// still has its default action, a handler that calls this and then dies of the signal is
// installed, so programs without a handler of their own are covered too.
int remove_temporaries_in_flight() noexcept;

// Holds SIGINT and SIGTERM back in the calling thread while it lives (they are delivered when it
// ends), so that a handler sees the few system calls that name a finished file, and the caller's
// record of that file, as one step: before them or after them, never between.
class InterruptsDeferred
{
  public:
    InterruptsDeferred() noexcept;
    ~InterruptsDeferred();
    InterruptsDeferred(const InterruptsDeferred&) = delete;
    InterruptsDeferred& operator=(const InterruptsDeferred&) = delete;

  private:
    sigset_t previous_;
};

} // namespace hamstrip::io
