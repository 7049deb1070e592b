// Strip extraction: walks the triangle cycle defined by the diagonal bits and writes it as a
// triangle list, a generalized strip (one vertex and one swap bit per triangle, paper sec. 1)
// and a sequential GL_TRIANGLE_STRIP with each swap as one repeated index.
//
// The walk follows the Eulerian circuit of the dual graph that the bits define (paper, sec. 4-5):
// a triangle is entered across one of its two original edges and left across the other.
#include "hamstrip/hamstrip.h"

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
    // reserve + push_back rather than resize: each output page is written once, not zeroed
    // first, which matters at millions of triangles.
    out.triangle_ids.clear();
    out.triangle_ids.reserve(nt);
    out.triangles.clear();
    out.triangles.reserve(size_t(3) * nt);
    out.generalized.clear();
    out.generalized.reserve(size_t(nt) + 2);
    out.swaps.clear();
    out.swaps.reserve(nt - 1);
    out.gl.clear();
    out.gl.reserve(size_t(nt) + 2 + nt / 2);

    // Local slot l = (k - b) mod 4 of halfedge k: slots 0,1 belong to triangle 2f, slots 2,3
    // to triangle 2f+1, and slot l^1 is the triangle's other original edge. The apex (the
    // corner shared by both original edges) is the end of slot 0 or 2 and the start of 1 or 3.
    auto slot = [&](uint32_t h) { return (h - bits[h >> 2]) & 3u; };

    // Start at triangle 0 of face 0, entering across its slot-0 edge, so that (g0, g1, g2) is
    // the triangle in its quad's winding and GL's first (even) triangle keeps that winding.
    const uint32_t b0 = bits[0] & 1u;
    const uint32_t h_start = b0;
    uint32_t a = corners[h_start], b = corners[(h_start + 1) & 3u];
    out.generalized.push_back(a);
    out.generalized.push_back(b);
    out.gl.push_back(a);
    out.gl.push_back(b);

    uint32_t h = h_start; // the halfedge through which the current triangle is entered
    for (uint32_t t = 0; t < nt; ++t)
    {
        const uint32_t f = h >> 2, l = slot(h);
        const uint32_t tri = l >> 1;
        const uint32_t bf = bits[f] & 1u;
        const uint32_t* c = corners + 4 * f;
        const uint32_t base = bf + 2 * tri; // first corner of this triangle in quad winding
        const uint32_t v0 = c[base & 3u], v1 = c[(base + 1) & 3u], v2 = c[(base + 2) & 3u];
        out.triangle_ids.push_back(2 * f + tri);
        out.triangles.insert(out.triangles.end(), {v0, v1, v2});

        // Triangle (v0,v1,v2) has original edges v0v1 (slot even) and v1v2 (slot odd): the
        // apex is v1, the new vertex is the one not on the entry edge.
        const uint32_t apex = v1;
        const uint32_t cvert = (l & 1u) ? v0 : v2;
        out.generalized.push_back(cvert);
        const uint32_t exit_h = 4 * f + ((((l ^ 1u) + bf)) & 3u);
        if (t + 1 < nt)
        {
            // The window (a,b) is the entry edge; it becomes (apex, c). Keeping a is a swap.
            const uint8_t s = apex == a ? 1 : 0;
            out.swaps.push_back(s);
            if (s) out.gl.push_back(a); // ...a,b,a,c: one degenerate, then (b,a,c)
            out.gl.push_back(cvert);
            a = apex;
            b = cvert;
        }
        else
        {
            out.gl.push_back(cvert);
            // The last triangle must leave across the edge triangle 0 was entered by.
            if (twin[exit_h] != h_start) return false;
        }
        h = twin[exit_h];
        if (t + 1 < nt && h == h_start) return false; // closed early: more than one cycle
    }
    return true;
}

} // namespace hamstrip
