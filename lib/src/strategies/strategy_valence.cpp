// The valence-greedy diagonal strategy (paper, sec. 7.1, strategy 1): "choosing the diagonal
// that locally maximizes the vertex valence of the spanning forest constructed so far".
//
// Read literally, with every face free to take either diagonal, it grows stars and closes
// cycles, and on a large torus it scores an ACMR of about 0.99. The paper speaks of a spanning
// forest, so only diagonals that keep D a forest are allowed; faces where both diagonals would
// close a cycle are exactly the faces figure 10 leaves out, and they become the flip set S.
#include "hamstrip/strategies.h"
#include "split/union_find.h"

namespace hamstrip
{

DiagonalChoice valence_diagonals(const QuadMesh& mesh, Traversal traversal)
{
    const uint32_t nf = mesh.num_faces();
    DiagonalChoice out;
    out.bits.assign(nf, 0);
    out.candidates_are_all_faces = false;
    detail::UnionFind forest(mesh.num_vertices);
    std::vector<uint32_t> valence(mesh.num_vertices, 0);
    for (uint32_t f : face_order(mesh, traversal))
    {
        const uint32_t* c = mesh.corners.data() + 4 * f;
        const uint32_t r[2] = {forest.find(c[0]), forest.find(c[1])};
        const bool keeps[2] = {r[0] != forest.find(c[2]), r[1] != forest.find(c[3])};
        const uint32_t score[2] = {valence[c[0]] + valence[c[2]], valence[c[1]] + valence[c[3]]};
        if (!keeps[0] && !keeps[1])
        {
            // Both would close a cycle: the face joins S; its bit still follows the valence.
            out.bits[f] = score[1] > score[0] ? 1 : 0;
            out.flip_candidates.push_back(f);
            continue;
        }
        const uint32_t b = !keeps[0] ? 1u : !keeps[1] ? 0u : (score[1] > score[0] ? 1u : 0u);
        out.bits[f] = uint8_t(b);
        forest.join(c[b], c[b + 2]);
        ++valence[c[b]];
        ++valence[c[b + 2]];
    }
    return out;
}

} // namespace hamstrip
