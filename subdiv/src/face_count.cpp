// Face counts of uniform Catmull-Clark levels, known from the cage's face sizes alone.
#include <hamstrip/subdiv.h>

#include <limits>

namespace hamstrip::subdiv
{

uint64_t refined_face_count(const std::vector<uint32_t>& face_sizes, uint32_t levels)
{
    constexpr uint64_t saturated = std::numeric_limits<uint64_t>::max();
    if (levels == 0) return face_sizes.size();
    // The first level splits an n-gon into n quads; each later level splits a quad into 4.
    uint64_t faces = 0;
    for (const uint32_t n : face_sizes)
        faces += n; // at most 2^32 sizes of < 2^32 each: no overflow
    for (uint32_t l = 1; l < levels; ++l)
    {
        if (faces > saturated / 4) return saturated;
        faces *= 4;
    }
    return faces;
}

} // namespace hamstrip::subdiv
