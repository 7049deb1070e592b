// glTF 2.0 (.glb) output of strips: one mesh per Catmull-Clark level, linked by MSFT_lod.
//
// Why glTF: adaptive LOD renderers consume it, and a single Hamiltonian strip needs no restart
// index, so each level is a valid core TRIANGLE_STRIP primitive (mode 5). glTF forbids the
// maximum value of the index type (it would be a primitive restart); the writer picks an index
// type whose maximum no index reaches. glTF's strip rule (spec 3.7.2.1: triangle i is
// (i, i+1+i%2, i+2-i%2)) gives every odd triangle the reversed order of GL's rule, which is a
// rotation of GL's, so a strip that keeps its winding under GL keeps it under glTF.
//
// Layout of the file (docs/rendering.md draws it):
//   * one buffer, one node and one mesh per level; the finest level's node is the only one in
//     the scene and carries MSFT_lod {"ids": [next coarser node, ..., coarsest node]} and, in
//     its extras, MSFT_screencoverage: one coverage per level, finest first, the last 0 so the
//     coarsest level is never culled;
//   * POSITION (float, with min/max) and NORMAL (unit float) per level, or, with shared vertices,
//     one POSITION/NORMAL buffer view for all levels, each level's accessors covering a prefix;
//   * each mesh's extras: {"hamstrip": {level, vertices, triangles, mode, geometric_error, stats}}.
// The bytes are assembled in memory by tinygltf and written with write_file_atomic.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hamstrip::io
{

enum class GltfMode : uint8_t
{
    triangle_strip = 5, // the level's GL strip, swaps as repeated indices
    triangles = 4,      // the triangle list in strip order (3 indices per triangle)
};

// One level, as the caller computed it. Vertex v of every level is the same surface point when
// the levels come from uniform refinement (OpenSubdiv numbers vertex children first).
struct GltfLevel
{
    uint32_t level = 0;         // Catmull-Clark level (0 = the cage)
    uint32_t num_vertices = 0;  // V of this level: indices must be < V
    std::vector<double> positions; // 3V: written when vertices are not shared
    std::vector<double> limit_positions; // 3V limit positions, if known: checked against the shared buffer
    std::vector<uint32_t> gl;          // sequential GL_TRIANGLE_STRIP (mode 5)
    std::vector<uint32_t> triangles;   // 3T, strip order, each with its quad's winding (mode 4, normals)
    double geometric_error = 0;        // relative to the bounding-box diagonal (see level_error)
    nlohmann::json stats;              // copied into the mesh's extras
};

struct GltfOptions
{
    GltfMode mode = GltfMode::triangle_strip;
    // Non-empty: one vertex buffer for every level, 3 * V_finest limit positions; level l's
    // accessors cover its first V_l vertices. Each level's limit_positions (when given) must
    // agree with the prefix, and every level's indices must fall inside it.
    std::vector<double> shared_positions;
    // MSFT_screencoverage hints: a level is good enough while its error, projected onto a
    // screen `screen_height` pixels high, stays under `pixel_tolerance` pixels (see
    // screen_coverage).
    double pixel_tolerance = 1.0;
    double screen_height = 1080.0;
    nlohmann::json asset_extras; // e.g. the input file and the strategy; in asset.extras
};

// Serialises the levels, ordered coarse to fine (levels.back() is the finest, the scene's node),
// into GLB bytes. Returns an empty string on success, else one line naming the level and the
// problem: an index outside the level's vertices, a non-finite position, sizes that disagree,
// a GL strip that does not decode to the level's triangles, or a shared buffer that disagrees
// with a level's limit positions. `glb` is untouched on failure.
[[nodiscard]] std::string gltf_glb(std::span<const GltfLevel> levels, const GltfOptions& options, std::string& glb);

// gltf_glb, then write_file_atomic(path). false with `error` set ("PATH: problem" or the
// serialiser's reason); nothing is left at `path` on failure.
bool write_gltf(const std::string& path, std::span<const GltfLevel> levels, const GltfOptions& options,
                std::string& error, std::span<const std::string> inputs = {});

// Area-weighted vertex normals of a triangle list, unit length. A vertex whose incident normals
// cancel (non-orientable surfaces) or that no triangle uses gets the normal of its first
// incident triangle, or +z; glTF requires unit NORMALs, so none is ever zero.
std::vector<float> vertex_normals(std::span<const double> positions, std::span<const uint32_t> triangles);

// Length of the diagonal of the axis-aligned bounding box of 3V positions.
double bbox_diagonal(std::span<const double> positions);

// The geometric error of a level: the largest distance from its vertices to their limit
// positions (the first V of `limit`), divided by `diagonal`.
double level_error(std::span<const double> positions, std::span<const double> limit, double diagonal);

// Sets every level's geometric_error: level_error of its positions against its own limit
// positions, over the bounding-box diagonal of the finest level's (levels.back()) limit
// positions. Leaves the levels alone when the finest level has no limit positions.
void set_geometric_errors(std::span<GltfLevel> levels);

// MSFT_screencoverage from the levels' errors (coarse to fine, as gltf_glb takes them), finest
// level first. A level shown on a screen H pixels high at coverage c (the share of the screen's
// area the object covers) spans about sqrt(c) * H pixels, so its error is e * sqrt(c) * H pixels.
// The finer of two neighbouring levels is needed once the coarser one's error exceeds the
// tolerance t: entry k (level N-k) is (t / (e_{N-k-1} * H))^2, clamped to [0, 1] and made
// non-increasing; the last entry (the coarsest level) is 0, so it is never culled.
std::vector<double> screen_coverage(std::span<const double> errors, double pixel_tolerance, double screen_height);

} // namespace hamstrip::io
