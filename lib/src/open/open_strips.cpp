// The strip construction on polygon meshes with boundary and mixed faces (build_strips): the
// baseline (Taubin-style linking and flips, paper sec. 4-5 generalised), then the pairing of odd
// faces and the merges that reach one strip per piece where they can.
//
// Counting (see open_strips.h): a face using u of its edges leaves (u odd) + 2 (u = 0) strip
// ends. The construction first makes every u even (so every strip is closed), then joins the
// closed strips. Strips are tracked as sets of "units" in a union-find: a Taubin quad has two
// units (its triangles), a pass-through face one (its whole path). Each root keeps the number of
// free link slots (strip ends) of its strip, so a strip is closed when that number is zero.
// Every move below joins two different strips into one, and a 2-opt exchange (remove one link
// from each, add two) does so exactly when one of the two is closed; so the union-find stays
// exact without ever listing a strip.
#include "hamstrip/open_strips.h"
#include "open/link_state.h"
#include "split/union_find.h"
#include "support/huge_pages.h"

#include <algorithm>

namespace hamstrip
{
namespace
{

using detail::LinkState;

constexpr uint32_t pairing_search_faces = 4096; // faces one pairing search may visit
// When a construction misses the bound, it is retried with other starting diagonals (and a
// rotated face order for the pairing), on meshes up to this size, at most this many times.
constexpr uint32_t retry_max_faces = 1u << 18, retry_count = 8;

struct Builder
{
    const PolygonMesh& m;
    LinkState s;

    explicit Builder(const PolygonMesh& mesh) : m(mesh) {}

    bool is_quad(uint32_t f) const { return m.face_size(f) == 4; }
    uint32_t local(uint32_t h) const { return h - m.first[m.face_of[h]]; }
    // The unit holding halfedge h: a Taubin quad's triangle (local edges diag, diag+1 are
    // triangle 0), else the face's single path.
    uint32_t unit(uint32_t h) const
    {
        const uint32_t f = m.face_of[h];
        if (!s.taubin[f]) return 2 * f;
        return 2 * f + (((local(h) - s.diag[f]) & 3u) >> 1);
    }
    // Links of a unit: a Taubin triangle's used edges, or a pass-through face's u.
    uint32_t links(uint32_t un) const
    {
        const uint32_t f = un >> 1;
        if (!s.taubin[f]) return s.u[f];
        const uint32_t b = m.first[f], k = (s.diag[f] + 2 * (un & 1u)) & 3u;
        return uint32_t(s.used[b + k]) + s.used[b + ((k + 1) & 3u)];
    }
    // Whether face f may use u2 edges with every strip through it closed: 2 (pass-through) or,
    // for a quad, 4 (Taubin).
    bool even_ok(uint32_t f, uint32_t u2) const { return u2 == 2 || (u2 == 4 && is_quad(f)); }

    void toggle(uint32_t h)
    {
        const uint32_t t = m.twin[h];
        const uint8_t now = uint8_t(!s.used[h]);
        s.used[h] = s.used[t] = now;
        if (now)
            ++s.u[m.face_of[h]], ++s.u[m.face_of[t]];
        else
            --s.u[m.face_of[h]], --s.u[m.face_of[t]];
    }

    // The baseline's links: every interior edge; a triangle or n-gon keeps two. It drops first
    // the edges whose other face also has too many (one drop serves both), then those whose
    // other face is odd (the drop makes it even), then any.
    void init_links()
    {
        const uint32_t nf = m.num_faces(), nh = m.num_halfedges();
        detail::assign_huge(s.used, nh, uint8_t(0));
        detail::assign_huge(s.u, nf, 0u);
        for (uint32_t h = 0; h < nh; ++h)
            if (m.twin[h] != invalid_index)
            {
                s.used[h] = 1;
                ++s.u[m.face_of[h]];
            }
        for (uint32_t f = 0; f < nf; ++f)
        {
            if (is_quad(f)) continue;
            for (int pass = 0; pass < 3 && s.u[f] > 2; ++pass)
                for (uint32_t h = m.first[f]; h < m.first[f + 1] && s.u[f] > 2; ++h)
                {
                    if (!s.used[h]) continue;
                    const uint32_t g = m.face_of[m.twin[h]];
                    const bool over = !is_quad(g) && s.u[g] > 2;
                    const bool odd = (s.u[g] & 1u) && s.u[g] > 2;
                    if (pass == 2 || (pass == 0 && over) || (pass == 1 && odd)) toggle(h);
                }
        }
        detail::assign_huge(s.taubin, nf, uint8_t(0));
        detail::assign_huge(s.diag, nf, uint8_t(0));
        set_modes();
    }

