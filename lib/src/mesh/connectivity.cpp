// Mesh construction and validation: polygon lists to quad halfedge connectivity (4f+k).
//
// This is the one place where bad data is detected. Everything downstream (split, strip,
// subdivision) assumes a closed, connected, edge-manifold quad mesh without repeated vertices
// in a face, and never checks again. Orientation is not required (paper, sec. 2.2): twins may
// run in the same direction, as on a Klein bottle.
#include "hamstrip/hamstrip.h"
#include "mesh/face_checks.h"
#include "mesh/quad_edge_match.h"
#include "split/union_find.h"
#include "support/huge_pages.h"

#include <algorithm>
#include <cassert>
#include <functional>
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
    return detail::check_face_list(num_vertices, face_sizes, indices, quads_only);
}

// check_faces for an all-quad array: the same answers, without per-face size bookkeeping.
// A clean face costs one OR of range flags and six comparisons; only a face that fails falls
// back to the general routine, which then names the problem. The same pass counts each
// vertex's halfedges for group_by_lower_vertex (into end[v + 1]), so the corners are read once.
Diagnostic check_and_count_quads(uint32_t num_vertices, std::span<const uint32_t> quads, std::vector<uint32_t>& end)
{
    const size_t nf = quads.size() / 4;
    if (nf == 0) return make(Status::empty);
    if (quads.size() >= size_t(invalid_index))
    {
        Diagnostic d = make(Status::too_large);
        d.value = uint32_t(std::min<size_t>(quads.size(), invalid_index));
        return d;
    }
    end.assign(size_t(num_vertices) + 1, 0);
    uint32_t* count = end.data() + 1;
    const uint32_t* q = quads.data();
    for (size_t f = 0; f < nf; ++f, q += 4)
    {
        const uint32_t a = q[0], b = q[1], c = q[2], e = q[3];
        if (detail::quad_is_bad(a, b, c, e, num_vertices))
        {
            const uint32_t four[1] = {4};
            Diagnostic d = check_faces(num_vertices, four, std::span<const uint32_t>(q, 4), true);
            d.face = uint32_t(f);
            return d;
        }
        ++count[std::min(a, b)];
        ++count[std::min(b, c)];
        ++count[std::min(c, e)];
        ++count[std::min(e, a)];
    }
    return {};
}

// Halfedge navigation for the two layouts that share the topology checks below: quads use
// pure arithmetic (h = 4f+k), general polygons use offset arrays. The checks are templates
// over these so the quad path, the hot one, touches no table it does not need.
struct QuadLayout
{
    const uint32_t* c;
    uint32_t nf;
    uint32_t num_faces() const { return nf; }
    uint32_t num_halfedges() const { return 4 * nf; }
    uint32_t from(uint32_t h) const { return c[h]; }
    uint32_t next(uint32_t h) const { return (h & ~3u) | ((h + 1) & 3u); }
    uint32_t prev(uint32_t h) const { return (h & ~3u) | ((h + 3) & 3u); }
    uint32_t to(uint32_t h) const { return c[next(h)]; }
    uint32_t face(uint32_t h) const { return h >> 2; }
    uint32_t begin(uint32_t f) const { return 4 * f; }
    uint32_t end(uint32_t f) const { return 4 * f + 4; }
    // fn(h, from(h), to(h)) for every halfedge in order, a face's corners loaded once.
    template <class Fn>
    void for_each_halfedge(Fn&& fn) const
    {
        const uint32_t* q = c;
        for (uint32_t h = 0; h < 4 * nf; h += 4, q += 4)
        {
            fn(h, q[0], q[1]);
            fn(h + 1, q[1], q[2]);
            fn(h + 2, q[2], q[3]);
            fn(h + 3, q[3], q[0]);
        }
    }
};

