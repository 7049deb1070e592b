// glTF LOD-chain reader (gltf_reader.h): tinygltf parses, this file walks MSFT_lod and copies
// accessors after checking that they lie inside their buffers.
#include "gltf_reader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

namespace hamstrip::io
{
namespace
{

nlohmann::json to_json(const tinygltf::Value& v)
{
    if (v.IsObject())
    {
        nlohmann::json o = nlohmann::json::object();
        for (const std::string& k : v.Keys())
            o[k] = to_json(v.Get(k));
        return o;
    }
    if (v.IsArray())
    {
        nlohmann::json a = nlohmann::json::array();
        for (size_t i = 0; i < v.ArrayLen(); ++i)
            a.push_back(to_json(v.Get(int(i))));
        return a;
    }
    if (v.IsBool()) return v.Get<bool>();
    if (v.IsInt()) return v.Get<int>();
    if (v.IsNumber()) return v.GetNumberAsDouble();
    if (v.IsString()) return v.Get<std::string>();
    return nullptr;
}

// Bytes of one accessor element's components, or an error.
struct View
{
    const unsigned char* data = nullptr;
    size_t stride = 0, count = 0;
};

std::string accessor_view(const tinygltf::Model& m, int index, int want_type, size_t component_bytes, View& out)
{
    if (index < 0 || size_t(index) >= m.accessors.size()) return "accessor " + std::to_string(index) + " missing";
    const tinygltf::Accessor& a = m.accessors[size_t(index)];
    if (a.type != want_type) return "accessor " + std::to_string(index) + " has the wrong type";
    if (a.sparse.isSparse) return "accessor " + std::to_string(index) + " is sparse (unsupported)";
    if (a.bufferView < 0 || size_t(a.bufferView) >= m.bufferViews.size())
        return "accessor " + std::to_string(index) + " has no buffer view";
    const tinygltf::BufferView& bv = m.bufferViews[size_t(a.bufferView)];
    if (bv.buffer < 0 || size_t(bv.buffer) >= m.buffers.size()) return "buffer view without buffer";
    const std::vector<unsigned char>& buf = m.buffers[size_t(bv.buffer)].data;
    const size_t elem = component_bytes * size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
    const size_t stride = bv.byteStride ? bv.byteStride : elem;
    const size_t begin = bv.byteOffset + a.byteOffset;
    const size_t need = a.count == 0 ? 0 : (a.count - 1) * stride + elem;
    if (a.byteOffset + need > bv.byteLength || bv.byteOffset + bv.byteLength > buf.size())
        return "accessor " + std::to_string(index) + " runs past its buffer";
    out = {buf.data() + begin, stride, a.count};
    return {};
}

std::string read_vec3(const tinygltf::Model& m, int index, std::vector<float>& out)
{
    if (index >= 0 && size_t(index) < m.accessors.size() &&
        m.accessors[size_t(index)].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
        return "accessor " + std::to_string(index) + " is not float";
    View v;
    if (std::string p = accessor_view(m, index, TINYGLTF_TYPE_VEC3, 4, v); !p.empty()) return p;
    out.resize(3 * v.count);
    for (size_t i = 0; i < v.count; ++i)
        std::memcpy(&out[3 * i], v.data + i * v.stride, 12);
    return {};
}

std::string read_indices(const tinygltf::Model& m, int index, std::vector<uint32_t>& out)
{
    if (index < 0 || size_t(index) >= m.accessors.size()) return "primitive without indices";
    const int ct = m.accessors[size_t(index)].componentType;
    const size_t bytes = ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                         : ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                         : ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                         : 0;
    if (bytes == 0) return "indices are not an unsigned integer type";
    View v;
    if (std::string p = accessor_view(m, index, TINYGLTF_TYPE_SCALAR, bytes, v); !p.empty()) return p;
    out.resize(v.count);
    for (size_t i = 0; i < v.count; ++i)
    {
        const unsigned char* p = v.data + i * v.stride;
        if (bytes == 1) out[i] = p[0];
        else if (bytes == 2)
        {
            uint16_t x;
            std::memcpy(&x, p, 2);
            out[i] = x;
        }
        else
            std::memcpy(&out[i], p, 4);
    }
    return {};
}

} // namespace

std::vector<uint32_t> gltf_triangles(const std::vector<uint32_t>& idx, int mode)
{
    std::vector<uint32_t> tris;
    const size_t n = mode == 5 ? (idx.size() >= 3 ? idx.size() - 2 : 0) : idx.size() / 3;
    tris.reserve(3 * n);
    for (size_t i = 0; i < n; ++i)
    {
        uint32_t t[3];
        if (mode == 5)
        {
            // glTF 2.0, 3.7.2.1: p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}}.
            const size_t odd = i % 2;
            t[0] = idx[i], t[1] = idx[i + 1 + odd], t[2] = idx[i + 2 - odd];
        }
        else
            t[0] = idx[3 * i], t[1] = idx[3 * i + 1], t[2] = idx[3 * i + 2];
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
        tris.insert(tris.end(), t, t + 3);
    }
    return tris;
}

GltfReadResult read_gltf_levels(const std::string& path)
{
    GltfReadResult r;
    auto fail = [&](const std::string& what) {
        r.ok = false;
        r.message = path + ": " + what;
        r.levels.clear();
        return r;
    };
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return fail("no such file");
    tinygltf::TinyGLTF loader;
    tinygltf::Model m;
    std::string err, warn;
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    const bool ok = ext == ".gltf" ? loader.LoadASCIIFromFile(&m, &err, &warn, path)
                                   : loader.LoadBinaryFromFile(&m, &err, &warn, path);
    if (!ok) return fail(err.empty() ? "not a readable glTF file" : err.substr(0, err.find('\n')));
    r.extensions_used = m.extensionsUsed;

    // The chain: the scene's first node, then the ids of its MSFT_lod (finer first, coarsest last).
    std::vector<int> chain;
    std::vector<double> coverage;
    const int scene = m.defaultScene >= 0 ? m.defaultScene : 0;
    if (size_t(scene) < m.scenes.size() && !m.scenes[size_t(scene)].nodes.empty())
    {
        const int root = m.scenes[size_t(scene)].nodes[0];
        if (root < 0 || size_t(root) >= m.nodes.size()) return fail("scene refers to a missing node");
        chain.push_back(root);
        const tinygltf::Node& n = m.nodes[size_t(root)];
        if (auto it = n.extensions.find("MSFT_lod"); it != n.extensions.end() && it->second.Has("ids"))
        {
            const tinygltf::Value& ids = it->second.Get("ids");
            for (size_t i = 0; i < ids.ArrayLen(); ++i)
                chain.push_back(ids.Get(int(i)).GetNumberAsInt());
        }
        if (n.extras.Has("MSFT_screencoverage"))
        {
            const tinygltf::Value& c = n.extras.Get("MSFT_screencoverage");
            for (size_t i = 0; i < c.ArrayLen(); ++i)
                coverage.push_back(c.Get(int(i)).GetNumberAsDouble());
        }
    }
    if (chain.size() <= 1 && m.meshes.size() > 1)
    {
        // No LOD chain: every mesh, finest taken to be the last.
        chain.clear();
        coverage.clear();
        for (size_t i = 0; i < m.nodes.size(); ++i)
            if (m.nodes[i].mesh >= 0) chain.insert(chain.begin(), int(i));
    }
    if (chain.empty()) return fail("no mesh in the default scene");

    for (size_t k = 0; k < chain.size(); ++k)
    {
        const int ni = chain[k];
        if (ni < 0 || size_t(ni) >= m.nodes.size()) return fail("MSFT_lod refers to a missing node");
        const tinygltf::Node& node = m.nodes[size_t(ni)];
        if (node.mesh < 0 || size_t(node.mesh) >= m.meshes.size()) return fail("node " + std::to_string(ni) + " has no mesh");
        const tinygltf::Mesh& mesh = m.meshes[size_t(node.mesh)];
        if (mesh.primitives.size() != 1) return fail("mesh " + std::to_string(node.mesh) + " has other than one primitive");
        const tinygltf::Primitive& prim = mesh.primitives[0];
        GltfMeshLevel l;
        l.name = node.name;
        l.mode = prim.mode;
        if (l.mode != 4 && l.mode != 5) return fail("mesh " + std::to_string(node.mesh) + " has mode " + std::to_string(l.mode));
        auto pos = prim.attributes.find("POSITION");
        if (pos == prim.attributes.end()) return fail("mesh " + std::to_string(node.mesh) + " has no POSITION");
        if (std::string p = read_vec3(m, pos->second, l.positions); !p.empty()) return fail(p);
        if (auto nrm = prim.attributes.find("NORMAL"); nrm != prim.attributes.end())
            if (std::string p = read_vec3(m, nrm->second, l.normals); !p.empty()) return fail(p);
        if (std::string p = read_indices(m, prim.indices, l.indices); !p.empty()) return fail(p);
        const size_t V = l.positions.size() / 3;
        for (uint32_t i : l.indices)
            if (i >= V) return fail("mesh " + std::to_string(node.mesh) + ": index " + std::to_string(i) + " >= " + std::to_string(V));
        l.extras = to_json(mesh.extras);
        const size_t place = chain.size() - 1 - k; // 0 = coarsest
        l.level = uint32_t(place);
        if (l.extras.contains("hamstrip") && l.extras["hamstrip"].contains("level") &&
            l.extras["hamstrip"]["level"].is_number_integer() && l.extras["hamstrip"]["level"].get<int64_t>() >= 0)
            l.level = l.extras["hamstrip"]["level"].get<uint32_t>();
        if (k < coverage.size()) l.coverage = coverage[k];
        r.levels.push_back(std::move(l));
    }
    std::reverse(r.levels.begin(), r.levels.end());
    r.ok = true;
    return r;
}

} // namespace hamstrip::io
