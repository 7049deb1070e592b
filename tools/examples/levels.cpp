// Example: strip every Catmull-Clark level of a cage with the installed hamstrip package
// (find_package(hamstrip)), one line per level. Usage: hamstrip_levels CAGE.obj [LEVELS]
#include <hamstrip/strip_hierarchy.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

int main(int argc, char** argv)
{
    if (argc < 2) return std::fprintf(stderr, "usage: %s CAGE.obj [LEVELS]\n", argv[0]), 1;
    // A minimal OBJ reader (v and f lines; "f 1/2/3" keeps the vertex): hamstrip's own readers
    // are the CLI's, not part of the library.
    hamstrip::PolyMesh cage;
    std::ifstream in(argv[1]);
    for (std::string line; std::getline(in, line);)
    {
        std::istringstream ls(line);
        std::string tag, corner;
        double x, y, z;
        ls >> tag;
        if (tag == "v" && ls >> x >> y >> z) cage.positions.insert(cage.positions.end(), {x, y, z});
        if (tag != "f") continue;
        uint32_t n = 0;
        for (; ls >> corner; ++n)
            cage.indices.push_back(uint32_t(std::stoul(corner)) - 1);
        cage.face_sizes.push_back(n);
    }
    hamstrip::subdiv::HierarchyOptions options;
    options.levels = argc > 2 ? uint32_t(std::stoul(argv[2])) : 4;
    hamstrip::subdiv::StripHierarchy levels(std::move(cage), options);
    while (levels.next())
    {
        const hamstrip::subdiv::StripLevel& l = levels.level();
        if (l.strips.empty())
        {
            std::printf("level %u: %u faces, not all quads: no strip\n", l.level, l.mesh.num_faces());
            continue;
        }
        const hamstrip::subdiv::StripStats& s = l.strips[0].stats;
        std::printf("level %u: %u faces, one strip of %u triangles, ACMR16 %.3f, %.3f GL indices/triangle\n",
                    l.level, l.mesh.num_faces(), s.triangles, s.acmr16, s.gl_indices_per_triangle);
    }
    if (!levels.ok()) return std::fprintf(stderr, "%s: %s\n", argv[1], levels.message().c_str()), 3;
    return 0;
}
