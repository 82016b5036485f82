#include "simcore/core/rng.h"

#include <cmath>

namespace simcore {

std::uint64_t splitMix64(std::uint64_t& state)
{
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

namespace {
inline std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
} // namespace

Rng::Rng(std::uint64_t seed, std::uint64_t stream)
{
    // Hash the seed, then the stream index on top of it, so that nearby
    // (seed, stream) pairs give unrelated states; the four state words are
    // successive SplitMix64 outputs as recommended by the xoshiro authors.
    std::uint64_t h = seed;
    std::uint64_t a = splitMix64(h);
    std::uint64_t s = a ^ (stream * 0xD1B54A32D192ED03ULL + 0x8CB92BA72F3D8DD7ULL);
    splitMix64(s);
    for (auto& w : mS)
        w = splitMix64(s);
    if ((mS[0] | mS[1] | mS[2] | mS[3]) == 0)
        mS[0] = 1; // the all-zero state is a fixed point
}

std::uint64_t Rng::next()
{
    const std::uint64_t result = rotl(mS[1] * 5, 7) * 9;
    const std::uint64_t t = mS[1] << 17;
    mS[2] ^= mS[0];
    mS[3] ^= mS[1];
    mS[1] ^= mS[2];
    mS[0] ^= mS[3];
    mS[2] ^= t;
    mS[3] = rotl(mS[3], 45);
    return result;
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Rng::normal()
{
    // Marsaglia polar method: exact normal pairs from uniforms in the unit
    // disc; only sqrt and log, which IEEE / glibc evaluate reproducibly.
    if (mHasSpare) {
        mHasSpare = false;
        return mSpare;
    }
    double u, v, s;
    do {
        u = 2.0 * uniform() - 1.0;
        v = 2.0 * uniform() - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    mSpare = v * f;
    mHasSpare = true;
    return u * f;
}

double Rng::truncatedNormal(double bound)
{
    if (!(bound > 0.5))
        bound = 0.5;
    for (;;) {
        const double x = normal();
        if (std::fabs(x) <= bound)
            return x;
    }
}

} // namespace simcore
