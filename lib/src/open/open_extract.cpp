// The strip walk on a polygon mesh: triangulates every face as its mode says, links the
// triangles, walks each open strip from an end and then each closed one, and writes the
// generalized strips (paper sec. 1) and one joined GL strip.
#include "open/link_state.h"
#include "support/huge_pages.h"

#include <algorithm>

namespace hamstrip::detail
{
namespace
{

// Triangles of the mesh and their links. Triangle ids of face f start at first[f] - 2f (an
// n-gon has n - 2). Slot k of triangle t: nb[2t+k], the triangle across it (invalid_index when
// free), and via[2t+k], the halfedge of t's face it crosses, or invalid_index for a diagonal
// inside the face (a triangulation's two triangles share at most one diagonal, so their common
// vertices name it; mesh links keep their halfedge, since two faces may share three vertices).
struct TriangleGraph
{
    std::vector<uint32_t> tri, nb, via, face;
};

constexpr uint32_t none = invalid_index;

// Corner positions of a zig-zag path triangulation of an n-gon from the ear at corner x to the
// ear at y (x != y, not adjacent): ear (x-1, x, x+1), then one vertex at a time, alternating
// sides, until y closes the last ear. Every triangle keeps the face's winding.
void zigzag(uint32_t n, uint32_t x, uint32_t y, uint32_t* out)
{
    uint32_t L = (x + n - 1) % n, R = (x + 1) % n;
    out[0] = L, out[1] = x, out[2] = R;
    out += 3;
    bool right = true;
    for (uint32_t k = 1; k < n - 2; ++k)
    {
        const uint32_t nr = (R + 1) % n, nl = (L + n - 1) % n;
        // The last vertex added is y itself; before that each side stops short of it.
        const bool can_r = nr != y || nl == y, can_l = nl != y;
        if ((right && can_r) || !can_l)
        {
            out[0] = L, out[1] = R, out[2] = nr;
            R = nr;
        }
        else
        {
            out[0] = nl, out[1] = L, out[2] = R;
            L = nl;
        }
        out += 3;
        right = !right;
    }
}

uint32_t cyc_dist(uint32_t a, uint32_t b, uint32_t n)
{
    const uint32_t d = (a + n - b) % n;
    return std::min(d, n - d);
}

// Triangulates face f and fills its slots; he_slot[h] = 2t + k for each used halfedge h.
void build_face(const PolygonMesh& m, const LinkState& s, uint32_t f, TriangleGraph& g,
                std::vector<uint32_t>& he_slot)
{
    const uint32_t b0 = m.first[f], n = m.face_size(f), t0 = b0 - 2 * f;
    const uint32_t* c = m.corners.data() + b0;
    for (uint32_t k = 0; k < n - 2; ++k)
        g.face[t0 + k] = f;
    if (s.taubin[f])
    {
        // The paper's split: triangle 0 holds local edges b, b+1; triangle 1 edges b+2, b+3.
        const uint32_t b = s.diag[f];
        const uint32_t v[6] = {c[b], c[(b + 1) & 3u], c[(b + 2) & 3u], c[(b + 2) & 3u], c[(b + 3) & 3u],
                               c[b]};
        std::copy(v, v + 6, g.tri.begin() + 3 * size_t(t0));
        for (uint32_t j = 0; j < 4; ++j)
        {
            const uint32_t k = (b + j) & 3u, slot = 2 * t0 + j;
            if (s.used[b0 + k]) he_slot[b0 + k] = slot;
        }
        return;
    }
    // Pass-through: the used edges (at most two) go on the two end ears.
    uint32_t e[2] = {none, none}, ne = 0;
    for (uint32_t k = 0; k < n; ++k)
        if (s.used[b0 + k]) e[ne++] = k;
    uint32_t pos[3 * 64];
    std::vector<uint32_t> big;
    uint32_t* p = pos;
    if (n > 66)
    {
        big.resize(3 * size_t(n));
        p = big.data();
    }
    uint32_t x = 1, y = 2;
    if (n == 3)
        p[0] = 0, p[1] = 1, p[2] = 2;
    else
    {
        if (ne == 0)
            x = 1, y = 1 + n / 2;
        else if (ne == 1)
            x = e[0], y = (e[0] + n / 2) % n;
        else
        {
            bool found = false;
            for (uint32_t i = 0; i < 4 && !found; ++i)
            {
                x = (e[0] + (i >> 1)) % n, y = (e[1] + (i & 1u)) % n;
                found = cyc_dist(x, y, n) >= 2;
            }
        }
        zigzag(n, x, y, p);
    }
    for (uint32_t k = 0; k < n - 2; ++k)
        for (uint32_t j = 0; j < 3; ++j)
            g.tri[3 * size_t(t0 + k) + j] = c[p[3 * k + j]];
    // Internal links along the path: slot 1 of a triangle to slot 0 of the next.
    for (uint32_t k = 0; k + 1 < n - 2; ++k)
    {
        g.nb[2 * (t0 + k) + 1] = t0 + k + 1;
        g.nb[2 * (t0 + k + 1)] = t0 + k;
    }
    // The first used edge lies on the first ear (x was chosen beside it), the second on the
    // last ear: slot 0 of the first triangle, slot 1 of the last (one triangle: both its slots).
    if (ne > 0) he_slot[b0 + e[0]] = 2 * t0;
    if (ne > 1) he_slot[b0 + e[1]] = 2 * (t0 + n - 3) + 1;
}

bool has(const uint32_t* t, uint32_t v)
{
    return t[0] == v || t[1] == v || t[2] == v;
}

// The two vertices of the link in slot k of triangle t.
void link_edge(const PolygonMesh& m, const TriangleGraph& g, uint32_t t, uint32_t k, uint32_t& p, uint32_t& q)
{
    const uint32_t h = g.via[2 * t + k];
    if (h != none)
    {
        p = m.from(h), q = m.to(h);
        return;
    }
    const uint32_t* x = g.tri.data() + 3 * size_t(t);
    const uint32_t* y = g.tri.data() + 3 * size_t(g.nb[2 * t + k]);
    uint32_t found[3] = {0, 0, 0}, nfound = 0;
    for (uint32_t i = 0; i < 3; ++i)
        if (has(y, x[i])) found[nfound++] = x[i];
    p = found[0], q = found[1];
}

} // namespace

void extract_strips(const PolygonMesh& m, const LinkState& s, StripSet& out)
{
    const uint32_t nf = m.num_faces(), nh = m.num_halfedges();
    const uint32_t nt = nh - 2 * nf;
    TriangleGraph g;
    resize_huge(g.tri, 3 * size_t(nt));
    assign_huge(g.nb, 2 * size_t(nt), none);
    assign_huge(g.via, 2 * size_t(nt), none);
    resize_huge(g.face, nt);
    std::vector<uint32_t> he_slot;
    assign_huge(he_slot, nh, none);
    uint32_t pass = 0, pass_quads = 0;
    for (uint32_t f = 0; f < nf; ++f)
    {
        build_face(m, s, f, g, he_slot);
        if (!s.taubin[f])
        {
            ++pass;
            pass_quads += m.face_size(f) == 4;
        }
    }
    for (uint32_t h = 0; h < nh; ++h)
        if (he_slot[h] != none)
        {
            g.nb[he_slot[h]] = he_slot[m.twin[h]] >> 1;
            g.via[he_slot[h]] = h;
        }

    out = StripSet{};
    out.num_vertices = m.num_vertices;
    reserve_huge(out.triangles, 3 * size_t(nt));
    reserve_huge(out.triangle_face, nt);
    reserve_huge(out.generalized, nt + 2 * size_t(nf));
    reserve_huge(out.swaps, nt);
    reserve_huge(out.gl, 2 * size_t(nt) + 3 * size_t(nf));
    out.strip_first.push_back(0);
    out.stats.pass_through_faces = pass;
    out.stats.pass_through_quads = pass_quads;
    std::vector<uint8_t> done;
    assign_huge(done, nt, uint8_t(0));
    std::vector<uint32_t> seq, exit_slot;
    reserve_huge(seq, nt);
    reserve_huge(exit_slot, nt);

    // The slot of triangle y holding the link that x's slot k crosses.
    auto entry_slot = [&](uint32_t x, uint32_t k)
    {
        const uint32_t y = g.nb[2 * x + k], h = g.via[2 * x + k];
        if (h != none) return he_slot[m.twin[h]] & 1u;
        return g.nb[2 * y] == x && g.via[2 * y] == none ? 0u : 1u;
    };
    auto tri = [&](uint32_t t) { return g.tri.data() + 3 * size_t(t); };

    // Walks from t0 leaving by slot k0 (none: a single triangle) and writes one strip.
    auto walk = [&](uint32_t t0, uint32_t k0, bool closed)
    {
        seq.clear();
        exit_slot.clear();
        uint32_t t = t0, k = k0;
        for (;;)
        {
            seq.push_back(t);
            exit_slot.push_back(k);
            done[t] = 1;
            if (k == none) break;
            const uint32_t nx = g.nb[2 * t + k];
            const uint32_t j = entry_slot(t, k);
            if (closed && nx == t0) break;
            t = nx;
            k = g.nb[2 * t + (1u - j)] == none ? none : 1u - j;
            if (k == none) // an open strip's far end
            {
                seq.push_back(t);
                exit_slot.push_back(none);
                done[t] = 1;
                break;
            }
        }
        const size_t len = seq.size();
        // First window: for a closed strip the link to the last triangle, ordered so that
        // (g0, g1, g2) keeps the winding; for an open one, a rotation of the first triangle whose
        // third vertex lies on the exit.
        const uint32_t* t0v = tri(seq[0]);
        uint32_t r = 0;
        if (len > 1)
        {
            uint32_t p = 0, q = 0;
            link_edge(m, g, seq[0], closed ? 1u - exit_slot[0] : exit_slot[0], p, q);
            // closed: g2 is off the entry {p, q}; open: g2 is on the exit {p, q}.
            while (r < 2 && ((t0v[(r + 2) % 3] == p || t0v[(r + 2) % 3] == q) == closed))
                ++r;
        }
        uint32_t a = t0v[r % 3], b = t0v[(r + 1) % 3];
        if (!out.gl.empty())
        {
            // Join: repeat the last index and the first, and once more where needed so that the
            // strip starts at an even position (its triangles keep their winding).
            out.gl.push_back(out.gl.back());
            out.gl.push_back(a);
            if (out.gl.size() & 1u) out.gl.push_back(a);
        }
        out.generalized.push_back(a);
        out.generalized.push_back(b);
        out.gl.push_back(a);
        out.gl.push_back(b);
        for (size_t i = 0; i < len; ++i)
        {
            const uint32_t* v = tri(seq[i]);
            out.triangles.insert(out.triangles.end(), v, v + 3);
            out.triangle_face.push_back(g.face[seq[i]]);
            const uint32_t c = v[0] != a && v[0] != b ? v[0] : v[1] != a && v[1] != b ? v[1] : v[2];
            out.generalized.push_back(c);
            if (i + 1 == len)
            {
                out.gl.push_back(c);
                break;
            }
            uint32_t p = 0, q = 0;
            link_edge(m, g, seq[i], exit_slot[i], p, q);
            const uint8_t swap = uint8_t(p == a || q == a);
            out.swaps.push_back(swap);
            if (swap) out.gl.push_back(a);
            out.gl.push_back(c);
            if (!swap) a = b;
            b = c;
        }
        out.strip_closed.push_back(uint8_t(closed));
        out.strip_first.push_back(uint32_t(out.triangle_face.size()));
    };

    for (uint32_t t = 0; t < nt; ++t)
    {
        if (done[t]) continue;
        const bool free0 = g.nb[2 * t] == none, free1 = g.nb[2 * t + 1] == none;
        if (free0 && free1)
            walk(t, none, false);
        else if (free0 || free1)
            walk(t, free0 ? 1u : 0u, false);
    }
    for (uint32_t t = 0; t < nt; ++t)
        if (!done[t]) walk(t, 0, true);
    out.stats.strips = out.num_strips();
    out.stats.closed_strips =
        uint32_t(std::count(out.strip_closed.begin(), out.strip_closed.end(), uint8_t(1)));
}

} // namespace hamstrip::detail
