// Fresh run seeds from the system's entropy source.
#include "experiments/run_seed.hpp"

#include <ostream>
#include <random>

namespace chaserig::experiments {

std::uint64_t seed_or_fresh(const std::optional<std::uint64_t>& given) {
  if (given) return *given;
  std::random_device entropy;
  for (;;) {
    // random_device yields 32 bits a call: two calls fill 64, the top bit is dropped.
    const std::uint64_t seed =
        ((std::uint64_t{entropy()} << 32) | std::uint64_t{entropy()}) & ~(std::uint64_t{1} << 63);
    if (seed != 0) return seed;
  }
}

void print_seed(std::uint64_t seed, bool given, std::ostream& out) {
  out << "seed      " << seed;
  if (!given) out << " (drawn; --seed " << seed << " repeats this run)";
  out << "\n";
}

}  // namespace chaserig::experiments
