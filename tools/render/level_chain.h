// From a cage to one strip per Catmull-Clark level: the small driver behind `hamstrip render` on
// an OBJ cage, the glTF tests and the pictures in docs/ (refine_uniform, then split_base_level on
// the first all-quad level and split_fine_level below it, the library's own per-level steps), and its conversion to glTF levels.
#pragma once

#include <io/gltf_writer.h>

#include <hamstrip/hamstrip.h>
#include <hamstrip/shapes.h>
#include <hamstrip/subdivision.h>

#include <cstdint>
#include <string>
#include <vector>

namespace hamstrip::render
{

struct ChainOptions
{
    uint32_t levels = 3;                        // refine to this level
    FineStrategy fine = FineStrategy::parallel; // how each finer level inherits the diagonals
    bool allow_non_manifold = false;            // refine cages OpenSubdiv sharpens (a Klein bottle)
};

struct ChainLevel
{
    uint32_t level = 0;
    QuadMesh mesh;
    LevelSplit split;
    Strip strip;
    std::vector<double> positions;       // 3V: OpenSubdiv's refined positions of this level
    std::vector<double> limit_positions; // 3V: limit positions (a prefix of the finest level's)
};

// Refines `cage` to options.levels and builds a strip on every all-quad level: level 0 of a quad
// cage, level 1 onwards of any other. Returns "" or one line (the refiner's reason, or a level
// whose split did not give one cycle); `out` is ordered coarse to fine.
[[nodiscard]] std::string build_level_chain(const PolyMesh& cage, const ChainOptions& options,
                                            std::vector<ChainLevel>& out);

// glTF levels of a chain: each level's own positions (or, with `shared`, none: the caller passes
// the finest level's limit positions as GltfOptions::shared_positions), its GL strip and
// triangle list, its limit positions for the shared-buffer check, its geometric error (largest
// distance of its vertices to their limit positions over the limit surface's bounding-box
// diagonal) and its statistics.
std::vector<io::GltfLevel> gltf_levels(const std::vector<ChainLevel>& chain, bool shared);

} // namespace hamstrip::render
