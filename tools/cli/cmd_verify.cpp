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
    std::string mesh, strip;
};

int run_verify(const VerifyOptions& o)
{
    const PolyMesh poly = load_mesh(o.mesh);
    const QuadMesh mesh = to_quad_mesh(o.mesh, poly);
    io::StripFile file;
    std::string error;
    if (!io::read_strip_file(o.strip, file, error)) throw Error(exit_input, error);
    if (file.num_vertices != mesh.num_vertices)
        throw Error(exit_invalid, o.strip + ": strip is for " + std::to_string(file.num_vertices) +
                                      " vertices but " + o.mesh + " has " + std::to_string(mesh.num_vertices));
    if (!file.closed) throw Error(exit_invalid, o.strip + ": strip is not closed; a Hamiltonian cycle was expected");
    const std::string problem = verify_strip(mesh, file.generalized, file.swaps, file.gl, file.closed);
    if (!problem.empty()) throw Error(exit_invalid, o.strip + ": " + problem);
    std::printf("%s: valid closed Hamiltonian strip of %zu triangles over %u quads of %s (GL strip %s)\n",
                o.strip.c_str(), file.generalized.size() - 2, mesh.num_faces(), o.mesh.c_str(),
                file.gl.empty() ? "absent" : "checked");
    return exit_ok;
}

} // namespace

void register_verify(CLI::App& app)
{
    auto o = std::make_shared<VerifyOptions>();
    CLI::App* c = app.add_subcommand("verify", "Check that a .strip file is a valid single cover of a mesh "
                                               "(exit 0 if valid, 5 if not)");
    c->add_option("mesh", o->mesh, "the quad mesh the strip was made for")->required();
    c->add_option("strip", o->strip, "the .strip file")->required();
    commands().push_back({c, [o] { return run_verify(*o); }});
}

} // namespace hamstrip::cli