struct PolyLayout
{
    const uint32_t* c;
    std::vector<uint32_t> first; // F+1 offsets
    std::vector<uint32_t> face_of;
    uint32_t num_faces() const { return uint32_t(first.size() - 1); }
    uint32_t num_halfedges() const { return first.back(); }
    uint32_t from(uint32_t h) const { return c[h]; }
    uint32_t next(uint32_t h) const { return h + 1 == first[face_of[h] + 1] ? first[face_of[h]] : h + 1; }
    uint32_t prev(uint32_t h) const { return h == first[face_of[h]] ? first[face_of[h] + 1] - 1 : h - 1; }
    uint32_t to(uint32_t h) const { return c[next(h)]; }
    uint32_t face(uint32_t h) const { return face_of[h]; }
    uint32_t begin(uint32_t f) const { return first[f]; }
    uint32_t end(uint32_t f) const { return first[f + 1]; }
    template <class Fn>
    void for_each_halfedge(Fn&& fn) const
    {
        for (uint32_t f = 0; f + 1 < first.size(); ++f)
            for (uint32_t h = first[f]; h < first[f + 1]; ++h)
                fn(h, c[h], c[h + 1 < first[f + 1] ? h + 1 : first[f]]);
    }
};

// Sorts a small run of (other endpoint, halfedge) keys. A vertex is the lower endpoint of
// about half its edges, each seen twice, so runs hold about its valence: insertion sort wins
// except at poles.
void sort_bucket(uint64_t* b, uint64_t* e)
{
    if (e - b > 32)
    {
        std::sort(b, e);
        return;
    }
    for (uint64_t* i = b + 1; i < e; ++i)
    {
        const uint64_t x = *i;
        uint64_t* j = i;
        for (; j > b && *(j - 1) > x; --j)
            *j = *(j - 1);
        *j = x;
    }
}

// Counts each vertex's halfedges as lower endpoint into end[v + 1], the first half of
// group_by_lower_vertex.
template <class Layout>
void count_by_lower_vertex(uint32_t num_vertices, const Layout& m, std::vector<uint32_t>& end)
{
    end.assign(size_t(num_vertices) + 1, 0);
    uint32_t* count = end.data() + 1;
    m.for_each_halfedge([count](uint32_t, uint32_t a, uint32_t b) { ++count[std::min(a, b)]; });
}

// Groups the halfedges by their lower endpoint with a counting sort, from the counts above:
// afterwards the halfedges whose lower endpoint is v are bucket[v ? end[v-1] : 0 .. end[v]).
// Sequential passes over the corners and scattered but local writes (the endpoints of a face
// are near one another in any sensibly ordered mesh), where a linked list per vertex would
// chase a pointer per halfedge.
template <class Layout>
void group_by_lower_vertex(uint32_t num_vertices, const Layout& m, std::vector<uint32_t>& end,
                           std::vector<uint32_t>& bucket)
{
    for (uint32_t v = 0; v < num_vertices; ++v)
        end[v + 1] += end[v];
    // end[v] is now the first slot of v; filling moves it to the first slot of v + 1.
    detail::resize_huge(bucket, m.num_halfedges());
    uint32_t* slot = end.data();
    uint32_t* out = bucket.data();
    m.for_each_halfedge([slot, out](uint32_t h, uint32_t a, uint32_t b) { out[slot[std::min(a, b)]++] = h; });
}

