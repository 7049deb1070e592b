// hamstrip.levels and hamstrip.Level: the Catmull-Clark levels of a cage, one at a time, through
// hamstrip::subdiv::StripHierarchy, each with one strip per fine strategy.
#include "bindings.h"

#include <hamstrip/strip_hierarchy.h>

#include <pybind11/stl.h>

#include <algorithm>

namespace hamstrip::python
{
namespace
{

// The `subdiv --json` row of one strategy on one level: cmd_subdiv.cpp's level_json and times.
nlohmann::json level_row(const subdiv::StripLevel& l, const subdiv::LevelStrip& s)
{
    const subdiv::StripStats& t = s.stats;
    const PassSpan& p = t.pass_span;
    const nlohmann::json none = nullptr;
    nlohmann::json j = {
        {"level", l.level},
        {"faces", l.quads.num_faces()},
        {"strategy", fine_strategy_name(s.strategy)},
        {"cycles_before_join", t.cycles_before_join},
        {"flips", t.flips},
        {"flip_candidates", t.flip_candidates},
        {"widened", t.widened},
        {"strips", 1},
        {"u_turns", t.has_pass_span ? nlohmann::json(t.u_turns) : none},
        {"inherited", t.inherited},
        {"inherited_kept",
         t.inherited ? nlohmann::json(double(t.inherited_kept) / double(t.inherited)) : none},
        {"pass_span",
         t.has_pass_span
             ? nlohmann::json{{"median", p.median}, {"p75", p.p75}, {"p95", p.p95}, {"max", p.max}}
             : none},
        {"acmr", {{"16", t.acmr16}, {"32", t.acmr32}, {"64", t.acmr64}}},
        {"gl_indices_per_triangle", t.gl_indices_per_triangle},
        {"swaps_per_triangle", t.swaps_per_triangle},
        {"time_ms",
         {{"refine", l.refine_ms},
          {"refine_total", l.refine_total_ms},
          {"connectivity", l.connectivity_ms},
          {"strip", t.strip_ms}}}};
    if (s.strategy == FineStrategy::hier) j["band"] = {{"source", t.band_source}, {"width", t.band_width}};
    return j;
}

// `fine`: "hier", "all", "hier,fresh" (as --fine takes them) or a sequence of names.
std::vector<FineStrategy> parse_fine(py::handle fine)
{
    const py::list names = py::isinstance<py::str>(fine) ? py::list(fine.attr("split")(","))
                                                         : py::list(py::reinterpret_borrow<py::object>(fine));
    std::vector<FineStrategy> out;
    for (py::handle h : names)
    {
        const std::string name = h.cast<std::string>();
        FineStrategy s;
        if (name == "all") return {fine_strategies().begin(), fine_strategies().end()};
        if (!parse_fine_strategy(name, s))
            throw py::value_error("fine strategy '" + name +
                                  "': unknown (parallel, orthogonal, hier, fresh, native, all)");
        if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
    }
    return out;
}

struct Levels
{
    subdiv::StripHierarchy hierarchy;

