// The hamstrip._hamstrip extension module: its parts register themselves (bindings.h).
#include "bindings.h"

PYBIND11_MODULE(_hamstrip, m)
{
    m.doc() = "Hamiltonian triangle strips on quad meshes and their Catmull-Clark levels (docs/python.md)";
    hamstrip::python::register_strip(m);
    hamstrip::python::register_levels(m);
    hamstrip::python::register_files(m);
}
