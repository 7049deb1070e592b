// Internal pieces shared by the subdivision strip files (subdivision_strips.cpp and
// subdivision_hier.cpp). Not part of the public API.
#pragma once

#include "hamstrip/subdivision.h"

#include <span>

namespace hamstrip::detail
{

// JoinCycles over S, then over every face if S does not suffice (counted in out.widened).
void join_restricted(const QuadMesh& mesh, LevelSplit& out, std::span<const uint32_t> S);

// The shared base-level split: the best band layout for the FIFO; sets hier's plan (source, field, width).
LevelSplit base_band_split(const QuadMesh& mesh, LevelOptions& options);

// hier on a fine level (bits and split counts; the caller counts the inheritance).
LevelSplit hier_fine_split(const QuadMesh& fine, std::span<const uint8_t> coarse_bits, BandPlan& plan,
                           uint32_t cache_size);

} // namespace hamstrip::detail
