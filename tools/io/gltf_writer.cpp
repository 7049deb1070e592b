// glTF 2.0 LOD-chain writer (gltf_writer.h): builds a tinygltf::Model in memory, serialises it as
// GLB, and hands the bytes to write_file_atomic.
#include "gltf_writer.h"

#include "atomic_file.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace hamstrip::io
{
namespace
{

// tinygltf keeps extras as its own Value tree; numbers that fit an int stay integers so the
// JSON reads naturally ("triangles": 3072, not 3072.0).
tinygltf::Value to_value(const nlohmann::json& j)
{
    switch (j.type())
    {
    case nlohmann::json::value_t::object:
    {
        tinygltf::Value::Object o;
        for (auto it = j.begin(); it != j.end(); ++it)
            o[it.key()] = to_value(it.value());
        return tinygltf::Value(std::move(o));
    }
    case nlohmann::json::value_t::array:
    {
        tinygltf::Value::Array a;
        for (const auto& e : j)
            a.push_back(to_value(e));
        return tinygltf::Value(std::move(a));
    }
    case nlohmann::json::value_t::string: return tinygltf::Value(j.get<std::string>());
    case nlohmann::json::value_t::boolean: return tinygltf::Value(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    {
        const int64_t v = j.get<int64_t>();
        if (v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max())
            return tinygltf::Value(int(v));
        return tinygltf::Value(double(v));
    }
    case nlohmann::json::value_t::number_float: return tinygltf::Value(j.get<double>());
    default: return tinygltf::Value();
    }
}

// The binary chunk, every view starting on a 4-byte boundary (glTF requires accessor offsets
// aligned to their component size, and the GLB chunk to 4 bytes).
struct BinBuilder
{
    tinygltf::Model& model;

    int add_view(const void* data, size_t bytes, int target)
    {
        std::vector<unsigned char>& bin = model.buffers[0].data;
        while (bin.size() % 4 != 0)
            bin.push_back(0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = bin.size();
        v.byteLength = bytes;
        v.target = target;
        // Vertex views state their stride: several accessors (one per level) share a view
        // when vertices are shared, and glTF then requires it.
        if (target == TINYGLTF_TARGET_ARRAY_BUFFER) v.byteStride = 3 * sizeof(float);
        const auto* p = static_cast<const unsigned char*>(data);
        bin.insert(bin.end(), p, p + bytes);
        model.bufferViews.push_back(v);
        return int(model.bufferViews.size() - 1);
    }
};

int add_vec3_accessor(tinygltf::Model& model, int view, std::span<const float> xyz, bool with_bounds)
{
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = xyz.size() / 3;
    if (with_bounds)
    {
        // The validator compares these with the stored floats exactly, so they come from the
        // floats, not from the doubles they were rounded from.
        a.minValues.assign(3, std::numeric_limits<double>::infinity());
        a.maxValues.assign(3, -std::numeric_limits<double>::infinity());
        for (size_t i = 0; i < xyz.size(); ++i)
        {
            a.minValues[i % 3] = std::min(a.minValues[i % 3], double(xyz[i]));
            a.maxValues[i % 3] = std::max(a.maxValues[i % 3], double(xyz[i]));
        }
    }
    model.accessors.push_back(a);
    return int(model.accessors.size() - 1);
}

// Index accessor in the smallest type whose maximum value (the forbidden primitive restart
// value) no index reaches: uint16 while every index is below 65535, else uint32.
int add_index_accessor(tinygltf::Model& model, BinBuilder& bin, std::span<const uint32_t> idx)
{
    const uint32_t max_index = idx.empty() ? 0 : *std::max_element(idx.begin(), idx.end());
    tinygltf::Accessor a;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = idx.size();
    if (max_index < 0xffffu)
    {
        std::vector<uint16_t> v(idx.begin(), idx.end()); // every value < 65535: exact
        a.bufferView = bin.add_view(v.data(), v.size() * sizeof(uint16_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    }
    else
    {
        a.bufferView = bin.add_view(idx.data(), idx.size() * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    }
    model.accessors.push_back(a);
    return int(model.accessors.size() - 1);
}

std::vector<float> to_float(std::span<const double> v)
{
    std::vector<float> out(v.size());
    for (size_t i = 0; i < v.size(); ++i)
        out[i] = float(v[i]);
    return out;
}

bool same_rotation(const uint32_t* a, const uint32_t* b)
{
    for (int r = 0; r < 3; ++r)
        if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
    return false;
}

// Decodes the strip under glTF's rule and compares it, triangle by triangle, with the level's
// triangle list. Returns a problem, or "" with the number of triangles whose winding differs
// (0 wherever the mesh is consistently oriented; a non-orientable mesh cannot avoid some).
std::string check_strip_against_triangles(const GltfLevel& l, uint32_t& winding_mismatches)
{
    winding_mismatches = 0;
    const size_t T = l.triangles.size() / 3;
    size_t t = 0;
    for (size_t i = 0; i + 2 < l.gl.size(); ++i)
    {
        const uint32_t odd = uint32_t(i & 1u);
        const uint32_t tri[3] = {l.gl[i], l.gl[i + 1 + odd], l.gl[i + 2 - odd]};
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue; // degenerate: drawn as nothing
        if (t == T) return "GL strip has more triangles than the triangle list (" + std::to_string(T) + ")";
        const uint32_t* ref = &l.triangles[3 * t];
        if (!same_rotation(tri, ref))
        {
            const uint32_t rev[3] = {tri[0], tri[2], tri[1]};
            if (!same_rotation(rev, ref))
                return "GL strip triangle " + std::to_string(t) + " (" + std::to_string(tri[0]) + "," +
                       std::to_string(tri[1]) + "," + std::to_string(tri[2]) + ") is not list triangle (" +
                       std::to_string(ref[0]) + "," + std::to_string(ref[1]) + "," + std::to_string(ref[2]) + ")";
            ++winding_mismatches;
        }
        ++t;
    }
    if (t != T) return "GL strip decodes to " + std::to_string(t) + " triangles, the list has " + std::to_string(T);
    return {};
}

std::string check_level(const GltfLevel& l, const GltfOptions& o, size_t shared_vertices)
{
    const std::string name = "level " + std::to_string(l.level) + ": ";
    if (l.num_vertices == 0) return name + "no vertices";
    if (l.triangles.empty() || l.triangles.size() % 3 != 0) return name + "triangle list is empty or not 3T indices";
    if (o.mode == GltfMode::triangle_strip && l.gl.size() < 3) return name + "no GL strip for mode 5";
    if (shared_vertices == 0 && l.positions.size() != 3 * size_t(l.num_vertices))
        return name + std::to_string(l.positions.size()) + " position values for " + std::to_string(l.num_vertices) +
               " vertices";
    if (shared_vertices != 0 && l.num_vertices > shared_vertices)
        return name + std::to_string(l.num_vertices) + " vertices, more than the shared buffer's " +
               std::to_string(shared_vertices);
    for (const std::vector<uint32_t>* idx : {&l.triangles, &l.gl})
        for (size_t i = 0; i < idx->size(); ++i)
            if ((*idx)[i] >= l.num_vertices)
                return name + "index " + std::to_string((*idx)[i]) + " at position " + std::to_string(i) +
                       " is outside the level's " + std::to_string(l.num_vertices) + " vertices";
    for (double p : l.positions)
        if (!std::isfinite(p)) return name + "non-finite position";
    if (!l.limit_positions.empty() && l.limit_positions.size() != 3 * size_t(l.num_vertices))
        return name + "limit positions are not 3V values";
    return {};
}

} // namespace

std::vector<float> vertex_normals(std::span<const double> positions, std::span<const uint32_t> triangles)
{
    const size_t V = positions.size() / 3;
    std::vector<double> acc(3 * V, 0.0), first(3 * V, 0.0);
    std::vector<uint8_t> has_first(V, 0);
    for (size_t t = 0; t + 2 < triangles.size(); t += 3)
    {
        const double* a = &positions[3 * size_t(triangles[t])];
        const double* b = &positions[3 * size_t(triangles[t + 1])];
        const double* c = &positions[3 * size_t(triangles[t + 2])];
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        // Cross product: twice the area times the unit normal, i.e. area weighting for free.
        const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
        for (int k = 0; k < 3; ++k)
        {
            const size_t v = triangles[t + size_t(k)];
            for (int d = 0; d < 3; ++d)
                acc[3 * v + size_t(d)] += n[d];
            if (!has_first[v] && std::hypot(n[0], n[1], n[2]) > 0)
            {
                has_first[v] = 1;
                std::copy(n, n + 3, &first[3 * v]);
            }
        }
    }
    std::vector<float> out(3 * V);
    for (size_t v = 0; v < V; ++v)
    {
        const double* n = &acc[3 * v];
        double len = std::hypot(n[0], n[1], n[2]);
        // Cancelled sums (a Klein bottle's folds) fall back to one incident face's normal.
        const double scale = std::max({std::fabs(n[0]), std::fabs(n[1]), std::fabs(n[2])});
        if (!(len > 1e-9 * scale) || len == 0)
        {
            n = has_first[v] ? &first[3 * v] : nullptr;
            len = n ? std::hypot(n[0], n[1], n[2]) : 0;
        }
        const double z_up[3] = {0, 0, 1};
        if (!n || len == 0) n = z_up, len = 1;
        // Normalise in float: the validator checks |n| against 1 on the stored floats.
        float f[3] = {float(n[0] / len), float(n[1] / len), float(n[2] / len)};
        const float fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
        for (int d = 0; d < 3; ++d)
            out[3 * v + size_t(d)] = f[d] / fl;
    }
    return out;
}

double bbox_diagonal(std::span<const double> positions)
{
    if (positions.size() < 3) return 0;
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d)
        lo[d] = hi[d] = positions[size_t(d)];
    for (size_t i = 0; i < positions.size(); ++i)
    {
        lo[i % 3] = std::min(lo[i % 3], positions[i]);
        hi[i % 3] = std::max(hi[i % 3], positions[i]);
    }
    return std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

double level_error(std::span<const double> positions, std::span<const double> limit, double diagonal)
{
    const size_t n = std::min(positions.size(), limit.size()) / 3;
    double worst = 0;
    for (size_t v = 0; v < n; ++v)
        worst = std::max(worst, std::hypot(positions[3 * v] - limit[3 * v], positions[3 * v + 1] - limit[3 * v + 1],
                                           positions[3 * v + 2] - limit[3 * v + 2]));
    return diagonal > 0 ? worst / diagonal : 0;
}

void set_geometric_errors(std::span<GltfLevel> levels)
{
    if (levels.empty() || levels.back().limit_positions.empty()) return;
    const double diagonal = bbox_diagonal(levels.back().limit_positions);
    for (GltfLevel& g : levels)
        g.geometric_error = level_error(g.positions, g.limit_positions, diagonal);
}

std::vector<double> screen_coverage(std::span<const double> errors, double pixel_tolerance, double screen_height)
{
    const size_t n = errors.size();
    std::vector<double> c(n, 0.0);
    for (size_t k = 0; k + 1 < n; ++k)
    {
        const double coarser = errors[n - 2 - k]; // the level that takes over below c[k]
        const double s = coarser > 0 ? pixel_tolerance / (coarser * screen_height) : 1.0;
        c[k] = std::clamp(s * s, 0.0, 1.0);
        if (k > 0) c[k] = std::min(c[k], c[k - 1]);
    }
    return c;
}

std::string gltf_glb(std::span<const GltfLevel> levels, const GltfOptions& o, std::string& glb)
{
    if (levels.empty()) return "no levels to write";
    const bool shared = !o.shared_positions.empty();
    const size_t shared_vertices = o.shared_positions.size() / 3;
    if (shared)
    {
        if (o.shared_positions.size() != 3 * size_t(levels.back().num_vertices))
            return "the shared vertex buffer has " + std::to_string(shared_vertices) +
                   " vertices, the finest level " + std::to_string(levels.back().num_vertices);
        for (double p : o.shared_positions)
            if (!std::isfinite(p)) return "non-finite shared position";
    }
    for (size_t i = 0; i < levels.size(); ++i)
    {
        if (std::string p = check_level(levels[i], o, shared_vertices); !p.empty()) return p;
        if (i > 0 && levels[i].level <= levels[i - 1].level) return "levels are not ordered coarse to fine";
    }

    // --shared-vertices: each level's indices address a prefix of the one buffer, so its limit
    // positions must be exactly that prefix (OpenSubdiv keeps vertex v's index on every level).
    const double diagonal = bbox_diagonal(shared ? std::span<const double>(o.shared_positions) : levels.back().positions);
    if (shared)
        for (const GltfLevel& l : levels)
        {
            if (l.limit_positions.empty()) continue;
            const double err = level_error(l.limit_positions, o.shared_positions, diagonal > 0 ? diagonal : 1);
            if (err > 1e-9)
                return "level " + std::to_string(l.level) +
                       ": its limit positions differ from the shared buffer's prefix by " + std::to_string(err) +
                       " of the bounding-box diagonal";
        }

    std::vector<uint32_t> mismatches(levels.size(), 0);
    for (size_t i = 0; i < levels.size(); ++i)
        if (!levels[i].gl.empty())
            if (std::string p = check_strip_against_triangles(levels[i], mismatches[i]); !p.empty())
                return "level " + std::to_string(levels[i].level) + ": " + p;

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "hamstrip";
    model.buffers.resize(1);
    BinBuilder bin{model};

    int shared_pos = -1, shared_nrm = -1;
    std::vector<float> shared_pos_f, shared_nrm_f;
    if (shared)
    {
        shared_pos_f = to_float(o.shared_positions);
        // Normals of the finest level on the limit surface serve every level's prefix.
        shared_nrm_f = vertex_normals(o.shared_positions, levels.back().triangles);
        shared_pos = bin.add_view(shared_pos_f.data(), shared_pos_f.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
        shared_nrm = bin.add_view(shared_nrm_f.data(), shared_nrm_f.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    }

    std::vector<double> errors;
    for (size_t i = 0; i < levels.size(); ++i)
    {
        const GltfLevel& l = levels[i];
        errors.push_back(l.geometric_error);
        tinygltf::Primitive prim;
        prim.mode = o.mode == GltfMode::triangle_strip ? TINYGLTF_MODE_TRIANGLE_STRIP : TINYGLTF_MODE_TRIANGLES;
        const size_t V = l.num_vertices;
        if (shared)
        {
            prim.attributes["POSITION"] = add_vec3_accessor(model, shared_pos, {shared_pos_f.data(), 3 * V}, true);
            prim.attributes["NORMAL"] = add_vec3_accessor(model, shared_nrm, {shared_nrm_f.data(), 3 * V}, false);
        }
        else
        {
            const std::vector<float> pos = to_float(l.positions);
            const std::vector<float> nrm = vertex_normals(l.positions, l.triangles);
            const int pv = bin.add_view(pos.data(), pos.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
            const int nv = bin.add_view(nrm.data(), nrm.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
            prim.attributes["POSITION"] = add_vec3_accessor(model, pv, pos, true);
            prim.attributes["NORMAL"] = add_vec3_accessor(model, nv, nrm, false);
        }
        prim.indices = add_index_accessor(model, bin, o.mode == GltfMode::triangle_strip ? l.gl : l.triangles);

        nlohmann::json info = {{"level", l.level},
                               {"vertices", l.num_vertices},
                               {"triangles", l.triangles.size() / 3},
                               {"mode", int(o.mode)},
                               {"indices", o.mode == GltfMode::triangle_strip ? l.gl.size() : l.triangles.size()},
                               {"geometric_error", l.geometric_error},
                               {"shared_vertices", shared}};
        if (!l.gl.empty()) info["gl_winding_mismatches"] = mismatches[i];
        if (!l.stats.is_null()) info["stats"] = l.stats;
        tinygltf::Mesh mesh;
        mesh.name = "level " + std::to_string(l.level);
        mesh.primitives.push_back(prim);
        mesh.extras = to_value(nlohmann::json{{"hamstrip", info}});
        model.meshes.push_back(std::move(mesh));

        tinygltf::Node node;
        node.name = "level " + std::to_string(l.level);
        node.mesh = int(i);
        model.nodes.push_back(std::move(node));
    }

    // The finest level's node is the scene; MSFT_lod lists the coarser nodes, coarsest last.
    const int finest = int(levels.size() - 1);
    nlohmann::json asset_extras = o.asset_extras.is_null() ? nlohmann::json::object() : o.asset_extras;
    if (levels.size() > 1)
    {
        tinygltf::Value::Array ids;
        for (int i = finest - 1; i >= 0; --i)
            ids.push_back(tinygltf::Value(i));
        tinygltf::Value::Object lod;
        lod["ids"] = tinygltf::Value(std::move(ids));
        model.nodes[size_t(finest)].extensions["MSFT_lod"] = tinygltf::Value(std::move(lod));
        const std::vector<double> coverage = screen_coverage(errors, o.pixel_tolerance, o.screen_height);
        model.nodes[size_t(finest)].extras = to_value(nlohmann::json{{"MSFT_screencoverage", coverage}});
        model.extensionsUsed.push_back("MSFT_lod");
        asset_extras["hamstrip_lod"] = {{"pixel_tolerance", o.pixel_tolerance},
                                        {"screen_height", o.screen_height},
                                        {"bbox_diagonal", diagonal},
                                        {"levels_coarse_to_fine", levels.size()}};
    }
    model.asset.extras = to_value(asset_extras);
    tinygltf::Scene scene;
    scene.nodes.push_back(finest);
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    model.buffers[0].data.resize((model.buffers[0].data.size() + 3) & ~size_t(3), 0);

    std::ostringstream out(std::ios::binary);
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, out, false, true) || !out) return "tinygltf could not serialise the model";
    glb = std::move(out).str();
    return {};
}

bool write_gltf(const std::string& path, std::span<const GltfLevel> levels, const GltfOptions& options,
                std::string& error, std::span<const std::string> inputs)
{
    std::string glb;
    if (std::string p = gltf_glb(levels, options, glb); !p.empty())
    {
        error = path + ": " + p;
        return false;
    }
    return write_file_atomic(path, glb, error, inputs);
}

} // namespace hamstrip::io