    void set_modes()
    {
        for (uint32_t f = 0; f < m.num_faces(); ++f)
            s.taubin[f] = uint8_t(is_quad(f) && s.u[f] >= 3);
    }

    // Starting diagonals for a retry: random_diagonals (a hash of seed and face).
    void seed_diagonals(uint64_t seed)
    {
        if (seed == 0) return;
        s.diag = random_diagonals(m.num_faces(), seed);
    }

    // Makes u even on as many faces as it can (every strip then closes): first across the edge
    // between two odd neighbours, then along a path of faces from each odd face to the nearest
    // other one, toggling the links on the path (a T-join built path by path). A face inside
    // the path changes u by -2, 0 or +2 and must stay even_ok; so must both ends.
    void pair_odd_faces(uint32_t rotate)
    {
        const uint32_t nf = m.num_faces();
        for (uint32_t i = 0; i < nf; ++i)
        {
            const uint32_t f = (i + rotate) % nf;
            if (!(s.u[f] & 1u)) continue;
            for (uint32_t h = m.first[f]; h < m.first[f + 1]; ++h)
            {
                const uint32_t t = m.twin[h];
                if (t == invalid_index) continue;
                const uint32_t g = m.face_of[t];
                if (!(s.u[g] & 1u)) continue;
                const uint32_t d2 = s.used[h] ? uint32_t(-1) : 1u;
                if (even_ok(f, s.u[f] + d2) && even_ok(g, s.u[g] + d2))
                {
                    toggle(h);
                    break;
                }
            }
        }
        // Only faces a search reaches are touched: the arrays stay untouched (and unfaulted)
        // on meshes whose odd faces all paired up with a neighbour.
        std::vector<uint32_t> seen, in_h, queue, delta_in;
        uint32_t epoch = 0;
        for (uint32_t i = 0; i < nf; ++i)
        {
            const uint32_t src = (i + rotate) % nf;
            if (!(s.u[src] & 1u)) continue;
            if (seen.empty())
            {
                detail::assign_huge(seen, nf, 0u);
                detail::resize_huge(in_h, nf);
                detail::resize_huge(delta_in, nf);
            }
            ++epoch;
            queue.clear();
            queue.push_back(src);
            seen[src] = epoch;
            in_h[src] = invalid_index;
            delta_in[src] = 0;
            bool found = false;
            for (size_t qi = 0; qi < queue.size() && !found && queue.size() < pairing_search_faces; ++qi)
            {
                const uint32_t w = queue[qi];
                for (uint32_t h = m.first[w]; h < m.first[w + 1] && !found; ++h)
                {
                    const uint32_t t = m.twin[h];
                    if (t == invalid_index || h == in_h[w]) continue;
                    const uint32_t x = m.face_of[t];
                    if (seen[x] == epoch) continue;
                    const uint32_t dh = s.used[h] ? uint32_t(-1) : 1u;
                    const uint32_t uw = s.u[w] + delta_in[w] + dh;
                    if (!even_ok(w, uw)) continue; // w (src included) must end up even
                    if (s.u[x] & 1u)
                    {
                        if (!even_ok(x, s.u[x] + dh)) continue;
                        toggle(h);
                        for (uint32_t cur = w; cur != src;)
                        {
                            const uint32_t e = in_h[cur];
                            toggle(e);
                            cur = m.face_of[m.twin[e]];
                        }
                        found = true;
                        break;
                    }
                    seen[x] = epoch;
                    in_h[x] = t;
                    delta_in[x] = dh;
                    queue.push_back(x);
                }
            }
        }
    }

    // ---- strips as union-find sets of units ------------------------------------------------
    detail::UnionFind* uf = nullptr;
    std::vector<uint32_t> ends; // at each root: the free link slots of its strip
    uint32_t strips = 0;        // sets of units, kept up to date by join_roots

    uint32_t join_roots(uint32_t a, uint32_t b, uint32_t ends_after)
    {
        const uint32_t r = uf->link(a, b);
        ends[r] = ends_after;
        --strips;
        return r;
    }

    void build_sets(detail::UnionFind& sets)
    {
        uf = &sets;
        const uint32_t nf = m.num_faces();
        detail::assign_huge(ends, size_t(2) * nf, 0u);
        for (uint32_t h = 0; h < m.num_halfedges(); ++h)
        {
            const uint32_t t = m.twin[h];
            if (t != invalid_index && t > h && s.used[h]) sets.join(unit(h), unit(t));
        }
        for (uint32_t f = 0; f < nf; ++f)
            for (uint32_t p = 0; p < (s.taubin[f] ? 2u : 1u); ++p)
                ends[sets.find(2 * f + p)] += 2 - links(2 * f + p);
        strips = count_strips();
    }

