// Banded comb trees: the diagonal choice behind the `cache`, `short` and `default` strategies.
//
// The strip is the contour of the diagonal trees (paper, sec. 6.1 and 6.3: cutting along the
// red tree leaves one boundary cycle, and the strip runs along it). A comb whose teeth are about
// K/2 long makes that contour sweep a band back and forth, one column of triangles up and the
// next one down, so that each vertex is reused before a FIFO cache of K entries forgets it.
//
// The comb is drawn on a breadth-first level field phi from one far vertex. On a 2-colourable
// mesh the colour of a vertex is the parity of its level, and each face has one diagonal whose
// ends differ by two levels (radial) or none (tangential). With W odd:
//   * spines: tangential diagonals on levels that are multiples of W (their parity alternates,
//     so red and black spines alternate, W levels apart);
//   * teeth: radial diagonals, except those crossing a spine level of the other colour;
//   * then, if still needed to connect, tangential diagonals off the spine levels, and last
//     the radial diagonals crossing a spine (the few bridges between bands).
// The keyed spanning forest (figure 10) takes them in that order. On a 2-colourable mesh the
// red tree is built first and the split has zero flips (sec. 6.3); otherwise the forest is one
// tree and JoinCycles runs over the faces it leaves out, S, in level order.
#include "hamstrip/strategies.h"
#include "vertex_star.h"

#include <algorithm>

namespace hamstrip
{
namespace
{

// Offer order. Spines go first: with teeth first, the cycles that teeth close where they meet
// are cut at arbitrary places and the spines come out broken (measured: 0.709 / 0.633 / 0.594
// against 0.626 / 0.596 / 0.579 at W = 13 over 15 meshes).
enum Class : uint32_t
{
    spine = 0,    // tangential, on a spine level
    tooth = 1,    // radial, inside a band
    side = 2,     // tangential, off the spine levels
    bridge = 3,   // radial, crossing a spine of the other colour
    irregular = 4 // ends one level apart: only where the levels are not a 2-colouring
};

uint32_t farthest(const std::vector<uint32_t>& level)
{
    uint32_t best = 0;
    for (uint32_t v = 0; v < level.size(); ++v)
        if (level[v] != invalid_index && (level[best] == invalid_index || level[v] > level[best])) best = v;
    return best;
}

// Levels from a far vertex: a double sweep, so that level sets are long. (A long shortest path
// as the source, giving tube-shaped levels, measured worse: 0.673 against 0.660 at k = 16.)
std::vector<uint32_t> band_field(const QuadMesh& mesh)
{
    const detail::VertexStar star(mesh);
    const uint32_t start = mesh.corners[0];
    const uint32_t a = farthest(detail::bfs_levels(mesh, star, std::span<const uint32_t>(&start, 1)));
    return detail::bfs_levels(mesh, star, std::span<const uint32_t>(&a, 1));
}

} // namespace

DiagonalChoice band_diagonals(const QuadMesh& mesh, const BandOptions& options)
{
    const uint32_t nf = mesh.num_faces();
    const uint32_t w = std::max(3u, options.width | 1u);
    const std::vector<uint32_t> phi = band_field(mesh);

    std::vector<uint32_t> keys(2 * size_t(nf));
    for (uint32_t d = 0; d < 2 * nf; ++d)
    {
        const uint32_t f = d >> 1, b = d & 1u;
        const uint32_t pu = phi[mesh.corners[4 * f + b]], pv = phi[mesh.corners[4 * f + b + 2]];
        const uint32_t lo = std::min(pu, pv), spread = std::max(pu, pv) - lo;
        uint32_t cls = irregular, phase = 2;
        if (spread == 0)
            cls = lo % w == 0 ? spine : side, phase = lo & 1u;
        else if (spread == 2)
            cls = (lo + 1) % w == 0 ? bridge : tooth, phase = lo & 1u;
        // Within a class, diagonals nearer their own colour's spine come first, so teeth grow
        // outward from the spine one level at a time and a vertex that two teeth could reach
        // joins the one nearer the spine (measured: 0.709 -> 0.626 at k = 16 for W = 13).
        const uint32_t m = lo % (2 * w), own = (lo & 1u) ? (m + w) % (2 * w) : m;
        const uint32_t from_spine = std::min(own, 2 * w - own);
        keys[d] = ((phase * 5 + cls) << 24) | from_spine;
    }

    DiagonalChoice out;
    out.candidates_are_all_faces = false;
    out.bits = two_colorable_split(mesh, keys);
    if (!out.bits.empty()) return out; // zero flips: S need not be searched at all

    DiagonalForest forest = spanning_forest(mesh, keys);
    out.bits = std::move(forest.bits);
    // JoinCycles in level order joins neighbouring cycles first, so each join is local.
    out.flip_candidates = std::move(forest.left_out);
    auto face_level = [&](uint32_t f) { return phi[mesh.corners[4 * f]]; };
    std::stable_sort(out.flip_candidates.begin(), out.flip_candidates.end(),
                     [&](uint32_t a, uint32_t b) { return face_level(a) < face_level(b); });
    return out;
}

} // namespace hamstrip
