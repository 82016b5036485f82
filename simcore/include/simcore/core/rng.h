#pragma once
// Reproducible random numbers for Monte Carlo ensembles. Every run gets its
// own generator whose state is a hash of (master seed, run index), so a run's
// draws do not depend on the thread that flies it or on the order of runs.
// The normal sampler is our own (Marsaglia polar method on 53-bit uniforms):
// std::normal_distribution's output is implementation-defined.
#include <cstdint>

namespace simcore {

/// SplitMix64 step: the hash used for seeding (Steele, Lea, Flood 2014).
std::uint64_t splitMix64(std::uint64_t& state);

/// xoshiro256** (Blackman & Vigna) seeded from SplitMix64.
class Rng {
public:
    /// Generator of run `stream` of an ensemble with master seed `seed`.
    Rng(std::uint64_t seed, std::uint64_t stream = 0);

    std::uint64_t next();
    /// Uniform in [0, 1) with 53 random bits.
    double uniform();
    /// Standard normal N(0, 1).
    double normal();
    /// Standard normal restricted to |x| <= bound (rejection; bound > 0.5).
    double truncatedNormal(double bound);

private:
    std::uint64_t mS[4];
    bool mHasSpare = false;
    double mSpare = 0.0;
};

} // namespace simcore
