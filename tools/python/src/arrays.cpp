// numpy in (bindings.h): index arrays as zero-copy views where their layout allows, else checked
// copies, and the faces and vertices hamstrip.strip(), verify() and levels() take.
#include "bindings.h"

#include <algorithm>
#include <string>
#include <type_traits>

namespace hamstrip::python
{
namespace
{

// The checked copy: every value in [0, invalid_index).
template <class T> void copy_checked(const py::array& a, const char* what, Indices& out)
{
    const auto src = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
    out.own.resize(size_t(src.size()));
    for (size_t i = 0; i < out.own.size(); ++i)
    {
        const T v = src.data()[i];
        if ((std::is_signed_v<T> && v < T(0)) || uint64_t(v) >= invalid_index)
            throw py::value_error(std::string(what) + " holds " + std::to_string(v) + " at position " +
                                  std::to_string(i) + ": not an index in [0, 4294967295)");
        out.own[i] = uint32_t(v);
        out.bound = std::max(out.bound, out.own[i] + 1);
    }
    out.values = out.own;
}

} // namespace

Indices indices_in(py::handle h, const char* what)
{
    const py::array a = py::array::ensure(h);
    const char kind = a ? a.dtype().kind() : '?';
    if (kind != 'i' && kind != 'u')
        throw py::type_error(std::string(what) + " must be integers" +
                             (a ? ", not " + std::string(py::str(a.dtype())) : std::string()));
    Indices out;
    if (a.itemsize() == 4 && (a.flags() & py::array::c_style))
    {
        // The view: one pass for the bound (and, for int32, the sign bit), which vectorises.
        const std::span<const uint32_t> p{static_cast<const uint32_t*>(a.data()), size_t(a.size())};
        const uint32_t max = p.empty() ? 0 : *std::max_element(p.begin(), p.end());
        if (max < (kind == 'u' ? invalid_index : 0x80000000u))
        {
            out.values = p, out.bound = p.empty() ? 0 : max + 1, out.keep = a;
            return out;
        }
    }
    kind == 'u' && a.itemsize() == 8 ? copy_checked<uint64_t>(a, what, out)
                                     : copy_checked<int64_t>(a, what, out);
    return out;
}

uint32_t vertex_count(const Indices& indices, std::optional<uint32_t> given)
{
    if (given && indices.bound > *given)
        throw py::value_error("vertex " + std::to_string(indices.bound - 1) +
                              " is out of range: there are only " + std::to_string(*given) + " vertices");
    if (!given && indices.bound > indices.values.size())
        throw py::value_error("vertex " + std::to_string(indices.bound - 1) + " is beyond the " +
                              std::to_string(indices.values.size()) + " corners given: pass num_vertices");
    return given ? *given : indices.bound;
}

Faces faces_in(py::handle h, std::optional<uint32_t> num_vertices)
{
    Faces f;
    if (py::isinstance<py::tuple>(h) && py::len(h) == 2)
    {
        f.face_sizes = indices_in(py::reinterpret_borrow<py::tuple>(h)[0], "face_sizes");
        f.indices = indices_in(py::reinterpret_borrow<py::tuple>(h)[1], "indices");
        uint64_t sum = 0;
        for (uint32_t n : f.face_sizes.values)
            sum += n;
        if (sum != f.indices.values.size())
            throw py::value_error("face sizes add up to " + std::to_string(sum) + " but there are " +
                                  std::to_string(f.indices.values.size()) + " indices");
    }
    else
    {
        const py::array a = py::array::ensure(h);
        if (!a || a.ndim() != 2 || a.shape(1) != 4)
            throw py::value_error(
                "faces must be an (F,4) array or a (face_sizes, indices) tuple, not " +
                std::string(py::str(a ? py::object(a.attr("shape")) : py::object(py::type::of(h)))));
        f.quads = true;
        f.indices = indices_in(a, "faces");
    }
    // A given count is the core's to check: its message for an index out of range is the CLI's.
    f.num_vertices = num_vertices ? *num_vertices : vertex_count(f.indices, {});
    return f;
}

Diagnostic Faces::build(QuadMesh& out) const
{
    return quads ? build_quad_mesh(num_vertices, indices.values, out)
                 : build_quad_mesh(num_vertices, face_sizes.values, indices.values, out);
}

std::vector<double> positions_in(py::handle vertices)
{
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(vertices);
    if (!a || a.ndim() != 2 || a.shape(1) != 3)
        throw py::value_error("vertices must be a (V,3) array of numbers" +
                              (a ? ", not " + std::string(py::str(a.attr("shape"))) : std::string()));
    return {a.data(), a.data() + a.size()};
}

} // namespace hamstrip::python
