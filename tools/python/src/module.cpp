// The hamstrip._hamstrip extension module: its parts register themselves (bindings.h).
#include "bindings.h"

#include <hamstrip/subdivision.h>

#include <pybind11/stl.h>

PYBIND11_MODULE(_hamstrip, m)
{
    namespace hp = hamstrip::python;
    m.doc() = "Hamiltonian triangle strips on quad meshes and their Catmull-Clark levels (docs/python.md)";
    hp::register_strip(m);
    hp::register_levels(m);
    hp::register_files(m);
    m.attr("strategies") = hamstrip::strategy_names();
    std::vector<std::string> fine;
    for (hamstrip::FineStrategy s : hamstrip::fine_strategies())
        fine.emplace_back(hamstrip::fine_strategy_name(s));
    m.attr("fine_strategies") = fine;
}
