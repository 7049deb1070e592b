// OBJ text writer: positions and polygon faces as "v" and "f" lines, formatted with std::to_chars.
//
// Doubles are written in their shortest form that parses back to the same double, so a file read
// by a double-precision parser round-trips exactly. (OpenMesh's OBJ reader, used by
// mesh_reader.h, keeps floats: a position comes back as the double nearest its float rounding.)
// Indices are written 1-based. Nothing here touches the file system; write the text with
// atomic_file.h.
#pragma once

#include <hamstrip/shapes.h>

#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

namespace hamstrip::io
{

// OBJ text for a polygon mesh. With face_sizes empty every face has fixed_size corners (3 for a
// triangle list, 4 for quads); otherwise face i has face_sizes[i] corners and fixed_size is ignored.
// comment, when given, is written first as "# " lines (one per line of comment).
// Preconditions (asserted): positions.size() % 3 == 0, the sizes add up to indices.size().
std::string obj_text(std::span<const double> positions, std::span<const uint32_t> face_sizes,
                     std::span<const uint32_t> indices, uint32_t fixed_size = 0,
                     std::string_view comment = {});

std::string obj_text(const PolyMesh& mesh, std::string_view comment = {});

// The same text streamed in blocks of about a megabyte, for outputs too large to build in memory.
// Returns out.good().
bool write_obj(std::ostream& out, std::span<const double> positions, std::span<const uint32_t> face_sizes,
               std::span<const uint32_t> indices, uint32_t fixed_size = 0, std::string_view comment = {});

} // namespace hamstrip::io
