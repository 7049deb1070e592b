// Mesh construction and validation: polygon lists to quad halfedge connectivity (4f+k).
//
// This is the one place where bad data is detected. Everything downstream (split, strip,
// subdivision) assumes a closed, connected, edge-manifold quad mesh without repeated vertices
// in a face, and never checks again. Orientation is not required (paper, sec. 2.2): twins may
// run in the same direction, as on a Klein bottle.
#include "hamstrip/hamstrip.h"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace hamstrip
{

const char* status_name(Status s)
{
    switch (s)
    {
    case Status::ok: return "ok";
    case Status::empty: return "empty mesh";
    case Status::not_quad: return "not a quad";
    case Status::index_out_of_range: return "vertex index out of range";
    case Status::degenerate_face: return "degenerate face";
    case Status::non_manifold_edge: return "non-manifold edge";
    case Status::boundary_edge: return "boundary edge";
    case Status::non_manifold_vertex: return "non-manifold vertex";
    case Status::disconnected: return "more than one connected component";
    case Status::too_large: return "too large";
    }
    return "unknown";
}

std::string Diagnostic::message() const
{
    using std::to_string;
    auto edge_text = [&] { return "(" + to_string(edge_v0) + "," + to_string(edge_v1) + ")"; };
    switch (status)
    {
    case Status::ok: return "ok";
    case Status::empty: return "mesh has no faces";
    case Status::not_quad:
        return "face " + to_string(face) + " has " + to_string(value) + " vertices, not a quad";
    case Status::index_out_of_range:
        return "face " + to_string(face) + " refers to vertex " + to_string(vertex) + " but there are only " +
               to_string(value) + " vertices";
    case Status::degenerate_face:
        if (vertex == invalid_index)
            return "face " + to_string(face) + " has " + to_string(value) + " vertices (at least 3 needed)";
        return "face " + to_string(face) + " repeats vertex " + to_string(vertex);
    case Status::non_manifold_edge:
    {
        std::string s = "non-manifold edge " + edge_text() + " shared by " + to_string(value) + " faces (";
        for (size_t i = 0; i < faces.size(); ++i)
            s += (i ? ", " : "") + to_string(faces[i]);
        return s + (faces.size() < value ? ", ...)" : ")");
    }
    case Status::boundary_edge:
        return "boundary edge " + edge_text() + " of face " + to_string(face) + " (the mesh must be closed)";
    case Status::non_manifold_vertex:
        return "non-manifold vertex " + to_string(vertex) + ": its faces form " + to_string(value) +
               " separate fans (bow-tie)";
    case Status::disconnected:
        return "mesh has " + to_string(value) + " connected components (face " + to_string(face) +
               " is not connected to face 0)";
    case Status::too_large: return "mesh too large for 32-bit indices (" + to_string(value) + ")";
    }
    return status_name(status);
}

namespace
{

Diagnostic make(Status s)
{
    Diagnostic d;
    d.status = s;
    return d;
}

// Checks sizes, index range and repeated vertices, in face order.
Diagnostic check_faces(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                       std::span<const uint32_t> indices, bool quads_only)
{
    if (face_sizes.empty()) return make(Status::empty);
    if (indices.size() >= size_t(invalid_index) || face_sizes.size() >= size_t(invalid_index) / 4)
    {
        Diagnostic d = make(Status::too_large);
        d.value = uint32_t(std::min<size_t>(indices.size(), invalid_index));
        return d;
    }
    size_t offset = 0;
    for (size_t f = 0; f < face_sizes.size(); ++f)
    {
        const uint32_t n = face_sizes[f];
        if (quads_only && n != 4)
        {
            Diagnostic d = make(Status::not_quad);
            d.face = uint32_t(f);
            d.value = n;
            return d;
        }
        if (n < 3 || offset + n > indices.size())
        {
            Diagnostic d = make(n < 3 ? Status::degenerate_face : Status::index_out_of_range);
            d.face = uint32_t(f);
            d.value = n < 3 ? n : num_vertices;
            return d;
        }
        const uint32_t* v = indices.data() + offset;
        for (uint32_t i = 0; i < n; ++i)
            if (v[i] >= num_vertices)
            {
                Diagnostic d = make(Status::index_out_of_range);
                d.face = uint32_t(f);
                d.vertex = v[i];
                d.value = num_vertices;
                return d;
            }
        // Faces are small; a quadratic scan beats any set for n <= 8 and stays exact for n-gons.
        for (uint32_t i = 0; i < n; ++i)
            for (uint32_t j = i + 1; j < n; ++j)
                if (v[i] == v[j])
                {
                    Diagnostic d = make(Status::degenerate_face);
                    d.face = uint32_t(f);
                    d.vertex = v[i];
                    d.value = n;
                    return d;
                }
        offset += n;
    }
    if (offset != indices.size())
    {
        Diagnostic d = make(Status::index_out_of_range);
        d.face = uint32_t(face_sizes.size());
        d.value = num_vertices;
        return d;
    }
    return {};
}

// Halfedge h of a polygon list, described by its endpoints. `next[h]` is the next halfedge of
// the same face, so the polygon and quad cases share the matching code below.
struct HalfedgeTable
{
    std::vector<uint32_t> from, to;
    std::vector<uint32_t> face; // face of each halfedge
};

// Matches halfedges into edges by a counting sort on the lower endpoint, then on the higher
// endpoint within each (valence-sized) bucket. O(V + H) except for sorting large buckets.
// Fills twin (invalid_index for a boundary halfedge) and reports the first non-manifold edge.
Diagnostic match_edges(uint32_t num_vertices, const std::vector<uint32_t>& from,
                       const std::vector<uint32_t>& to, const std::vector<uint32_t>& face_of,
                       std::vector<uint32_t>& twin)
{
    const size_t nh = from.size();
    std::vector<uint32_t> start(size_t(num_vertices) + 1, 0);
    for (size_t h = 0; h < nh; ++h)
        ++start[std::min(from[h], to[h]) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());

    // (higher endpoint, halfedge) pairs, bucketed by the lower endpoint.
    std::vector<uint64_t> sorted(nh);
    {
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (size_t h = 0; h < nh; ++h)
        {
            const uint32_t lo = std::min(from[h], to[h]), hi = std::max(from[h], to[h]);
            sorted[fill[lo]++] = (uint64_t(hi) << 32) | uint64_t(h);
        }
    }

    twin.assign(nh, invalid_index);
    uint32_t worst_h = invalid_index; // lowest halfedge on a non-manifold edge
    for (uint32_t v = 0; v < num_vertices; ++v)
    {
        uint64_t* b = sorted.data() + start[v];
        uint64_t* e = sorted.data() + start[v + 1];
        // Halfedges were inserted in increasing order, so sorting by the whole key keeps that
        // order within a group: the first entry of each group is its lowest halfedge.
        std::sort(b, e);
        for (uint64_t* g = b; g != e;)
        {
            uint64_t* ge = g + 1;
            while (ge != e && (*ge >> 32) == (*g >> 32))
                ++ge;
            const uint32_t h0 = uint32_t(*g);
            if (ge - g == 2)
            {
                const uint32_t h1 = uint32_t(g[1]);
                twin[h0] = h1;
                twin[h1] = h0;
            }
            else if (ge - g > 2 && h0 < worst_h)
                worst_h = h0;
            g = ge;
        }
    }
    if (worst_h != invalid_index)
    {
        Diagnostic d = make(Status::non_manifold_edge);
        d.edge_v0 = std::min(from[worst_h], to[worst_h]);
        d.edge_v1 = std::max(from[worst_h], to[worst_h]);
        const uint32_t lo = d.edge_v0;
        for (uint32_t i = start[lo]; i < start[lo + 1]; ++i)
            if ((sorted[i] >> 32) == d.edge_v1)
            {
                ++d.value;
                if (d.faces.size() < 8) d.faces.push_back(face_of[uint32_t(sorted[i])]);
            }
        d.face = d.faces.front();
        return d;
    }
    for (size_t h = 0; h < nh; ++h)
        if (twin[h] == invalid_index)
        {
            Diagnostic d = make(Status::boundary_edge);
            d.face = face_of[h];
            d.edge_v0 = std::min(from[h], to[h]);
            d.edge_v1 = std::max(from[h], to[h]);
            return d;
        }
    return {};
}

// Connected components of the dual graph by BFS over twins. Returns the count and the lowest
// face outside face 0's component.
uint32_t count_face_components(uint32_t num_faces, const std::vector<uint32_t>& face_first,
                               const std::vector<uint32_t>& face_of, const std::vector<uint32_t>& twin,
                               uint32_t& first_other)
{
    std::vector<uint8_t> seen(num_faces, 0);
    std::vector<uint32_t> stack;
    uint32_t components = 0;
    first_other = invalid_index;
    for (uint32_t root = 0; root < num_faces; ++root)
    {
        if (seen[root]) continue;
        if (++components == 2) first_other = root;
        seen[root] = 1;
        stack.push_back(root);
        while (!stack.empty())
        {
            const uint32_t f = stack.back();
            stack.pop_back();
            for (uint32_t h = face_first[f]; h < face_first[f + 1]; ++h)
            {
                const uint32_t t = twin[h];
                if (t == invalid_index) continue;
                const uint32_t g = face_of[t];
                if (!seen[g])
                {
                    seen[g] = 1;
                    stack.push_back(g);
                }
            }
        }
    }
    return components;
}

// Bow-tie check: the corners around each vertex, linked across edges, must form one fan.
// Works for any polygon sizes and either twin direction.
Diagnostic check_vertex_fans(uint32_t num_vertices, const std::vector<uint32_t>& face_first,
                             const std::vector<uint32_t>& from, const std::vector<uint32_t>& face_of,
                             const std::vector<uint32_t>& twin)
{
    const size_t nh = from.size();
    std::vector<uint32_t> corners_at(num_vertices, 0), fans(num_vertices, 0);
    for (size_t h = 0; h < nh; ++h)
        ++corners_at[from[h]];
    // Corner c is the corner at from[c]; its two halfedges are c (outgoing) and prev(c).
    auto prev = [&](uint32_t h) { return h == face_first[face_of[h]] ? face_first[face_of[h] + 1] - 1 : h - 1; };
    auto next = [&](uint32_t h) { return h + 1 == face_first[face_of[h] + 1] ? face_first[face_of[h]] : h + 1; };
    std::vector<uint8_t> seen(nh, 0);
    for (uint32_t c0 = 0; c0 < nh; ++c0)
    {
        if (seen[c0]) continue;
        const uint32_t v = from[c0];
        ++fans[v];
        // Walk around v: leave corner c through halfedge `out` (one of its two), cross to the
        // twin, and find the corner at v on the other side.
        uint32_t c = c0, out = c0;
        while (!seen[c])
        {
            seen[c] = 1;
            const uint32_t t = twin[out];
            // The twin touches v at its start or at its end; the corner at v is t or next(t).
            const uint32_t cn = from[t] == v ? t : next(t);
            // Leave the new corner through its other halfedge at v.
            out = (cn == t) ? prev(cn) : cn;
            c = cn;
        }
    }
    for (uint32_t v = 0; v < num_vertices; ++v)
        if (fans[v] > 1)
        {
            Diagnostic d = make(Status::non_manifold_vertex);
            d.vertex = v;
            d.value = fans[v];
            return d;
        }
    return {};
}

Diagnostic check_topology(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                          std::span<const uint32_t> indices, std::vector<uint32_t>& twin_out,
                          std::vector<uint32_t>* face_of_out)
{
    const uint32_t nf = uint32_t(face_sizes.size());
    const size_t nh = indices.size();
    std::vector<uint32_t> face_first(size_t(nf) + 1, 0), from(nh), to(nh), face_of(nh);
    for (uint32_t f = 0; f < nf; ++f)
        face_first[f + 1] = face_first[f] + face_sizes[f];
    for (uint32_t f = 0; f < nf; ++f)
    {
        const uint32_t b = face_first[f], n = face_sizes[f];
        for (uint32_t k = 0; k < n; ++k)
        {
            from[b + k] = indices[b + k];
            to[b + k] = indices[b + (k + 1) % n];
            face_of[b + k] = f;
        }
    }
    Diagnostic d = match_edges(num_vertices, from, to, face_of, twin_out);
    if (!d.ok()) return d;
    d = check_vertex_fans(num_vertices, face_first, from, face_of, twin_out);
    if (!d.ok()) return d;
    uint32_t other = invalid_index;
    const uint32_t comps = count_face_components(nf, face_first, face_of, twin_out, other);
    if (comps > 1)
    {
        d = make(Status::disconnected);
        d.value = comps;
        d.face = other;
        return d;
    }
    if (face_of_out) *face_of_out = std::move(face_of);
    return {};
}

} // namespace

Diagnostic validate_polygon_mesh(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                                 std::span<const uint32_t> indices)
{
    Diagnostic d = check_faces(num_vertices, face_sizes, indices, false);
    if (!d.ok()) return d;
    std::vector<uint32_t> twin;
    return check_topology(num_vertices, face_sizes, indices, twin, nullptr);
}

Diagnostic build_quad_mesh(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                           std::span<const uint32_t> indices, QuadMesh& out)
{
    Diagnostic d = check_faces(num_vertices, face_sizes, indices, true);
    if (!d.ok()) return d;
    std::vector<uint32_t> twin;
    d = check_topology(num_vertices, face_sizes, indices, twin, nullptr);
    if (!d.ok()) return d;

    out.num_vertices = num_vertices;
    out.corners.assign(indices.begin(), indices.end());
    out.twin = std::move(twin);
    const uint32_t nh = out.num_halfedges();
    out.edge.assign(nh, invalid_index);
    out.edge_halfedge.clear();
    out.edge_halfedge.reserve(nh / 2);
    // Edges are numbered in halfedge order, so the union-find of the split walks memory
    // roughly in face order.
    for (uint32_t h = 0; h < nh; ++h)
        if (out.twin[h] > h)
        {
            out.edge[h] = out.edge[out.twin[h]] = uint32_t(out.edge_halfedge.size());
            out.edge_halfedge.push_back(h);
        }
    return {};
}

Diagnostic build_quad_mesh(uint32_t num_vertices, std::span<const uint32_t> quads, QuadMesh& out)
{
    if (quads.size() % 4 != 0)
    {
        Diagnostic d = make(Status::not_quad);
        d.face = uint32_t(quads.size() / 4);
        d.value = uint32_t(quads.size() % 4);
        return d;
    }
    std::vector<uint32_t> sizes(quads.size() / 4, 4);
    return build_quad_mesh(num_vertices, sizes, quads, out);
}

} // namespace hamstrip
