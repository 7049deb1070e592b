// hamstrip::subdiv: uniform Catmull-Clark refinement of a polygon cage through OpenSubdiv (Far).
//
// This is the only place hamstrip talks to OpenSubdiv, and it holds no strip logic: it turns a
// cage into a hierarchy of flat index/position arrays, one per level, and *checks at run time*
// the facts about OpenSubdiv's numbering that the strip inheritance in hamstrip::core relies on.
// Those facts are observed behaviour of OpenSubdiv 3.x uniform refinement, not documented API
// (../shared/notes/opensubdiv.md), so refine_uniform() refuses to return a hierarchy in which any
// of them fails:
//
//   * Child faces. For a face f of level l-1 with n corners p_0..p_{n-1} and edges e_k joining
//     p_k and p_{k+1}, write V_k, E_k and F for the child vertices of p_k, e_k and f. Its n
//     children on level l are contiguous, and child k is the quad (V_k, E_k, F, E_{k-1}):
//       - quad parent: rotated so that V_k sits at slot k,
//           c0 = (V0,E0,F,E3)  c1 = (E0,V1,E1,F)  c2 = (F,E1,V2,E2)  c3 = (E3,F,E2,V3);
//         every child keeps the parent's (u,v) frame and winding;
//       - non-quad parent (level 0 only): unrotated, V_k at slot 0.
//     On a level whose parent level is all quads, child k of face f is face 4f + k, so
//     parent = c >> 2 and slot = c & 3 (Level::parent(), Level::slot()).
//   * Vertex numbering. Level l numbers the child vertices of level l-1's vertices first
//     (V(v) = v), then its faces (nV + f), then its edges (nV + nF + e). A coarse vertex therefore
//     keeps its index on every level: each level's vertex set is a prefix of the next one's.
//
// Thread safety: refine_uniform() may run concurrently on different threads (each call owns its
// refiner). OpenSubdiv's error and warning callbacks are process-global; the first call installs
// hamstrip's own, which route a message to the refine_uniform() call that raised it on the same
// thread, and to stderr otherwise (never to stdout). This replaces any callback the application
// had set.
#pragma once

#include <hamstrip/poly_mesh.h>

#include <cstdint>
#include <string>
#include <vector>

namespace hamstrip::subdiv
{

// Rule for vertices on a boundary (Sdc::Options::VtxBoundaryInterpolation, never the default
// VTX_BOUNDARY_NONE, which silently turns every face touching a boundary into a hole).
// refine_uniform() accepts closed cages only, so today the rule decides nothing; it is set
// explicitly anyway so that no OpenSubdiv default is ever relied on.
enum class BoundaryRule : uint8_t
{
    edge_only,       // boundary edges sharp, corners smooth
    edge_and_corner, // boundary edges sharp, vertices with one face are corners
};

struct RefineOptions
{
    // Uniform refinement levels. OpenSubdiv stores the level in a 4-bit field (16 silently
    // becomes 0), so at most 15; the face count grows 4x per level, so max_faces bites first.
    uint32_t levels = 3;

    // Also compute limit positions (Far::PrimvarRefiner::Limit, on the last level). This needs
    // full topology on the last level, which makes refinement 2.5-3x slower and doubles the
    // refiner's memory. Limit is right only on an all-quad level (it takes the vertex two
    // corners away as a face's opposite vertex), so a non-quad cage asked for 0 levels is
    // refined once more internally. At a vertex with exactly two faces OpenSubdiv applies its
    // corner limit mask although it refines the vertex with the smooth rule, so the limit
    // positions of such vertices depend on `levels` (tests/subdiv_refiner_test.cpp).
    bool limit_positions = false;

    BoundaryRule boundary = BoundaryRule::edge_and_corner;

    // Refuse, before refining, a request whose last level would have more faces than this.
    // Peak memory is about 200 bytes per final face, 360 with limit_positions (the refiner plus
    // this hierarchy's arrays, measured on a 4M-face torus): 10 GB and 18 GB at the default.
    // Independently of this option, OpenSubdiv's int indices cap the last level at 2^29 - 1
    // faces (4 face-vertices each).
    uint64_t max_faces = 50'000'000;

