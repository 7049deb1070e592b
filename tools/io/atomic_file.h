// Atomic file output: write a temporary file beside the target, optionally fsync, rename over it.
//
// Readers of the target see either the old file or the complete new one, never a partial write,
// and a failure leaves no file behind (the temporary is removed; the old target, if any, stays).
// The output may not be one of the inputs: an output path that resolves to the same file as an
// input (std::filesystem::equivalent, so links and "./a/../a" spellings count) is refused before
// anything is written.
#pragma once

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

// Just the refusal test: error set and true when path resolves to the same file as an input.
bool same_file_as_input(const std::string& path, std::span<const std::string> inputs, std::string& error);

} // namespace hamstrip::io
