// Connected components of a polygon list through shared edges, for the `--components each`
// policy: a mesh of several closed pieces gets one strip per piece instead of an error.
#include "hamstrip/hamstrip.h"
#include "split/union_find.h"

#include <algorithm>

namespace hamstrip
{

uint32_t face_components(std::span<const uint32_t> face_sizes, std::span<const uint32_t> indices,
                         std::vector<uint32_t>& component)
{
    const uint32_t nf = uint32_t(face_sizes.size());
    // (edge key, face) for every face side; equal keys are faces across one edge.
    std::vector<std::pair<uint64_t, uint32_t>> sides;
    sides.reserve(indices.size());
    size_t o = 0;
    for (uint32_t f = 0; f < nf; ++f)
    {
        const uint32_t n = face_sizes[f];
        for (uint32_t k = 0; k < n; ++k)
        {
            const uint32_t a = indices[o + k], b = indices[o + (k + 1) % n];
            sides.push_back({(uint64_t(std::min(a, b)) << 32) | std::max(a, b), f});
        }
        o += n;
    }
    std::sort(sides.begin(), sides.end());
    detail::UnionFind faces(nf);
    for (size_t i = 1; i < sides.size(); ++i)
        if (sides[i].first == sides[i - 1].first) faces.join(sides[i].second, sides[i - 1].second);
    // Number components by their lowest face, so component 0 always holds face 0.
    component.assign(nf, invalid_index);
    std::vector<uint32_t> root_id(nf, invalid_index);
    uint32_t count = 0;
    for (uint32_t f = 0; f < nf; ++f)
    {
        uint32_t& id = root_id[faces.find(f)];
        if (id == invalid_index) id = count++;
        component[f] = id;
    }
    return count;
}

} // namespace hamstrip
