// Shared helpers for the tests: building meshes from generators, listing the shared models,
// and the split-then-check property every strip must satisfy.
#pragma once

#include "strip_checker.h"

#include <hamstrip/hamstrip.h>
#include <hamstrip/shapes.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace test
{

inline hamstrip::QuadMesh quad_mesh(const hamstrip::PolyMesh& m)
{
    hamstrip::QuadMesh q;
    const hamstrip::Diagnostic d = hamstrip::build_quad_mesh(m.num_vertices(), m.face_sizes, m.indices, q);
    INFO(d.message());
    REQUIRE(d.ok());
    return q;
}

inline std::vector<uint8_t> random_bits(size_t n, uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::vector<uint8_t> bits(n);
    for (auto& b : bits)
        b = uint8_t(rng() & 1u);
    return bits;
}

// Files of ../shared/models/<folder>/, sorted; empty (with a warning) if the folder is absent.
inline std::vector<std::filesystem::path> shared_models(const std::string& folder)
{
    const std::filesystem::path dir = std::filesystem::path(HAMSTRIP_SHARED_MODELS) / folder;
    std::vector<std::filesystem::path> files;
    if (!std::filesystem::is_directory(dir))
    {
        WARN("skipping shared models: " << dir.string() << " is absent");
        return files;
    }
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".obj") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

// Splits with the given bits (JoinCycles over S = F), extracts the strip, and checks it with
// the independent checker and with the library's verify. Returns the split statistics.
inline hamstrip::SplitStats split_and_check(const hamstrip::QuadMesh& mesh, std::vector<uint8_t> bits,
                                            hamstrip::Strip* strip_out = nullptr)
{
    const hamstrip::SplitStats st = hamstrip::hamiltonian_split(mesh, bits);
    REQUIRE(st.cycles_after_join == 1);
    CHECK(st.flips == st.cycles_before_join - 1);
    REQUIRE(hamstrip::count_cycles(mesh, bits) == 1);
    hamstrip::Strip strip;
    REQUIRE(hamstrip::extract_strip(mesh, bits, strip));
    CHECK(strip.num_triangles() == 2 * mesh.num_faces());
    const std::string problem = checker::check_strip(mesh.corners, strip);
    INFO(problem);
    CHECK(problem.empty());
    CHECK(hamstrip::verify_strip(mesh, strip.generalized, strip.swaps, strip.gl, strip.closed).empty());
    if (strip_out) *strip_out = std::move(strip);
    return st;
}

} // namespace test
