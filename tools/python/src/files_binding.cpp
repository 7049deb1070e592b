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
// (face_sizes, indices) tuple. New arrays over the reader's own buffers, writable.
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
    auto array = [&](const auto& v, py::ssize_t columns = 0) // writable: nothing else sees these arrays
    {
        py::array a = view(v, owner, columns);
        py::detail::array_proxy(a.ptr())->flags |= py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
        return a;
    };
    if (std::all_of(mesh->face_sizes.begin(), mesh->face_sizes.end(), [](uint32_t n) { return n == 4; }))
        return py::make_tuple(array(mesh->positions, 3), array(mesh->indices, 4));
    return py::make_tuple(array(mesh->positions, 3),
                          py::make_tuple(array(mesh->face_sizes), array(mesh->indices)));
}

// One strip of each level, coarse to fine, as `subdiv --gltf` writes them.
void write_gltf(const py::iterable& levels, const std::filesystem::path& path,
                std::optional<std::string> strategy, const std::string& mode, bool shared_vertices,
                const py::object& extras, bool timings_in_extras, double pixel_tolerance,
                double screen_height)
{
    if (mode != "strip" && mode != "triangles")
        throw py::value_error("unknown mode '" + mode + "' (strip, triangles)");
    std::vector<io::GltfLevel> out;
    for (py::handle h : levels)
    {
        if (!py::isinstance<LevelResult>(h)) throw py::type_error("levels must hold hamstrip.Level objects");
        const LevelResult& l = h.cast<const LevelResult&>();
        if (py::len(l.strips) == 0) continue; // a non-quad cage's level 0 (the CLI skips it too)
        const std::string at = "level " + std::to_string(l.level);
        if (!strategy && py::len(l.strips) > 1)
            throw py::value_error(at + " has strips of several strategies: pass strategy=");
        const std::string name = strategy ? *strategy : (*l.strips.begin()).first.cast<std::string>();
        if (!l.strips.contains(name)) throw py::value_error(at + " has no '" + name + "' strip");
        StripResult& r = l.strips[py::str(name)].cast<StripResult&>();
        io::GltfLevel& g = out.emplace_back();
        g.level = l.level;
        g.num_vertices = l.mesh.num_vertices();
        g.positions = l.mesh.positions;
        g.limit_positions = l.limit_positions;
        g.gl = r.strip.gl;
        g.triangles = r.strip.triangles;
        g.stats = r.statistics();
        if (!timings_in_extras) g.stats.erase("time_ms"); // so that two runs write the same bytes
    }
    if (out.empty()) throw py::value_error(path.string() + ": no level with a strip to write");
    io::GltfOptions o;
    o.mode = mode == "triangles" ? io::GltfMode::triangles : io::GltfMode::triangle_strip;
    o.asset_extras = extras.is_none() ? nlohmann::json::object() : from_python(extras);
    o.pixel_tolerance = pixel_tolerance;
    o.screen_height = screen_height;
    std::string problem, glb, error;
    bool written = false;
    {
        py::gil_scoped_release free_the_interpreter;
        io::set_geometric_errors(out);
        if (shared_vertices && out.back().limit_positions.empty())
            problem = "shared_vertices needs limit positions: hamstrip.levels(..., limit=True)";
        else if (shared_vertices)
        {
            o.shared_positions = out.back().limit_positions;
            for (io::GltfLevel& g : out)
                g.positions.clear();
        }
        if (problem.empty()) problem = io::gltf_glb(out, o, glb);
        if (problem.empty()) written = io::write_file_atomic(path.string(), glb, error);
    }
    if (!problem.empty()) throw py::value_error(path.string() + ": " + problem);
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
    m.def(
        "write_gltf", &write_gltf, py::arg("levels"), py::arg("path"), py::kw_only(),
        py::arg("strategy") = py::none(), py::arg("mode") = "strip", py::arg("shared_vertices") = false,
        py::arg("extras") = py::none(), py::arg("timings_in_extras") = false,
        py::arg("pixel_tolerance") = 1.0, py::arg("screen_height") = 1080.0,
        "Writes levels (coarse to fine) as a glTF LOD chain (.glb), atomically: nothing is left on failure.");
}

} // namespace hamstrip::python
