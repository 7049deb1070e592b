// Shape generators (shapes.h): torus, subdivided cube, Klein bottle, voxel genus-g surfaces, and
// one level of Catmull-Clark refinement for any polygon mesh.
//
// The cube and the genus surfaces are built as grids of quads on integer lattice points: every
// face of the cube (or every exposed voxel face) is one square patch of quads, and patches share
// their border points. Points are merged by sorting their lattice keys, then numbered in order of
// first use by the faces, so that vertex order follows face order (row by row within a patch).
// Everything is deterministic. Standard library only.
#include <hamstrip/shapes.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <utility>

namespace hamstrip
{
namespace
{

constexpr double two_pi = 2.0 * std::numbers::pi;

// Square patches of quads on an integer lattice, merged into one mesh.
class LatticePatches
{
public:
    // Lattice points are (x, y, z) with 0 <= y < ey, 0 <= z < ez (x is unbounded: it is the
    // most significant part of the key).
    LatticePatches(uint64_t ey, uint64_t ez) : ey_(ey), ez_(ez) {}

    // An r x r grid of quads on the square origin + a*u + b*v, 0 <= a, b <= r, where u and v are
    // unit lattice axes. Quads run (a,b) (a+1,b) (a+1,b+1) (a,b+1): counter-clockwise seen from
    // the side u x v points to.
    void add_patch(const int64_t origin[3], const int u[3], const int v[3], uint32_t r)
    {
        const uint32_t base = uint32_t(keys_.size());
        for (uint32_t b = 0; b <= r; ++b)
            for (uint32_t a = 0; a <= r; ++a)
            {
                int64_t p[3];
                for (int c = 0; c < 3; ++c)
                    p[c] = origin[c] + int64_t(a) * u[c] + int64_t(b) * v[c];
                keys_.push_back((uint64_t(p[0]) * ey_ + uint64_t(p[1])) * ez_ + uint64_t(p[2]));
            }
        const uint32_t row = r + 1;
        for (uint32_t b = 0; b < r; ++b)
            for (uint32_t a = 0; a < r; ++a)
            {
                const uint32_t p = base + b * row + a;
                corners_.insert(corners_.end(), {p, p + 1, p + 1 + row, p + row});
            }
    }

