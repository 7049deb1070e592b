// The end-to-end rows of `hamstrip bench` (end_to_end.h): the CLI timed from the outside.
//
// Each run spawns this binary (/proc/self/exe) with the command line a user would type, reads
// its --json from a pipe and reaps it with wait4, whose rusage gives the child's own peak RSS;
// the wall time runs from the spawn to the reaping, so it counts the process start, the file
// reads and writes and the exit, which the core-only rows leave out. The child runs under the
// CLI's own malloc policy and file output (atomic, O_TMPFILE), exactly as a user gets them.
//
// Outputs are removed before each run, outside the timing: on this ext4 VM (mounted with
// discard), replacing a 100 MB file costs 50-270 ms of freeing the old one inside the rename,
// which a user writing a fresh output does not pay. The torus is generated once with
// `hamstrip gen torus 1000 1000`, as the issue that asked for these rows (18) prescribes.
#include "end_to_end.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace hamstrip::bench
{
namespace
{

namespace fs = std::filesystem;

double median_of(std::vector<double> v)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// A scratch directory for the inputs and outputs, removed with everything in it.
class Scratch
{
  public:
    Scratch()
    {
        std::string tmpl = (fs::temp_directory_path() / "hamstrip-bench-XXXXXX").string();
        if (!::mkdtemp(tmpl.data())) throw std::runtime_error("bench: cannot create a scratch directory");
        path_ = tmpl;
    }
    ~Scratch()
    {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }

  private:
    fs::path path_;
};

struct ChildRun
{
    int status = -1;
    std::string out, err;
    double wall_ms = 0, peak_mb = 0;
};

std::string own_executable()
{
    char buf[4096];
    const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0) throw std::runtime_error("bench: cannot find this program (/proc/self/exe)");
    return std::string(buf, size_t(n));
}

// Runs this binary with args; stdout through a pipe, stderr into a file of the scratch dir.
ChildRun run_child(const std::vector<std::string>& args, const Scratch& scratch)
{
    static const std::string exe = own_executable();
    const std::string err_path = scratch / "stderr.txt";
    int out_pipe[2];
    if (::pipe2(out_pipe, O_CLOEXEC) != 0) throw std::runtime_error("bench: pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
    posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const std::string& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);

    ChildRun r;
    pid_t pid = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const int spawned = ::posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(out_pipe[1]);
    if (spawned != 0)
    {
        ::close(out_pipe[0]);
        throw std::runtime_error("bench: cannot start " + exe);
    }
    char buf[65536];
    for (ssize_t n; (n = ::read(out_pipe[0], buf, sizeof buf)) > 0;)
        r.out.append(buf, size_t(n));
    ::close(out_pipe[0]);
    rusage usage{};
    while (::wait4(pid, &r.status, 0, &usage) < 0 && errno == EINTR)
    {
    }
    r.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    r.peak_mb = double(usage.ru_maxrss) / 1024.0; // KiB on Linux
    std::ifstream err(err_path);
    std::getline(err, r.err);
    return r;
}

std::string joined(const std::vector<std::string>& args)
{
    std::string s;
    for (const std::string& a : args)
        s += (s.empty() ? "" : " ") + a;
    return s;
}

uint64_t bytes_under(const std::string& path)
{
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) return fs::file_size(path, ec);
    uint64_t n = 0;
    if (fs::is_directory(path, ec))
        for (const auto& e : fs::recursive_directory_iterator(path, ec))
            if (e.is_regular_file(ec)) n += e.file_size(ec);
    return n;
}

void remove_outputs(const std::vector<std::string>& outputs)
{
    std::error_code ec;
    for (const std::string& o : outputs)
        fs::remove_all(o, ec);
    ::sync(); // the removed blocks are freed now, not during the next run
}

// subdiv: the core's own time over every level (refinement with its checks, connectivity, strip).
double subdiv_core_ms(const nlohmann::json& j)
{
    double ms = 0;
    for (const nlohmann::json& level : j.at("levels"))
    {
        const nlohmann::json& t = level.at("time_ms");
        for (const char* k : {"refine_total", "connectivity", "strip"})
            if (t.contains(k)) ms += t[k].get<double>();
    }
    return ms;
}

