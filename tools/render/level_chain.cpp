// Cage -> levels -> strips (level_chain.h), and the per-level glTF data with its statistics.
#include "level_chain.h"

#include <hamstrip/subdiv.h>

namespace hamstrip::render
{

std::string build_level_chain(const PolyMesh& cage, const ChainOptions& o, std::vector<ChainLevel>& out)
{
    out.clear();
    subdiv::RefineOptions ro;
    ro.levels = o.levels;
    ro.limit_positions = true;
    ro.allow_non_manifold = o.allow_non_manifold;
    subdiv::Hierarchy h;
    if (std::string p = subdiv::refine_uniform(cage, ro, h); !p.empty()) return p;

    std::vector<uint8_t> coarse_bits;
    LevelOptions level_options; // the base level fixes the band plan hier carries down
    for (subdiv::Level& l : h.levels)
    {
        if (l.level > o.levels) break; // a non-quad cage asked for 0 levels is refined once more
        if (!l.all_quads()) continue;  // a non-quad cage has its first strip on level 1
        ChainLevel c;
        c.level = l.level;
        const Diagnostic d = build_quad_mesh(l.num_vertices, std::vector<uint32_t>(l.indices), c.mesh);
        if (!d.ok()) return "level " + std::to_string(l.level) + ": " + d.message();
        c.split = coarse_bits.empty() ? split_base_level(c.mesh, o.fine, level_options)
                                      : split_fine_level(c.mesh, coarse_bits, o.fine, level_options);
        if (c.split.split.cycles_after_join != 1 || !extract_strip(c.mesh, c.split.bits, c.strip))
            return "level " + std::to_string(l.level) + ": the diagonals do not give one cycle";
        coarse_bits = c.split.bits;
        c.positions = std::move(l.positions);
        c.limit_positions = std::move(l.limit_positions);
        out.push_back(std::move(c));
    }
    if (out.empty()) return "no all-quad level up to level " + std::to_string(o.levels);
    return {};
}

std::vector<io::GltfLevel> gltf_levels(const std::vector<ChainLevel>& chain, bool shared)
{
    std::vector<io::GltfLevel> out;
    if (chain.empty()) return out;
    const double diagonal = io::bbox_diagonal(chain.back().limit_positions);
    for (const ChainLevel& c : chain)
    {
        io::GltfLevel g;
        g.level = c.level;
        g.num_vertices = c.mesh.num_vertices;
        if (!shared) g.positions = c.positions;
        g.limit_positions = c.limit_positions;
        g.gl = c.strip.gl;
        g.triangles = c.strip.triangles;
        g.geometric_error = io::level_error(c.positions, c.limit_positions, diagonal);
        const uint32_t T = c.strip.num_triangles();
        g.stats = {{"triangles", T},
                   {"swaps", c.strip.num_swaps()},
                   {"gl_indices", c.strip.gl.size()},
                   {"gl_indices_per_triangle", T ? double(c.strip.gl.size()) / T : 0.0},
                   {"acmr", {{"16", fifo_acmr(c.strip.triangles, c.mesh.num_vertices, 16)},
                             {"32", fifo_acmr(c.strip.triangles, c.mesh.num_vertices, 32)},
                             {"64", fifo_acmr(c.strip.triangles, c.mesh.num_vertices, 64)}}},
                   {"cycles_before_join", c.split.split.cycles_before_join},
                   {"flips", c.split.split.flips},
                   {"inherited", c.split.inherited},
                   {"inherited_kept", c.split.inherited_kept},
                   {"u_turns", c.split.u_turns},
                   {"closed", c.strip.closed}};
        out.push_back(std::move(g));
    }
    return out;
}

} // namespace hamstrip::render