// Matches halfedges into edges, one lower-endpoint bucket at a time: within a bucket, sorting
// by the other endpoint puts the halfedges of each edge side by side. O(V + H) except for
// sorting long buckets at poles. Fills twin (invalid_index for a boundary halfedge) and
// reports the first non-manifold or boundary edge, "first" meaning the one with the lowest
// halfedge. `end` and `bucket` come from group_by_lower_vertex.
template <class Layout>
Diagnostic match_edges(uint32_t num_vertices, const Layout& m, const std::vector<uint32_t>& end,
                       const std::vector<uint32_t>& bucket, std::vector<uint32_t>& twin)
{
    detail::resize_huge(twin, m.num_halfedges());
    uint32_t* tw = twin.data();
    uint32_t worst_h = invalid_index, boundary_h = invalid_index;
    uint64_t local[64];
    std::vector<uint64_t> pole;
    for (uint32_t v = 0, first = 0; v < num_vertices; first = end[v++])
    {
        const uint32_t n = end[v] - first;
        uint64_t* keys = local;
        if (n > 64)
        {
            pole.resize(n);
            keys = pole.data();
        }
        // The other endpoint is from ^ to ^ v; both corners lie in the halfedge's own face.
        for (uint32_t i = 0; i < n; ++i)
        {
            const uint32_t h = bucket[first + i];
            keys[i] = (uint64_t(m.from(h) ^ m.to(h) ^ v) << 32) | h;
        }
        sort_bucket(keys, keys + n);
        for (uint32_t g = 0; g < n;)
        {
            uint32_t ge = g + 1;
            while (ge < n && (keys[ge] >> 32) == (keys[g] >> 32))
                ++ge;
            const uint32_t h0 = uint32_t(keys[g]);
            if (ge - g == 2)
            {
                const uint32_t h1 = uint32_t(keys[g + 1]);
                tw[h0] = h1;
                tw[h1] = h0;
            }
            else if (ge - g > 2)
                worst_h = std::min(worst_h, h0);
            else
            {
                tw[h0] = invalid_index;
                boundary_h = std::min(boundary_h, h0);
            }
            g = ge;
        }
    }
    if (worst_h != invalid_index)
    {
        Diagnostic d = make(Status::non_manifold_edge);
        d.edge_v0 = std::min(m.from(worst_h), m.to(worst_h));
        d.edge_v1 = std::max(m.from(worst_h), m.to(worst_h));
        for (uint32_t i = d.edge_v0 ? end[d.edge_v0 - 1] : 0; i < end[d.edge_v0]; ++i)
        {
            const uint32_t h = bucket[i];
            if (std::max(m.from(h), m.to(h)) != d.edge_v1) continue;
            ++d.value;
            d.faces.push_back(m.face(h));
        }
        std::sort(d.faces.begin(), d.faces.end());
        if (d.faces.size() > 8) d.faces.resize(8);
        d.face = d.faces.front();
        return d;
    }
    if (boundary_h != invalid_index)
    {
        Diagnostic d = make(Status::boundary_edge);
        d.face = m.face(boundary_h);
        d.edge_v0 = std::min(m.from(boundary_h), m.to(boundary_h));
        d.edge_v1 = std::max(m.from(boundary_h), m.to(boundary_h));
        return d;
    }
    return {};
}

// Walks the corners around vertex from(c0), starting at corner c0, calling visit(c) on each;
// returns how many there are. Leave a corner through one of its halfedges, cross to the twin, find the corner at v on
// the other side, then leave that corner through its other halfedge; on a closed edge-manifold
// mesh this permutes the corners at v, so the walk comes back to c0. Either twin direction.
template <class Layout, class Visit>
uint32_t walk_fan(const Layout& m, const uint32_t* twin, uint32_t c0, Visit&& visit)
{
    const uint32_t v = m.from(c0);
    uint32_t c = c0, out = c0, n = 0;
    do
    {
        visit(c);
        const uint32_t t = twin[out];
        const bool starts_at_v = m.from(t) == v;
        c = starts_at_v ? t : m.next(t);
        out = starts_at_v ? m.prev(t) : c;
        ++n;
    } while (c != c0 && n <= m.num_halfedges()); // the bound only guards against a broken twin table
    return n;
}

