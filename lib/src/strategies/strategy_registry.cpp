// The named strategies and the common ending of every strategy: the split over the flip set the
// strategy proposed, falling back to every face should it ever be too small.
#include "hamstrip/strategies.h"

#include <algorithm>

namespace hamstrip
{
namespace
{

// The width that is good at every cache size at once (docs/strategies.md): measured over the 15
// benchmark meshes of 2,000 faces or more but the 1000 x 1000 torus, W = 9 / 11 / 13 / 15 give
// 0.604 / 0.589 / 0.578, 0.604 / 0.585 / 0.573, 0.607 / 0.584 / 0.571 and 0.674 / 0.584 / 0.570
// at k = 16 / 32 / 64: 13 has the lowest sum, the last width before a FIFO of 16 thrashes.
constexpr uint32_t default_band_width = 13;

} // namespace

const std::vector<std::string>& strategy_names()
{
    static const std::vector<std::string> names = {"default", "random", "valence", "spiral", "bands", "cache", "short"};
    return names;
}

bool is_strategy(std::string_view name)
{
    const auto& n = strategy_names();
    return std::find(n.begin(), n.end(), name) != n.end();
}

const char* default_strategy() { return "bands"; }

StrategyResult finish_split(const QuadMesh& mesh, DiagonalChoice choice, std::string name)
{
    StrategyResult r;
    r.name = std::move(name);
    r.bits = std::move(choice.bits);
    if (choice.candidates_are_all_faces)
    {
        r.flip_candidates = mesh.num_faces();
        r.split = hamiltonian_split(mesh, r.bits);
    }
    else
    {
        r.flip_candidates = uint32_t(choice.flip_candidates.size());
        // An empty span means S = F to hamiltonian_split; an empty proposed S (no flips
        // needed) is passed as one harmless face, which JoinCycles never reaches.
        const uint32_t none[1] = {0};
        std::span<const uint32_t> s = choice.flip_candidates;
        if (s.empty()) s = none;
        r.split = hamiltonian_split(mesh, r.bits, s);
        if (r.split.cycles_after_join != 1)
        {
            const uint32_t before = r.split.cycles_before_join, flips = r.split.flips;
            r.split = hamiltonian_split(mesh, r.bits);
            r.split.cycles_before_join = before;
            r.split.flips += flips;
            r.fell_back = true;
        }
    }
    return r;
}

void add_diagonal_statistics(const QuadMesh& mesh, StrategyResult& r)
{
    r.components = diagonal_components(mesh, r.bits);
    // A single cycle cuts D into C = 1 + two_colourable components (sec. 6.1-6.2), so C + F - V
    // comes from the split itself without colouring the mesh again.
    r.min_flip_set = r.components + mesh.num_faces() - used_vertex_count(mesh);
}

StrategyResult run_strategy(const QuadMesh& mesh, const StrategyOptions& o)
{
    const std::string& n = o.name;
    if (n == "random")
    {
        DiagonalChoice c;
        c.bits = random_diagonals(mesh.num_faces(), o.seed);
        return finish_split(mesh, std::move(c), n);
    }
    if (n == "valence") return finish_split(mesh, valence_diagonals(mesh, o.traversal), n);
    if (n == "spiral") return finish_split(mesh, spiral_diagonals(mesh, o.traversal), n);
    if (n == "cache") return cache_strategy(mesh, o.cache_size);
    if (n == "short") return short_strategy(mesh);
    // "bands" and "default": the band layout at the all-round width.
    return finish_split(mesh, band_diagonals(mesh, {default_band_width}), "bands");
}

} // namespace hamstrip