    // The merged mesh; position(x, y, z, out) maps a lattice point to space.
    template <typename Position> PolyMesh finish(Position position) const
    {
        // Merge equal keys: sort (key, local point) pairs, one id per distinct key.
        std::vector<std::pair<uint64_t, uint32_t>> order(keys_.size());
        for (uint32_t i = 0; i < keys_.size(); ++i)
            order[i] = {keys_[i], i};
        std::sort(order.begin(), order.end());
        std::vector<uint32_t> group(keys_.size());
        std::vector<uint64_t> group_key;
        for (size_t i = 0; i < order.size(); ++i)
        {
            if (i == 0 || order[i].first != order[i - 1].first)
                group_key.push_back(order[i].first);
            group[order[i].second] = uint32_t(group_key.size() - 1);
        }
        // Number vertices by first use.
        std::vector<uint32_t> id(group_key.size(), 0xffffffffu);
        PolyMesh m;
        m.indices.resize(corners_.size());
        m.face_sizes.assign(corners_.size() / 4, 4);
        m.positions.reserve(group_key.size() * 3);
        uint32_t next = 0;
        for (size_t k = 0; k < corners_.size(); ++k)
        {
            const uint32_t g = group[corners_[k]];
            if (id[g] == 0xffffffffu)
            {
                id[g] = next++;
                const uint64_t key = group_key[g];
                const uint64_t z = key % ez_, y = (key / ez_) % ey_, x = key / ez_ / ey_;
                double p[3];
                position(double(x), double(y), double(z), p);
                m.positions.insert(m.positions.end(), {p[0], p[1], p[2]});
            }
            m.indices[k] = id[g];
        }
        return m;
    }

private:
    uint64_t ey_, ez_;
    std::vector<uint64_t> keys_;     // lattice key of each patch point
    std::vector<uint32_t> corners_;  // 4 patch points per quad
};

// The six face directions of an axis-aligned box: outward normal axis and sign, and tangent axes
// u, v with u x v = normal, so that patches built with them are counter-clockwise from outside.
struct BoxFace
{
    int axis, sign;
    int u[3], v[3];
};
constexpr BoxFace box_faces[6] = {
    {0, +1, {0, 1, 0}, {0, 0, 1}}, // +X: Y x Z = X
    {0, -1, {0, 0, 1}, {0, 1, 0}}, // -X: Z x Y = -X
    {1, +1, {0, 0, 1}, {1, 0, 0}}, // +Y: Z x X = Y
    {1, -1, {1, 0, 0}, {0, 0, 1}}, // -Y: X x Z = -Y
    {2, +1, {1, 0, 0}, {0, 1, 0}}, // +Z: X x Y = Z
    {2, -1, {0, 1, 0}, {1, 0, 0}}, // -Z: Y x X = -Z
};

} // namespace

PolyMesh make_torus(uint32_t n, uint32_t m)
{
    assert(n >= 3 && m >= 3);
    // Major radius 1, minor 0.4: a ring that reads as a torus at any grid size.
    const double big = 1.0, small = 0.4;
    PolyMesh mesh;
    mesh.positions.reserve(size_t(n) * m * 3);
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j)
        {
            const double u = two_pi * i / n, v = two_pi * j / m;
            const double ring = big + small * std::cos(v);
            mesh.positions.insert(mesh.positions.end(), {ring * std::cos(u), ring * std::sin(u), small * std::sin(v)});
        }
    // Vertex (i, j) is i*m + j. Going +i then +j turns counter-clockwise seen from outside:
    // d/du x d/dv points away from the tube's core circle.
    mesh.face_sizes.assign(size_t(n) * m, 4);
    mesh.indices.reserve(size_t(n) * m * 4);
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j)
        {
            const uint32_t i1 = (i + 1) % n, j1 = (j + 1) % m;
            mesh.indices.insert(mesh.indices.end(), {i * m + j, i1 * m + j, i1 * m + j1, i * m + j1});
        }
    return mesh;
}

PolyMesh make_cube(uint32_t levels)
{
    assert(levels <= 13); // 6*4^13 faces: the last level whose indices fit 32 bits
    // Catmull-Clark refinement of a quad cube leaves, on every face of the cube, an N x N grid
    // (N = 2^L) sharing its border with the neighbouring faces: built here directly.
    const uint32_t n = 1u << levels;
    const uint64_t ext = uint64_t(n) + 1;
    LatticePatches lattice(ext, ext);
    for (const BoxFace& f : box_faces)
    {
        int64_t origin[3] = {0, 0, 0};
        origin[f.axis] = f.sign > 0 ? int64_t(n) : 0;
        lattice.add_patch(origin, f.u, f.v, n);
    }
    // Rounded: the cube [-1,1]^3 mapped onto the unit sphere by the area-balanced map
    // x' = x sqrt(1 - y^2/2 - z^2/2 + y^2 z^2/3) (and cyclically), which keeps the grid cells of
    // similar size, unlike plain normalization that crowds them toward the face centres.
    return lattice.finish([n](double x, double y, double z, double out[3]) {
        const double a = 2 * x / n - 1, b = 2 * y / n - 1, c = 2 * z / n - 1;
        out[0] = a * std::sqrt(std::max(0.0, 1 - b * b / 2 - c * c / 2 + b * b * c * c / 3));
        out[1] = b * std::sqrt(std::max(0.0, 1 - c * c / 2 - a * a / 2 + c * c * a * a / 3));
        out[2] = c * std::sqrt(std::max(0.0, 1 - a * a / 2 - b * b / 2 + a * a * b * b / 3));
    });
}

