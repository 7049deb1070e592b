// Cage and option checks: nothing reaches OpenSubdiv that it would silently misread.
#include "cage_checks.h"

#include <hamstrip/hamstrip.h>

#include <opensubdiv/vtr/types.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <vector>

namespace hamstrip::subdiv::detail
{
namespace
{

// Far::TopologyDescriptor and every Vtr array are indexed by int.
constexpr uint64_t osd_index_limit = uint64_t(INT_MAX);
// Far::UniformOptions::refinementLevel is a 4-bit field.
constexpr uint32_t osd_level_limit = 15;
// Faces and vertices are counted in 16-bit local indices (Vtr::VALENCE_LIMIT = 65535).
constexpr uint64_t osd_valence_limit = uint64_t(OpenSubdiv::Vtr::VALENCE_LIMIT);

} // namespace

std::string check_request(const PolyMesh& cage, const RefineOptions& options)
{
    if (options.levels > osd_level_limit)
        return "refinement level " + std::to_string(options.levels) +
               " is out of range: OpenSubdiv stores the level in 4 bits (at most " +
               std::to_string(osd_level_limit) + ", and " + std::to_string(options.levels) +
               " would silently become " + std::to_string(options.levels & 0xfu) + ")";
    const uint64_t faces = refined_face_count(cage.face_sizes, options.levels);
    if (faces > options.max_faces)
        return "level " + std::to_string(options.levels) + " would have " + std::to_string(faces) +
               " faces, more than max_faces = " + std::to_string(options.max_faces);
    // The last level holds 4 face-vertex indices per face in one int-indexed array.
    if (faces > osd_index_limit / 4)
        return "level " + std::to_string(options.levels) + " would have " + std::to_string(faces) +
               " faces, more than OpenSubdiv's int indices can address (" +
               std::to_string(osd_index_limit / 4) + ")";
    return {};
}

std::string check_cage(const PolyMesh& cage)
{
    if (cage.positions.size() % 3 != 0)
        return "cage has " + std::to_string(cage.positions.size()) + " position values, not a multiple of 3";
    if (cage.positions.size() / 3 > osd_index_limit || cage.face_sizes.size() > osd_index_limit ||
        cage.indices.size() > osd_index_limit)
        return "cage is too large for OpenSubdiv's int indices (" +
               std::to_string(cage.positions.size() / 3) + " vertices, " +
               std::to_string(cage.face_sizes.size()) + " faces, " + std::to_string(cage.indices.size()) +
               " face-vertex indices)";

    // Face sizes must account for the index array exactly: OpenSubdiv reads sum(sizes) indices
    // and trusts that they exist.
    uint64_t corners = 0;
    for (size_t f = 0; f < cage.face_sizes.size(); ++f)
    {
        const uint32_t n = cage.face_sizes[f];
        if (n > osd_valence_limit)
            return "cage face " + std::to_string(f) + " has " + std::to_string(n) +
                   " corners, more than OpenSubdiv's " + std::to_string(osd_valence_limit);
        corners += n;
    }
    if (corners != cage.indices.size())
        return "cage face sizes add up to " + std::to_string(corners) + " corners but there are " +
               std::to_string(cage.indices.size()) + " face-vertex indices";

    const Diagnostic d = validate_polygon_mesh(cage.num_vertices(), cage.face_sizes, cage.indices);
    if (!d.ok()) return "invalid cage: " + d.message();

    // OpenSubdiv refuses a vertex on more faces than its 16-bit local indices can count, but
    // only after spending time quadratic in that valence (seconds at 70000): count them first.
    // The indices are in range now.
    std::vector<uint32_t> valence(cage.num_vertices(), 0);
    for (const uint32_t v : cage.indices)
        if (++valence[v] > osd_valence_limit)
            return "cage vertex " + std::to_string(v) + " is on more than " +
                   std::to_string(osd_valence_limit) + " faces, OpenSubdiv's limit";

    // OpenSubdiv would propagate a NaN or infinity into every level around it.
    for (size_t i = 0; i < cage.positions.size(); ++i)
        if (!std::isfinite(cage.positions[i]))
            return "cage vertex " + std::to_string(i / 3) + " has a non-finite coordinate";
    return {};
}

std::string check_osd_manifold(const OpenSubdiv::Far::TopologyLevel& cage_level)
{
    // Edges first: an inconsistently wound edge also makes its end vertices non-manifold, and
    // the edge is the more useful thing to name.
    for (int e = 0; e < cage_level.GetNumEdges(); ++e)
        if (cage_level.IsEdgeNonManifold(e))
        {
            const auto ev = cage_level.GetEdgeVertices(e);
            return "cage edge (" + std::to_string(ev[0]) + "," + std::to_string(ev[1]) +
                   ") is non-manifold to OpenSubdiv: its two faces traverse it in the same "
                   "direction (inconsistent winding or a non-orientable cage), and it would be "
                   "made infinitely sharp; orient the cage consistently, or set "
                   "allow_non_manifold to refine it anyway";
        }
    for (int v = 0; v < cage_level.GetNumVertices(); ++v)
        // A vertex no face uses is non-manifold to OpenSubdiv too, but harmless: it is carried
        // from level to level unchanged and touches no face.
        if (cage_level.IsVertexNonManifold(v) && cage_level.GetVertexFaces(v).size() > 0)
            return "cage vertex " + std::to_string(v) +
                   " is non-manifold to OpenSubdiv and would be made infinitely sharp; set "
                   "allow_non_manifold to refine it anyway";
    return {};
}

} // namespace hamstrip::subdiv::detail