    void raise_if_failed() const
    {
        if (hierarchy.error() == subdiv::HierarchyError::internal)
            throw std::runtime_error("internal error: " + hierarchy.message());
        if (!hierarchy.ok()) throw py::value_error(hierarchy.message());
    }
};

// The level next() built. The hierarchy refines the next level from its mesh and bits: they are
// copied, but moved out on the last level, as the strips and limit positions always are.
void take_level(subdiv::StripHierarchy& h, LevelResult& out,
                std::vector<std::unique_ptr<StripResult>>& strips)
{
    subdiv::StripLevel& l = h.level();
    const bool last = l.level == h.options().levels;
    out.level = l.level;
    out.mesh = last ? std::move(l.mesh) : l.mesh;
    out.limit_positions = std::move(l.limit_positions);
    out.quads = std::all_of(out.mesh.face_sizes.begin(), out.mesh.face_sizes.end(),
                            [](uint32_t n) { return n == 4; });
    for (subdiv::LevelStrip& s : l.strips)
    {
        StripResult& r = *strips.emplace_back(std::make_unique<StripResult>());
        r.stats = level_row(l, s);
        r.strip = std::move(s.strip);
        r.chosen.name = fine_strategy_name(s.strategy);
        r.chosen.bits = last ? std::move(s.split.bits) : s.split.bits;
        r.chosen.split = s.split.split;
    }
}

py::object next_level(Levels& it)
{
    auto out = std::make_unique<LevelResult>();
    std::vector<std::unique_ptr<StripResult>> strips;
    bool more = false;
    {
        py::gil_scoped_release free_the_interpreter;
        more = it.hierarchy.next();
        if (more) take_level(it.hierarchy, *out, strips);
    }
    it.raise_if_failed();
    if (!more) throw py::stop_iteration();
    for (std::unique_ptr<StripResult>& r : strips)
    {
        const std::string name = r->chosen.name;
        out->strips[py::str(name)] = py::cast(std::move(r));
    }
    return py::cast(std::move(out));
}

std::unique_ptr<Levels> make_levels(py::handle vertices, py::handle faces, uint32_t levels, py::handle fine,
                                    bool limit, uint32_t cache_size, bool verify, uint64_t max_faces,
                                    bool allow_non_manifold)
{
    if (cache_size < 1 || cache_size > 4096)
        throw py::value_error("cache size " + std::to_string(cache_size) + " is not in [1, 4096]");
    const subdiv::HierarchyOptions o{.levels = levels,
                                     .strategies = parse_fine(fine),
                                     .cache_size = cache_size,
                                     .verify = verify,
                                     .limit_positions = limit,
                                     .max_faces = max_faces,
                                     .allow_non_manifold = allow_non_manifold};
    PolyMesh cage;
    cage.positions = positions_in(vertices);
    const Faces f = faces_in(faces, cage.num_vertices());
    cage.indices.assign(f.indices.values.begin(), f.indices.values.end());
    if (f.quads)
        cage.face_sizes.assign(f.indices.values.size() / 4, 4);
    else
        cage.face_sizes.assign(f.face_sizes.values.begin(), f.face_sizes.values.end());
    std::unique_ptr<Levels> it;
    {
        py::gil_scoped_release free_the_interpreter; // the cage's validation
        it.reset(new Levels{subdiv::StripHierarchy(std::move(cage), o)});
    }
    it->raise_if_failed();
    return it;
}

} // namespace

void register_levels(py::module_& m)
{
    using L = LevelResult;
    py::class_<L>(m, "Level",
                  "One Catmull-Clark level and its strips (docs/python.md); arrays are read-only views.")
        .def_property_readonly("level", [](const L& l) { return l.level; })
        .def_property_readonly("vertices",
                               [](py::handle h) { return view(h.cast<const L&>().mesh.positions, h, 3); })
        .def_property_readonly("quads",
                               [](py::handle h) -> py::object
                               {
                                   const PolyMesh& mesh = h.cast<const L&>().mesh;
                                   if (h.cast<const L&>().quads) return view(mesh.indices, h, 4);
                                   return py::make_tuple(view(mesh.face_sizes, h), view(mesh.indices, h));
                               })
        .def_property_readonly("limit_positions",
                               [](py::handle h) -> py::object
                               {
                                   const std::vector<double>& p = h.cast<const L&>().limit_positions;
                                   return p.empty() ? py::object(py::none()) : view(p, h, 3);
                               })
        // A copy of the dict, so that what write_gltf reads stays whole.
        .def_property_readonly("strips", [](const L& l) { return py::dict(l.strips); });

    py::class_<Levels>(m, "Levels", "The iterator hamstrip.levels() returns: one Level per next().")
        .def("__iter__", [](py::handle self) { return self; })
        .def("__next__", &next_level);
    m.def("levels", &make_levels, py::arg("vertices"), py::arg("faces"), py::arg("levels") = 4,
          py::arg("fine") = "hier", py::arg("limit") = false, py::kw_only(), py::arg("cache_size") = 16,
          py::arg("verify") = false, py::arg("max_faces") = 50'000'000, py::arg("allow_non_manifold") = false,
          "The levels 0..levels of a cage, one at a time, each with one strip per fine strategy.");
}

} // namespace hamstrip::python
