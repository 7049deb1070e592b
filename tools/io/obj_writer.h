// OBJ text writer: positions, optional texture coordinates and polygon faces as "v", "vt" and "f"
// lines, every number formatted with std::to_chars in place (text_buffer.h).
//
// Doubles are written in std::to_chars' shortest form that parses back to the same double (fixed
// or scientific, whichever is shorter: "0.1", "1e-07", "-0", "1.7976931348623157e+308"), so
// read_mesh (mesh_reader.h), which parses OBJ coordinates as doubles, gives back every position
// bit for bit. Indices are written 1-based. Nothing here touches the file system: give the text
// to atomic_file.h, whole (obj_text) or block by block (stream_obj_text into an AtomicFile).
#pragma once

#include "text_buffer.h"

#include <hamstrip/shapes.h> // PolyMesh (and, for callers, the shapes they write)

#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

namespace hamstrip::io
{

// What to write: positions (3 per vertex) and faces. With face_sizes empty every face has
// fixed_size corners (3 for a triangle list, 4 for quads); otherwise face i has face_sizes[i]
// corners and fixed_size is ignored. Optional face-varying texture coordinates, as read_mesh
// returns them: uvs (u, v per "vt" line) and uv_indices (one per corner, 0-based, or no_uv for a
// corner without one; empty: the faces name none). comment, when given, is written first as
// "# " lines (one per line of comment).
// Preconditions (asserted): positions.size() % 3 == 0, uvs.size() % 2 == 0, the sizes add up to
// indices.size(), uv_indices is empty or as long as indices.
struct ObjContent
{
    std::span<const double> positions;
    std::span<const uint32_t> face_sizes;
    std::span<const uint32_t> indices;
    uint32_t fixed_size = 0;
    std::string_view comment = {};
    std::span<const double> uvs = {};
    std::span<const uint32_t> uv_indices = {};
};

// The whole text as one string.
std::string obj_text(const ObjContent& content);
std::string obj_text(std::span<const double> positions, std::span<const uint32_t> face_sizes,
                     std::span<const uint32_t> indices, uint32_t fixed_size = 0,
                     std::string_view comment = {});
std::string obj_text(const PolyMesh& mesh, std::string_view comment = {});

// Appends the text to out (reserved once, so a caller can reuse one string for file after file).
void append_obj_text(std::string& out, const ObjContent& content);

// The same text in blocks of 256 KiB, for outputs too large to build in memory: nothing but one
// block is held. Returns false as soon as the sink does (the rest is not formatted).
bool stream_obj_text(const TextSink& sink, const ObjContent& content);

// Streamed to an ostream. Returns out.good().
bool write_obj(std::ostream& out, std::span<const double> positions, std::span<const uint32_t> face_sizes,
               std::span<const uint32_t> indices, uint32_t fixed_size = 0, std::string_view comment = {});

} // namespace hamstrip::io
