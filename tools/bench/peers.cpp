// The peers of `hamstrip bench`: meshoptimizer 0.18 (optimizeVertexCache, optimizeVertexCacheFifo
// at each k, optimizeVertexCacheStrip + stripify with a restart index and with degenerate
// triangles) and OpenMesh's StripifierT, all on the (v0,v2) triangulation, in this process.
#include "bench.h"

#include <meshoptimizer.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <OpenMesh/Tools/Utils/StripifierT.hh>

#include <chrono>
#include <stdexcept>
#include <string>

namespace hamstrip::bench
{
namespace
{

uint64_t g_crosschecks = 0;

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// OpenMesh's mesh of the triangles; returns how many it refused (it needs a consistent
// orientation, which a Klein bottle has not).
size_t fill_openmesh(TriMesh& mesh, const std::vector<uint32_t>& tris, uint32_t nv)
{
    for (uint32_t v = 0; v < nv; ++v)
        mesh.add_vertex(TriMesh::Point(0, 0, 0));
    size_t refused = 0;
    // A refused face is an expected outcome here (reported in the table), not console noise.
    omerr().disable();
    for (size_t t = 0; t < tris.size() / 3; ++t)
    {
        const TriMesh::VertexHandle vh[3] = {TriMesh::VertexHandle(int(tris[3 * t])),
                                             TriMesh::VertexHandle(int(tris[3 * t + 1])),
                                             TriMesh::VertexHandle(int(tris[3 * t + 2]))};
        if (!mesh.add_face(vh[0], vh[1], vh[2]).is_valid()) ++refused;
    }
    omerr().enable();
    return refused;
}

} // namespace

struct ReferencePeers::Impl
{
    std::vector<uint32_t> tris, order;
    uint32_t nv = 0;
    TriMesh mesh;
};

ReferencePeers::ReferencePeers(std::vector<uint32_t> triangles, uint32_t num_vertices)
    // ../shared/notes/peers.md, "Speed (single thread, 1000x1000 torus, 2M triangles)".
    : clocks{{"meshopt_optimizeVertexCache", 7.8, {}, {}},
             {"meshopt_optimizeVertexCacheFifo k=16", 37.0, {}, {}},
             {"OpenMesh StripifierT (its mesh already built)", 18.4, {}, {}}},
      impl_(std::make_unique<Impl>())
{
    impl_->tris = std::move(triangles);
    impl_->order.resize(impl_->tris.size());
    impl_->nv = num_vertices;
    if (fill_openmesh(impl_->mesh, impl_->tris, num_vertices) != 0)
        throw std::logic_error("OpenMesh refused the reference torus");
}

ReferencePeers::~ReferencePeers() = default;

void ReferencePeers::time_once()
{
    const std::vector<uint32_t>& tris = impl_->tris;
    uint32_t* order = impl_->order.data();
    timed(clocks[0].wall, clocks[0].cpu,
          [&] { meshopt_optimizeVertexCache(order, tris.data(), tris.size(), impl_->nv); });
    timed(clocks[1].wall, clocks[1].cpu,
          [&] { meshopt_optimizeVertexCacheFifo(order, tris.data(), tris.size(), impl_->nv, 16); });
    OpenMesh::StripifierT<TriMesh> stripifier(impl_->mesh);
    timed(clocks[2].wall, clocks[2].cpu, [&] { stripifier.stripify(); });
}

uint64_t crosschecks_done()
{
    return g_crosschecks;
}

void measure_acmr(const std::vector<uint32_t>& triangles, uint32_t num_vertices, double acmr[3])
{
    const uint32_t ks[3] = {16, 32, 64};
    for (int i = 0; i < 3; ++i)
    {
        const uint64_t ours = fifo_cache_misses(triangles, num_vertices, ks[i]);
        const meshopt_VertexCacheStatistics st =
            meshopt_analyzeVertexCache(triangles.data(), triangles.size(), num_vertices, ks[i], 0, 0);
        // With warp and primgroup 0 meshopt's model is a pure FIFO: the counts must be equal.
        if (uint64_t(st.vertices_transformed) != ours)
            throw std::logic_error(
                "FIFO simulator disagrees with meshopt_analyzeVertexCache at k=" + std::to_string(ks[i]) +
                ": " + std::to_string(ours) + " vs " + std::to_string(st.vertices_transformed));
        ++g_crosschecks;
        acmr[i] = triangles.size() >= 3 ? double(ours) / double(triangles.size() / 3) : 0.0;
    }
}

std::vector<uint32_t> gl_strip_triangles(const std::vector<uint32_t>& strip, uint32_t restart)
{
    std::vector<uint32_t> out;
    size_t begin = 0;
    for (size_t i = 0; i <= strip.size(); ++i)
    {
        if (i < strip.size() && strip[i] != restart) continue;
        for (size_t j = begin; j + 2 < i; ++j)
        {
            uint32_t a = strip[j], b = strip[j + 1], c = strip[j + 2];
            if (a == b || b == c || a == c) continue;
            if ((j - begin) & 1u) std::swap(a, b);
            out.insert(out.end(), {a, b, c});
        }
        begin = i + 1;
    }
    return out;
}

std::vector<OrderResult> run_peers(const std::vector<uint32_t>& tris, uint32_t nv, unsigned reps)
{
    std::vector<OrderResult> out;
    const size_t n = tris.size(), nt = n / 3;
    std::vector<uint32_t> order(n);

    auto list_order = [&](const std::string& name, auto&& optimize)
    {
        OrderResult r;
        r.order = name;
        for (unsigned i = 0; i < reps; ++i)
            timed(r.ms, r.cpu_ms, [&] { optimize(order.data()); });
        measure_acmr(order, nv, r.acmr);
        r.indices_per_triangle = 3.0;
        out.push_back(std::move(r));
    };
    list_order("meshopt_optimizeVertexCache",
               [&](uint32_t* dst) { meshopt_optimizeVertexCache(dst, tris.data(), n, nv); });
    for (unsigned k : {16u, 32u, 64u})
        list_order("meshopt_optimizeVertexCacheFifo k=" + std::to_string(k),
                   [&, k](uint32_t* dst) { meshopt_optimizeVertexCacheFifo(dst, tris.data(), n, nv, k); });

    // optimizeVertexCacheStrip, then stripify: restart-index form and degenerate-triangle form.
    std::vector<uint32_t> strip(meshopt_stripifyBound(n));
    for (bool restart : {true, false})
    {
        OrderResult r;
        r.order = std::string("meshopt_optimizeVertexCacheStrip + stripify (") +
                  (restart ? "restart)" : "degenerate)");
        size_t len = 0;
        for (unsigned i = 0; i < reps; ++i)
            timed(r.ms, r.cpu_ms,
                  [&]
                  {
                      meshopt_optimizeVertexCacheStrip(order.data(), tris.data(), n, nv);
                      len = meshopt_stripify(strip.data(), order.data(), n, nv, restart ? ~0u : 0u);
                  });
        std::vector<uint32_t> s(strip.begin(), strip.begin() + ptrdiff_t(len));
        const std::vector<uint32_t> drawn = gl_strip_triangles(s, restart ? ~0u : invalid_index);
        if (drawn.size() != n) throw std::logic_error(r.order + " lost triangles");
        measure_acmr(drawn, nv, r.acmr);
        r.indices_per_triangle = double(len) / double(nt);
        out.push_back(std::move(r));
    }

    // OpenMesh StripifierT: several strips; indices counted with one restart between strips.
    {
        OrderResult r;
        r.order = "OpenMesh StripifierT";
        TriMesh mesh;
        const size_t refused = fill_openmesh(mesh, tris, nv);
        if (refused)
        {
            // OpenMesh's halfedge mesh needs a consistent orientation (a Klein bottle has none).
            r.available = false;
            r.note = "OpenMesh refused " + std::to_string(refused) + " triangles (no consistent orientation)";
            out.push_back(std::move(r));
            return out;
        }
        size_t indices = 0;
        std::vector<uint32_t> drawn;
        for (unsigned i = 0; i < reps; ++i)
        {
            OpenMesh::StripifierT<TriMesh> stripifier(mesh);
            timed(r.ms, r.cpu_ms, [&] { stripifier.stripify(); });
            if (i + 1 < reps) continue;
            drawn.clear();
            indices = stripifier.n_strips() - 1;
            for (auto it = stripifier.begin(); it != stripifier.end(); ++it)
            {
                const std::vector<uint32_t> s(it->begin(), it->end());
                indices += s.size();
                const std::vector<uint32_t> t = gl_strip_triangles(s);
                drawn.insert(drawn.end(), t.begin(), t.end());
            }
        }
        if (drawn.size() != n)
        {
            r.available = false;
            r.note = "StripifierT covered " + std::to_string(drawn.size() / 3) + " of " + std::to_string(nt) +
                     " triangles";
        }
        else
        {
            measure_acmr(drawn, nv, r.acmr);
            r.indices_per_triangle = double(indices) / double(nt);
        }
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace hamstrip::bench