    // OpenSubdiv marks an edge non-manifold when its two faces traverse it in the same
    // direction (inconsistent winding, unavoidable on a non-orientable cage such as a Klein
    // bottle) and makes it, and its end vertices, infinitely sharp: the levels' connectivity is
    // unaffected but the surface is no longer the smooth Catmull-Clark surface there. By
    // default such cages are refused, naming the first edge; set this to refine them anyway.
    bool allow_non_manifold = false;
};

// One level of the hierarchy. Level 0 is the cage itself (its own face order and rotation);
// every level >= 1 is all quads.
struct Level
{
    uint32_t level = 0;
    uint32_t num_vertices = 0;

    // Corners per face; empty when every face is a quad (always the case from level 1 on).
    std::vector<uint32_t> face_sizes;
    // Concatenated face-vertex indices: 4F on quad levels, in OpenSubdiv's face order and
    // rotation (the child-face rule above).
    std::vector<uint32_t> indices;
    // 3V: the cage's positions on level 0, Far::PrimvarRefiner::Interpolate on the others.
    std::vector<double> positions;
    // 3V when RefineOptions::limit_positions is set, else empty. Vertex v has the same limit
    // position on every level, so these are the first 3V values of the last level's limit
    // positions: one buffer of the finest level serves every level.
    std::vector<double> limit_positions;

    // Level >= 1: each face's parent face on level-1 and its slot k among that parent's
    // children. Stored only where the parent level has non-quads (level 1 of a non-quad cage);
    // elsewhere both are empty and implied by c = 4f + k (checked). Use parent() and slot().
    std::vector<uint32_t> parent_face;
    std::vector<uint32_t> child_slot;

    bool all_quads() const { return face_sizes.empty(); }
    uint32_t num_faces() const
    {
        return all_quads() ? uint32_t(indices.size() / 4) : uint32_t(face_sizes.size());
    }
    // Parent face and child slot of face c of this level (level >= 1).
    uint32_t parent(uint32_t c) const { return parent_face.empty() ? c >> 2 : parent_face[c]; }
    uint32_t slot(uint32_t c) const { return child_slot.empty() ? c & 3u : child_slot[c]; }
};

struct Hierarchy
{
    std::vector<Level> levels; // levels[0] is the cage, levels[l].level == l

    // Wall-clock milliseconds of each phase.
    double refine_ms = 0;      // TopologyRefinerFactory::Create + RefineUniform
    double check_ms = 0;       // the child-face and numbering checks
    double extract_ms = 0;     // copying each level's face-vertex indices out of the refiner
    double interpolate_ms = 0; // PrimvarRefiner::Interpolate, every level
    double limit_ms = 0;       // PrimvarRefiner::Limit (0 unless requested)

    // Warnings OpenSubdiv raised during the call, one line each (normally none).
    std::vector<std::string> warnings;
};

// Faces on level `levels` of a cage with these face sizes: sum(sizes) * 4^(levels-1) for
// levels >= 1 (F * 4^levels when all faces are quads), F for levels == 0. Saturates at
// UINT64_MAX instead of overflowing.
uint64_t refined_face_count(const std::vector<uint32_t>& face_sizes, uint32_t levels);

// Refines `cage` uniformly with the Catmull-Clark scheme to options.levels levels.
//
// The cage is validated before OpenSubdiv sees it (OpenSubdiv accepts bad topology silently
// and a negative index corrupts its heap): hamstrip::validate_polygon_mesh (closed, connected,
// manifold, faces of 3+ distinct in-range vertices), plus the limits OpenSubdiv's int indices
// and 16-bit local indices impose, finite positions, and the face-count guard. Vertices that no
// face uses are allowed; they are carried along unchanged.
//
// Returns an empty string on success, with `out` filled. Otherwise returns a one-line reason
// (an invalid cage, a refused option, an OpenSubdiv error, or a violated numbering rule) and
// leaves `out` empty.
[[nodiscard]] std::string refine_uniform(const PolyMesh& cage, const RefineOptions& options, Hierarchy& out);

} // namespace hamstrip::subdiv
