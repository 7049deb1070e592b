// `hamstrip gen`: writes a generated closed quad mesh (torus, cube, Klein bottle, genus g).
#include "cli_common.h"
#include "commands.h"

#include <io/obj_writer.h>

#include <cstdio>

namespace hamstrip::cli
{
namespace
{

struct GenOptions
{
    std::string output;
    uint32_t n = 8, m = 8, level = 2, genus = 2, refine = 2;
};

void write_mesh(const GenOptions& o, const PolyMesh& mesh, const char* what)
{
    write_output(o.output, io::obj_text(mesh.positions, mesh.face_sizes, mesh.indices, 0), "");
    std::printf("%s: %s, %u vertices, %u quads\n", o.output.c_str(), what, mesh.num_vertices(), mesh.num_faces());
}

} // namespace

void register_gen(CLI::App& app)
{
    auto o = std::make_shared<GenOptions>();
    CLI::App* gen = app.add_subcommand("gen", "Generate a closed quad mesh");
    gen->require_subcommand(1);
    gen->fallthrough(); // `gen torus 8 8 -o x.obj`: -o after the shape still belongs to gen
    gen->add_option("-o,--output", o->output, "output OBJ file")->required();

    CLI::App* torus = gen->add_subcommand("torus", "n x m torus grid (2-colourable iff n and m are even)");
    torus->add_option("n", o->n, "faces around the ring (>= 3)")->required()->check(CLI::Range(3u, 100000u));
    torus->add_option("m", o->m, "faces around the tube (>= 3)")->required()->check(CLI::Range(3u, 100000u));
    commands().push_back({torus, [o] {
                              write_mesh(*o, make_torus(o->n, o->m), "torus");
                              return exit_ok;
                          }});

    CLI::App* cube = gen->add_subcommand("cube", "cube refined L times with Catmull-Clark connectivity "
                                                 "(V = 6*4^L + 2)");
    cube->add_option("L", o->level, "refinement levels")->required()->check(CLI::Range(0u, 11u));
    commands().push_back({cube, [o] {
                              write_mesh(*o, make_cube(o->level), "cube");
                              return exit_ok;
                          }});

    CLI::App* klein = gen->add_subcommand("klein", "n x m Klein bottle grid (non-orientable)");
    klein->add_option("n", o->n, "faces along the twisted direction (>= 3)")->required()->check(CLI::Range(3u, 100000u));
    klein->add_option("m", o->m, "faces around the tube (>= 3)")->required()->check(CLI::Range(3u, 100000u));
    commands().push_back({klein, [o] {
                              write_mesh(*o, make_klein(o->n, o->m), "Klein bottle");
                              return exit_ok;
                          }});

    CLI::App* genus = gen->add_subcommand("genus", "closed quad surface of genus G (voxel block with G tunnels)");
    genus->add_option("G", o->genus, "genus")->required()->check(CLI::Range(0u, 10000u));
    genus->add_option("--refine", o->refine, "grid resolution of each voxel face")->capture_default_str()->check(
        CLI::Range(1u, 1000u));
    commands().push_back({genus, [o] {
                              write_mesh(*o, make_genus(o->genus, o->refine), "genus surface");
                              return exit_ok;
                          }});
}

} // namespace hamstrip::cli
