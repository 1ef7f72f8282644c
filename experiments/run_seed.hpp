// The seed of a run (the schedule and a simulated subject): the one the operator gave, or a fresh
// one, so two sessions recorded without --seed never share their targets. Always recorded.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>

namespace chaserig::experiments {

// `given` when set; else a fresh seed from std::random_device, positive and below 2^63 (so it
// survives JSON readers that hold integers as signed 64-bit).
std::uint64_t seed_or_fresh(const std::optional<std::uint64_t>& given);

// The summary line "seed      N", saying how to repeat the run when the seed was drawn.
void print_seed(std::uint64_t seed, bool given, std::ostream& out);

}  // namespace chaserig::experiments
