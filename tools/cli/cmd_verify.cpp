// `hamstrip verify`: re-derives everything from a mesh file and a .strip file and accepts the
// strip only if it is a valid single cover of the mesh's triangulation.
#include "cli_common.h"
#include "commands.h"

#include <io/strip_file.h>

#include <cstdio>

namespace hamstrip::cli
{
namespace
{

struct VerifyOptions
{
    std::string mesh, strip, components = "one";
    bool subdivide_first = false;
};

// Verifies one strip file against one (validated) part of the mesh.
void verify_part(const VerifyOptions& o, const PolyMesh& part, const std::string& strip_path)
{
    const QuadMesh mesh = to_quad_mesh(o.mesh, part);
    io::StripFile file;
    std::string error;
    if (!io::read_strip_file(strip_path, file, error)) throw Error(exit_input, error);
    if (file.num_vertices != mesh.num_vertices)
        throw Error(exit_invalid, strip_path + ": strip is for " + std::to_string(file.num_vertices) +
                                      " vertices but " + o.mesh + " has " + std::to_string(mesh.num_vertices));
    if (!file.closed)
        throw Error(exit_invalid, strip_path + ": strip is not closed; a Hamiltonian cycle was expected");
    const std::string problem = verify_strip(mesh, file.generalized, file.swaps, file.gl, file.closed);
    if (!problem.empty()) throw Error(exit_invalid, strip_path + ": " + problem);
    std::printf("%s: valid closed Hamiltonian strip of %zu triangles over %u quads of %s (GL strip %s)\n",
                strip_path.c_str(), file.generalized.size() - 2, mesh.num_faces(), o.mesh.c_str(),
                file.gl.empty() ? "absent" : "checked");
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
    CLI::App* c = app.add_subcommand("verify", "Check that a .strip file is a valid single cover of a mesh "
                                               "(exit 0 if valid, 5 if not)");
    c->add_option("mesh", o->mesh, "the quad mesh the strip was made for")->required();
    c->add_option("strip", o->strip, "the .strip file (with --components each: the path given to strip)")
        ->required();
    c->add_option("--components", o->components, "'each': verify out.K.strip against component K")
        ->capture_default_str()
        ->check(CLI::IsMember({"one", "each"}));
    c->add_flag("--subdivide-first", o->subdivide_first, "verify against the Catmull-Clark level 1 of non-quad input");
    commands().push_back({c, [o] { return run_verify(*o); }});
}

} // namespace hamstrip::cli