    // The paper's flip (fig. 3) on a Taubin quad whose triangles lie in different strips, one of
    // them closed: the 2-opt that re-pairs the quad's four edges joins them.
    uint32_t flips()
    {
        uint32_t merged = 0;
        for (uint32_t f = 0; f < m.num_faces(); ++f)
        {
            if (!s.taubin[f]) continue;
            const uint32_t r0 = uf->find(2 * f), r1 = uf->find(2 * f + 1);
            if (r0 == r1 || (ends[r0] && ends[r1])) continue;
            s.diag[f] ^= 1u;
            join_roots(r0, r1, ends[r0] + ends[r1]);
            ++merged;
        }
        return merged;
    }

    // A unit's free slot can take the edge h (unused) of its face.
    bool can_take(uint32_t h) const
    {
        const uint32_t f = m.face_of[h];
        return s.taubin[f] ? links(unit(h)) < 2 : s.u[f] < 2;
    }

    // Links two strip ends across an unused interior edge. Different strips: one strip, two ends
    // fewer. The same strip (only when `close`): the strip closes, so it can later be absorbed.
    uint32_t link_ends(bool close)
    {
        uint32_t merged = 0;
        for (uint32_t h = 0; h < m.num_halfedges(); ++h)
        {
            const uint32_t t = m.twin[h];
            if (t == invalid_index || t < h || s.used[h] || !can_take(h) || !can_take(t)) continue;
            const uint32_t a = uf->find(unit(h)), b = uf->find(unit(t));
            if (a == b && !close) continue;
            const uint32_t e = (a == b ? ends[a] : ends[a] + ends[b]) - 2;
            toggle(h);
            if (a == b)
                ends[a] = e;
            else
                join_roots(a, b, e);
            ++merged;
        }
        return merged;
    }

    // For a pass-through face f using two edges, one of them, d, whose other side k may lose the
    // link (k is neither of `avoid`), leaving the other used edge to go on with. invalid_index
    // if none.
    uint32_t droppable(uint32_t f, uint32_t avoid0, uint32_t avoid1) const
    {
        for (uint32_t d = m.first[f]; d < m.first[f + 1]; ++d)
        {
            if (!s.used[d]) continue;
            const uint32_t k = m.face_of[m.twin[d]];
            if (k == avoid0 || k == avoid1) continue;
            if (links(unit(m.twin[d])) == 2) return d;
        }
        return invalid_index;
    }

    // Re-routes pass-through faces across an unused interior edge h (faces f, g) whose strips
    // differ and at least one is closed: a face on a closed strip swaps one of its two links d
    // for h (a 2-opt: the closed strip opens at d and is spliced in). With a strip end on the
    // other side (`absorb`), the result keeps that strip's ends; with two closed strips, both
    // faces re-route and the result is one open strip.
    uint32_t reroute(bool absorb)
    {
        uint32_t merged = 0;
        for (uint32_t h = 0; h < m.num_halfedges(); ++h)
        {
            const uint32_t t = m.twin[h];
            if (t == invalid_index || t < h || s.used[h]) continue;
            const uint32_t f = m.face_of[h], g = m.face_of[t];
            const uint32_t a = uf->find(unit(h)), b = uf->find(unit(t));
            if (a == b) continue;
            const bool take_f = can_take(h), take_g = can_take(t);
            if (absorb && take_f != take_g)
            {
                // The face without a free slot re-routes; its strip must be closed.
                const uint32_t x = take_f ? g : f, other = take_f ? f : g;
                const uint32_t closed_root = take_f ? b : a, open_root = take_f ? a : b;
                if (s.taubin[x] || s.u[x] != 2 || ends[closed_root] != 0) continue;
                const uint32_t d = droppable(x, other, x);
                if (d == invalid_index) continue;
                toggle(d);
                toggle(h);
                join_roots(open_root, closed_root, ends[open_root]);
                ++merged;
            }
            else if (!absorb && !take_f && !take_g)
            {
                if (s.taubin[f] || s.taubin[g] || s.u[f] != 2 || s.u[g] != 2 || ends[a] || ends[b]) continue;
                const uint32_t df = droppable(f, g, f), dg = droppable(g, f, g);
                if (df == invalid_index || dg == invalid_index) continue;
                if (m.face_of[m.twin[df]] == m.face_of[m.twin[dg]]) continue;
                toggle(df);
                toggle(dg);
                toggle(h);
                join_roots(a, b, 2);
                ++merged;
            }
        }
        return merged;
    }

