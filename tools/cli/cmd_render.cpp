// `hamstrip render`: pictures of strips drawn by a real GL (OSMesa) as GL_TRIANGLE_STRIP, each
// triangle coloured by its position along the strip, from a .glb LOD chain or a mesh/cage file.
#include "cli_common.h"
#include "commands.h"

#include <io/gltf_reader.h>
#include <hamstrip/strip_hierarchy.h>
#include <nlohmann/json.hpp>
#include <render/gl_draw.h>
#include <render/image.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

// Third-party one-time state that is never freed, which the sanitizer build (scripts/sanitize.sh,
// detect_leaks=1) would report as leaks of ours: Mesa's OSMesa keeps a few hundred bytes of
// global state, and OpenMesh 9.0's log streams allocate their console targets (48 bytes in 3
// objects, in libOpenMeshCore) and never delete them. Only these libraries are suppressed.
extern "C" const char* __lsan_default_suppressions()
{
    return "leak:libOSMesa.so\nleak:libLLVM\nleak:libgallium\nleak:libOpenMeshCore.so\n";
}
// Without this LSan lists the suppressions it used on stderr, breaking the one-line errors.
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }

namespace hamstrip::cli
{
namespace
{

struct RenderOptions
{
    std::string input, output, fine = "parallel", edges = "auto";
    int level = -1; // -1: the finest level of a .glb, the first strip level of a mesh
    uint32_t levels = 3;
    bool sheet = false;
    int size = 480;
};

// One picture: what GL draws and the lines under it.
struct Tile
{
    uint32_t level = 0;
    std::vector<float> positions;
    std::vector<uint32_t> indices;
    render::Primitive primitive = render::Primitive::triangle_strip;
    std::vector<std::string> caption;
};

std::string fmt(const char* f, double v)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

size_t strip_triangles(const Tile& t)
{
    size_t n = 0;
    if (t.primitive == render::Primitive::triangles) return t.indices.size() / 3;
    for (size_t i = 0; i + 2 < t.indices.size(); ++i)
        n += t.indices[i] != t.indices[i + 1] && t.indices[i + 1] != t.indices[i + 2] && t.indices[i] != t.indices[i + 2];
    return n;
}

std::string index_caption(const Tile& t)
{
    const size_t T = strip_triangles(t);
    if (t.primitive == render::Primitive::triangles) return std::to_string(T) + " triangles, list";
    return std::to_string(T) + " tris, " + fmt("%.3f", T ? double(t.indices.size()) / double(T) : 0.0) +
           " GL idx/tri";
}

std::vector<std::string> split_list(const std::string& s)
{
    std::vector<std::string> out;
    std::stringstream ss(s);
    for (std::string item; std::getline(ss, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

bool is_gltf(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".glb" || ext == ".gltf";
}

// Rows of tiles: from a .glb, one row with its levels; from a mesh, one row per fine strategy.
std::vector<std::vector<Tile>> gltf_rows(const RenderOptions& o, std::string& subtitle)
{
    const io::GltfReadResult r = io::read_gltf_levels(o.input);
    if (!r.ok) throw Error(exit_input, r.message);
    if (r.levels.size() > 1)
    {
        // The chain as the file links it: the scene's node, then MSFT_lod's ids, coarsest last.
        subtitle = "scene node: " + r.levels.back().name + "  -> MSFT_lod ids:";
        for (size_t k = r.levels.size() - 1; k-- > 0;)
            subtitle += " " + r.levels[k].name + (k ? "," : "");
    }
    std::vector<Tile> row;
    for (const io::GltfMeshLevel& l : r.levels)
    {
        Tile t;
        t.level = l.level;
        t.positions = l.positions;
        t.indices = l.indices;
        t.primitive = l.mode == 5 ? render::Primitive::triangle_strip : render::Primitive::triangles;
        t.caption = {"level " + std::to_string(l.level) + (l.mode == 5 ? "  (mode 5, strip)" : "  (mode 4, list)"),
                     index_caption(t)};
        if (l.coverage >= 0) t.caption.push_back("shown at coverage >= " + fmt("%.3g", l.coverage));
        const nlohmann::json& h = l.extras.contains("hamstrip") ? l.extras["hamstrip"] : nlohmann::json();
        if (h.contains("geometric_error") && h["geometric_error"].is_number())
            t.caption.push_back("error " + fmt("%.3g", 100 * h["geometric_error"].get<double>()) + "% of diag" +
                                (h.value("shared_vertices", false) ? ", shared" : ""));
        row.push_back(std::move(t));
    }
    return {row};
}

std::vector<std::vector<Tile>> mesh_rows(const RenderOptions& o)
{
    const PolyMesh cage = load_mesh(o.input);
    const bool quad_cage = std::all_of(cage.face_sizes.begin(), cage.face_sizes.end(), [](uint32_t s) { return s == 4; });
    const uint32_t first = quad_cage ? 0 : 1;
    const uint32_t top = o.sheet ? o.levels : uint32_t(o.level < 0 ? int(first) : o.level);
    if (top < first) throw Error(exit_usage, o.input + ": a non-quad cage has its first strip on level 1");
    std::vector<std::vector<Tile>> rows;
    for (const std::string& name : split_list(o.fine))
    {
        subdiv::HierarchyOptions ho;
        ho.levels = top;
        ho.allow_non_manifold = true; // a picture of a Klein bottle is still a picture
        ho.strategies.resize(1);
        if (!parse_fine_strategy(name, ho.strategies[0])) throw Error(exit_usage, "unknown fine strategy '" + name + "'");
        subdiv::StripHierarchy h(cage, ho);
        std::vector<Tile> row;
        while (h.next())
        {
            const subdiv::StripLevel& l = h.level();
            if (l.strips.empty() || (!o.sheet && l.level != top)) continue;
            Tile t;
            t.level = l.level;
            t.positions.assign(l.mesh.positions.begin(), l.mesh.positions.end());
            t.indices = l.strips[0].strip.gl;
            const std::string how = l.level != first ? name : name == "native" ? "base, all (0,2)" : "base, cache bands";
            t.caption = {"level " + std::to_string(l.level) + "  " + how, index_caption(t)};
            row.push_back(std::move(t));
        }
        if (!h.ok()) throw Error(exit_topology, o.input + ": " + h.message());
        rows.push_back(std::move(row));
    }
    if (rows.empty()) throw Error(exit_usage, "--fine names no strategy");
    return rows;
}

int run_render(const RenderOptions& o)
{
    if (o.sheet && o.level >= 0) throw Error(exit_usage, "--level and --sheet exclude each other");
    if (o.size < 64 || o.size > 4096) throw Error(exit_usage, "--size must be within 64..4096");
    if (o.edges != "auto" && o.edges != "on" && o.edges != "off") throw Error(exit_usage, "--edges is auto, on or off");
    std::string subtitle;
    std::vector<std::vector<Tile>> rows = is_gltf(o.input) ? gltf_rows(o, subtitle) : mesh_rows(o);
    if (is_gltf(o.input) && !o.sheet)
    {
        // One level of the file: the finest unless --level names another.
        std::vector<Tile>& row = rows[0];
        const uint32_t want = o.level < 0 ? row.back().level : uint32_t(o.level);
        auto it = std::find_if(row.begin(), row.end(), [&](const Tile& t) { return t.level == want; });
        if (it == row.end()) throw Error(exit_usage, o.input + ": no level " + std::to_string(want));
        Tile keep = std::move(*it);
        row.clear();
        row.push_back(std::move(keep));
    }

    // One camera for every tile, framing the union of all levels' boxes: levels line up.
    std::array<float, 3> lo{}, hi{};
    bool any = false;
    for (const auto& row : rows)
        for (const Tile& t : row)
        {
            std::array<float, 3> l, h;
            render::bounds(t.positions, l, h);
            for (size_t d = 0; d < 3; ++d)
            {
                lo[d] = any ? std::min(lo[d], l[d]) : l[d];
                hi[d] = any ? std::max(hi[d], h[d]) : h[d];
            }
            any = true;
        }
    const std::array<float, 3> center = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    float radius = 0;
    for (const auto& row : rows)
        for (const Tile& t : row)
            radius = std::max(radius, render::max_distance(t.positions, center));
    const render::View view = render::frame_box(lo, hi, 1.0f, radius);

    // Several strategies at one level: side by side in one row.
    if (rows.size() > 1 && std::all_of(rows.begin(), rows.end(), [](const auto& r) { return r.size() == 1; }))
    {
        std::vector<Tile> one;
        for (auto& r : rows)
            one.push_back(std::move(r[0]));
        rows = {std::move(one)};
    }

    const int S = o.size, caption_h = 90, pad = 12, title_h = 40, legend_h = 40;
    size_t columns = 0;
    for (const auto& row : rows)
        columns = std::max(columns, row.size());
    render::Image img(pad + int(columns) * (S + pad), title_h + int(rows.size()) * (S + caption_h + pad) + legend_h);
    const int title_w = render::draw_text(img, pad, 12, std::filesystem::path(o.input).filename().string(), {20, 20, 20}, 3);
    if (o.sheet && !subtitle.empty()) render::draw_text(img, pad + title_w + 24, 16, subtitle, {20, 20, 20}, 2);
    for (size_t r = 0; r < rows.size(); ++r)
        for (size_t c = 0; c < rows[r].size(); ++c)
        {
            const Tile& t = rows[r][c];
            render::DrawOptions d;
            d.width = d.height = S;
            d.edges = o.edges == "on" || (o.edges == "auto" && strip_triangles(t) * 60 <= size_t(S) * size_t(S));
            render::Image tile;
            if (std::string p = render::draw_shaded(t.positions, t.indices, t.primitive, view, d, tile); !p.empty())
                throw Error(exit_internal, o.input + ": level " + std::to_string(t.level) + ": " + p);
            const int x = pad + int(c) * (S + pad), y = title_h + int(r) * (S + caption_h + pad);
            render::blit(img, tile, x, y);
            for (size_t k = 0; k < t.caption.size(); ++k)
                render::draw_text(img, x + 4, y + S + 4 + int(k) * 20, t.caption[k], {20, 20, 20}, 2);
        }
    // Legend: the ramp from the strip's first triangle to its last.
    const int lx = pad + render::text_width("strip start", 2) + 10;
    const int ly = img.height - legend_h + 8, lw = std::max(40, std::min(img.width - lx - 150, 400));
    for (int x = 0; x < lw; ++x)
    {
        const std::array<float, 3> col = render::viridis(float(x) / float(std::max(1, lw - 1)));
        for (int y = 0; y < 14; ++y)
            for (size_t k = 0; k < 3; ++k)
                img.at(lx + x, ly - 1 + y)[k] = uint8_t(255.0f * col[k] + 0.5f);
    }
    render::draw_text(img, pad, ly, "strip start", {20, 20, 20}, 2);
    render::draw_text(img, lx + lw + 10, ly, "strip end", {20, 20, 20}, 2);

    const std::string png = render::encode_png(img);
    if (png.empty()) throw Error(exit_internal, "PNG encoding failed");
    write_output(o.output, png, o.input);
    std::printf("%s: %zu picture(s), %dx%d\n", o.output.c_str(), rows.size() * columns, img.width, img.height);
    return exit_ok;
}

} // namespace

void register_render(CLI::App& app)
{
    auto o = std::make_shared<RenderOptions>();
    CLI::App* c = app.add_subcommand("render", "Draw strips with OpenGL (headless OSMesa) as GL_TRIANGLE_STRIP into a "
                                               "PNG, coloured by position along the strip");
    c->add_option("input", o->input, "a .glb/.gltf LOD chain (hamstrip strip/subdiv --gltf) or a mesh/cage file")
        ->required();
    c->add_option("-o,--output", o->output, "the PNG to write")->required();
    c->add_option("--level", o->level, "draw this level only (default: the finest of a .glb; of a mesh, its first "
                                       "strip level, refining a cage to it)");
    c->add_flag("--sheet", o->sheet, "draw every level side by side, labelled");
    c->add_option("--levels", o->levels, "mesh input with --sheet: refine to this level")
        ->capture_default_str()
        ->check(CLI::Range(0, 8));
    c->add_option("--fine", o->fine, "mesh input: fine-level strategies, comma-separated (one row each): parallel, "
                                     "orthogonal, hier, fresh, native")
        ->capture_default_str();
    c->add_option("--size", o->size, "pixels per picture (square)")->capture_default_str();
    c->add_option("--edges", o->edges, "outline the triangles: auto (when they are large enough), on, off")
        ->capture_default_str();
    commands().push_back({c, [o] { return run_render(*o); }});
}

} // namespace hamstrip::cli