PolyMesh make_klein(uint32_t n, uint32_t m)
{
    assert(n >= 3 && m >= 3); // n = 2 or m = 2 would put one edge in four faces
    // Figure-8 immersion: (u, v) in [0, 2pi)^2,
    //   x = (r + cos(u/2) sin v - sin(u/2) sin 2v) cos u,  y = (...) sin u,
    //   z = sin(u/2) sin v + cos(u/2) sin 2v,
    // where (u + 2pi, v) is the same point as (u, -v): the twisted identification along u.
    const double r = 2.0;
    PolyMesh mesh;
    mesh.positions.reserve(size_t(n) * m * 3);
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j)
        {
            const double u = two_pi * i / n, v = two_pi * j / m;
            const double c = std::cos(u / 2), s = std::sin(u / 2);
            const double w = r + c * std::sin(v) - s * std::sin(2 * v);
            mesh.positions.insert(mesh.positions.end(),
                                  {w * std::cos(u), w * std::sin(u), s * std::sin(v) + c * std::sin(2 * v)});
        }
    // Vertex (i, j) is i*m + j; stepping past i = n-1 lands on (0, -j mod m).
    auto vid = [n, m](uint32_t i, uint32_t j) {
        j %= m;
        if (i == n)
            return (m - j) % m;
        return i * m + j;
    };
    mesh.face_sizes.assign(size_t(n) * m, 4);
    mesh.indices.reserve(size_t(n) * m * 4);
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < m; ++j)
            mesh.indices.insert(mesh.indices.end(), {vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)});
    return mesh;
}

PolyMesh make_genus(uint32_t g, uint32_t refine)
{
    assert(refine >= 1);
    // Voxels (x, y) with 0 <= x < 3, 0 <= y < 2g+1, one layer thick; tunnels at (1, 2i+1).
    // Each tunnel is ringed by solid voxels on all eight sides and tunnels are two apart, so no
    // two empty cells share an edge or a corner inside the slab: the boundary is a manifold.
    const uint32_t nx = 3, ny = 2 * g + 1;
    auto solid = [&](int64_t x, int64_t y, int64_t z) {
        if (x < 0 || y < 0 || z != 0 || x >= int64_t(nx) || y >= int64_t(ny))
            return false;
        return !(x == 1 && y % 2 == 1);
    };
    const uint64_t r = refine;
    LatticePatches lattice(ny * r + 1, r + 1);
    for (int64_t y = 0; y < int64_t(ny); ++y)
        for (int64_t x = 0; x < int64_t(nx); ++x)
        {
            if (!solid(x, y, 0))
                continue;
            const int64_t cell[3] = {x, y, 0};
            for (const BoxFace& f : box_faces)
            {
                int64_t nb[3] = {x, y, 0};
                nb[f.axis] += f.sign;
                if (solid(nb[0], nb[1], nb[2]))
                    continue; // interior face
                int64_t origin[3];
                for (int c = 0; c < 3; ++c)
                    origin[c] = cell[c] * int64_t(r);
                if (f.sign > 0)
                    origin[f.axis] += int64_t(r);
                lattice.add_patch(origin, f.u, f.v, refine);
            }
        }
    // Unit voxels, centred on the origin.
    const double cx = nx / 2.0, cy = ny / 2.0, cz = 0.5, s = 1.0 / double(r);
    return lattice.finish([=](double x, double y, double z, double out[3]) {
        out[0] = x * s - cx;
        out[1] = y * s - cy;
        out[2] = z * s - cz;
    });
}

