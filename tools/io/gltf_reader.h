// Reading back a glTF LOD chain (.glb or .gltf) as flat per-level arrays, for `hamstrip render`
// and for the tests that check what gltf_writer.h wrote. Parsing is tinygltf's; this file only
// finds the levels and bounds-checks every accessor before copying it.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hamstrip::io
{

struct GltfMeshLevel
{
    uint32_t level = 0;    // from the mesh's extras.hamstrip.level, else its place in the chain
    std::string name;      // the node's name
    int mode = 4;          // the primitive's mode: 4 (TRIANGLES) or 5 (TRIANGLE_STRIP)
    std::vector<float> positions; // 3V
    std::vector<float> normals;   // 3V, empty when absent
    std::vector<uint32_t> indices;
    double coverage = -1;  // this level's MSFT_screencoverage entry, -1 when none
    nlohmann::json extras; // the mesh's extras
};

struct GltfReadResult
{
    bool ok = false;
    std::string message;               // when !ok: "FILE: problem"
    std::vector<GltfMeshLevel> levels; // coarse to fine
    std::vector<std::string> extensions_used;
};

// Reads the default scene's first node and, when it carries MSFT_lod, the nodes it lists: the
// chain, reordered coarse to fine. Without MSFT_lod, every mesh is a level, in file order. Only
// one primitive per mesh, mode 4 or 5, float VEC3 positions and unsigned indices are accepted.
GltfReadResult read_gltf_levels(const std::string& path);

// The triangles a triangle list or strip (glTF's rule: odd triangles reversed) describes, 3T
// indices, degenerate triangles (a repeated index) left out.
std::vector<uint32_t> gltf_triangles(const std::vector<uint32_t>& indices, int mode);

} // namespace hamstrip::io
