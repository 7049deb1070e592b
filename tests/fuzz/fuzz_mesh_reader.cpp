// libFuzzer target for the mesh loader: arbitrary bytes as an OBJ, OFF, PLY, STL or OM file.
// The reader must never crash, hang or allocate without bound, must give a one-line message
// naming the file when it refuses, and whatever it accepts must be safe for the core.
#include <io/mesh_reader.h>

#include <hamstrip/hamstrip.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

// OpenMesh 9.0's log streams allocate their console targets once and never free them (48 bytes
// in libOpenMeshCore); that is not a leak of the reader's.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOpenMeshCore.so\n"; }
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size < 1) return 0;
    static const char* const ext[] = {"obj", "off", "ply", "stl", "om"};
    const std::string path = "/tmp/hamstrip-fuzz-" + std::to_string(::getpid()) + "." + ext[data[0] % 5];
    if (FILE* f = std::fopen(path.c_str(), "wb"))
    {
        std::fwrite(data + 1, 1, size - 1, f);
        std::fclose(f);
    }
    const hamstrip::io::ReadResult r = hamstrip::io::read_mesh(path);
    std::remove(path.c_str());
    if (!r.ok)
    {
        if (r.message.empty() || r.message.find('\n') != std::string::npos ||
            r.message.find("hamstrip-fuzz") == std::string::npos)
            __builtin_trap();
        return 0;
    }
    const hamstrip::PolyMesh& m = r.mesh;
    hamstrip::QuadMesh q;
    const hamstrip::Diagnostic d = hamstrip::build_quad_mesh(m.num_vertices(), m.face_sizes, m.indices, q);
    if (d.ok())
    {
        std::vector<uint8_t> bits = hamstrip::random_diagonals(q.num_faces(), 1);
        if (hamstrip::hamiltonian_split(q, bits).cycles_after_join != 1) __builtin_trap();
    }
    return 0;
}
