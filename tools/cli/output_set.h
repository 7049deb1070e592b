// The files one CLI run writes, kept or removed as one set, also when SIGINT or SIGTERM stops the
// run (docs/formats.md, "Interrupted runs").
//
// Each file is written atomically (io/atomic_file.h), so a file is either complete or absent;
// the set makes the same true of the run: a run that fails part-way, or is interrupted, removes
// the files it had written (and the output directory if it made it and it is empty), so there is
// never a half-finished set of levels next to a complete one. Sets nest: the CLI wraps every
// command in one (commands.cpp), and write_output() records into the innermost; a set committed
// inside another hands its files to the outer one, so they are kept only once the whole run is.
#pragma once

#include <io/text_buffer.h>

#include <functional>
#include <string>
#include <vector>

namespace hamstrip::io
{
class AtomicFile;
}

namespace hamstrip::cli
{

class OutputSet
{
  public:
    OutputSet();  // becomes the innermost set
    ~OutputSet(); // without commit(): removes this set's files, then its directory if empty
    OutputSet(const OutputSet&) = delete;
    OutputSet& operator=(const OutputSet&) = delete;

    // Writes content to path atomically and records it; refuses to overwrite `input`. Throws
    // Error(exit_output) with write_output's one-line messages.
    void write(const std::string& path, const std::string& content, const std::string& input);
    // Writes path atomically from a producer that formats into the sink block by block (e.g.
    // io::stream_obj_text), so no whole text is built in memory; records it as write() does.
    // Throws as write, also when the producer stops early (the sink's error).
    void stream(const std::string& path, const std::string& input,
                const std::function<bool(const io::TextSink&)>& produce);
    // For streamed files: commits a file the caller opened and wrote, and records it, as one step
    // for the signal handler (the file is never named without being recorded). Throws as write.
    void commit_file(io::AtomicFile& file);

    // The output directory this run is about to create: removed with the files when it is left
    // empty. Call it before creating the directory.
    void set_created_dir(const std::string& dir);
    const std::string& created_dir() const { return created_dir_; }

    // The run's outputs are complete: keep them, at destruction and on a signal (the outer set,
    // if any, takes them over instead).
    void commit();
    bool committed() const { return committed_; }

    const std::vector<std::string>& files() const { return files_; }

    static OutputSet* innermost();

  private:
    void record(int entry, std::string path);

    OutputSet* outer_;
    std::vector<int> entries_; // this set's rows in the signal-safe table (output_set.cpp)
    std::vector<std::string> files_;
    std::string created_dir_;
    bool committed_ = false;
};

// Installs the CLI's SIGINT and SIGTERM handler (once, before any output): it removes the
// uncommitted files of every set and any named temporary in flight, prints one line on stderr
// saying what it removed and what it kept, and exits with 130 (SIGINT) or 143 (SIGTERM).
void install_interrupt_handlers();

} // namespace hamstrip::cli
