// Checks on the cage and the options, before and right after OpenSubdiv first sees the cage.
#pragma once

#include <hamstrip/shapes.h>
#include <hamstrip/subdiv.h>

#include <opensubdiv/far/topologyLevel.h>

#include <string>

namespace hamstrip::subdiv::detail
{

// The options alone, and the options against the cage's size: the 4-bit level field, the
// max_faces guard and the int range of the last level. Cheap; nothing is allocated.
std::string check_request(const PolyMesh& cage, const RefineOptions& options);

// Everything OpenSubdiv would accept silently, crash on or refuse: array sizes, its int limits
// and 16-bit face sizes and valences, hamstrip::validate_polygon_mesh, finite positions. After this, the
// cage's arrays may be handed to Far::TopologyDescriptor as they are.
std::string check_cage(const PolyMesh& cage);

// What OpenSubdiv itself made of the cage (level 0 of the refiner): an edge it found non-manifold
// (its faces disagree on its direction) or a vertex it found non-manifold, other than a vertex no
// face uses. Both would be made infinitely sharp.
std::string check_osd_manifold(const OpenSubdiv::Far::TopologyLevel& cage_level);

} // namespace hamstrip::subdiv::detail
