// `hamstrip verify`: re-derives everything from a mesh file and a .strip file (version 1 or 2)
// and accepts the strips only if together they are a valid single cover of the mesh's faces.
#include "cli_common.h"
#include "commands.h"

#include <io/strip_file.h>

#include <hamstrip/open_strips.h>

#include <algorithm>

#include <cstdio>
#include <cstdlib>

namespace hamstrip::cli
{
namespace
{

struct VerifyOptions
{
    std::string mesh, strip, components = "one";
    bool subdivide_first = false;
};

// The file's line for a problem verify_strips names by "strip K" or "triangle T": that strip's
// 'generalized' line, so that the one-line message points into the file.
std::string line_of(const io::StripSetFile& file, const std::string& problem)
{
    auto number_after = [&](const std::string& word, uint64_t& n)
    {
        const size_t at = problem.find(word);
        if (at == std::string::npos || at + word.size() >= problem.size()) return false;
        const char* p = problem.c_str() + at + word.size();
        if (*p < '0' || *p > '9') return false;
        n = std::strtoull(p, nullptr, 10);
        return true;
    };
    uint64_t n = 0;
    size_t k = file.num_strips();
    if (number_after("strip ", n))
        k = size_t(n);
    else if (number_after("triangle ", n) && n < file.num_triangles())
        k = size_t(std::upper_bound(file.strip_first.begin(), file.strip_first.end(), uint32_t(n)) -
                   file.strip_first.begin() - 1);
    if (k >= file.num_strips()) return "";
    return "line " + std::to_string(file.strip_line[k]) + ": ";
}

// The file as a StripSet over `mesh`: each decoded triangle gets the face holding its three
// vertices, in that face's winding. A file does not name faces: after a strip's first triangle
// the window says which (across a side of the previous face, or inside it across a diagonal);
// a first triangle, or one the window does not place, gets the first face holding its three
// vertices that still lacks triangles (two faces can share three corners). Throws Error(exit_invalid)
// naming the line of a strip that does not decode or a triangle that lies in no face.
StripSet to_strip_set(const PolygonMesh& mesh, const io::StripSetFile& file, const std::string& path)
{
    // Faces around each vertex (CSR).
    const uint32_t nv = mesh.num_vertices;
    std::vector<uint32_t> first(nv + 1, 0), faces(mesh.num_halfedges());
    for (uint32_t v : mesh.corners)
        ++first[v + 1];
    for (uint32_t v = 0; v < nv; ++v)
        first[v + 1] += first[v];
    {
        std::vector<uint32_t> slot(first.begin(), first.end() - 1);
        for (uint32_t h = 0; h < mesh.num_halfedges(); ++h)
            faces[slot[mesh.corners[h]]++] = mesh.face_of[h];
    }
    auto position = [&](uint32_t f, uint32_t v)
    {
        for (uint32_t h = mesh.first[f]; h < mesh.first[f + 1]; ++h)
            if (mesh.corners[h] == v) return h - mesh.first[f];
        return invalid_index;
    };
    std::vector<uint32_t> count(mesh.num_faces(), 0);

    StripSet s;
    s.num_vertices = file.num_vertices;
    s.strip_first = file.strip_first;
    s.strip_closed = file.strip_closed;
    s.generalized = file.generalized;
    s.swaps = file.swaps;
    s.gl = file.gl;
    s.triangles.reserve(3 * size_t(file.num_triangles()));
    s.triangle_face.reserve(file.num_triangles());
    std::vector<uint32_t> tris;
    for (uint32_t k = 0; k < file.num_strips(); ++k)
    {
        const std::string where =
            path + ": line " + std::to_string(file.strip_line[k]) + ": strip " + std::to_string(k);
        if (!decode_generalized(s.strip_generalized(k), s.strip_swaps(k), tris))
            throw Error(exit_invalid, where + " does not decode");
        uint32_t previous = invalid_index;
        for (size_t i = 0; i * 3 < tris.size(); ++i)
        {
            const uint32_t a = tris[3 * i], b = tris[3 * i + 1], c = tris[3 * i + 2];
            uint32_t chosen = invalid_index, fallback = invalid_index;
            uint32_t pa = 0, pb = 0, pc = 0;
            // After the first triangle the window names the face: the two vertices shared with
            // the previous triangle are a side of its face (then this triangle lies across that
            // side) or a diagonal (then it lies in the same face).
            if (previous != invalid_index)
            {
                const uint32_t* t0 = &tris[3 * (i - 1)];
                uint32_t shared[3], n_shared = 0, fresh = invalid_index;
                for (uint32_t v : {a, b, c})
                    if (v == t0[0] || v == t0[1] || v == t0[2])
                        shared[n_shared++] = v;
                    else
                        fresh = v;
                if (n_shared == 2)
                {
                    const uint32_t n = mesh.face_size(previous);
                    const uint32_t pu = position(previous, shared[0]), pw = position(previous, shared[1]);
                    if (pu != invalid_index && pw != invalid_index)
                    {
                        const uint32_t lo = std::min(pu, pw), hi = std::max(pu, pw);
                        uint32_t f = previous;
                        if (hi - lo == 1 || hi - lo == n - 1) // a side: the face across it
                        {
                            const uint32_t h = mesh.first[previous] + (hi - lo == 1 ? lo : hi);
                            f = mesh.twin[h] == invalid_index ? invalid_index : mesh.face_of[mesh.twin[h]];
                        }
                        if (f != invalid_index && position(f, fresh) != invalid_index &&
                            position(f, shared[0]) != invalid_index &&
                            position(f, shared[1]) != invalid_index)
                            chosen = f;
                    }
                }
            }
            for (uint32_t j = first[a]; chosen == invalid_index && j < first[a + 1]; ++j)
            {
                const uint32_t f = faces[j];
                const uint32_t qb = position(f, b), qc = position(f, c);
                if (qb == invalid_index || qc == invalid_index || b == a || c == a || b == c) continue;
                const bool room = count[f] + 2 < mesh.face_size(f);
                if (room) chosen = f;
                if (fallback == invalid_index) fallback = f;
            }
            if (chosen == invalid_index) chosen = fallback;
            if (chosen == invalid_index)
                throw Error(exit_invalid, where + " triangle " + std::to_string(i) + " (" +
                                              std::to_string(a) + "," + std::to_string(b) + "," +
                                              std::to_string(c) +
                                              ") is not three corners of one face of the mesh");
            pa = position(chosen, a), pb = position(chosen, b), pc = position(chosen, c);
            // The face's winding: the three corners in the order they come around the face.
            uint32_t p[3] = {pa, pb, pc};
            std::sort(p, p + 3);
            for (uint32_t q : p)
                s.triangles.push_back(mesh.corners[mesh.first[chosen] + q]);
            s.triangle_face.push_back(chosen);
            ++count[chosen];
            previous = chosen;
        }
    }
    return s;
}

// Verifies one strip file against one part of the mesh.
void verify_part(const VerifyOptions& o, const PolyMesh& part, const std::string& strip_path)
{
    QuadMesh quads;
    const Diagnostic d = build_quad_mesh(part.num_vertices(), part.face_sizes, part.indices, quads);
    if (!d.ok() && !(d.status == Status::not_quad || d.status == Status::boundary_edge ||
                     d.status == Status::disconnected))
        (void)to_quad_mesh(o.mesh, part); // throws today's refusal (non-manifold input)
    io::StripSetFile file;
    std::string error;
    if (!io::read_strip_set_file(strip_path, file, error)) throw Error(exit_input, error);
    if (file.num_vertices != part.num_vertices())
        throw Error(exit_invalid, strip_path + ": strip is for " + std::to_string(file.num_vertices) +
                                      " vertices but " + o.mesh + " has " +
                                      std::to_string(part.num_vertices()));
    if (d.ok() && file.version == 1)
    {
        // A closed connected quad mesh and one strip: the Hamiltonian cycle check, as before.
        if (!file.strip_closed[0])
            throw Error(exit_invalid, strip_path + ": strip is not closed; a Hamiltonian cycle was expected");
        const std::string problem = verify_strip(quads, file.generalized, file.swaps, file.gl, true);
        if (!problem.empty()) throw Error(exit_invalid, strip_path + ": " + problem);
        std::printf("%s: valid closed Hamiltonian strip of %u triangles over %u quads of %s (GL strip %s)\n",
                    strip_path.c_str(), file.num_triangles(), quads.num_faces(), o.mesh.c_str(),
                    file.gl.empty() ? "absent" : "checked");
        return;
    }

    PolygonMesh mesh;
    const Diagnostic pd = build_polygon_mesh(part.num_vertices(), part.face_sizes, part.indices, mesh);
    if (!pd.ok()) throw Error(exit_topology, o.mesh + ": " + pd.message());
    const StripSet strips = to_strip_set(mesh, file, strip_path);
    const std::string problem = verify_strips(mesh, strips);
    if (!problem.empty()) throw Error(exit_invalid, strip_path + ": " + line_of(file, problem) + problem);
    uint32_t closed = 0;
    for (uint8_t c : file.strip_closed)
        closed += c;
    std::printf(
        "%s: valid cover by %u strip%s (%u closed) of %u triangles over %u faces of %s (lower bound %u, GL "
        "strip checked)\n",
        strip_path.c_str(), file.num_strips(), file.num_strips() == 1 ? "" : "s", closed,
        file.num_triangles(), mesh.num_faces(), o.mesh.c_str(), strip_lower_bound(mesh));
}

int run_verify(const VerifyOptions& o)
{
    // The same policies as `strip`, so that what strip wrote can be re-derived from the input.
    const InputPolicy policy{o.subdivide_first, o.components == "each"};
    const PolyMesh poly = apply_subdivide_first(o.mesh, load_mesh(o.mesh), policy);
    const std::vector<PolyMesh> parts = apply_components(poly, policy);
    for (size_t k = 0; k < parts.size(); ++k)
        verify_part(o, parts[k], part_path(o.strip, k, parts.size()));
    return exit_ok;
}

} // namespace

void register_verify(CLI::App& app)
{
    auto o = std::make_shared<VerifyOptions>();
    CLI::App* c = app.add_subcommand("verify", "Check that a .strip file (version 1 or 2) is a valid single "
                                               "cover of a mesh (exit 0 if valid, 5 if not)");
    c->add_option("mesh", o->mesh, "the mesh the strips were made for")->required();
    c->add_option("strip", o->strip, "the .strip file (with --components each: the path given to strip)")
        ->required();
    c->add_option("--components", o->components, "'each': verify out.K.strip against component K")
        ->capture_default_str()
        ->check(CLI::IsMember({"one", "each"}));
    c->add_flag("--subdivide-first", o->subdivide_first, "verify against the Catmull-Clark level 1 of non-quad input");
    commands().push_back({c, [o] { return run_verify(*o); }});
}

} // namespace hamstrip::cli
