// hamstrip open strips API (open_strips.h): triangle strips on any manifold polygon mesh, with or
// without boundary, any face sizes >= 3, several connected pieces; the fewest strips we can find.
//
// The paper (Taubin, "Constructing Hamiltonian Triangle Strips on Quadrilateral Meshes") covers
// closed connected quad meshes and leaves boundaries, triangles and n-gons as future work
// (sec. 10). This generalises its construction (sec. 4-5) as follows.
//
//   * Every face is triangulated and its triangles are linked into strips across mesh edges
//     ("links") and, inside a face, across the face's own diagonals.
//   * A quad is either a Taubin face (split on one diagonal, each triangle linked across its own
//     original edges, no link across the diagonal: the paper's construction) or a pass-through
//     face (its two triangles linked across the diagonal, so the face uses at most two of its
//     edges). Triangles and n-gons are always pass-through: an n-gon is cut as a zig-zag whose
//     two end triangles hold the two edges it uses.
//   * With u the number of edges a face uses, a face leaves (u odd) + 2 (u = 0) strip ends, and
//     strips = ends / 2 + closed strips.
//
// The baseline is Taubin-style linking: every interior edge used (a triangle or n-gon keeps two),
// quads split on one diagonal, then the paper's flips (fig. 3, 7) wherever a quad's two triangles
// lie in different strips and one of them is closed. On a pure-quad mesh with B boundary edges
// that ends at no more than B/2 open strips plus one per closed piece. The construction then
// pairs the odd faces off (so that all strips close), joins the closed strips by flips and by
// re-routing pass-through faces, and keeps the baseline whenever that would give fewer strips.
//
// A closed connected all-quad mesh goes through the existing code (build_quad_mesh,
// run_strategy, extract_strip) unchanged: the same bits, one closed Hamiltonian strip. A caller
// that wants that path's speed too tests PolygonMesh::closed_quad() (or tries build_quad_mesh
// first) and calls strip_mesh itself: build_strips adds this validation, the lower bound and a
// copy into the StripSet.
//
// Everything here is flat arrays and plain structs, standard library only.
#pragma once

