// Shared pieces of the hamstrip CLI: exit codes, the one-line error type, timers, and loading a
// mesh file into a validated quad mesh.
#pragma once

#include <hamstrip/hamstrip.h>
#include <hamstrip/poly_mesh.h>
#include <hamstrip/strip_hierarchy.h>

#include <io/text_buffer.h>

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>

namespace hamstrip::cli
{

// Exit codes, documented in docs/cli.md and docs/errors.md. Distinct per failure class.
enum Exit : int
{
    exit_ok = 0,
    exit_usage = 1,     // bad command line
    exit_input = 2,     // input file missing, unreadable or malformed
    exit_topology = 3,  // the mesh is readable but its topology is unsupported
    exit_output = 4,    // an output file could not be written
    exit_invalid = 5,   // verify: the strip is not a valid single cover
    exit_internal = 6,  // a bug: an invariant failed
    exit_too_large = 7, // the job would exceed --max-faces
};

// Thrown by commands; main prints "hamstrip: error: <message>" and exits with `code`.
struct Error : std::runtime_error
{
    int code;
    Error(int c, const std::string& what) : std::runtime_error(what), code(c) {}
};

class Timer
{
  public:
    Timer() : start_(std::chrono::steady_clock::now()) {}
    double ms() const
    {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    }
    double lap()
    {
        const auto now = std::chrono::steady_clock::now();
        const double r = std::chrono::duration<double, std::milli>(now - start_).count();
        start_ = now;
        return r;
    }

  private:
    std::chrono::steady_clock::time_point start_;
};

// Reads any mesh file OpenMesh reads; throws Error(exit_input) with "FILE: problem".
PolyMesh load_mesh(const std::string& path);

// Builds and validates the quad connectivity; throws Error(exit_topology) naming the file
// and the first offending element. `hint` is appended (e.g. the flag that would help).
QuadMesh to_quad_mesh(const std::string& path, const PolyMesh& mesh);

// Input policies (docs/errors.md): results a user may want instead of an error.
struct InputPolicy
{
    bool subdivide_first = false; // non-quad input goes through one Catmull-Clark level first
    bool components_each = false; // one strip per connected component
};

// Applies --subdivide-first: a mesh with any non-quad face is replaced by its Catmull-Clark
// level 1 (OpenSubdiv), which is all quads. Quad meshes are returned unchanged. Throws
// Error(exit_topology) if the cage cannot be refined.
PolyMesh apply_subdivide_first(const std::string& path, PolyMesh mesh, const InputPolicy& policy);

// The exit code of a StripHierarchy failure (strip_hierarchy.h).
int hierarchy_exit(subdiv::HierarchyError e);

// Splits a mesh into its connected components (through shared edges) when --components each
// is set and there is more than one; otherwise returns the mesh alone. Each part keeps every
// vertex (indices unchanged), so strips of the parts index the input's vertex buffer.
std::vector<PolyMesh> apply_components(const PolyMesh& mesh, const InputPolicy& policy);

// The file name of part k of n: "out.strip" -> "out.k.strip" when n > 1, unchanged otherwise.
std::string part_path(const std::string& path, size_t k, size_t n);

// Writes `content` atomically; throws Error(exit_output). Refuses to overwrite `input`.
void write_output(const std::string& path, const std::string& content, const std::string& input);

// The same for a text formatted block by block into the sink (io::stream_obj_text, say), so that
// no whole text is built in memory. Throws Error(exit_output).
void stream_output(const std::string& path, const std::string& input,
                   const std::function<bool(const io::TextSink&)>& produce);

} // namespace hamstrip::cli
