// The child-face and vertex-numbering rule of OpenSubdiv uniform refinement, asserted per level.
#include "child_rule.h"

#include <array>

namespace hamstrip::subdiv::detail
{
namespace
{

using OpenSubdiv::Far::ConstIndexArray;
using OpenSubdiv::Far::Index;
using OpenSubdiv::Far::TopologyLevel;

std::string prefix(uint32_t child_level)
{
    return "OpenSubdiv refinement to level " + std::to_string(child_level) +
           " breaks the numbering hamstrip relies on: ";
}

// "(a,b,...)" of n indices, for messages.
std::string tuple(const Index* a, int n)
{
    std::string s = "(";
    for (int i = 0; i < n; ++i)
        s += (i ? "," : "") + std::to_string(a[i]);
    return s + ")";
}

std::string check_vertex_numbering(const TopologyLevel& parent, const TopologyLevel& child,
                                   uint32_t child_level)
{
    const int nv = parent.GetNumVertices(), nf = parent.GetNumFaces(), ne = parent.GetNumEdges();
    // Uniform refinement gives every vertex, face and edge exactly one child vertex. Compare in
    // 64 bits: the sum is not known to fit in an int until it has been checked.
    if (int64_t(child.GetNumVertices()) != int64_t(nv) + nf + ne)
        return prefix(child_level) + std::to_string(child.GetNumVertices()) + " vertices, not " +
               std::to_string(int64_t(nv) + nf + ne) + " = V + F + E of the level above";
    for (Index v = 0; v < nv; ++v)
        if (parent.GetVertexChildVertex(v) != v)
            return prefix(child_level) + "vertex " + std::to_string(v) + " has child vertex " +
                   std::to_string(parent.GetVertexChildVertex(v)) + " (vertex prefix V(v) = v)";
    for (Index f = 0; f < nf; ++f)
        if (parent.GetFaceChildVertex(f) != nv + f)
            return prefix(child_level) + "face " + std::to_string(f) + " has child vertex " +
                   std::to_string(parent.GetFaceChildVertex(f)) + ", expected " + std::to_string(nv + f) +
                   " = V + f";
    for (Index e = 0; e < ne; ++e)
        if (parent.GetEdgeChildVertex(e) != nv + nf + e)
            return prefix(child_level) + "edge " + std::to_string(e) + " has child vertex " +
                   std::to_string(parent.GetEdgeChildVertex(e)) + ", expected " +
                   std::to_string(nv + nf + e) + " = V + F + e";
    return {};
}

} // namespace

std::string check_child_rule(const TopologyLevel& parent, const TopologyLevel& child, uint32_t child_level)
{
    if (std::string e = check_vertex_numbering(parent, child, child_level); !e.empty()) return e;

    Index next_child = 0; // the first child the next parent face must have
    for (Index f = 0; f < parent.GetNumFaces(); ++f)
    {
        // Holes come only from the cage (hamstrip tags none, and the boundary rule is never
        // VTX_BOUNDARY_NONE) and are inherited by children; checking parents on every level
        // therefore covers the last level, whose own tags are never consulted.
        if (parent.IsFaceHole(f))
            return prefix(child_level) + "face " + std::to_string(f) + " of level " +
                   std::to_string(child_level - 1) + " is a hole";

        const ConstIndexArray corners = parent.GetFaceVertices(f);
        const ConstIndexArray edges = parent.GetFaceEdges(f);
        const ConstIndexArray children = parent.GetFaceChildFaces(f);
        const int n = corners.size();
        if (edges.size() != n || children.size() != n)
            return prefix(child_level) + "face " + std::to_string(f) + " has " + std::to_string(n) +
                   " corners, " + std::to_string(edges.size()) + " edges and " +
                   std::to_string(children.size()) + " child faces";

        const Index face_point = parent.GetFaceChildVertex(f);
        // The rule is stated for edge k joining corners k and k+1; check that premise too.
        for (int k = 0; k < n; ++k)
        {
            const ConstIndexArray ev = parent.GetEdgeVertices(edges[k]);
            const Index a = corners[k], b = corners[(k + 1) % n];
            if (!((ev[0] == a && ev[1] == b) || (ev[0] == b && ev[1] == a)))
                return prefix(child_level) + "edge " + std::to_string(k) + " of face " + std::to_string(f) +
                       " joins " + tuple(ev.begin(), 2) + ", not corners " + std::to_string(k) + " and " +
                       std::to_string((k + 1) % n) + " " + tuple(std::array<Index, 2>{a, b}.data(), 2);
        }

        // A quad's children keep its (u,v) frame: child k is rotated so that V_k sits at slot
        // k. A non-quad's children have no frame to keep and start at V_k.
        const int rotation_step = n == 4 ? 1 : 0;
        for (int k = 0; k < n; ++k)
        {
            const Index c = children[k];
            if (c != next_child + k)
                return prefix(child_level) + "child " + std::to_string(k) + " of face " + std::to_string(f) +
                       " is face " + std::to_string(c) + ", expected " + std::to_string(next_child + k) +
                       " (children contiguous, in face order)";
            if (child.GetFaceParentFace(c) != f)
                return prefix(child_level) + "face " + std::to_string(c) + " has parent " +
                       std::to_string(child.GetFaceParentFace(c)) + ", expected " + std::to_string(f);

            const std::array<Index, 4> quadrant = {
                parent.GetVertexChildVertex(corners[k]),          // V_k
                parent.GetEdgeChildVertex(edges[k]),              // E_k
                face_point,                                       // F
                parent.GetEdgeChildVertex(edges[(k + n - 1) % n]) // E_{k-1}
            };
            std::array<Index, 4> expected{};
            const int rotation = (rotation_step * k) & 3;
            for (int j = 0; j < 4; ++j)
                expected[size_t((j + rotation) & 3)] = quadrant[size_t(j)];

            const ConstIndexArray got = child.GetFaceVertices(c);
            if (got.size() != 4)
                return prefix(child_level) + "child " + std::to_string(k) + " of face " + std::to_string(f) +
                       " has " + std::to_string(got.size()) + " corners";
            for (int j = 0; j < 4; ++j)
                if (got[j] != expected[size_t(j)])
                    return prefix(child_level) + "child " + std::to_string(k) + " (face " +
                           std::to_string(c) + ") of " + std::to_string(n) + "-gon " + std::to_string(f) +
                           " is " + tuple(got.begin(), 4) + ", expected " + tuple(expected.data(), 4) +
                           " = (V_k, E_k, F, E_{k-1}) rotated by " + std::to_string(rotation);
        }
        next_child += n;
    }
    if (next_child != child.GetNumFaces())
        return prefix(child_level) + std::to_string(child.GetNumFaces()) + " faces, but the " +
               "faces of the level above have " + std::to_string(next_child) + " children";
    return {};
}

} // namespace hamstrip::subdiv::detail
