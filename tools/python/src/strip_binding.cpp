// hamstrip.strip, hamstrip.Strip, hamstrip.verify and hamstrip.fifo_acmr: one Hamiltonian strip
// of a closed quad mesh through the core, its arrays handed out as read-only numpy views.
#include "bindings.h"

#include <heap_policy.h>

#include <pybind11/stl.h>

namespace hamstrip::python
{

const nlohmann::json& StripResult::statistics()
{
    if (!mesh) return stats;
    // The analysis stage of `strip --json`, run when first asked for, so that strip() spends
    // only what the core's own callers spend.
    const auto t = std::chrono::steady_clock::now();
    const MeshReport report = analyze_mesh(*mesh);
    add_diagonal_statistics(*mesh, chosen);
    times.analysis = ms_since(t);
    times.total = times.connectivity + times.analysis + times.split + times.strip;
    stats = {{"input", nullptr},
             {"mesh", cli::mesh_json(report)},
             {"diagonals", // cmd_strip.cpp's diagonals_json
              {{"components", chosen.components},
               {"min_flip_set", chosen.min_flip_set},
               {"flip_candidates", chosen.flip_candidates},
               {"fell_back", chosen.fell_back}}},
             {"strip", cli::strip_json(cli::summarize(strip, chosen.split, chosen.name))},
             {"time_ms", cli::times_json(times)}};
    mesh.reset();
    return stats;
}

namespace
{

using Clock = std::chrono::steady_clock;

std::unique_ptr<StripResult> make_strip(py::handle faces, const std::string& strategy, uint32_t cache_size,
                                        uint64_t seed, std::optional<uint32_t> num_vertices,
                                        const std::string& traversal)
{
    if (!is_strategy(strategy))
        throw py::value_error("unknown strategy '" + strategy + "' (" +
                              py::str(", ").attr("join")(strategy_names()).cast<std::string>() + ")");
    check_cache_size(cache_size, 4096); // the CLI's --cache-size range
    if (traversal != "spiral" && traversal != "input")
        throw py::value_error("unknown traversal '" + traversal + "' (spiral, input)");
    const Faces f = faces_in(faces, num_vertices);
    auto r = std::make_unique<StripResult>();
    r->mesh = std::make_unique<QuadMesh>();
    const StrategyOptions options{strategy, seed, cache_size,
                                  traversal == "input" ? Traversal::input : Traversal::spiral};
    Diagnostic d;
    MeshStrip job;
    std::string problem;
    {
        py::gil_scoped_release free_the_interpreter;
        const Clock::time_point t = Clock::now();
        d = f.build(*r->mesh);
        r->times.connectivity = ms_since(t);
        if (d.ok()) problem = strip_mesh(*r->mesh, options, job); // the strategy, the split, the walk
    }
    if (!d.ok()) throw py::value_error(d.message());
    if (!problem.empty()) throw std::runtime_error("internal error: " + problem);
    r->times.split = job.split_ms, r->times.strip = job.strip_ms;
    r->chosen = std::move(job.chosen), r->strip = std::move(job.strip);
    return r;
}

// hamstrip.verify (in __init__.py) takes a Strip or a (generalized, swaps[, gl]) tuple apart.
std::string verify(py::handle faces, py::handle generalized, py::handle swaps, py::handle gl,
                   std::optional<uint32_t> num_vertices)
{
    const Indices g = indices_in(generalized, "generalized"),
                  l = gl.is_none() ? Indices{} : indices_in(gl, "gl");
    const auto s = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(swaps);
    if (!s) throw py::type_error("swaps must be an array of 0/1 or booleans");
    const Faces f = faces_in(faces, num_vertices);
    QuadMesh mesh;
    Diagnostic d;
    std::string problem;
    {
        py::gil_scoped_release free_the_interpreter;
        d = f.build(mesh);
        if (d.ok()) problem = verify_strip(mesh, g.values, {s.data(), size_t(s.size())}, l.values, true);
    }
    if (!d.ok()) throw py::value_error(d.message());
    return problem;
}

double acmr(std::span<const uint32_t> triangles, uint32_t num_vertices, uint32_t k)
{
    check_cache_size(k, invalid_index - 1);
    py::gil_scoped_release free_the_interpreter;
    return fifo_acmr(triangles, num_vertices, k);
}

const Strip& strip_of(py::handle self)
{
    return self.cast<const StripResult&>().strip;
}

} // namespace

void register_strip(py::module_& m)
{
    using R = StripResult;
    py::class_<R>(m, "Strip",
                  "One closed Hamiltonian triangle strip (docs/python.md); arrays are read-only views.")
        .def_property_readonly("triangles", [](py::handle h) { return view(strip_of(h).triangles, h, 3); })
        .def_property_readonly("generalized", [](py::handle h) { return view(strip_of(h).generalized, h); })
        .def_property_readonly("swaps", [](py::handle h) { return view(strip_of(h).swaps, h, 0, "?"); })
        .def_property_readonly("gl", [](py::handle h) { return view(strip_of(h).gl, h); })
        .def_property_readonly("triangle_ids", [](py::handle h) { return view(strip_of(h).triangle_ids, h); })
        .def_property_readonly("bits", [](py::handle h) { return view(h.cast<const R&>().chosen.bits, h); })
        .def_property_readonly("closed", [](const R& r) { return r.strip.closed; })
        .def_property_readonly("num_vertices", [](const R& r) { return r.strip.num_vertices; })
        .def_property_readonly("strategy", [](const R& r) { return r.chosen.name; })
        .def_property_readonly("stats", [](R& r) { return to_python(r.statistics()); })
        .def(
            "acmr", [](const R& r, uint32_t k) { return acmr(r.strip.triangles, r.strip.num_vertices, k); },
            py::arg("k"), "Average cache miss ratio under a FIFO vertex cache of k entries.")
        .def("__len__", [](const R& r) { return r.strip.num_triangles(); });

    m.def("strip", &make_strip, py::arg("faces"), py::arg("strategy") = "default", py::arg("cache_size") = 16,
          py::arg("seed") = 1, py::kw_only(), py::arg("num_vertices") = py::none(),
          py::arg("traversal") = "spiral",
          "One closed Hamiltonian strip of a closed, connected, manifold quad mesh.");
    m.def("_verify", &verify);
    m.attr("strategies") = strategy_names();
    m.def("keep_freed_memory", &cli::keep_freed_memory,
          "From now on this process keeps the memory it frees (glibc), as the CLI does: on a large mesh new "
          "pages can cost more than the strip. It holds for the process's lifetime; RSS stays at its peak.");
    m.def(
        "fifo_acmr",
        [](py::handle triangles, uint32_t k, std::optional<uint32_t> num_vertices)
        {
            const Indices t = indices_in(triangles, "triangles");
            if (t.values.size() % 3)
                throw py::value_error("triangles hold " + std::to_string(t.values.size()) +
                                      " indices, not 3 each");
            return acmr(t.values, vertex_count(t, num_vertices), k);
        },
        py::arg("triangles"), py::arg("k"), py::kw_only(), py::arg("num_vertices") = py::none(),
        "Average cache miss ratio of a triangle list under a FIFO vertex cache of k entries.");
}

} // namespace hamstrip::python
