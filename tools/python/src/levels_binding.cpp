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

std::vector<FineStrategy> parse_fine(const std::vector<std::string>& names)
{
    std::vector<FineStrategy> out(names.size());
    for (size_t i = 0; i < names.size(); ++i)
        if (!parse_fine_strategy(names[i], out[i]))
            throw py::value_error("fine strategy '" + names[i] +
                                  "': unknown (parallel, orthogonal, hier, fresh, native, all)");
    return out;
}

void raise_if_failed(const subdiv::StripHierarchy& h)
{
    if (h.error() == subdiv::HierarchyError::internal)
        throw std::runtime_error("internal error: " + h.message());
    if (!h.ok()) throw py::value_error(h.message());
}

// The level next() built. The hierarchy refines the next level from its mesh and bits: they are
// copied, but moved out on the last level, as the strips and limit positions always are.
void take_level(subdiv::StripLevel& l, bool last, LevelResult& out,
                std::vector<std::unique_ptr<StripResult>>& strips)
{
    out.level = l.level;
    out.mesh = last ? std::move(l.mesh) : l.mesh;
    out.limit_positions = std::move(l.limit_positions);
    const std::vector<uint32_t>& sizes = out.mesh.face_sizes;
    out.quads = std::all_of(sizes.begin(), sizes.end(), [](uint32_t n) { return n == 4; });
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

// The next level, or None after the last.
py::object next_level(subdiv::StripHierarchy& h)
{
    auto out = std::make_unique<LevelResult>();
    std::vector<std::unique_ptr<StripResult>> strips;
    bool more = false;
    {
        py::gil_scoped_release free_the_interpreter;
        more = h.next();
        if (more) take_level(h.level(), h.level().level == h.options().levels, *out, strips);
    }
    raise_if_failed(h);
    if (!more) return py::none();
    for (std::unique_ptr<StripResult>& r : strips)
    {
        const py::str name(r->chosen.name); // before the cast, which moves r (evaluated first)
        out->strips[name] = py::cast(std::move(r));
    }
    return py::cast(std::move(out));
}

std::unique_ptr<subdiv::StripHierarchy> make_levels(py::handle vertices, py::handle faces, uint32_t levels,
                                                    const std::vector<std::string>& fine, bool limit,
                                                    uint32_t cache_size, bool verify, uint64_t max_faces,
                                                    bool allow_non_manifold)
{
    check_cache_size(cache_size, 4096); // the CLI's --cache-size range
    subdiv::HierarchyOptions o;
    o.levels = levels, o.strategies = parse_fine(fine), o.cache_size = cache_size, o.verify = verify;
    o.limit_positions = limit, o.max_faces = max_faces, o.allow_non_manifold = allow_non_manifold;
    PolyMesh cage;
    cage.positions = positions_in(vertices);
    const Faces f = faces_in(faces, cage.num_vertices());
    cage.indices.assign(f.indices.values.begin(), f.indices.values.end());
    cage.face_sizes.assign(f.face_sizes.values.begin(), f.face_sizes.values.end());
    if (f.quads) cage.face_sizes.assign(f.indices.values.size() / 4, 4);
    std::unique_ptr<subdiv::StripHierarchy> h;
    {
        py::gil_scoped_release free_the_interpreter; // the cage's validation
        h = std::make_unique<subdiv::StripHierarchy>(std::move(cage), o);
    }
    raise_if_failed(*h);
    return h;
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

    // hamstrip.levels (in __init__.py) iterates next() until it returns None.
    py::class_<subdiv::StripHierarchy>(m, "_Levels").def("next", &next_level);
    m.def("_levels", &make_levels);
    py::list fine;
    for (FineStrategy s : fine_strategies())
        fine.append(fine_strategy_name(s));
    m.attr("fine_strategies") = fine;
}

} // namespace hamstrip::python
