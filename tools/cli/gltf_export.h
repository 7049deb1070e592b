// `--gltf OUT.glb` for the commands that make strips (strip, subdiv): the shared options and a
// collector that takes each level as the command finishes it and writes the LOD chain at the end
// (io/gltf_writer.h), so that a command needs only a few lines for it.
#pragma once

#include "cli_common.h"

#include <io/gltf_writer.h>

#include <hamstrip/hamstrip.h>
#include <hamstrip/shapes.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hamstrip::cli
{

struct GltfCliOptions
{
    std::string path;          // --gltf; empty: no glTF output
    std::string mode = "strip"; // --gltf-mode strip (5) | triangles (4)
    bool shared_vertices = false;
};

// Adds --gltf, --gltf-mode and (when `levels`, i.e. for subdiv) --shared-vertices.
void add_gltf_options(CLI::App* command, GltfCliOptions& options, bool levels);

class GltfExport
{
public:
    GltfExport(const GltfCliOptions& options, const std::string& input) : o_(options), input_(input) {}
    bool enabled() const { return !o_.path.empty(); }

    // Records one level: its mesh (positions and quads, as refined) and its strip. With
    // `limit` (subdiv), the level's own limit positions are computed (OpenSubdiv, the level as
    // a cage), for its geometric error and for the shared-vertex check. Throws Error.
    void add_level(uint32_t level, const PolyMesh& mesh, const Strip& strip, const nlohmann::json& stats, bool limit,
                   bool allow_non_manifold = false);

    // Writes the chain atomically: exit_internal if the writer's checks refuse the levels,
    // exit_output if the file cannot be written. `extras` goes into asset.extras.
    void write(const nlohmann::json& extras) const;

private:
    GltfCliOptions o_;
    std::string input_;
    std::vector<io::GltfLevel> levels_;
};

} // namespace hamstrip::cli