// Bow-tie check: the corners around each vertex, linked across edges, must form one fan.
// Corner c is the corner at from(c); its two halfedges there are c and prev(c). Walking one
// fan per vertex covers every corner exactly when no vertex has a second fan, so the clean
// case needs one bit per vertex and no mark per corner. visit(h, twin[h]) sees every halfedge
// in order, as in check_connected.
template <class Layout, class Visit>
Diagnostic check_vertex_fans(uint32_t num_vertices, const Layout& m, const std::vector<uint32_t>& twin,
                             Visit&& visit)
{
    const uint32_t nh = m.num_halfedges();
    std::vector<uint64_t> walked((size_t(num_vertices) + 63) / 64, 0);
    uint64_t covered = 0;
    for (uint32_t c0 = 0; c0 < nh; ++c0)
    {
        visit(c0, twin[c0]);
        const uint32_t v = m.from(c0);
        uint64_t& word = walked[v >> 6];
        const uint64_t bit = uint64_t(1) << (v & 63);
        if (word & bit) continue;
        word |= bit;
        covered += walk_fan(m, twin.data(), c0, [](uint32_t) {});
    }
    if (covered == nh) return {};
    // Error path only: find the lowest vertex with two fans and count them.
    std::vector<uint32_t> fan_of(nh, invalid_index), fans(num_vertices, 0);
    for (uint32_t c0 = 0; c0 < nh; ++c0)
    {
        if (fan_of[c0] != invalid_index) continue;
        ++fans[m.from(c0)];
        walk_fan(m, twin.data(), c0, [&fan_of, c0](uint32_t c) { fan_of[c] = c0; });
    }
    Diagnostic d = make(Status::non_manifold_vertex);
    for (uint32_t v = 0; v < num_vertices && d.vertex == invalid_index; ++v)
        if (fans[v] > 1)
        {
            d.vertex = v;
            d.value = std::min(fans[v], 255u);
        }
    return d;
}

// The disconnected diagnostic once `parts` has joined the faces across every edge.
Diagnostic disconnected_check(detail::UnionFind& parts, uint32_t nf)
{
    if (parts.sets() < 2) return {};
    Diagnostic d = make(Status::disconnected);
    d.value = parts.sets();
    const uint32_t root0 = parts.find(0);
    for (uint32_t f = 1; f < nf && d.face == invalid_index; ++f)
        if (parts.find(f) != root0) d.face = f;
    return d;
}

// Connected components of the dual graph: a union-find over faces, joined across every edge
// in face order. Unlike a breadth-first search, this reads the twin table in memory order.
// Only earlier faces have been joined when face f comes up, so f is still a root of its own
// and one find per neighbour suffices. visit(h, twin[h]) sees every halfedge in order, for a
// caller that wants one more pass over the twins without reading them again.
template <class Layout, class Visit>
Diagnostic check_connected(const Layout& m, const std::vector<uint32_t>& twin, Visit&& visit)
{
    const uint32_t nf = m.num_faces();
    detail::UnionFind parts(nf);
    for (uint32_t f = 0; f < nf; ++f)
    {
        uint32_t root = f;
        for (uint32_t h = m.begin(f); h < m.end(f); ++h)
        {
            const uint32_t t = twin[h];
            visit(h, t);
            const uint32_t g = m.face(t);
            if (g >= f) continue;
            if (const uint32_t r = parts.find(g); r != root) root = parts.link(root, r);
        }
    }
    return disconnected_check(parts, nf);
}

// The checks after the per-face ones, in their documented order, once count_by_lower_vertex
// (or check_and_count_quads) has filled `end`. `bucket` is scratch space.
template <class Layout, class Visit>
Diagnostic check_topology(uint32_t num_vertices, const Layout& m, std::vector<uint32_t>& twin,
                          std::vector<uint32_t>& end, std::vector<uint32_t>& bucket, Visit&& visit)
{
    group_by_lower_vertex(num_vertices, m, end, bucket);
    Diagnostic d = match_edges(num_vertices, m, end, bucket, twin);
    if (!d.ok()) return d;
    d = check_vertex_fans(num_vertices, m, twin, [](uint32_t, uint32_t) {});
    if (!d.ok()) return d;
    return check_connected(m, twin, visit);
}

} // namespace

