// Run-time check of the OpenSubdiv child numbering that hamstrip's strip inheritance relies on.
#pragma once

#include <opensubdiv/far/topologyLevel.h>

#include <cstdint>
#include <string>

namespace hamstrip::subdiv::detail
{

// Checks one uniform refinement step, from `parent` (level `child_level` - 1) to `child`, against
// the rules stated in hamstrip/subdiv.h:
//   * child vertex numbering: V(v) = v, F(f) = nV + f, E(e) = nV + nF + e, and nothing else;
//   * every parent face has exactly one child per corner, the children of consecutive faces are
//     consecutive (so c = 4f + k over an all-quad parent level), and each child's parent is f;
//   * child k of face f is the quad (V_k, E_k, F, E_{k-1}), rotated so that V_k sits at slot k
//     when f is a quad and unrotated otherwise, where edge k of f joins its corners k and k+1;
//   * no face is a hole (a hole's children would have to be skipped, breaking c = 4f + k).
// Returns an empty string, or a one-line description of the first violation.
//
// Only parent->child queries on `parent` and child->parent queries on `child` are made: the
// former segfault on the last level and the latter on level 0. Cost: O(faces of `child`).
std::string check_child_rule(const OpenSubdiv::Far::TopologyLevel& parent,
                             const OpenSubdiv::Far::TopologyLevel& child, uint32_t child_level);

} // namespace hamstrip::subdiv::detail
