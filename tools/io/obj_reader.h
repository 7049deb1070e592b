// One-pass OBJ reader: "v", "vt" and "f" lines to flat arrays, every malformed element refused
// with its line. Internal to hamstrip_io; read_mesh (mesh_reader.h) is the public entry point.
//
// It replaced the pre-scan that guarded OpenMesh's OBJ reader plus that reader itself (two parses
// of every byte, and positions rounded to float): the checks are the pre-scan's, made while the
// arrays are built. Measured side by side with OpenMesh and tinyobjloader in docs/results.md.
#pragma once

#include "mesh_reader.h"

#include <hamstrip/poly_mesh.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hamstrip::io::detail
{

struct ObjData
{
    PolyMesh mesh;           // positions as the file's doubles (correctly rounded), faces in file order
    std::vector<double> uvs; // u, v of each "vt" line in file order (v = 0 when absent)
    std::vector<uint32_t> uv_indices; // empty when no corner names a "vt", else one per corner (or no_uv)
    // Material libraries named by "mtllib" lines, as written (the caller checks what they are).
    struct Reference
    {
        uint64_t line;
        std::string name;
    };
    std::vector<Reference> references;
};

// Parses OBJ text. Returns the problem ("line N: ..."), or "" with out filled.
std::string read_obj(std::string_view text, ObjData& out);

} // namespace hamstrip::io::detail
