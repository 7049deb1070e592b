// Shared CLI steps: loading a mesh file, validating it as a quad mesh, atomic output.
#include "cli_common.h"

#include <io/atomic_file.h>
#include <io/mesh_reader.h>

namespace hamstrip::cli
{

PolyMesh load_mesh(const std::string& path)
{
    io::ReadResult r = io::read_mesh(path);
    if (!r.ok) throw Error(exit_input, r.message);
    return std::move(r.mesh);
}

QuadMesh to_quad_mesh(const std::string& path, const PolyMesh& mesh)
{
    QuadMesh q;
    const Diagnostic d = build_quad_mesh(mesh.num_vertices(), mesh.face_sizes, mesh.indices, q);
    if (d.ok()) return q;
    std::string hint;
    if (d.status == Status::not_quad) hint = " (use `hamstrip subdiv` to strip a non-quad cage from level 1)";
    throw Error(exit_topology, path + ": " + d.message() + hint);
}

void write_output(const std::string& path, const std::string& content, const std::string& input)
{
    std::string error;
    const std::string inputs[1] = {input};
    const std::span<const std::string> in = input.empty() ? std::span<const std::string>() : inputs;
    if (!io::write_file_atomic(path, content, error, in)) throw Error(exit_output, error);
}

} // namespace hamstrip::cli
