// Fault test of interrupted runs (issue 23): `hamstrip subdiv -o DIR` (two strategies, 15 files)
// and `hamstrip strip -o --strip --gltf`, stopped by SIGINT, SIGTERM or SIGKILL at random points,
// leave no temporary or hidden file, only complete outputs, and the input untouched, and exit
// 130, 143 or by signal 9.
//
// Each command first runs to the end once: its files are checked for form (a .strip passes
// `hamstrip verify`, an .obj loads, a .glb's header length is its size) and remembered by
// checksum. Every file an interrupted run leaves must then be one of those names with the same
// bytes, i.e. complete. Kill points are drawn with a fixed seed over the uninterrupted run's
// duration, counted from the moment the process has its signal handlers (so none lands in the
// dynamic loader). Counts: 20 kills in all (8 + 2 per command, the 2 with the named-temporary
// fallback forced by HAMSTRIP_NO_O_TMPFILE=1); 10 with smaller meshes under the sanitizers.
#include "cli_support.h"

#include <io/mesh_reader.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <functional>
#include <map>
#include <random>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace
{

using namespace clitest;
using Clock = std::chrono::steady_clock;

#ifdef HAMSTRIP_TESTS_SANITIZED
constexpr bool sanitized = true; // everything runs ~3x slower: smaller meshes, fewer kills
#else
constexpr bool sanitized = false;
#endif

// How a child ended: its exit code, or the signal that killed it.
struct Ended
{
    bool signaled = false;
    int code = -1;
};

// Starts the CLI with stdout to /dev/null and stderr to err_path, with SIGINT and SIGTERM at their
// default actions and unblocked whatever the test runner set (a SIG_IGN would be inherited).
pid_t spawn(const std::vector<std::string>& args, const fs::path& err_path, bool named_fallback)
{
    std::vector<std::string> argv_text = {HAMSTRIP_CLI};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<std::string> env_text;
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, "HAMSTRIP_NO_O_TMPFILE=", 22) != 0) env_text.push_back(*e);
    if (named_fallback) env_text.push_back("HAMSTRIP_NO_O_TMPFILE=1");
    std::vector<char*> argv, envp;
    for (std::string& s : argv_text)
        argv.push_back(s.data());
    argv.push_back(nullptr);
    for (std::string& s : env_text)
        envp.push_back(s.data());
    envp.push_back(nullptr);
    const std::string err = err_path.string();

    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0)
    {
        // Only async-signal-safe calls between fork and exec.
        struct sigaction dfl
        {
        };
        dfl.sa_handler = SIG_DFL;
        ::sigaction(SIGINT, &dfl, nullptr);
        ::sigaction(SIGTERM, &dfl, nullptr);
        sigset_t none;
        sigemptyset(&none);
        ::sigprocmask(SIG_SETMASK, &none, nullptr);
        const int in = ::open("/dev/null", O_RDONLY), out = ::open("/dev/null", O_WRONLY),
                  e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (in < 0 || out < 0 || e < 0) _exit(126);
        ::dup2(in, 0);
        ::dup2(out, 1);
        ::dup2(e, 2);
        ::execve(argv[0], argv.data(), envp.data());
        _exit(127);
    }
    return pid;
}

