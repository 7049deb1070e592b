// Strip extraction: walks the triangle cycle defined by the diagonal bits and writes it as a
// triangle list, a generalized strip (one vertex and one swap bit per triangle, paper sec. 1)
// and a sequential GL_TRIANGLE_STRIP with each swap as one repeated index.
//
// The walk follows the Eulerian circuit of the dual graph that the bits define (paper, sec. 4-5):
// a triangle is entered across one of its two original edges and left across the other.
#include "hamstrip/hamstrip.h"
#include "support/huge_pages.h"
#include "support/prefetch.h"

#include <algorithm>
#include <cassert>

namespace hamstrip
{

uint32_t Strip::num_swaps() const
{
    return uint32_t(std::count(swaps.begin(), swaps.end(), uint8_t(1)));
}

void face_triangles(const QuadMesh& mesh, uint32_t f, uint8_t bit, uint32_t tri0[3], uint32_t tri1[3])
{
    const uint32_t* c = mesh.corners.data() + 4 * f;
    const uint32_t b = bit & 1u;
    tri0[0] = c[b], tri0[1] = c[b + 1], tri0[2] = c[b + 2];
    tri1[0] = c[b + 2], tri1[1] = c[(b + 3) & 3u], tri1[2] = c[b];
}

bool extract_strip(const QuadMesh& mesh, std::span<const uint8_t> bits, Strip& out)
{
    const uint32_t nf = mesh.num_faces();
    assert(bits.size() == nf);
    const uint32_t nt = 2 * nf;
    const uint32_t* corners = mesh.corners.data();
    const uint32_t* twin = mesh.twin.data();

    out.num_vertices = mesh.num_vertices;
    out.closed = true;
    detail::resize_huge(out.triangle_ids, nt);
    detail::resize_huge(out.triangles, size_t(3) * nt);
    detail::resize_huge(out.generalized, size_t(nt) + 2);
    detail::resize_huge(out.swaps, size_t(nt) - 1);
    // The GL strip is at most T + 2 + (T - 1) long; trimmed at the end.
    detail::resize_huge(out.gl, size_t(2) * nt + 1);
    uint32_t* ids = out.triangle_ids.data();
    uint32_t* tris = out.triangles.data();
    uint32_t* gen = out.generalized.data();
    uint8_t* swaps = out.swaps.data();
    uint32_t* gl = out.gl.data();
    const uint8_t* bit = bits.data();

    // Start at triangle 0 of face 0, entering across its slot-0 edge, so that (g0, g1, g2) is
    // the triangle in its quad's winding and GL's first (even) triangle keeps that winding.
    const uint32_t h_start = bit[0] & 1u;
    uint32_t a = corners[h_start], b = corners[(h_start + 1) & 3u];
    *gen++ = a;
    *gen++ = b;
    *gl++ = a;
    *gl++ = b;

    // Local slot l = (k - b) mod 4 of halfedge k: slots 0,1 belong to triangle 2f, slots 2,3
    // to triangle 2f+1, and slot l^1 is the triangle's other original edge. That exit is h ^ 1
    // when b = 0 (slot pairs 0-1, 2-3) and h ^ 3 when b = 1 (pairs 1-2, 3-0).
    //
    // Each step of the walk (paper, sec. 5) takes its address from the previous step's load,
    // so the walk is one dependent chain and runs at the latency of a step. Loading
    // twin[h ^ (1 + 2b)] would chain two loads per step (the bit, then the twin); loading both
    // candidates, which lie in h's own face, and choosing with the bit overlaps them (about
    // 1.4x faster from 10k to 16M faces). Walking several stretches of the cycle at once (say
    // from both of its ends) did not pay off: with one load per step the loop is nearly as
    // bound by its stores and its scattered reads of corners, and the extra state and the
    // joins cost about what the overlap saved.
    //
    // What does pay is a guess at where the cycle goes later: the face across the edge
    // opposite the entry (h ^ 2) is the one a cycle crossing the quad straight on reaches, and
    // a cycle that fills the surface comes back there soon. Its twin entry sits in the line
    // the walk is loading anyway, so fetching that face's twin and corner lines ahead costs one
    // load from L1 and two prefetches a step (measured, thread CPU time per triangle, random
    // diagonals on n x n tori: 13.1 -> 9.4 ns at n = 1000 and 13.3 -> 8.9 ns at n = 4000, the
    // same at n = 100; also fetching the other exit's face, or the faces two steps out, gained
    // nothing more).
    const uint32_t* const ids_end = ids + nt;
    uint32_t h = h_start; // the halfedge through which the current triangle is entered
    for (;;)
    {
        const uint32_t f = h >> 2;
        const uint32_t bf = bit[f] & 1u;
        const uint32_t l = (h - bf) & 3u;
        const uint32_t* c = corners + 4 * f;
        detail::prefetch_face_ahead(twin, corners, h);
        const uint32_t base = bf + (l & 2u); // first corner of this triangle in quad winding
        const uint32_t v0 = c[base & 3u], v1 = c[(base + 1) & 3u], v2 = c[(base + 2) & 3u];
        *ids++ = 2 * f + (l >> 1);
        tris[0] = v0;
        tris[1] = v1;
        tris[2] = v2;
        tris += 3;

        // Triangle (v0,v1,v2) has original edges v0v1 (even slot) and v1v2 (odd slot): the
        // apex is v1, and the new vertex is the one not on the entry edge.
        const uint32_t cvert = (l & 1u) ? v0 : v2;
        *gen++ = cvert;
        const uint32_t next1 = twin[h ^ 1u], next3 = twin[h ^ 3u];
        h = bf ? next3 : next1;
        if (ids == ids_end)
        {
            *gl++ = cvert;
            break;
        }

        // The window (a,b) is the entry edge; it becomes (apex, c). Keeping a is a swap,
        // written as ...a,b,a,c: one degenerate triangle, then (b,a,c).
        const uint32_t s = v1 == a ? 1 : 0;
        *swaps++ = uint8_t(s);
        gl[0] = a;
        gl += s;
        *gl++ = cvert;
        a = v1;
        if (h == h_start) return false; // closed early: more than one cycle
    }
    // The last triangle must leave across the edge triangle 0 was entered by.
    if (h != h_start) return false;
    out.gl.resize(size_t(gl - out.gl.data()));
    return true;
}

} // namespace hamstrip
