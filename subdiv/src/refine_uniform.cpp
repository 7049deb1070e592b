// refine_uniform(): cage -> checked OpenSubdiv refiner -> per-level flat arrays and positions.
#include <hamstrip/subdiv.h>

#include "cage_checks.h"
#include "child_rule.h"
#include "osd_messages.h"
#include "primvar_buffer.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <chrono>
#include <memory>

namespace hamstrip::subdiv
{
namespace
{

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

Sdc::Options scheme_options(BoundaryRule boundary)
{
    Sdc::Options o;
    // Never VTX_BOUNDARY_NONE (the default): it turns boundary faces into holes.
    o.SetVtxBoundaryInterpolation(boundary == BoundaryRule::edge_only
                                      ? Sdc::Options::VTX_BOUNDARY_EDGE_ONLY
                                      : Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    // The Catmull-Clark defaults, stated rather than inherited.
    o.SetCreasingMethod(Sdc::Options::CREASE_UNIFORM);
    o.SetTriangleSubdivision(Sdc::Options::TRI_SUB_CATMARK);
    return o;
}

// Only after detail::check_cage(): every count and index then fits in an int, and uint32_t and
// int may alias (they are corresponding unsigned/signed types), so the cage's arrays are
// handed over without a copy. OpenSubdiv copies them during Create.
std::unique_ptr<Far::TopologyRefiner> create_refiner(const PolyMesh& cage, BoundaryRule boundary)
{
    Far::TopologyDescriptor desc;
    desc.numVertices = int(cage.num_vertices());
    desc.numFaces = int(cage.num_faces());
    desc.numVertsPerFace = reinterpret_cast<const int*>(cage.face_sizes.data());
    desc.vertIndicesPerFace = reinterpret_cast<const int*>(cage.indices.data());

    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    Factory::Options options(Sdc::SCHEME_CATMARK, scheme_options(boundary));
    return std::unique_ptr<Far::TopologyRefiner>(Factory::Create(desc, options));
}

bool all_quads(const PolyMesh& cage)
{
    return std::all_of(cage.face_sizes.begin(), cage.face_sizes.end(), [](uint32_t n) { return n == 4; });
}

Level cage_level(const PolyMesh& cage)
{
    Level l;
    l.level = 0;
    l.num_vertices = cage.num_vertices();
    if (!all_quads(cage)) l.face_sizes = cage.face_sizes;
    l.indices = cage.indices;
    l.positions = cage.positions;
    return l;
}

// Level l >= 1, after check_child_rule() has passed for it.
Level refined_level(const Far::TopologyLevel& topology, const Level& parent, uint32_t l)
{
    Level out;
    out.level = l;
    out.num_vertices = uint32_t(topology.GetNumVertices());
    const int nf = topology.GetNumFaces();
    out.indices.resize(4 * size_t(nf));
    uint32_t* dst = out.indices.data();
    for (int c = 0; c < nf; ++c, dst += 4)
    {
        const Far::ConstIndexArray fv = topology.GetFaceVertices(c);
        for (int j = 0; j < 4; ++j)
            dst[j] = uint32_t(fv[j]);
    }
    // Children are consecutive in parent order (checked), so the parent map follows from the
    // parent's face sizes. Over an all-quad parent it is c = 4f + k and is left implicit.
    if (!parent.all_quads())
    {
        out.parent_face.reserve(size_t(nf));
        out.child_slot.reserve(size_t(nf));
        for (uint32_t f = 0; f < parent.face_sizes.size(); ++f)
            for (uint32_t k = 0; k < parent.face_sizes[f]; ++k)
            {
                out.parent_face.push_back(f);
                out.child_slot.push_back(k);
            }
    }
    return out;
}

std::string refine_checked(const PolyMesh& cage, const RefineOptions& options, Hierarchy& h,
                           detail::MessageCapture& messages)
{
    const uint32_t levels = options.levels;
    // PrimvarRefiner::Limit takes each face's "opposite" vertex as the one two corners away,
    // which is right only for quads: on a level with triangles or n-gons it silently returns
    // wrong limits. Every refined level is all quads, but a non-quad cage asked for 0 levels is
    // not; refine it once more, internally, and read the cage's limits off that level.
    const bool extra_level = options.limit_positions && levels == 0 && !all_quads(cage);
    const uint32_t refined = levels + (extra_level ? 1u : 0u);

    Clock::time_point start = Clock::now();
    const std::unique_ptr<Far::TopologyRefiner> refiner = create_refiner(cage, options.boundary);
    if (messages.has_error()) return messages.error();
    if (!refiner) return "OpenSubdiv could not build a refiner for the cage";
    if (!options.allow_non_manifold)
        if (std::string e = detail::check_osd_manifold(refiner->GetLevel(0)); !e.empty()) return e;

    if (refined > 0)
    {
        Far::TopologyRefiner::UniformOptions uniform{int(refined)};
        uniform.orderVerticesFromFacesFirst = false; // V(v) = v: the prefix numbering
        // Full topology on the last level costs 2.5-3x the time and twice the memory, and only
        // Limit needs it.
        uniform.fullTopologyInLastLevel = options.limit_positions;
        refiner->RefineUniform(uniform);
        if (messages.has_error()) return messages.error();
    }
    if (refiner->GetMaxLevel() != int(refined))
        return "OpenSubdiv refined to " + std::to_string(refiner->GetMaxLevel()) + " levels instead of " +
               std::to_string(refined);
    h.refine_ms = ms_since(start);

    start = Clock::now();
    for (uint32_t l = 1; l <= refined; ++l)
        if (std::string e =
                detail::check_child_rule(refiner->GetLevel(int(l - 1)), refiner->GetLevel(int(l)), l);
            !e.empty())
            return e;
    h.check_ms = ms_since(start);

    start = Clock::now();
    h.levels.reserve(levels + 1);
    h.levels.push_back(cage_level(cage));
    for (uint32_t l = 1; l <= levels; ++l)
        h.levels.push_back(refined_level(refiner->GetLevel(int(l)), h.levels.back(), l));
    h.extract_ms = ms_since(start);

    start = Clock::now();
    const Far::PrimvarRefinerReal<double> primvars(*refiner);
    for (uint32_t l = 1; l <= levels; ++l)
    {
        Level& fine = h.levels[l];
        fine.positions.resize(3 * size_t(fine.num_vertices));
        const detail::ConstPoint3Buffer src(h.levels[l - 1].positions.data());
        detail::Point3Buffer dst(fine.positions.data());
        primvars.Interpolate(int(l), src, dst);
    }
    // Positions of the internal extra level, if any: Limit's input.
    std::vector<double> extra_positions;
    if (extra_level)
    {
        extra_positions.resize(3 * size_t(refiner->GetLevel(int(refined)).GetNumVertices()));
        const detail::ConstPoint3Buffer src(h.levels.back().positions.data());
        detail::Point3Buffer dst(extra_positions.data());
        primvars.Interpolate(int(refined), src, dst);
    }
    h.interpolate_ms = ms_since(start);

    if (options.limit_positions)
    {
        start = Clock::now();
        const std::vector<double>& finest = extra_level ? extra_positions : h.levels.back().positions;
        std::vector<double> limit(finest.size());
        const detail::ConstPoint3Buffer src(finest.data());
        detail::Point3Buffer dst(limit.data());
        primvars.Limit(src, dst);
        if (messages.has_error()) return messages.error();
        // Vertex v keeps its index and its limit position on every level, so each coarser
        // level's limit positions are a prefix of the finest level's.
        for (Level& l : h.levels)
            if (&l != &h.levels.back() || extra_level)
                l.limit_positions.assign(limit.begin(), limit.begin() + std::ptrdiff_t(l.positions.size()));
        if (!extra_level) h.levels.back().limit_positions = std::move(limit);
        h.limit_ms = ms_since(start);
    }
    if (messages.has_error()) return messages.error();
    return {};
}

} // namespace

std::string refine_uniform(const PolyMesh& cage, const RefineOptions& options, Hierarchy& out)
{
    out = Hierarchy{};
    if (std::string e = detail::check_request(cage, options); !e.empty()) return e;
    if (std::string e = detail::check_cage(cage); !e.empty()) return e;

    detail::MessageCapture messages;
    Hierarchy h;
    if (std::string e = refine_checked(cage, options, h, messages); !e.empty()) return e;
    h.warnings = messages.take_warnings();
    out = std::move(h);
    return {};
}

} // namespace hamstrip::subdiv
