// `--gltf OUT.glb` for the commands that make strips (strip, subdiv): the shared options and a
// collector that takes each level as the command finishes it and writes the LOD chain at the end
// (io/gltf_writer.h), so that a command needs only a few lines for it.
#pragma once

#include "cli_common.h"

#include <io/gltf_writer.h>

#include <hamstrip/hamstrip.h>
#include <hamstrip/poly_mesh.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hamstrip::cli
{

struct GltfCliOptions
{
    std::string path;           // --gltf; empty: no glTF output
    std::string mode = "strip"; // --gltf-mode strip (5) | triangles (4)
    bool shared_vertices = false;
    bool timings_in_extras = false; // --timings-in-extras: times make the bytes differ run to run
};

// Adds --gltf, --gltf-mode and (when `levels`, i.e. for subdiv) --shared-vertices and
// --timings-in-extras.
void add_gltf_options(CLI::App* command, GltfCliOptions& options, bool levels);

class GltfExport
{
public:
    GltfExport(const GltfCliOptions& options, const std::string& input) : o_(options), input_(input) {}
    bool enabled() const { return !o_.path.empty(); }

    // Records one level: its mesh (positions and quads, as refined), its strip, the statistics
    // for its extras and, for subdiv, its own limit positions (StripHierarchy), from which the
    // levels' geometric errors and the shared buffer come.
    void add_level(uint32_t level, const PolyMesh& mesh, const Strip& strip, const nlohmann::json& stats,
                   const std::vector<double>& limit_positions = {});

    // Writes the chain atomically, once: exit_internal if the writer's checks refuse the
    // levels, exit_output if the file cannot be written. `extras` goes into asset.extras, with
    // "input" set to the input's base name: a file that users distribute names no local path.
    void write(nlohmann::json extras);

private:
    GltfCliOptions o_;
    std::string input_;
    std::vector<io::GltfLevel> levels_;
};

} // namespace hamstrip::cli