// Times one command line reps times. shown: the command as the report prints it.
EndToEndRow time_command(const std::string& shown, const std::vector<std::string>& args,
                         const std::string& input, const std::vector<std::string>& outputs, unsigned reps,
                         const Scratch& scratch)
{
    EndToEndRow row;
    row.command = shown;
    row.input = fs::path(input).filename().string();
    row.input_bytes = bytes_under(input);
    std::vector<nlohmann::json> reports;
    std::vector<double> core, written;
    for (unsigned i = 0; i < reps; ++i)
    {
        remove_outputs(outputs);
        std::fprintf(stderr, "bench: end to end: %s (run %u of %u)\n", shown.c_str(), i + 1, reps);
        const ChildRun r = run_child(args, scratch);
        if (!WIFEXITED(r.status) || WEXITSTATUS(r.status) != 0)
            throw std::runtime_error("bench: `hamstrip " + joined(args) + "` failed" +
                                     (r.err.empty() ? std::string() : ": " + r.err));
        row.wall_ms.push_back(r.wall_ms);
        row.peak_mb.push_back(r.peak_mb);
        reports.push_back(nlohmann::json::parse(r.out));
        if (reports.back().contains("levels")) core.push_back(subdiv_core_ms(reports.back()));
        uint64_t bytes = 0;
        for (const std::string& o : outputs)
            bytes += bytes_under(o);
        written.push_back(double(bytes));
    }
    remove_outputs(outputs);
    row.output_bytes = uint64_t(median_of(written));
    row.core_ms = median_of(core);
    // Stage medians: strip's "time_ms" is an object of stages, subdiv's the total.
    const nlohmann::json& first = reports.front().at("time_ms");
    if (first.is_object())
    {
        row.time_ms = nlohmann::json::object();
        for (const auto& [key, value] : first.items())
        {
            std::vector<double> v;
            for (const nlohmann::json& rep : reports)
                v.push_back(rep.at("time_ms").at(key).get<double>());
            row.time_ms[key] = median_of(v);
        }
    }
    else
    {
        std::vector<double> v;
        for (const nlohmann::json& rep : reports)
            v.push_back(rep.at("time_ms").get<double>());
        row.time_ms = {{"total", median_of(v)}};
    }
    return row;
}

} // namespace

EndToEnd run_end_to_end(const std::string& models_dir, unsigned reps)
{
    EndToEnd e;
    Scratch scratch;
    const std::string torus = scratch / "torus1000.obj";
    const ChildRun gen = run_child({"gen", "torus", "1000", "1000", "-o", torus}, scratch);
    if (!WIFEXITED(gen.status) || WEXITSTATUS(gen.status) != 0)
        throw std::runtime_error("bench: `hamstrip gen torus 1000 1000` failed: " + gen.err);
    const std::string tris = scratch / "out.tris.obj", strip = scratch / "out.strip",
                      glb = scratch / "out.glb";
    e.rows.push_back(time_command("strip IN --json", {"strip", torus, "--json"}, torus, {}, reps, scratch));
    e.rows.push_back(time_command("strip IN -o OUT.tris.obj --strip OUT.strip --json",
                                  {"strip", torus, "-o", tris, "--strip", strip, "--json"}, torus,
                                  {tris, strip}, reps, scratch));
    e.rows.push_back(time_command("strip IN --gltf OUT.glb --json", {"strip", torus, "--gltf", glb, "--json"},
                                  torus, {glb}, reps, scratch));
    std::error_code ec;
    fs::remove(torus, ec);

    const std::string blub = (fs::path(models_dir) / "keenan_blub_quadrangulated.obj").string();
    if (!fs::is_regular_file(blub, ec))
    {
        e.notes.push_back("subdiv rows skipped: " + blub + " is absent (they need ../shared/models)");
        return e;
    }
    const std::string dir = scratch / "levels";
    const std::vector<std::string> base = {"subdiv", blub, "--levels", "5", "--fine", "hier", "--json"};
    auto with = [&](std::vector<std::string> extra)
    {
        std::vector<std::string> a = base;
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    e.rows.push_back(time_command("subdiv IN --levels 5 --fine hier --json", base, blub, {}, reps, scratch));
    e.rows.push_back(time_command("subdiv IN --levels 5 --fine hier -o DIR --json", with({"-o", dir}), blub,
                                  {dir}, reps, scratch));
    e.rows.push_back(time_command("subdiv IN --levels 5 --fine hier --gltf OUT.glb --json",
                                  with({"--gltf", glb}), blub, {glb}, reps, scratch));
    return e;
}

} // namespace hamstrip::bench
