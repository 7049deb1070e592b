// hamstrip shape generators: closed quad meshes with sensible positions, for tests, the CLI's
// `gen` command and the benchmark. Flat arrays only, like the rest of the core, but not part of
// it: the definitions are in the hamstrip::shapes target (lib/shapes/), which is not installed.
#pragma once

#include <hamstrip/poly_mesh.h>

#include <cstdint>

namespace hamstrip
{

// n x m torus grid (n around the tube's axis, m around the tube). n, m >= 3.
// 2-colourable iff n and m are both even.
PolyMesh make_torus(uint32_t n, uint32_t m);

// Cube refined `levels` times with Catmull-Clark connectivity, V = 6*4^L + 2, positions
// projected to a rounded cube.
PolyMesh make_cube(uint32_t levels);

// n x m Klein bottle grid (figure-8 immersion), non-orientable. n, m >= 3; n is the
// direction of the twisted identification.
PolyMesh make_klein(uint32_t n, uint32_t m);

// Closed quad surface of genus g: the boundary of a voxel slab 3 x (2g+1) x 1 voxels with g
// tunnels punched through, each voxel face refined `refine` times into a grid.
PolyMesh make_genus(uint32_t g, uint32_t refine = 1);

// Applies one level of Catmull-Clark *connectivity* refinement (any polygon sizes in, quads
// out), with positions from the Catmull-Clark averaging rules for closed meshes.
PolyMesh refine_catmull_clark(const PolyMesh& mesh);

} // namespace hamstrip
