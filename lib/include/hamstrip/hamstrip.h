// hamstrip core API: Hamiltonian triangle strips on closed quadrilateral meshes.
//
// Everything here works on flat index arrays and plain structs. The core knows nothing of
// files, OpenMesh or OpenSubdiv. The algorithms follow
//   "Constructing Hamiltonian Triangle Strips on Quadrilateral Meshes" (Taubin),
// cited below as "the paper", with its section and figure numbers.
//
// Conventions used throughout:
//   * A quad face f has corners 4f+0 .. 4f+3. Halfedge h = 4f+k runs from corner k to corner
//     k+1 (mod 4) of face f, so face(h) = h >> 2 and corner(h) = h & 3.
//   * A face's diagonal bit b_f is 0 for the (v0,v2) diagonal and 1 for (v1,v3) (paper, sec. 5).
//   * Face f splits into triangles 2f and 2f+1:
//       b=0: 2f = (v0,v1,v2), 2f+1 = (v2,v3,v0)
//       b=1: 2f = (v1,v2,v3), 2f+1 = (v3,v0,v1)
//     Each keeps the quad's winding. Triangle 2f holds halfedges {4f+b, 4f+b+1}, triangle 2f+1
//     the other two: the two original edges it "marches" across.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hamstrip
{

inline constexpr uint32_t invalid_index = 0xffffffffu;

// ---------------------------------------------------------------------------------------------
// Mesh construction and validation (connectivity.cpp)
// ---------------------------------------------------------------------------------------------

// Why a mesh was refused. Bad data is detected once, here, and never again downstream.
enum class Status : uint8_t
{
    ok = 0,
    empty,              // no faces
    not_quad,           // face has a size other than 4
    index_out_of_range, // face refers to vertex >= num_vertices
    degenerate_face,    // face repeats a vertex
    non_manifold_edge,  // an edge is shared by three or more faces
    boundary_edge,      // an edge belongs to a single face
    non_manifold_vertex, // a vertex whose faces form two or more fans (bow-tie)
    disconnected,       // more than one connected component (dual graph)
    too_large,          // counts exceed the 32-bit index range
};

// The first offending element found. Unused fields are invalid_index.
struct Diagnostic
{
    Status status = Status::ok;
    uint32_t face = invalid_index;   // the offending face (or the first face of a component)
    uint32_t vertex = invalid_index; // offending vertex index (out of range, repeated)
    uint32_t edge_v0 = invalid_index, edge_v1 = invalid_index; // offending edge (vertex pair)
    uint32_t value = 0;              // face size, number of faces on an edge, component count
    std::vector<uint32_t> faces;     // faces on a non-manifold edge (first few)

    bool ok() const { return status == Status::ok; }
    // One line, e.g. "non-manifold edge (12,40) shared by 3 faces (317, 318, 902)".
    std::string message() const;
};

const char* status_name(Status s);

// A validated closed, connected, manifold quad mesh (orientation not required).
// Built only by build_quad_mesh; every array is indexed as described above.
struct QuadMesh
{
    uint32_t num_vertices = 0;
    std::vector<uint32_t> corners;       // 4F vertex indices
    std::vector<uint32_t> twin;          // 4F: the other halfedge on the same edge
    std::vector<uint32_t> edge;          // 4F: edge id of each halfedge, in [0, E)
    std::vector<uint32_t> edge_halfedge; // E: the lower-numbered halfedge of each edge

    uint32_t num_faces() const { return uint32_t(corners.size() / 4); }
    uint32_t num_edges() const { return uint32_t(edge_halfedge.size()); }
    uint32_t num_halfedges() const { return uint32_t(corners.size()); }
    uint32_t from(uint32_t h) const { return corners[h]; }
    uint32_t to(uint32_t h) const { return corners[(h & ~3u) | ((h + 1) & 3u)]; }
    // True when the twin runs the same direction as h (the faces disagree on orientation).
    bool twin_same_direction(uint32_t h) const { return from(twin[h]) == from(h); }
};

// Builds connectivity from a polygon list: face_sizes[i] corners per face, indices concatenated.
// Checks, in this order, and reports the first failure: empty, too_large, not_quad,
// index_out_of_range, degenerate_face (face order), non_manifold_edge, boundary_edge,
// non_manifold_vertex, disconnected.
// O(V + F) time and memory (edges matched at their lower vertex: one pass for clean all-quad
// input, a counting sort for the rest). The buffers `out` already holds are reused as scratch
// space and for the result, so rebuilding into the same QuadMesh allocates nothing new; on
// failure `out` is left empty.
Diagnostic build_quad_mesh(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                           std::span<const uint32_t> indices, QuadMesh& out);

// The same checks for a polygon mesh of any face sizes >= 3 (a cage for subdivision): everything
// but not_quad; faces of size < 3 are reported as degenerate_face. Builds nothing.
Diagnostic validate_polygon_mesh(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                                 std::span<const uint32_t> indices);

// All-quad input (4 indices per face); takes the array over instead of copying it.
Diagnostic build_quad_mesh(uint32_t num_vertices, std::vector<uint32_t>&& quads, QuadMesh& out);
Diagnostic build_quad_mesh(uint32_t num_vertices, std::span<const uint32_t> quads, QuadMesh& out);

// Connected components of a polygon list through shared edges (any face sizes; no validation
// beyond what indexing needs: sizes must add up to indices.size()). component[f] numbers the
// components 0.. in order of their lowest face. Returns the number of components.
// O(H log H) in the number of face corners H (a sort of edge keys); used by the CLI's
// `--components each` policy, not by the strip pipeline.
uint32_t face_components(std::span<const uint32_t> face_sizes, std::span<const uint32_t> indices,
                         std::vector<uint32_t>& component);

// Topological facts about a validated mesh (topology_report.cpp).
struct MeshReport
{
    uint32_t vertices = 0, faces = 0, edges = 0;
    uint32_t used_vertices = 0;         // vertices referenced by a face
    int64_t euler = 0;                  // V - E + F over used vertices
    bool orientable = false;            // a consistent orientation exists
    bool consistently_oriented = false; // the input's own windings already agree
    int64_t genus = -1;                 // (2 - euler) / 2 when orientable, else -1
    bool two_colorable = false;         // vertex graph is bipartite (paper, fig. 9)
    uint32_t components = 1;
};

MeshReport analyze_mesh(const QuadMesh& mesh);

// Face orientation flags making the mesh consistently oriented, relative to face 0
// (1 = reverse face). Empty when the mesh is not orientable.
std::vector<uint8_t> consistent_orientation(const QuadMesh& mesh);

// Vertex 2-colouring by BFS (paper, fig. 9): colour 0/1 per vertex; empty if not bipartite.
std::vector<uint8_t> two_coloring(const QuadMesh& mesh);

// ---------------------------------------------------------------------------------------------
// Union-find (union_find.h is internal; the split exposes its results)
// ---------------------------------------------------------------------------------------------

// ---------------------------------------------------------------------------------------------
// The Hamiltonian split (split.cpp): paper sec. 4-5, figures 4 and 7
// ---------------------------------------------------------------------------------------------

struct SplitStats
{
    uint32_t cycles_before_join = 0; // cycles defined by the initial bits
    uint32_t flips = 0;              // faces whose bit JoinCycles flipped
    uint32_t cycles_after_join = 0;  // 1 on success
};

// Number of triangle cycles the bits define (PartitionEdges alone). O(F).
uint32_t count_cycles(const QuadMesh& mesh, std::span<const uint8_t> bits);

// PartitionEdges + JoinCycles (figure 7). bits (one per face) are read and modified in place.
// flip_candidates is the set S of faces considered for flipping, visited in the given order;
// empty means every face in index order (S = F, which always succeeds). Returns the counts;
// cycles_after_join > 1 means S was too small.
SplitStats hamiltonian_split(const QuadMesh& mesh, std::vector<uint8_t>& bits,
                             std::span<const uint32_t> flip_candidates = {});

// Random diagonal bits (paper, sec. 7.1, the third strategy): bit f is a hash of (seed, f), so
// the result is reproducible on every platform and independent of the face visiting order.
std::vector<uint8_t> random_diagonals(uint32_t num_faces, uint64_t seed);

// ---------------------------------------------------------------------------------------------
// Strip extraction (strip.cpp)
// ---------------------------------------------------------------------------------------------

// One generalized triangle strip (paper sec. 1) in three equivalent forms.
struct Strip
{
    uint32_t num_vertices = 0;
    bool closed = false;                // the last triangle shares edge {g0,g1} with the first
    std::vector<uint32_t> triangle_ids; // T ids (2f or 2f+1) in strip order
    std::vector<uint32_t> triangles;    // 3T vertex indices, each with its quad's winding
    std::vector<uint32_t> generalized;  // T+2 vertices g_0 .. g_{T+1}
    std::vector<uint8_t> swaps;         // T-1 bits s_1 .. s_{T-1}; 1 keeps the older window vertex
    std::vector<uint32_t> gl;           // sequential GL_TRIANGLE_STRIP, swaps as repeated indices

    uint32_t num_triangles() const { return uint32_t(triangle_ids.size()); }
    uint32_t num_swaps() const;
};

// Walks the triangle cycle defined by bits starting from triangle 0 (the strip walk along the
// Eulerian circuit, paper sec. 5). Returns false (leaving out unspecified) if the bits do not
// define a single cycle over all 2F triangles. The GL form keeps the input's winding under GL's
// parity rule wherever the input is consistently oriented. O(F).
bool extract_strip(const QuadMesh& mesh, std::span<const uint8_t> bits, Strip& out);

// The triangles of face f for a given bit, with the quad's winding (see the conventions above).
void face_triangles(const QuadMesh& mesh, uint32_t f, uint8_t bit, uint32_t tri0[3], uint32_t tri1[3]);

// ---------------------------------------------------------------------------------------------
// Decoding and verification (strip_decode.cpp)
// ---------------------------------------------------------------------------------------------

// Decodes a generalized strip (the .strip format's rule): window (a,b)=(g0,g1); triangle t is
// {a,b,g_{t+2}}; then the window becomes (a,c) if s_{t+1} is 1, else (b,c). Output 3T indices.
// Returns false if the sizes disagree (generalized.size() != swaps.size() + 3).
bool decode_generalized(std::span<const uint32_t> generalized, std::span<const uint8_t> swaps,
                        std::vector<uint32_t>& triangles);

// Decodes a GL_TRIANGLE_STRIP the way GL does: triangle i is (j_i, j_i+1, j_i+2), odd ones
// reversed, degenerate ones (a repeated index) skipped. Output 3T indices, GL winding.
void decode_gl_strip(std::span<const uint32_t> gl, std::vector<uint32_t>& triangles);

// Checks that the generalized strip is a single cover of the mesh triangulation: every quad is
// covered by exactly its two triangles sharing one diagonal, consecutive triangles (and, when
// closed, last and first) share an original edge, and the GL form (if non-empty) decodes to the
// same triangles with the same winding when the mesh is consistently oriented.
// Returns an empty string when valid, else a one-line reason naming the first bad triangle.
std::string verify_strip(const QuadMesh& mesh, std::span<const uint32_t> generalized,
                         std::span<const uint8_t> swaps, std::span<const uint32_t> gl, bool closed);

// ---------------------------------------------------------------------------------------------
// Vertex cache simulation (cache_sim.cpp)
// ---------------------------------------------------------------------------------------------

// Misses of a FIFO cache of cache_size entries: a vertex misses when it is not among the last
// cache_size distinct vertices loaded; a hit does not reorder. O(indices + V).
uint64_t fifo_cache_misses(std::span<const uint32_t> indices, uint32_t num_vertices, uint32_t cache_size);

// Average cache miss ratio: misses per triangle of the triangle list.
double fifo_acmr(std::span<const uint32_t> triangles, uint32_t num_vertices, uint32_t cache_size);

} // namespace hamstrip