#include "hamstrip/hamstrip.h"
#include "hamstrip/strategies.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hamstrip
{

// ---------------------------------------------------------------------------------------------
// Validated polygon connectivity (open_mesh.cpp)
// ---------------------------------------------------------------------------------------------

// A validated manifold polygon mesh: faces of size >= 3 without repeated vertices, every edge on
// one or two faces, every vertex on a single fan of faces (no bow-tie). Boundary edges and
// several connected pieces are valid; orientation is not required. Built only by
// build_polygon_mesh. Halfedge h of face f runs from corner h to the next corner of f.
struct PolygonMesh
{
    uint32_t num_vertices = 0;
    std::vector<uint32_t> first;   // F + 1 corner offsets: face f is corners [first[f], first[f+1])
    std::vector<uint32_t> corners; // H vertex indices, the input's faces concatenated
    std::vector<uint32_t> face_of; // H: the face of each halfedge
    std::vector<uint32_t> twin;    // H: the other halfedge of the edge, invalid_index on a boundary
    std::vector<uint32_t> piece;   // F: connected piece (through shared edges), 0.. by lowest face
    uint32_t num_pieces = 0;
    uint32_t boundary_edges = 0; // B
    bool all_quads = false;
    bool consistently_oriented = false; // every interior edge is run in opposite directions

    uint32_t num_faces() const { return uint32_t(first.size() - 1); }
    uint32_t num_halfedges() const { return uint32_t(corners.size()); }
    uint32_t face_size(uint32_t f) const { return first[f + 1] - first[f]; }
    uint32_t next(uint32_t h) const { return h + 1 == first[face_of[h] + 1] ? first[face_of[h]] : h + 1; }
    uint32_t from(uint32_t h) const { return corners[h]; }
    uint32_t to(uint32_t h) const { return corners[next(h)]; }
    // True for a closed connected all-quad mesh: the paper's case, stripped by the existing code.
    bool closed_quad() const { return all_quads && boundary_edges == 0 && num_pieces == 1; }
};

// Validates a polygon list and builds its connectivity. Checks, in this order, and reports the
// first failure (the Diagnostic of build_quad_mesh, naming the element): empty, too_large,
// then per face in face order a size < 3 (degenerate_face), an index out of range, a repeated
// vertex (degenerate_face); then the non-manifold edge with the lowest halfedge; then the
// lowest bow-tie vertex (non_manifold_vertex, with its fan count). Boundary edges and several
// pieces are not errors. On failure `out` is left empty.
// O(V + H) time and memory for H corners (edges grouped by a counting sort on their lower
// vertex; fans and pieces by union-find, near-linear).
Diagnostic build_polygon_mesh(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                              std::span<const uint32_t> indices, PolygonMesh& out);

// The lower bound on the number of strips: the sum over pieces of max(1, ceil(L / 2)), L the
// number of leaf blocks of the bridge tree of the piece's face-adjacency graph (a leaf block
// holds a strip end when its bridge is linked and a whole strip when it is not). Bridges by an
// iterative Tarjan/Hopcroft depth-first search. O(F + H).
uint32_t strip_lower_bound(const PolygonMesh& mesh);

// ---------------------------------------------------------------------------------------------
// Strips (open_strips.cpp, open_extract.cpp)
// ---------------------------------------------------------------------------------------------

struct StripSetStats
{
    uint32_t strips = 0;             // open and closed
    uint32_t closed_strips = 0;      // of which closed
    uint32_t lower_bound = 0;        // strip_lower_bound
    uint32_t boundary_edges = 0;     // B
    uint32_t half_boundary = 0;      // ceil(B / 2); B is even on a pure-quad mesh
    uint32_t pass_through_faces = 0; // faces whose triangles are linked across their diagonals
                                     // (every triangle and n-gon, and the pass-through quads)
    uint32_t pass_through_quads = 0; // of which quads
    uint32_t pieces = 0;             // connected pieces
    uint32_t closed_pieces = 0;      // pieces without boundary
    uint32_t baseline_strips = 0;    // Taubin-style linking's count, when it was computed
    bool baseline_computed = false;  // the baseline ran (the construction missed the bound, or
                                     // StripSetOptions::compare_baseline asked for it)
    bool used_baseline = false;      // the baseline had fewer strips and was kept
    bool closed_quad_path = false;   // closed connected all-quad mesh: the paper's single cycle
};

// Several generalized triangle strips (paper, sec. 1), as flat arrays. Strip k holds triangles
// [strip_first[k], strip_first[k+1]) of `triangles`; its generalized strip is
// generalized[strip_first[k] + 2k ..] (T_k + 2 vertices) and its swap bits
// swaps[strip_first[k] - k ..] (T_k - 1 bits), decoded exactly as Strip (decode_generalized):
// window (a,b) = (g0,g1); triangle t = {a, b, g_{t+2}}; then (a, c) if the bit is 1, else (b, c).
// A closed strip's last triangle shares {g0, g1} with its first.
struct StripSet
{
    uint32_t num_vertices = 0;
    std::vector<uint32_t> strip_first;   // S + 1 triangle offsets
    std::vector<uint8_t> strip_closed;   // S
    std::vector<uint32_t> triangles;     // 3T indices in strip order, each with its face's winding
    std::vector<uint32_t> triangle_face; // T: the input face of each triangle
    std::vector<uint32_t> generalized;   // T + 2S
    std::vector<uint8_t> swaps;          // T - S
    // One sequential GL_TRIANGLE_STRIP for all strips: each strip as Strip::gl writes it (a swap
    // is one repeated index), strips joined by repeating the last index of one and the first of
    // the next, plus one more where needed so that every strip starts at an even position: the
    // join's triangles are degenerate and each strip keeps its winding under GL's parity rule.
    std::vector<uint32_t> gl;
    StripSetStats stats;

    uint32_t num_strips() const { return uint32_t(strip_closed.size()); }
    uint32_t num_triangles() const { return uint32_t(triangle_face.size()); }
    uint32_t strip_triangles(uint32_t k) const { return strip_first[k + 1] - strip_first[k]; }
    std::span<const uint32_t> strip_generalized(uint32_t k) const
    {
        return std::span<const uint32_t>(generalized).subspan(strip_first[k] + 2 * k, strip_triangles(k) + 2);
    }
    std::span<const uint8_t> strip_swaps(uint32_t k) const
    {
        return std::span<const uint8_t>(swaps).subspan(strip_first[k] - k, strip_triangles(k) - 1);
    }
    std::span<const uint32_t> strip_triangle_list(uint32_t k) const
    {
        return std::span<const uint32_t>(triangles).subspan(3 * size_t(strip_first[k]),
                                                            3 * size_t(strip_triangles(k)));
    }
};

struct StripSetOptions
{
    bool improve = true;           // false: the baseline alone (Taubin-style linking)
    bool compare_baseline = false; // also run the baseline when the construction meets the bound
    // The closed all-quad path's strategy (run_strategy); the default is the CLI's default.
    StrategyOptions closed_strategy{};
};

// Strips covering every face of a validated mesh exactly once, each face triangulated with
// its own winding (quads on one diagonal, n-gons as zig-zags). Never more strips than the
// baseline; stats.strips >= stats.lower_bound always. A closed connected all-quad mesh gives
// strip_mesh's single closed strip (closed_quad_path). O(F + H) for the construction, except
// the pairing searches, each bounded to a fixed number of faces (near-linear in practice).
StripSet build_strips(const PolygonMesh& mesh, const StripSetOptions& options = {});

// ---------------------------------------------------------------------------------------------
// Verification (open_verify.cpp)
// ---------------------------------------------------------------------------------------------

// Checks a StripSet against the mesh, independently of how it was made: the array sizes; every
// strip decodes (decode_generalized) to its listed triangles; each listed triangle is three
// corners of its face in the face's winding; consecutive triangles (and, when closed, the last
// and first) share their decoding window, which is a mesh edge joining their two faces or a
// diagonal of their common face; the triangles of each face are a triangulation of it (each
// side once, each diagonal on two triangles, no two diagonals crossing); every face is covered
// exactly once; and the GL strip decodes (decode_gl_strip) to the same triangles in the same
// order, with each face's winding when the mesh is consistently oriented.
// Returns "" when valid, else one line naming the first problem. O(T + H), plus the square of
// the size of each n-gon's diagonal set.
std::string verify_strips(const PolygonMesh& mesh, const StripSet& strips);

} // namespace hamstrip
