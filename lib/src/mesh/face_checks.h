// The per-face checks every mesh builder runs first (connectivity.cpp): sizes, index range and
// repeated vertices, in face order, naming the first offending face.
#pragma once

#include "hamstrip/hamstrip.h"

#include <cstdint>
#include <span>

namespace hamstrip::detail
{

// Each face has at least 3 corners (exactly 4 with quads_only), all below num_vertices and
// pairwise distinct, and the sizes add up to indices.size(). Does not check for an empty or
// too large mesh: the builders bound those themselves. O(sum of n^2) over faces of n corners.
Diagnostic check_face_list(uint32_t num_vertices, std::span<const uint32_t> face_sizes,
                           std::span<const uint32_t> indices, bool quads_only);

} // namespace hamstrip::detail
