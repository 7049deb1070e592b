// The CLI's output sets (see output_set.h): a process-wide table of the files and directories
// written, which the SIGINT/SIGTERM handler can read, and the handler itself.
#include "output_set.h"

#include "cli_common.h"

#include <io/atomic_file.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <span>
#include <unistd.h>

namespace hamstrip::cli
{
namespace
{

namespace fs = std::filesystem;

// One row per output file or created directory of this process. A signal handler may only read
// memory that nobody frees or moves under it, so the table is static and fixed (a run writes at
// most a few hundred files: levels x strategies x 2), rows are never reused, and each path is a
// copy that lives until exit. A row's path is stored before its state leaves row_unused.
constexpr int table_size = 4096;
enum RowState : int
{
    row_unused = 0, // reserved; its file is not named yet (or its commit failed)
    row_file,       // written by a set not yet committed: removed on a signal
    row_dir,        // created by such a set: removed on a signal when empty
    row_kept_file,  // the run committed it: kept
    row_kept_dir,
    row_gone // removed by a set that was not committed
};
struct Row
{
    std::atomic<int> state{row_unused};
    std::atomic<const char*> path{nullptr};
};
Row rows[table_size];
std::atomic<int> rows_used{0};

OutputSet* innermost_set = nullptr;

int new_row(const std::string& path)
{
    const int i = rows_used.fetch_add(1);
    if (i >= table_size)
        throw Error(exit_internal,
                    path + ": more than " + std::to_string(table_size) + " output files in one run");
    char* copy = new char[path.size() + 1]; // never freed: see the table's comment
    std::memcpy(copy, path.c_str(), path.size() + 1);
    rows[i].path.store(copy);
    return i;
}

// The handler's one line, built without allocation (snprintf is not async-signal-safe).
struct Line
{
    char text[512];
    size_t size = 0;
    void add(const char* s)
    {
        for (; *s && size < sizeof text - 1; ++s)
            text[size++] = *s;
    }
    void add(int n)
    {
        char digits[12];
        int k = 0;
        do
            digits[k++] = char('0' + n % 10);
        while ((n /= 10) > 0 && k < 11);
        while (k > 0 && size < sizeof text - 1)
            text[size++] = digits[--k];
    }
    void count(int n, const char* one, const char* many)
    {
        add(n);
        add(n == 1 ? one : many);
    }
};

void on_interrupt(int sig)
{
    // A second signal (from another thread's delivery) waits for the first handler's _exit.
    static std::atomic_flag busy = ATOMIC_FLAG_INIT;
    if (busy.test_and_set())
        for (;;)
            pause();
    const int temporaries = io::remove_temporaries_in_flight();
    int removed = 0, kept = 0;
    const char* dir = nullptr;
    const int n = std::min(rows_used.load(), table_size);
    for (int i = 0; i < n; ++i)
    {
        const int state = rows[i].state.load(std::memory_order_acquire);
        if (state == row_file && ::unlink(rows[i].path.load()) == 0) ++removed;
        if (state == row_kept_file) ++kept;
    }
    for (int i = n; i-- > 0;) // inner directories were registered last
        if (rows[i].state.load(std::memory_order_acquire) == row_dir && ::rmdir(rows[i].path.load()) == 0)
            dir = rows[i].path.load();

    Line line;
    line.add("hamstrip: interrupted by ");
    line.add(sig == SIGINT ? "SIGINT" : "SIGTERM");
    if (removed == 0 && dir == nullptr && temporaries == 0 && kept == 0)
        line.add(": no output had been written");
    else
    {
        line.add(": ");
        if (removed > 0 || dir || temporaries > 0)
        {
            line.add("removed ");
            const bool two = (removed > 0) + (dir != nullptr) + (temporaries > 0) >= 2;
            if (removed > 0)
                line.count(removed, " file of the unfinished output", " files of the unfinished output");
            if (dir)
            {
                line.add(removed > 0 ? (temporaries > 0 ? ", " : " and ") : "");
                line.add("the directory '");
                line.add(dir);
                line.add("' it had made");
            }
            if (temporaries > 0)
            {
                line.add(two ? " and " : "");
                line.count(temporaries, " temporary file", " temporary files");
            }
            line.add("; ");
        }
        if (kept > 0)
            line.count(kept, " finished file kept", " finished files kept");
        else
            line.add("no output kept");
    }
    line.add("\n");
    [[maybe_unused]] const ssize_t w = ::write(STDERR_FILENO, line.text, line.size);
    _exit(128 + sig); // 130 for SIGINT, 143 for SIGTERM, as a shell reports a death by signal
}

} // namespace

OutputSet::OutputSet() : outer_(innermost_set)
{
    innermost_set = this;
}

OutputSet::~OutputSet()
{
    innermost_set = outer_;
    if (committed_) return;
    std::error_code ec;
    for (int e : entries_)
        if (rows[e].state.load() == row_file)
        {
            fs::remove(rows[e].path.load(), ec);
            rows[e].state.store(row_gone);
        }
    for (auto e = entries_.rbegin(); e != entries_.rend(); ++e)
        if (rows[*e].state.load() == row_dir)
        {
            const char* dir = rows[*e].path.load();
            if (fs::is_empty(dir, ec)) fs::remove(dir, ec);
            rows[*e].state.store(row_gone);
        }
}

OutputSet* OutputSet::innermost()
{
    return innermost_set;
}

void OutputSet::write(const std::string& path, const std::string& content, const std::string& input)
{
    std::string error;
    const std::string inputs[1] = {input};
    const std::span<const std::string> in = input.empty() ? std::span<const std::string>() : inputs;
    io::AtomicFile file;
    if (!file.open(path, error, in) || !file.write(content, error)) throw Error(exit_output, error);
    commit_file(file);
}

void OutputSet::stream(const std::string& path, const std::string& input,
                       const std::function<bool(const io::TextSink&)>& produce)
{
    std::string error;
    const std::string inputs[1] = {input};
    const std::span<const std::string> in = input.empty() ? std::span<const std::string>() : inputs;
    io::AtomicFile file;
    if (!file.open(path, error, in)) throw Error(exit_output, error);
    const io::TextSink sink = [&](std::string_view block) { return file.write(block, error); };
    if (!produce(sink)) throw Error(exit_output, error.empty() ? path + ": formatting failed" : error);
    commit_file(file);
}

void OutputSet::commit_file(io::AtomicFile& file)
{
    const std::string path = file.path();
    const int row = new_row(path); // allocated first: the step below must not fail half-way
    entries_.reserve(entries_.size() + 1);
    files_.reserve(files_.size() + 1);
    std::string error;
    bool ok;
    {
        io::InterruptsDeferred hold; // a signal sees the file either unnamed or named and recorded
        ok = file.commit(error);
        if (ok)
            rows[row].state.store(committed_ && !outer_ ? row_kept_file : row_file,
                                  std::memory_order_release);
    }
    if (!ok) throw Error(exit_output, error);
    record(row, path);
}

void OutputSet::set_created_dir(const std::string& dir)
{
    created_dir_ = dir;
    const int row = new_row(dir);
    rows[row].state.store(committed_ && !outer_ ? row_kept_dir : row_dir, std::memory_order_release);
    record(row, {});
}

void OutputSet::record(int row, std::string path)
{
    if (committed_ && outer_) return outer_->record(row, std::move(path));
    entries_.push_back(row);
    if (!path.empty()) files_.push_back(std::move(path));
}

void OutputSet::commit()
{
    if (committed_) return;
    committed_ = true;
    for (int e : entries_)
        if (outer_)
            outer_->record(e, rows[e].state.load() == row_file ? rows[e].path.load() : std::string());
        else
        {
            int file = row_file, dir = row_dir;
            rows[e].state.compare_exchange_strong(file, row_kept_file);
            rows[e].state.compare_exchange_strong(dir, row_kept_dir);
        }
}

void install_interrupt_handlers()
{
    struct sigaction sa
    {
    };
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask); // the other signal waits while the handler runs
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    for (int sig : {SIGINT, SIGTERM})
    {
        struct sigaction old
        {
        };
        // A signal the parent set to be ignored (nohup, `cmd &` in a script) stays ignored.
        if (sigaction(sig, nullptr, &old) == 0 && !(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_IGN)
            continue;
        sigaction(sig, &sa, nullptr);
    }
}

} // namespace hamstrip::cli
