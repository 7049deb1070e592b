// Mesh file reader: OBJ and PLY through one-pass readers of our own, OFF, STL and OM through
// OpenMesh; delivered to the core exactly as the file states it, or refused with one line naming
// the file and the element.
//
// OBJ (obj_reader.h) and PLY (mesh_guard.h, read_ply) are parsed once, with every check made
// while the arrays are built. Until issue 18 they went through OpenMesh like the other formats,
// behind a pre-scan: two parses of every byte, at 30-50 MB/s (docs/results.md, "File I/O").
// PLY keeps the pre-scan's rules, including those that only protected OpenMesh (list count types,
// the vertex list first among face properties, float or double binary positions, end_header
// alone on its line), so that every file refused before is refused still.
//
// The other formats: OpenMesh does the parsing, through an importer of our own (never
// PolyMeshT::add_face, which rewrites non-manifold faces). Its readers are not safe on bad input,
// though. Measured on Debian 12's OpenMesh 9.0: the OBJ reader silently drops a "v" line whose
// numbers do not parse (shifting every later index), drops an unparseable or beyond-int vertex
// reference from its face, removes repeated vertices, drops faces left with under 3 vertices, and
// reads an "mtllib" file to its end (../../dev/zero never ends); the OFF reader hands over
// uninitialised indices after a bad number, repeats the last face of a short file and loops for
// minutes on a header declaring a billion elements; the ASCII PLY reader returns empty faces after
// a "nan" and fewer faces from a short file, both as success, and spins forever in its header loop
// on a number that does not parse; the OM reader aborts the process on an assertion for an
// unexpected chunk layout. So every such file first goes through a pre-scan (mesh_guard.h) that
// walks it the way OpenMesh will, bounds every declared count by the bytes present and finds the
// first malformed element with its line; OpenMesh's result is then compared with what the
// pre-scan counted. Any disagreement is an error, never a silent change of the mesh.
//
// What reaches the core is exact in topology: the file's vertex count, its faces in file order,
// each with its vertices in file order. Positions: OBJ and ASCII PLY coordinates are read at full
// precision, as the double nearest the decimal text (std::from_chars), so a file written by
// obj_writer.h reads back bit for bit; binary PLY float and double values arrive exact; a
// coordinate beyond double range is refused. (Before issue 18 they were rounded to float, as
// OpenMesh reads them, and refused beyond float range.) OFF and STL positions are still the
// file's values rounded to float, because OpenMesh's readers parse into Vec3f (OM files may store
// doubles; those arrive exact). STL has no shared vertices; OpenMesh merges equal positions, and
// that merged mesh is what is returned. Topology (manifoldness, repeated vertices in OFF/PLY/OM
// faces) is judged by the core, not here; a face needs at least 3 vertices and valid indices to
// pass.
#pragma once

#include <hamstrip/shapes.h>

#include <string>
#include <vector>

namespace hamstrip::io
{

// A face corner that names no texture coordinate ("f 1 2 3", "f 1//4") in a file where others do.
constexpr uint32_t no_uv = 0xffffffffu;

struct ReadResult
{
    bool ok = false;
    std::string message; // when !ok: one line, "FILE: problem", e.g. "a.obj: line 12: face ..."
    PolyMesh mesh;       // when ok: the file's vertices and faces
    // Face-varying texture coordinates, OBJ only (empty for the other formats). uvs holds u, v of
    // every "vt" line in file order (v = 0 where the line gives only u; a third value is dropped).
    // uv_indices is empty when no face corner names a "vt"; otherwise it has one entry per corner,
    // parallel to mesh.indices: the 0-based "vt" of "f v/vt" or "f v/vt/vn", or no_uv.
    std::vector<double> uvs;
    std::vector<uint32_t> uv_indices;
};

// Reads a mesh file; the format comes from the extension (case-insensitive). Never throws.
// Element numbers in messages follow the file's own convention: OBJ vertex references are
// 1-based as written; OFF, PLY, STL and OM elements are 0-based. Text formats also give the line.
// OBJ and PLY reads need no lock; OFF, STL and OM reads are not thread-safe against other users
// of OpenMesh's IOManager and log streams (serialised here).
ReadResult read_mesh(const std::string& filename);

// The extensions read_mesh accepts, lower case without the dot: obj, off, ply, stl, om.
const std::vector<std::string>& readable_extensions();

} // namespace hamstrip::io
