// hamstrip::PolyMesh: a polygon mesh as flat arrays, the form in which meshes enter and leave the
// core's users (file readers and writers, the OpenSubdiv cage and levels, the shape generators).
#pragma once

#include <cstdint>
#include <vector>

namespace hamstrip
{

// A polygon mesh as flat arrays: positions (3 per vertex), face sizes, concatenated indices.
struct PolyMesh
{
    std::vector<double> positions;    // 3V
    std::vector<uint32_t> face_sizes; // F
    std::vector<uint32_t> indices;    // sum of face_sizes

    uint32_t num_vertices() const { return uint32_t(positions.size() / 3); }
    uint32_t num_faces() const { return uint32_t(face_sizes.size()); }
};

} // namespace hamstrip
