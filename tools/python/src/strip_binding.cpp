// hamstrip.strip, hamstrip.Strip, hamstrip.verify and hamstrip.fifo_acmr: one Hamiltonian strip
// of a closed quad mesh through the core, its arrays handed out as read-only numpy views.
#include "bindings.h"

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
    const StrategyResult& c = chosen;
    stats = {{"input", nullptr},
             {"mesh", cli::mesh_json(report)},
             {"diagonals", // cmd_strip.cpp's diagonals_json
              {{"components", c.components},
               {"min_flip_set", c.min_flip_set},
               {"flip_candidates", c.flip_candidates},
               {"fell_back", c.fell_back}}},
             {"strip", cli::strip_json(cli::summarize(strip, c.split, c.name))},
             {"time_ms", cli::times_json(times)}};
    mesh.reset();
    return stats;
}

namespace
{

using Clock = std::chrono::steady_clock;

void check_cache_size(uint32_t k, uint32_t most)
{
    if (k < 1 || k > most)
        throw py::value_error("cache size " + std::to_string(k) + " is not in [1, " + std::to_string(most) +
                              "]");
}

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
    bool single = false;
    {
        py::gil_scoped_release free_the_interpreter;
        Clock::time_point t = Clock::now();
        d = f.build(*r->mesh);
        r->times.connectivity = ms_since(t);
        if (d.ok())
        {
            t = Clock::now();
            r->chosen = run_strategy(*r->mesh, options);
            r->times.split = ms_since(t);
            t = Clock::now();
            single =
                r->chosen.split.cycles_after_join == 1 && extract_strip(*r->mesh, r->chosen.bits, r->strip);
            r->times.strip = ms_since(t);
        }
    }
    if (!d.ok()) throw py::value_error(d.message());
    if (!single) throw std::runtime_error("internal error: the split does not define a single cycle");
    return r;
}

// verify()'s strip: a Strip, or a (generalized, swaps[, gl]) tuple of arrays.
std::string verify(py::handle faces, py::handle strip, std::optional<uint32_t> num_vertices)
{
    Indices generalized, gl;
    py::array_t<uint8_t, py::array::c_style | py::array::forcecast> swaps;
    std::span<const uint8_t> s;
    if (py::isinstance<StripResult>(strip))
    {
        const Strip& st = strip.cast<const StripResult&>().strip;
        generalized.values = st.generalized, gl.values = st.gl, s = st.swaps;
        num_vertices = num_vertices.value_or(st.num_vertices);
    }
    else if (py::isinstance<py::tuple>(strip) && (py::len(strip) == 2 || py::len(strip) == 3))
    {
        const auto t = py::reinterpret_borrow<py::tuple>(strip);
        generalized = indices_in(t[0], "generalized");
        swaps = decltype(swaps)::ensure(t[1]);
        if (!swaps) throw py::type_error("swaps must be an array of 0/1 or booleans");
        s = {swaps.data(), size_t(swaps.size())};
        if (t.size() == 3) gl = indices_in(t[2], "gl");
    }
    else
        throw py::type_error("strip must be a hamstrip.Strip or a (generalized, swaps[, gl]) tuple");
    const Faces f = faces_in(faces, num_vertices);
    QuadMesh mesh;
    Diagnostic d;
    std::string problem;
    {
        py::gil_scoped_release free_the_interpreter;
        d = f.build(mesh);
        if (d.ok()) problem = verify_strip(mesh, generalized.values, s, gl.values, true);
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
    m.def("verify", &verify, py::arg("faces"), py::arg("strip"), py::kw_only(),
          py::arg("num_vertices") = py::none(),
          "'' when the strip is a valid single cover of the faces' triangulation, else the reason.");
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