// Waits until the child runs hamstrip (Name, so not the test's forked copy, which has Catch's
// handlers) and has caught SIGINT and SIGTERM (SigCgt in /proc/PID/status), or has exited.
void wait_for_handlers(pid_t pid)
{
    const uint64_t want = (uint64_t(1) << (SIGINT - 1)) | (uint64_t(1) << (SIGTERM - 1));
    const auto deadline = Clock::now() + std::chrono::seconds(30);
    while (Clock::now() < deadline)
    {
        std::ifstream status("/proc/" + std::to_string(pid) + "/status");
        std::string line;
        bool zombie = !status, cli = false;
        while (std::getline(status, line))
        {
            if (line.rfind("Name:", 0) == 0)
                cli = line.find("hamstrip") != std::string::npos &&
                      line.find("hamstrip_tests") == std::string::npos;
            if (line.rfind("State:", 0) == 0 && line.find('Z') != std::string::npos) zombie = true;
            if (cli && line.rfind("SigCgt:", 0) == 0 &&
                (std::stoull(line.substr(7), nullptr, 16) & want) == want)
                return;
        }
        if (zombie) return;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    FAIL("the CLI did not install its signal handlers within 30 s");
}

Ended wait_exit(pid_t pid)
{
    const auto deadline = Clock::now() + std::chrono::seconds(120);
    int status = 0;
    while (::waitpid(pid, &status, WNOHANG) == 0)
    {
        if (Clock::now() > deadline)
        {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            FAIL("the CLI did not end within 120 s of the signal");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (WIFSIGNALED(status)) return {true, WTERMSIG(status)};
    return {false, WEXITSTATUS(status)};
}

// A .glb is complete when its header's total length (bytes 8-11, little-endian) is its size.
bool glb_complete(const fs::path& p)
{
    const std::string bytes = slurp(p);
    if (bytes.size() < 12 || bytes.compare(0, 4, "glTF") != 0) return false;
    uint32_t length = 0;
    for (int i = 3; i >= 0; --i)
        length = (length << 8) | uint8_t(bytes[size_t(8 + i)]);
    return length == bytes.size();
}

// One command under test: its arguments, the directory only its outputs may appear in, its
// input, and for each .strip output the mesh `verify` checks it against.
struct Job
{
    std::string name;
    std::vector<std::string> args;
    fs::path out_dir;
    fs::path input;
    bool out_dir_is_made = false; // subdiv creates its -o directory; strip writes into an existing one
    std::function<fs::path(const std::string& strip_name, const fs::path& reference_dir)> strip_mesh;
};

std::vector<std::string> names_in(const fs::path& dir)
{
    std::vector<std::string> names;
    std::error_code ec;
    if (fs::is_directory(dir, ec))
        for (const auto& e : fs::directory_iterator(dir))
            names.push_back(e.path().filename().string());
    return names;
}

void clear_outputs(const Job& job)
{
    if (job.out_dir_is_made)
        fs::remove_all(job.out_dir);
    else
        for (const std::string& n : names_in(job.out_dir))
            fs::remove_all(job.out_dir / n);
}

const char* signal_name(int sig)
{
    return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGKILL";
}

// Runs job to the end, checks each output's form, and returns its duration and file checksums.
std::map<std::string, uint64_t> reference_run(const Job& job, const TempDir& dir, double& seconds)
{
    clear_outputs(job);
    const pid_t pid = spawn(job.args, dir / "stderr.txt", false);
    wait_for_handlers(pid); // timed from here, as the kill points are (ASan's start-up is long)
    const auto start = Clock::now();
    const Ended end = wait_exit(pid);
    seconds = std::chrono::duration<double>(Clock::now() - start).count();
    INFO(job.name << ": " << slurp(dir / "stderr.txt"));
    REQUIRE(!end.signaled);
    REQUIRE(end.code == 0);
    const fs::path reference = dir / (job.name + "-reference");
    fs::remove_all(reference);
    fs::copy(job.out_dir, reference);
    std::map<std::string, uint64_t> sums;
    for (const std::string& n : names_in(reference))
    {
        const fs::path p = reference / n;
        INFO(p.string());
        sums[n] = checksum(p);
        const std::string ext = p.extension().string();
        if (ext == ".strip")
            CHECK(run_cli("verify '" + job.strip_mesh(n, reference).string() + "' '" + p.string() + "'", dir)
                      .code == 0);
        else if (ext == ".obj")
            CHECK(hamstrip::io::read_mesh(p.string()).ok);
        else if (ext == ".glb")
            CHECK(glb_complete(p));
        else
            FAIL("unexpected output " << n);
    }
    return sums;
}

// The finished run once, then kills + fallback_kills interrupted ones, each checked as the file
// comment says.
void interrupt_runs(const Job& job, const TempDir& dir, int kills, int fallback_kills, uint32_t seed)
{
    double seconds = 0;
    const std::map<std::string, uint64_t> reference = reference_run(job, dir, seconds);
    REQUIRE(reference.size() >= 3);
    const uint64_t input_sum = checksum(job.input);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> at(0.03, 0.97);
    int interrupted = 0;
    for (int k = 0; k < kills + fallback_kills; ++k)
    {
        const bool fallback = k >= kills; // SIGKILL leaves a named temporary by design: not tried there
        const int sig =
            fallback ? (k % 2 ? SIGTERM : SIGINT) : std::array{SIGINT, SIGTERM, SIGKILL}[size_t(k % 3)];
        const double delay = at(rng) * seconds;
        clear_outputs(job);
        INFO(job.name << ": " << signal_name(sig) << " after " << int(delay * 1000) << " ms of a "
                      << int(seconds * 1000) << " ms run" << (fallback ? ", named temporaries" : ""));
        const pid_t pid = spawn(job.args, dir / "stderr.txt", fallback);
        wait_for_handlers(pid);
        std::this_thread::sleep_for(std::chrono::duration<double>(delay));
        ::kill(pid, sig);
        const Ended end = wait_exit(pid);
        const std::string err = slurp(dir / "stderr.txt");
        INFO("stderr: " << err);

        // Only complete final names: nothing hidden, no temporary, each file the finished run's bytes.
        const std::vector<std::string> left = names_in(job.out_dir);
        for (const std::string& n : left)
        {
            INFO("left behind: " << n);
            CHECK(n[0] != '.');
            CHECK(n.find(".tmp") == std::string::npos);
            REQUIRE(reference.count(n) == 1);
            CHECK(checksum(job.out_dir / n) == reference.at(n));
        }
        CHECK(checksum(job.input) == input_sum);
        if (!end.signaled && end.code == 0)
        {
            CHECK(left.size() == reference.size()); // it had finished before the signal came
            continue;
        }
        ++interrupted;
        if (sig == SIGKILL)
        {
            CHECK(end.signaled);
            CHECK(end.code == SIGKILL);
            continue;
        }
        CHECK_FALSE(end.signaled);
        CHECK(end.code == (sig == SIGINT ? 130 : 143));
        // One line on stderr says what was removed and kept; an interrupted run keeps nothing.
        size_t said = 0;
        for (size_t at_ = err.find("interrupted by"); at_ != std::string::npos;
             at_ = err.find("interrupted by", at_ + 1))
            ++said;
        CHECK(said == 1);
        const size_t from = err.rfind('\n', err.size() >= 2 ? err.size() - 2 : 0);
        const std::string last = err.substr(from == std::string::npos ? 0 : from + 1);
        CHECK(last.rfind(std::string("hamstrip: interrupted by ") + signal_name(sig), 0) == 0);
        if (last.find("no output") != std::string::npos) CHECK(left.empty());
    }
    INFO(job.name << ": " << interrupted << " of " << kills + fallback_kills << " runs interrupted");
    CHECK(interrupted * 2 >= kills + fallback_kills); // most kill points land inside the run
}

// An n x n torus from `hamstrip gen`, the input of a job.
fs::path torus(const TempDir& dir, int n)
{
    const fs::path input = dir / "torus.obj";
    const std::string size = std::to_string(n) + " " + std::to_string(n);
    REQUIRE(run_cli("gen torus " + size + " -o '" + input.string() + "'", dir).code == 0);
    return input;
}

} // namespace

TEST_CASE("interrupt: subdiv -o DIR stopped by SIGINT, SIGTERM or SIGKILL leaves only complete levels",
          "[cli][interrupt]")
{
    TempDir dir;
    const fs::path input = torus(dir, sanitized ? 50 : 100), levels = dir / "levels";
    const Job job{
        "subdiv",
        {"subdiv", input.string(), "--levels", "2", "--fine", "hier,parallel", "-o", levels.string()},
        levels,
        input,
        true,
        [](const std::string& strip, const fs::path& reference)
        {
            return reference / (strip.substr(0, strip.find('.')) + ".obj"); // level-L.TAG.strip
        }};
    interrupt_runs(job, dir, sanitized ? 4 : 8, sanitized ? 1 : 2, 23);
}

TEST_CASE(
    "interrupt: strip -o --strip --gltf stopped by SIGINT, SIGTERM or SIGKILL leaves only complete files",
    "[cli][interrupt]")
{
    TempDir dir;
    const fs::path input = torus(dir, sanitized ? 200 : 400);
    fs::create_directories(dir / "out");
    const std::string out = (dir / "out" / "torus").string();
    const Job job{
        "strip",
        {"strip", input.string(), "-o", out + ".obj", "--strip", out + ".strip", "--gltf", out + ".glb"},
        dir / "out",
        input,
        false,
        [input](const std::string&, const fs::path&) { return input; }};
    interrupt_runs(job, dir, sanitized ? 4 : 8, sanitized ? 1 : 2, 2023);
}
