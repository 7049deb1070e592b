// --gltf for strip and subdiv (gltf_export.h): per-level limit positions, geometric errors and
// the atomic write of the LOD chain.
#include "gltf_export.h"

#include <hamstrip/subdiv.h>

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
}

void GltfExport::add_level(uint32_t level, const PolyMesh& mesh, const Strip& strip, const nlohmann::json& stats,
                           bool limit, bool allow_non_manifold)
{
    if (!enabled()) return;
    io::GltfLevel g;
    g.level = level;
    g.num_vertices = mesh.num_vertices();
    g.positions = mesh.positions;
    g.gl = strip.gl;
    g.triangles = strip.triangles;
    g.stats = stats;
    if (limit)
    {
        // The level's own limit positions, from the level taken as a cage: Catmull-Clark is
        // stationary, so these must equal the finest level's for the same vertex index.
        subdiv::RefineOptions ro;
        ro.levels = 0;
        ro.limit_positions = true;
        ro.allow_non_manifold = allow_non_manifold;
        subdiv::Hierarchy h;
        if (std::string p = subdiv::refine_uniform(mesh, ro, h); !p.empty())
            throw Error(exit_internal, input_ + ": level " + std::to_string(level) + ": limit positions: " + p);
        g.limit_positions = std::move(h.levels[0].limit_positions);
    }
    levels_.push_back(std::move(g));
}

void GltfExport::write(const nlohmann::json& extras) const
{
    if (!enabled()) return;
    if (levels_.empty()) throw Error(exit_internal, input_ + ": no strip level to write to " + o_.path);
    std::vector<io::GltfLevel> levels = levels_;
    io::GltfOptions go;
    go.mode = o_.mode == "triangles" ? io::GltfMode::triangles : io::GltfMode::triangle_strip;
    go.asset_extras = extras;
    const std::vector<double>& finest_limit = levels.back().limit_positions;
    if (!finest_limit.empty())
    {
        // Geometric error of every level against the limit surface, relative to its size.
        const double diagonal = io::bbox_diagonal(finest_limit);
        for (io::GltfLevel& g : levels)
            g.geometric_error = io::level_error(g.positions, g.limit_positions, diagonal);
    }
    if (o_.shared_vertices)
    {
        if (finest_limit.empty()) throw Error(exit_internal, input_ + ": --shared-vertices needs limit positions");
        go.shared_positions = finest_limit;
        for (io::GltfLevel& g : levels)
            g.positions.clear();
    }
    std::string glb;
    if (std::string p = io::gltf_glb(levels, go, glb); !p.empty()) throw Error(exit_internal, o_.path + ": " + p);
    write_output(o_.path, glb, input_);
}

} // namespace hamstrip::cli
