// Pre-scan of OFF, STL and OM files before OpenMesh reads them (bounds, malformed elements,
// expected counts), and the one-pass PLY reader, which is the same walk building the mesh.
//
// OpenMesh 9.0's readers trust their input (see mesh_reader.h for what they do with bad files),
// so each guard walks the file bytes once, the way OpenMesh will consume them, without building
// anything: it checks every declared count against the bytes actually present, finds the first
// malformed element with its line, and records how many vertices and faces OpenMesh must deliver
// (and each face's size), so that the reader can detect anything OpenMesh drops or alters.
// Internal to hamstrip_io; OpenMesh is not used here.
#pragma once

#include <hamstrip/poly_mesh.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hamstrip::io::detail
{

enum class MeshFormat : uint8_t
{
    obj,
    off,
    ply,
    stl,
    om,
};

struct GuardResult
{
    std::string error;                // non-empty: refuse the file (the message, without "FILE: ")
    uint64_t vertices = 0;            // vertex count OpenMesh must deliver
    bool vertices_at_most = false;    // STL: OpenMesh merges equal corners; vertices is a bound
    uint64_t faces = 0;               // face count OpenMesh must deliver
    std::vector<uint32_t> face_sizes; // per face as the file states it; empty: not known (STL, OM)
    std::vector<uint32_t> face_lines; // per face its 1-based line (text formats); may be empty
    bool binary = false;              // the file is in a binary variant of its format
};

GuardResult guard_off(std::string_view bytes);
// PLY (ASCII and binary) is not left to OpenMesh either: the same walk that checks the file also
// builds the mesh when out is given (positions as doubles: binary float and double values exact,
// ASCII text to the nearest double; faces in file order; face_sizes stay in the result).
GuardResult read_ply(std::string_view bytes, PolyMesh* out);
GuardResult guard_stl(std::string_view bytes);
GuardResult guard_om(std::string_view bytes);

// The guard of a format's file (for PLY, read_ply without building); MeshFormat::obj has none
// (obj_reader.h reads it in one pass).
GuardResult guard(MeshFormat format, std::string_view bytes);

} // namespace hamstrip::io::detail
