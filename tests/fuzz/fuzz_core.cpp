// libFuzzer target for the core: random face lists -> connectivity -> split -> strip -> verify.
// Any accepted mesh must give a single closed strip that verify_strip accepts; anything else is
// a bug and traps. Rejected meshes must come with a diagnostic that names a status.
#include <hamstrip/hamstrip.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace
{

[[noreturn]] void fail() { __builtin_trap(); }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    // Layout: byte 0 = vertex count, byte 1 = mode (bit 0: polygon sizes present, bit 1: take
    // diagonal bits from the data), then faces as bytes: [size] v0 v1 ... (size mod 7 + 1
    // corners, so sizes 1..7 appear), or quads of 4 bytes.
    if (size < 2) return 0;
    const uint32_t nv = data[0];
    const bool polygons = data[1] & 1u, data_bits = data[1] & 2u;
    std::vector<uint32_t> sizes, indices;
    size_t i = 2;
    while (i < size && sizes.size() < 512)
    {
        const uint32_t n = polygons ? uint32_t(data[i++] % 7 + 1) : 4u;
        if (i + n > size) break;
        sizes.push_back(n);
        for (uint32_t k = 0; k < n; ++k)
            indices.push_back(data[i++]);
    }
    const hamstrip::Diagnostic pd = hamstrip::validate_polygon_mesh(nv, sizes, indices);
    if (!pd.ok() && pd.message().empty()) fail();
    hamstrip::QuadMesh mesh;
    const hamstrip::Diagnostic d = hamstrip::build_quad_mesh(nv, sizes, indices, mesh);
    if (!d.ok())
    {
        if (d.message().empty()) fail();
        // A quad mesh refused for its topology must be refused by the polygon check as well.
        if (d.status != hamstrip::Status::not_quad && pd.ok()) fail();
        return 0;
    }
    if (!pd.ok()) fail(); // every valid quad mesh is a valid polygon mesh
    std::vector<uint8_t> bits = hamstrip::random_diagonals(mesh.num_faces(), size);
    if (data_bits)
        for (uint32_t f = 0; f < mesh.num_faces(); ++f)
            bits[f] = data[(2 + f) % size] & 1u;
    const hamstrip::SplitStats st = hamstrip::hamiltonian_split(mesh, bits);
    if (st.cycles_after_join != 1 || st.flips + 1 != st.cycles_before_join) fail();
    hamstrip::Strip strip;
    if (!hamstrip::extract_strip(mesh, bits, strip)) fail();
    if (!hamstrip::verify_strip(mesh, strip.generalized, strip.swaps, strip.gl, true).empty()) fail();
    (void)hamstrip::analyze_mesh(mesh);
    return 0;
}