PolyMesh refine_catmull_clark(const PolyMesh& mesh)
{
    const uint32_t nv = mesh.num_vertices(), nf = mesh.num_faces();
    const size_t nh = mesh.indices.size();
    // Halfedge h is corner k of face f: from indices[h] to the face's next corner.
    std::vector<uint32_t> face_start(size_t(nf) + 1, 0);
    for (uint32_t f = 0; f < nf; ++f)
        face_start[f + 1] = face_start[f] + mesh.face_sizes[f];
    assert(face_start[nf] == nh);
    std::vector<uint32_t> next_corner(nh);
    for (uint32_t f = 0; f < nf; ++f)
        for (uint32_t k = face_start[f]; k < face_start[f + 1]; ++k)
            next_corner[k] = k + 1 < face_start[f + 1] ? k + 1 : face_start[f];

    // Edges: halfedges bucketed by their lower vertex (a counting sort), then matched by their
    // upper vertex within the bucket. Ids follow (lower vertex, first appearance): deterministic.
    std::vector<uint32_t> bucket_start(size_t(nv) + 1, 0);
    for (size_t h = 0; h < nh; ++h)
        ++bucket_start[std::min(mesh.indices[h], mesh.indices[next_corner[h]]) + 1];
    for (uint32_t v = 0; v < nv; ++v)
        bucket_start[v + 1] += bucket_start[v];
    std::vector<uint32_t> bucket(nh);
    {
        std::vector<uint32_t> fill(bucket_start.begin(), bucket_start.end() - 1);
        for (size_t h = 0; h < nh; ++h)
            bucket[fill[std::min(mesh.indices[h], mesh.indices[next_corner[h]])]++] = uint32_t(h);
    }
    std::vector<uint32_t> edge_of(nh);
    std::vector<uint32_t> edge_v0, edge_v1, edge_faces; // endpoints, number of halfedges
    for (uint32_t v = 0; v < nv; ++v)
    {
        const uint32_t b = bucket_start[v], e = bucket_start[v + 1];
        const uint32_t first_edge = uint32_t(edge_v0.size());
        auto upper = [&](uint32_t h) { return std::max(mesh.indices[h], mesh.indices[next_corner[h]]); };
        if (e - b > 32) // a high-valence vertex: group by sorting instead of scanning
            std::sort(bucket.begin() + b, bucket.begin() + e, [&](uint32_t h0, uint32_t h1) {
                return std::pair(upper(h0), h0) < std::pair(upper(h1), h1);
            });
        for (uint32_t i = b; i < e; ++i)
        {
            const uint32_t h = bucket[i];
            const uint32_t other = upper(h);
            uint32_t id = uint32_t(edge_v0.size());
            if (e - b > 32)
            {
                if (id > first_edge && edge_v1[id - 1] == other)
                    id = id - 1;
            }
            else // a vertex's few edges: a linear scan beats hashing at valence ~4-8
                for (uint32_t k = first_edge; k < edge_v0.size(); ++k)
                    if (edge_v1[k] == other)
                    {
                        id = k;
                        break;
                    }
            if (id == edge_v0.size())
            {
                edge_v0.push_back(v);
                edge_v1.push_back(other);
                edge_faces.push_back(0);
            }
            ++edge_faces[id];
            edge_of[h] = id;
        }
    }
    const uint32_t ne = uint32_t(edge_v0.size());

    // Positions. Face points: centroids. Edge points: (a + b + f1 + f2) / 4 on an edge of two
    // faces, the midpoint elsewhere (boundary or non-manifold). Vertex points: (Q + 2R + (n-3)P)/n
    // when every incident edge has two faces; the boundary B-spline rule (a + 6P + b) / 8 with
    // exactly two boundary edges; else the vertex stays.
    const double* P = mesh.positions.data();
    PolyMesh out;
    out.positions.assign((size_t(nv) + ne + nf) * 3, 0.0);
    double* vp = out.positions.data();
    double* ep = vp + size_t(nv) * 3;
    double* fp = ep + size_t(ne) * 3;
    for (uint32_t f = 0; f < nf; ++f)
    {
        const uint32_t k0 = face_start[f], k1 = face_start[f + 1];
        for (uint32_t k = k0; k < k1; ++k)
            for (int c = 0; c < 3; ++c)
                fp[size_t(f) * 3 + size_t(c)] += P[size_t(mesh.indices[k]) * 3 + size_t(c)];
        for (int c = 0; c < 3; ++c)
            fp[size_t(f) * 3 + size_t(c)] /= double(std::max(1u, k1 - k0));
    }
    std::vector<uint32_t> face_of(nh);
    for (uint32_t f = 0; f < nf; ++f)
        for (uint32_t k = face_start[f]; k < face_start[f + 1]; ++k)
            face_of[k] = f;
    for (uint32_t e = 0; e < ne; ++e)
        for (int c = 0; c < 3; ++c)
            ep[size_t(e) * 3 + size_t(c)] =
                P[size_t(edge_v0[e]) * 3 + size_t(c)] + P[size_t(edge_v1[e]) * 3 + size_t(c)];
    for (size_t h = 0; h < nh; ++h)
        if (edge_faces[edge_of[h]] == 2)
            for (int c = 0; c < 3; ++c)
                ep[size_t(edge_of[h]) * 3 + size_t(c)] += fp[size_t(face_of[h]) * 3 + size_t(c)];
    for (uint32_t e = 0; e < ne; ++e)
        for (int c = 0; c < 3; ++c)
            ep[size_t(e) * 3 + size_t(c)] *= edge_faces[e] == 2 ? 0.25 : 0.5;

    std::vector<double> q(size_t(nv) * 3, 0.0), rsum(size_t(nv) * 3, 0.0), bsum(size_t(nv) * 3, 0.0);
    std::vector<uint32_t> corners(nv, 0), valence(nv, 0), boundary(nv, 0);
    for (size_t h = 0; h < nh; ++h)
    {
        const uint32_t v = mesh.indices[h];
        ++corners[v];
        for (int c = 0; c < 3; ++c)
            q[size_t(v) * 3 + size_t(c)] += fp[size_t(face_of[h]) * 3 + size_t(c)];
    }
    for (uint32_t e = 0; e < ne; ++e)
        for (uint32_t end = 0; end < 2; ++end)
        {
            const uint32_t v = end ? edge_v1[e] : edge_v0[e], w = end ? edge_v0[e] : edge_v1[e];
            ++valence[v];
            for (int c = 0; c < 3; ++c)
                rsum[size_t(v) * 3 + size_t(c)] +=
                    0.5 * (P[size_t(v) * 3 + size_t(c)] + P[size_t(w) * 3 + size_t(c)]);
            if (edge_faces[e] != 2)
            {
                ++boundary[v];
                for (int c = 0; c < 3; ++c)
                    bsum[size_t(v) * 3 + size_t(c)] += P[size_t(w) * 3 + size_t(c)];
            }
        }
    for (uint32_t v = 0; v < nv; ++v)
        for (int c = 0; c < 3; ++c)
        {
            const size_t i = size_t(v) * 3 + size_t(c);
            const double n = valence[v];
            if (boundary[v] == 0 && corners[v] > 0 && valence[v] > 0)
                vp[i] = (q[i] / corners[v] + 2 * rsum[i] / n + (n - 3) * P[i]) / n;
            else if (boundary[v] == 2)
                vp[i] = (bsum[i] + 6 * P[i]) / 8;
            else
                vp[i] = P[i];
        }

    // Faces: corner k of face f gives the quad (v_k, edge(k, k+1), face f, edge(k-1, k)), which
    // keeps the parent's winding.
    out.face_sizes.assign(nh, 4);
    out.indices.resize(nh * 4);
    for (uint32_t f = 0; f < nf; ++f)
    {
        const uint32_t k0 = face_start[f], k1 = face_start[f + 1];
        for (uint32_t k = k0; k < k1; ++k)
        {
            const uint32_t prev = k == k0 ? k1 - 1 : k - 1;
            uint32_t* q4 = &out.indices[size_t(k) * 4];
            q4[0] = mesh.indices[k];
            q4[1] = nv + edge_of[k];
            q4[2] = nv + ne + f;
            q4[3] = nv + edge_of[prev];
        }
    }
    return out;
}

} // namespace hamstrip
