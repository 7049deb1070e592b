// Random diagonal choice (paper, sec. 7.1): one pseudo-random bit per face.
#include "hamstrip/hamstrip.h"
#include "support/huge_pages.h"

namespace hamstrip
{

std::vector<uint8_t> random_diagonals(uint32_t num_faces, uint64_t seed)
{
    // SplitMix64 of (seed, face): a counter-based generator, so bit f does not depend on how
    // many bits were drawn before it.
    std::vector<uint8_t> bits;
    detail::resize_huge(bits, num_faces);
    const uint64_t key = seed * 0x9E3779B97F4A7C15ull;
    for (uint32_t f = 0; f < num_faces; ++f)
    {
        uint64_t z = key + (uint64_t(f) + 1) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        bits[f] = uint8_t(z >> 63);
    }
    return bits;
}

} // namespace hamstrip