namespace detail
{

Diagnostic check_face_list(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                           std::span<const uint32_t> indices, bool quads_only)
{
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


} // namespace detail

Diagnostic validate_polygon_mesh(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                                 std::span<const uint32_t> indices)
{
    Diagnostic d = check_faces(num_vertices, face_sizes, indices, false);
    if (!d.ok()) return d;
    PolyLayout m{indices.data(), std::vector<uint32_t>(face_sizes.size() + 1, 0), {}};
    m.face_of.resize(indices.size());
    for (size_t f = 0; f < face_sizes.size(); ++f)
    {
        m.first[f + 1] = m.first[f] + face_sizes[f];
        std::fill(m.face_of.begin() + m.first[f], m.face_of.begin() + m.first[f + 1], uint32_t(f));
    }
    std::vector<uint32_t> twin, end, bucket;
    count_by_lower_vertex(num_vertices, m, end);
    return check_topology(num_vertices, m, twin, end, bucket, [](uint32_t, uint32_t) {});
}

namespace
{

// A visit(h, twin[h]) for a pass over the halfedges in order that numbers the edges in the
// order of their lower halfedge: ids[h] for every halfedge, first[e] for every edge. The
// split's union-find then walks memory roughly in face order.
struct EdgeNumbering
{
    uint32_t* ids;
    uint32_t* first;
    uint32_t count = 0;
    void operator()(uint32_t h, uint32_t t)
    {
        if (t <= h) return;
        ids[h] = ids[t] = count;
        first[count++] = h;
    }
};

// The fast path of build_from_quads: one pass matches the edges and joins the faces
// (quad_edge_match.h), then come the vertex fans and the edge numbering. Returns false,
// leaving the buffers as scratch, when the one pass cannot vouch for the mesh; the general
// checks then find the problem. `edge` and `edge_halfedge` serve as the pass's slots and
// vertex states before they get their final contents.
bool build_clean_quads(uint32_t num_vertices, const std::vector<uint32_t>& quads, std::vector<uint32_t>& twin,
                       std::vector<uint32_t>& edge, std::vector<uint32_t>& edge_halfedge, Diagnostic& d)
{
    const uint32_t nh = uint32_t(quads.size()), nf = nh / 4;
    detail::resize_huge(twin, nh);
    detail::resize_huge(edge, std::max<size_t>(nh, size_t(detail::quad_match_slots) * num_vertices));
    detail::resize_huge(edge_halfedge, std::max<size_t>(nh / 2, (size_t(num_vertices) + 3) / 4));
    detail::UnionFind parts(nf);
    const detail::QuadMatchResult r =
        detail::match_quad_edges(num_vertices, quads, twin.data(), edge.data(),
                                 reinterpret_cast<uint8_t*>(edge_halfedge.data()), parts);
    if (!r.clean) return false;
    // The edges are numbered on the fan check's pass over the twins.
    edge.resize(nh);
    edge_halfedge.resize(nh / 2);
    EdgeNumbering numbering{edge.data(), edge_halfedge.data()};
    const QuadLayout m{quads.data(), nf};
    d = check_vertex_fans(num_vertices, m, twin, numbering);
    if (!d.ok()) return true;
    assert(numbering.count == nh / 2);
    d = r.faces_joined ? disconnected_check(parts, nf) : check_connected(m, twin, [](uint32_t, uint32_t) {});
    return true;
}

// Validates an all-quad index array and, if it is good, moves it into `out` with its
// halfedge tables. The scratch space of the checks is `out`'s own edge tables, so a caller
// that rebuilds into the same QuadMesh allocates (and page-faults) nothing new.
Diagnostic build_from_quads(uint32_t num_vertices, std::vector<uint32_t>&& quads, QuadMesh& out)
{
    std::vector<uint32_t> twin = std::move(out.twin), edge = std::move(out.edge),
                          edge_halfedge = std::move(out.edge_halfedge);
    out = QuadMesh{};
    const uint32_t nh = uint32_t(quads.size());
    Diagnostic d;
    // The fast path's scratch is 17 bytes a vertex. A closed quad mesh uses at most F + 2
    // vertices per component, so more vertices than halfedges means many unreferenced ones;
    // those meshes go to the general checks, whose scratch is 4 bytes a vertex.
    const bool fits = !quads.empty() && quads.size() < size_t(invalid_index) && num_vertices <= quads.size();
    if (!fits || !build_clean_quads(num_vertices, quads, twin, edge, edge_halfedge, d))
    {
        // The general checks, which name the first problem. They also build a clean mesh: one
        // with more vertices than halfedges, or, were the two paths ever to disagree, one the
        // fast path refused (the tests compare both on good and broken meshes).
        // edge_halfedge first serves as the V + 1 bucket ends; reserving its final size up
        // front keeps the later resize from reallocating.
        detail::reserve_huge(edge_halfedge, std::max<size_t>(quads.size() / 2, size_t(num_vertices) + 1));
        d = check_and_count_quads(num_vertices, quads, edge_halfedge);
        if (!d.ok()) return d;
        // `edge` holds the bucket of the checks, then the edge ids; `edge_halfedge` the bucket
        // ends, then each edge's first halfedge. The numbering rides on the component check's
        // pass over the twins, when both buffers are free again.
        detail::resize_huge(edge, nh);
        edge_halfedge.resize(std::max<size_t>(nh / 2, size_t(num_vertices) + 1));
        EdgeNumbering numbering{edge.data(), edge_halfedge.data()};
        d = check_topology(num_vertices, QuadLayout{quads.data(), nh / 4}, twin, edge_halfedge, edge, numbering);
        assert(!d.ok() || numbering.count == nh / 2);
        edge_halfedge.resize(nh / 2);
    }
    if (!d.ok()) return d;
    out.num_vertices = num_vertices;
    out.corners = std::move(quads);
    out.twin = std::move(twin);
    out.edge = std::move(edge);
    out.edge_halfedge = std::move(edge_halfedge);
    return {};
}

// An all-quad index array must hold 4 indices a face; a trailing partial face is not a quad.
Diagnostic check_quad_array(size_t n)
{
    if (n % 4 == 0) return {};
    Diagnostic d = make(Status::not_quad);
    d.face = uint32_t(n / 4);
    d.value = uint32_t(n % 4);
    return d;
}

// A copy of the caller's indices in out.corners' storage, so that rebuilding into the same
// QuadMesh reuses it. Indices that are that storage themselves are copied first.
std::vector<uint32_t> copy_corners(std::span<const uint32_t> indices, QuadMesh& out)
{
    std::vector<uint32_t> corners = std::move(out.corners);
    const std::less<const uint32_t*> before;
    if (!indices.empty() && !before(indices.data(), corners.data()) &&
        before(indices.data(), corners.data() + corners.size()))
        return std::vector<uint32_t>(indices.begin(), indices.end());
    corners.clear();
    detail::reserve_huge(corners, indices.size());
    corners.assign(indices.begin(), indices.end());
    return corners;
}

} // namespace

Diagnostic build_quad_mesh(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                           std::span<const uint32_t> indices, QuadMesh& out)
{
    Diagnostic d;
    if (face_sizes.empty()) d = make(Status::empty);
    for (size_t f = 0; f < face_sizes.size() && d.ok(); ++f)
        if (face_sizes[f] != 4)
        {
            d = make(Status::not_quad);
            d.face = uint32_t(f);
            d.value = face_sizes[f];
        }
    if (d.ok() && indices.size() != 4 * face_sizes.size()) d = check_faces(num_vertices, face_sizes, indices, true);
    if (d.ok()) return build_quad_mesh(num_vertices, copy_corners(indices, out), out);
    out = QuadMesh{};
    return d;
}

Diagnostic build_quad_mesh(uint32_t num_vertices, std::vector<uint32_t>&& quads, QuadMesh& out)
{
    Diagnostic d = check_quad_array(quads.size());
    if (d.ok()) return build_from_quads(num_vertices, std::move(quads), out);
    out = QuadMesh{};
    return d;
}

Diagnostic build_quad_mesh(uint32_t num_vertices, std::span<const uint32_t> quads, QuadMesh& out)
{
    return build_quad_mesh(num_vertices, copy_corners(quads, out), out);
}

} // namespace hamstrip