    // Joins strips until no move applies, `target` (the lower bound) is met, or a few rounds
    // have passed: flips and splices first, as they add no strip end, then closing paths (which
    // lets a later splice absorb them), then the opening merge of two closed strips.
    void merge(bool improve, uint32_t target)
    {
        flips();
        if (!improve) return;
        for (int round = 0; round < 8 && strips > target; ++round)
        {
            uint32_t n = flips() + link_ends(false) + reroute(true);
            if (n == 0) n = link_ends(true) + reroute(true) + flips();
            if (n == 0) n = reroute(false);
            if (n == 0) break;
        }
    }

    uint32_t count_strips() const
    {
        uint32_t n = 0;
        for (uint32_t f = 0; f < m.num_faces(); ++f)
            for (uint32_t p = 0; p < (s.taubin[f] ? 2u : 1u); ++p)
                n += uf->find(2 * f + p) == 2 * f + p;
        return n;
    }
};

// Builds the links of one construction and returns its strip count.
uint32_t construct(const PolygonMesh& mesh, bool improve, uint32_t target, LinkState& out, uint64_t seed = 0)
{
    Builder b(mesh);
    b.init_links();
    b.seed_diagonals(seed);
    if (improve)
    {
        b.pair_odd_faces(uint32_t(seed * 2654435761u % mesh.num_faces()));
        b.set_modes();
    }
    detail::UnionFind sets(2 * mesh.num_faces());
    b.build_sets(sets);
    b.merge(improve, target);
    const uint32_t n = b.strips;
    out = std::move(b.s);
    return n;
}

// The closed connected all-quad case: the existing pipeline, its one closed strip copied over.
StripSet closed_quad_strips(const PolygonMesh& mesh, const StripSetOptions& options)
{
    QuadMesh quads;
    const Diagnostic d = build_quad_mesh(mesh.num_vertices, std::span<const uint32_t>(mesh.corners), quads);
    StripSet out;
    MeshStrip ms;
    if (!d.ok() || !strip_mesh(quads, options.closed_strategy, ms).empty()) return out;
    const Strip& st = ms.strip;
    out.num_vertices = mesh.num_vertices;
    out.strip_first = {0, st.num_triangles()};
    out.strip_closed = {1};
    out.triangles = st.triangles;
    out.triangle_face.resize(st.num_triangles());
    for (uint32_t t = 0; t < st.num_triangles(); ++t)
        out.triangle_face[t] = st.triangle_ids[t] >> 1;
    out.generalized = st.generalized;
    out.swaps = st.swaps;
    out.gl = st.gl;
    out.stats.strips = out.stats.closed_strips = 1;
    out.stats.closed_quad_path = true;
    return out;
}

} // namespace

StripSet build_strips(const PolygonMesh& mesh, const StripSetOptions& options)
{
    StripSet out;
    if (mesh.num_faces() == 0) return out;
    const uint32_t bound = strip_lower_bound(mesh);
    if (mesh.closed_quad()) out = closed_quad_strips(mesh, options);
    if (!out.stats.closed_quad_path)
    {
        detail::LinkState chosen;
        uint32_t n = construct(mesh, options.improve, bound, chosen);
        StripSetStats st;
        if (options.improve && mesh.num_faces() <= retry_max_faces)
            for (uint64_t seed = 1; seed <= retry_count && n > bound; ++seed)
            {
                detail::LinkState other;
                const uint32_t k = construct(mesh, true, bound, other, seed);
                if (k < n) n = k, chosen = std::move(other);
            }
        if (options.improve && (n > bound || options.compare_baseline))
        {
            detail::LinkState base;
            st.baseline_strips = construct(mesh, false, bound, base);
            st.baseline_computed = true;
            if (st.baseline_strips < n)
            {
                chosen = std::move(base);
                st.used_baseline = true;
            }
        }
        detail::extract_strips(mesh, chosen, out);
        st.strips = out.stats.strips;
        st.closed_strips = out.stats.closed_strips;
        st.pass_through_faces = out.stats.pass_through_faces;
        st.pass_through_quads = out.stats.pass_through_quads;
        out.stats = st;
    }
    StripSetStats& st = out.stats;
    st.lower_bound = bound;
    st.boundary_edges = mesh.boundary_edges;
    st.half_boundary = (mesh.boundary_edges + 1) / 2;
    st.pieces = mesh.num_pieces;
    std::vector<uint8_t> open_piece(mesh.num_pieces, 0);
    for (uint32_t h = 0; h < mesh.num_halfedges(); ++h)
        if (mesh.twin[h] == invalid_index) open_piece[mesh.piece[mesh.face_of[h]]] = 1;
    st.closed_pieces = uint32_t(std::count(open_piece.begin(), open_piece.end(), uint8_t(0)));
    return out;
}

} // namespace hamstrip
