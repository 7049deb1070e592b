// hamstrip.read_mesh and hamstrip.write_gltf: mesh files in and glTF LOD chains out through the
// tools' own reader and writer (tools/io), so that both refuse what the CLI refuses, in its words.
#include "bindings.h"

#include <io/atomic_file.h>
#include <io/gltf_writer.h>
#include <io/mesh_reader.h>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

namespace hamstrip::python
{
namespace
{

// (vertices (V,3) float64, faces): faces (F,4) uint32 when every face is a quad, else a
// (face_sizes, indices) tuple: read-only views of the mesh the reader returned.
py::tuple read_mesh(const std::filesystem::path& path)
{
    io::ReadResult r;
    {
        py::gil_scoped_release free_the_interpreter;
        r = io::read_mesh(path.string());
    }
    if (!r.ok) throw py::value_error(r.message);
    auto* mesh = new PolyMesh(std::move(r.mesh));
    const py::capsule owner(mesh, [](void* p) { delete static_cast<PolyMesh*>(p); });
    const py::array vertices = view(mesh->positions, owner, 3);
    if (std::all_of(mesh->face_sizes.begin(), mesh->face_sizes.end(), [](uint32_t n) { return n == 4; }))
        return py::make_tuple(vertices, view(mesh->indices, owner, 4));
    return py::make_tuple(vertices,
                          py::make_tuple(view(mesh->face_sizes, owner), view(mesh->indices, owner)));
}

// One strip of each level, coarse to fine, as `subdiv --gltf` writes them (the strips chosen and
// the extras encoded by hamstrip.write_gltf in __init__.py).
void write_gltf(const std::vector<std::pair<const LevelResult*, StripResult*>>& levels,
                const std::string& path, const std::string& mode, bool shared_vertices,
                const std::string& extras, bool timings_in_extras, double pixel_tolerance,
                double screen_height)
{
    if (mode != "strip" && mode != "triangles")
        throw py::value_error("unknown mode '" + mode + "' (strip, triangles)");
    std::vector<io::GltfLevel> out;
    for (const auto& [l, r] : levels)
    {
        io::GltfLevel& g = out.emplace_back();
        g.level = l->level;
        g.num_vertices = l->mesh.num_vertices();
        g.positions = l->mesh.positions;
        g.limit_positions = l->limit_positions;
        g.gl = r->strip.gl;
        g.triangles = r->strip.triangles;
        g.stats = r->statistics();
        if (!timings_in_extras) g.stats.erase("time_ms"); // so that two runs write the same bytes
    }
    io::GltfOptions o;
    o.mode = mode == "triangles" ? io::GltfMode::triangles : io::GltfMode::triangle_strip;
    o.asset_extras = nlohmann::json::parse(extras);
    o.pixel_tolerance = pixel_tolerance;
    o.screen_height = screen_height;
    std::string problem, glb, error;
    bool written = false;
    {
        py::gil_scoped_release free_the_interpreter;
        io::set_geometric_errors(out);
        if (shared_vertices) // with the finest level's limit positions (hamstrip.write_gltf checks)
        {
            o.shared_positions = out.back().limit_positions;
            for (io::GltfLevel& g : out)
                g.positions.clear();
        }
        problem = io::gltf_glb(out, o, glb);
        if (problem.empty()) written = io::write_file_atomic(path, glb, error);
    }
    if (!problem.empty()) throw py::value_error(path + ": " + problem);
    if (!written)
    {
        PyErr_SetString(PyExc_OSError, error.c_str());
        throw py::error_already_set();
    }
}

} // namespace

void register_files(py::module_& m)
{
    m.def("read_mesh", &read_mesh, py::arg("path"),
          "(vertices, faces) of a mesh file (OBJ, OFF, PLY, STL, OM); ValueError with the CLI's message.");
    m.def("_write_gltf", &write_gltf);
}

} // namespace hamstrip::python
