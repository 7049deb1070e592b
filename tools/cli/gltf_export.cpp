// --gltf for strip and subdiv (gltf_export.h): the levels' geometric errors, the shared buffer
// and the atomic write of the LOD chain.
#include "gltf_export.h"

#include <filesystem>

namespace hamstrip::cli
{

void add_gltf_options(CLI::App* c, GltfCliOptions& o, bool levels)
{
    c->add_option("--gltf", o.path,
                  levels ? "write the levels as a glTF LOD chain (.glb): one mesh per level, MSFT_lod on the finest"
                         : "write the strip as a glTF mesh (.glb), TRIANGLE_STRIP with no restart index");
    c->add_option("--gltf-mode", o.mode, "glTF primitive: strip (mode 5, the GL strip) or triangles (mode 4, the list "
                                         "in strip order)")
        ->check(CLI::IsMember({"strip", "triangles"}))
        ->capture_default_str();
    if (levels)
        c->add_flag("--shared-vertices", o.shared_vertices,
                    "one vertex buffer of limit positions for all levels, each level indexing a prefix of it");
    if (levels)
        c->add_flag("--timings-in-extras", o.timings_in_extras,
                    "also record each level's times in its extras (the file then differs from run to run)");
}

void GltfExport::add_level(uint32_t level, const PolyMesh& mesh, const Strip& strip, const nlohmann::json& stats,
                           const std::vector<double>& limit_positions)
{
    if (!enabled()) return;
    io::GltfLevel g;
    g.level = level;
    g.num_vertices = mesh.num_vertices();
    g.positions = mesh.positions;
    g.gl = strip.gl;
    g.triangles = strip.triangles;
    g.stats = stats;
    g.limit_positions = limit_positions;
    levels_.push_back(std::move(g));
}

void GltfExport::write(nlohmann::json extras)
{
    if (!enabled()) return;
    if (levels_.empty()) throw Error(exit_internal, input_ + ": no strip level to write to " + o_.path);
    io::GltfOptions go;
    go.mode = o_.mode == "triangles" ? io::GltfMode::triangles : io::GltfMode::triangle_strip;
    extras["input"] = std::filesystem::path(input_).filename().string();
    go.asset_extras = std::move(extras);
    // Geometric error of every level against the limit surface, relative to its size.
    io::set_geometric_errors(levels_);
    if (o_.shared_vertices)
    {
        if (levels_.back().limit_positions.empty())
            throw Error(exit_internal, input_ + ": --shared-vertices needs limit positions");
        go.shared_positions = levels_.back().limit_positions;
        for (io::GltfLevel& g : levels_)
            g.positions.clear();
    }
    std::string glb;
    if (std::string p = io::gltf_glb(levels_, go, glb); !p.empty()) throw Error(exit_internal, o_.path + ": " + p);
    write_output(o_.path, glb, input_);
}

} // namespace hamstrip::cli
