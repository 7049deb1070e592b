// What the files of the hamstrip module share: the objects behind hamstrip.Strip and
// hamstrip.Level, numpy in and out, the JSON conversion, and one registration per part of the API.
#pragma once

#include <strip_report.h>

#include <hamstrip/hamstrip.h>
#include <hamstrip/poly_mesh.h>
#include <hamstrip/strategies.h>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <chrono>
#include <memory>
#include <optional>
#include <span>

namespace hamstrip::python
{
namespace py = pybind11;

// One strip: from hamstrip.strip(), or one strategy's strip on one level of hamstrip.levels().
struct StripResult
{
    Strip strip;
    StrategyResult chosen;          // the bits, the split's statistics, the strategy's name
    nlohmann::json stats;           // levels(): the `subdiv --json` row; strip(): made on first use
    std::unique_ptr<QuadMesh> mesh; // strip(): what its statistics need, dropped once they are made
    cli::StageTimes times;

    // The statistics, as the CLI's JSON has them (`strip --json`, or a `subdiv --json` row).
    const nlohmann::json& statistics();
};

// One level from hamstrip.levels(): its own copy of the level's mesh, and its strips.
struct LevelResult
{
    uint32_t level = 0;
    PolyMesh mesh;
    bool quads = true; // every face has 4 corners (all levels but a non-quad cage's level 0)
    std::vector<double> limit_positions;
    py::dict strips; // fine strategy name -> Strip
};

// Unsigned 32-bit indices from any integer array-like: a view of C-contiguous uint32 data (and
// of int32 data with no negative value), else a checked copy. Values outside [0, 2^32 - 1) are
// refused with ValueError, other dtypes with TypeError.
struct Indices
{
    std::span<const uint32_t> values;
    uint32_t bound = 0; // 1 + the largest value, 0 when empty
    py::object keep;    // the viewed array
    std::vector<uint32_t> own;
};
Indices indices_in(py::handle array, const char* what);

// The vertex count for `indices`: `given` (every index must be below it), or 1 + the largest
// index, refused when that exceeds the number of indices: only unused vertices or a stray index
// can cause that, and a stray index would size the core's per-vertex arrays.
uint32_t vertex_count(const Indices& indices, std::optional<uint32_t> given);

// Faces: an (F,4) integer array, or a (face_sizes, indices) tuple of two 1-D arrays.
struct Faces
{
    bool quads = false; // (F,4) input: face_sizes is empty
    Indices face_sizes, indices;
    uint32_t num_vertices = 0; // given, or vertex_count(indices)
    Diagnostic build(QuadMesh& out) const;
};
Faces faces_in(py::handle faces, std::optional<uint32_t> num_vertices);

// A (V,3) float64 copy of input vertices.
std::vector<double> positions_in(py::handle vertices);

// A read-only view of v, in rows of `columns` (0: flat), that keeps `owner` alive; dtype
// overrides v's own (bool for the swap bits).
template <class T>
py::array view(const std::vector<T>& v, py::handle owner, py::ssize_t columns = 0,
               const char* dtype = nullptr)
{
    const auto n = py::ssize_t(v.size());
    static const T empty{}; // an empty vector's data() may be null, which would mean "copy"
    py::array a(dtype ? py::dtype(dtype) : py::dtype::of<T>(),
                columns ? std::vector<py::ssize_t>{n / columns, columns} : std::vector<py::ssize_t>{n}, {},
                v.empty() ? &empty : v.data(), owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

// A JSON value as Python objects (dicts, lists, numbers, strings, None), and back, through
// Python's own json module: it knows every type a user may put in extras and refuses the rest.
inline py::object to_python(const nlohmann::json& j)
{
    return py::module_::import("json").attr("loads")(j.dump());
}
inline nlohmann::json from_python(py::handle object)
{
    const py::object text = py::module_::import("json").attr("dumps")(object, py::arg("allow_nan") = false);
    return nlohmann::json::parse(text.cast<std::string>());
}

inline void check_cache_size(uint32_t k, uint32_t most)
{
    if (k < 1 || k > most)
        throw py::value_error("cache size " + std::to_string(k) + " is not in [1, " + std::to_string(most) +
                              "]");
}

inline double ms_since(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

void register_strip(py::module_& m);  // Strip, strip, _verify, fifo_acmr
void register_levels(py::module_& m); // Level, _levels
void register_files(py::module_& m);  // read_mesh, _write_gltf

} // namespace hamstrip::python
