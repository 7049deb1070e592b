// Shared CLI steps: loading a mesh file, validating it as a quad mesh, atomic output.
#include "cli_common.h"
#include "output_set.h"

#include <io/mesh_reader.h>

#include <hamstrip/strip_hierarchy.h>

#include <algorithm>
#include <filesystem>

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
    if (d.status == Status::not_quad)
        hint = " (use --subdivide-first to strip its Catmull-Clark level 1, or `hamstrip subdiv`)";
    if (d.status == Status::disconnected) hint = " (use --components each for one strip per component)";
    throw Error(exit_topology, path + ": " + d.message() + hint);
}

PolyMesh apply_subdivide_first(const std::string& path, PolyMesh mesh, const InputPolicy& policy)
{
    if (!policy.subdivide_first ||
        std::all_of(mesh.face_sizes.begin(), mesh.face_sizes.end(), [](uint32_t n) { return n == 4; }))
        return mesh;
    subdiv::HierarchyOptions options;
    options.levels = 1;
    options.strips = false;
    subdiv::StripHierarchy h(std::move(mesh), options);
    while (h.next() && h.level().level < 1)
    {
    }
    if (!h.ok()) throw Error(hierarchy_exit(h.error()), path + ": " + h.message());
    return std::move(h.level().mesh);
}

int hierarchy_exit(subdiv::HierarchyError e)
{
    switch (e)
    {
    case subdiv::HierarchyError::invalid_cage:
        return exit_topology;
    case subdiv::HierarchyError::too_large:
        return exit_too_large;
    case subdiv::HierarchyError::bad_options:
        return exit_usage;
    default:
        return exit_internal;
    }
}

std::vector<PolyMesh> apply_components(const PolyMesh& mesh, const InputPolicy& policy)
{
    std::vector<PolyMesh> parts;
    std::vector<uint32_t> component;
    const uint32_t n = policy.components_each ? face_components(mesh.face_sizes, mesh.indices, component) : 1;
    if (n <= 1)
    {
        parts.push_back(mesh);
        return parts;
    }
    parts.resize(n);
    size_t o = 0;
    for (uint32_t f = 0; f < mesh.num_faces(); ++f)
    {
        PolyMesh& p = parts[component[f]];
        const uint32_t size = mesh.face_sizes[f];
        p.face_sizes.push_back(size);
        p.indices.insert(p.indices.end(), mesh.indices.begin() + long(o),
                         mesh.indices.begin() + long(o + size));
        o += size;
    }
    for (PolyMesh& p : parts)
        p.positions = mesh.positions;
    return parts;
}

std::string part_path(const std::string& path, size_t k, size_t n)
{
    if (n <= 1) return path;
    const std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + "." + std::to_string(k) + p.extension().string()))
        .string();
}

void write_output(const std::string& path, const std::string& content, const std::string& input)
{
    // Into the run's output set, so that a failure or SIGINT/SIGTERM removes it with the rest.
    if (OutputSet* set = OutputSet::innermost()) return set->write(path, content, input);
    OutputSet single; // outside any set (not the CLI's own path): one file, kept at once
    single.write(path, content, input);
    single.commit();
}

void stream_output(const std::string& path, const std::string& input,
                   const std::function<bool(const io::TextSink&)>& produce)
{
    if (OutputSet* set = OutputSet::innermost()) return set->stream(path, input, produce);
    OutputSet single;
    single.stream(path, input, produce);
    single.commit();
}

} // namespace hamstrip::cli
