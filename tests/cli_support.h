// Running the hamstrip CLI from tests: a scratch directory, the command's exit code (never a
// signal), its stdout and stderr.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace clitest
{

namespace fs = std::filesystem;


struct Run
{
    int code = -1;
    std::string out, err;
};

inline std::string slurp(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A scratch directory per test case, removed afterwards.
struct TempDir
{
    fs::path path;
    TempDir()
    {
        path = fs::temp_directory_path() / ("hamstrip-cli-" + std::to_string(::getpid()) + "-" +
                                            std::to_string(reinterpret_cast<uintptr_t>(this)));
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    fs::path operator/(const std::string& name) const { return path / name; }
};

inline Run run_cli(const std::string& args, const TempDir& dir)
{
    const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
    // "--as-nobody " in front runs the CLI as user nobody (for permission tests under root).
    std::string rest = args, prefix;
    if (rest.rfind("--as-nobody ", 0) == 0)
    {
        prefix = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
        rest = rest.substr(12);
    }
    const std::string cmd = prefix + "'" + HAMSTRIP_CLI + "' " + rest + " >'" + out.string() + "' 2>'" +
                            err.string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    Run r;
    REQUIRE(WIFEXITED(status)); // never a signal
    r.code = WEXITSTATUS(status);
    r.out = slurp(out);
    r.err = slurp(err);
    fs::remove(out);
    fs::remove(err);
    return r;
}

inline void write_text(const fs::path& p, const std::string& text)
{
    std::ofstream(p, std::ios::binary) << text;
}

inline size_t lines(const std::string& s)
{
    return size_t(std::count(s.begin(), s.end(), '\n'));
}


// FNV-1a of a file's bytes: inputs must be unchanged by any run.
inline uint64_t checksum(const fs::path& p)
{
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : slurp(p))
        h = (h ^ c) * 1099511628211ull;
    return h;
}

} // namespace clitest
