// The strip levels of a cage through hamstrip::subdiv::StripHierarchy, for the tests that draw
// or export them (gltf_test, gl_id_test): the levels that have a strip, coarse to fine.
#pragma once

#include <hamstrip/strip_hierarchy.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace test
{

inline std::vector<hamstrip::subdiv::StripLevel> strip_levels(const hamstrip::PolyMesh& cage, uint32_t levels,
                                                              hamstrip::FineStrategy fine,
                                                              bool limit_positions = false)
{
    hamstrip::subdiv::HierarchyOptions o;
    o.levels = levels;
    o.strategies = {fine};
    o.limit_positions = limit_positions;
    std::vector<hamstrip::subdiv::StripLevel> out;
    std::string message;
    const hamstrip::subdiv::HierarchyError e = hamstrip::subdiv::build_strip_hierarchy(cage, o, out, message);
    INFO(message);
    REQUIRE(e == hamstrip::subdiv::HierarchyError::none);
    // A non-quad cage has its first strip on level 1.
    out.erase(std::remove_if(out.begin(), out.end(), [](const auto& l) { return l.strips.empty(); }),
              out.end());
    REQUIRE(!out.empty());
    return out;
}

} // namespace test
