#include "simcore/ensemble/distribution.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <boost/math/distributions/lognormal.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/triangular.hpp>
#include <boost/math/distributions/uniform.hpp>

namespace simcore {

namespace {

struct KindName {
    DistributionKind kind;
    const char* name;
};
constexpr KindName kKindNames[] = {{DistributionKind::Normal, "normal"},
    {DistributionKind::TruncatedNormal, "truncated_normal"}, {DistributionKind::Uniform, "uniform"},
    {DistributionKind::LogNormal, "lognormal"}, {DistributionKind::Triangular, "triangular"}};

// Standard normal CDF through erfc: accurate in both tails (1 - erf loses
// the lower tail to cancellation).
double phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// Boost.Math's quantiles throw at p = 0 or 1 (an infinite bound); a
// standard normal score maps to p in [~1e-300, 1 - 2^-53], so clamp
// to the open interval the quantile functions accept.
double openUnit(double p) { return std::clamp(p, 1e-300, 1.0 - 0x1.0p-53); }

} // namespace

const char* distributionKindName(DistributionKind k)
{
    for (const KindName& n : kKindNames)
        if (n.kind == k)
            return n.name;
    return "normal";
}

bool distributionKindFromName(const std::string& name, DistributionKind& out)
{
    for (const KindName& n : kKindNames)
        if (name == n.name) {
            out = n.kind;
            return true;
        }
    return false;
}

Distribution Distribution::normal(double mean, double sd)
{
    Distribution d;
    d.kind = DistributionKind::Normal;
    d.mean = mean;
    d.sd = sd;
    return d;
}

Distribution Distribution::truncatedNormal(double mean, double sd, double low, double high)
{
    Distribution d = normal(mean, sd);
    d.kind = DistributionKind::TruncatedNormal;
    d.low = low;
    d.high = high;
    return d;
}

Distribution Distribution::uniform(double low, double high)
{
    Distribution d;
    d.kind = DistributionKind::Uniform;
    d.low = low;
    d.high = high;
    return d;
}

Distribution Distribution::logNormal(double mu, double sigma)
{
    Distribution d = normal(mu, sigma);
    d.kind = DistributionKind::LogNormal;
    return d;
}

Distribution Distribution::triangular(double low, double mode, double high)
{
    Distribution d;
    d.kind = DistributionKind::Triangular;
    d.low = low;
    d.mode = mode;
    d.high = high;
    return d;
}

std::string Distribution::problem() const
{
    auto finite = [](std::initializer_list<double> v) {
        return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    switch (kind) {
    case DistributionKind::Normal:
    case DistributionKind::LogNormal:
        if (!finite({mean, sd}))
            return "mean and sd must be finite numbers";
        if (sd < 0.0)
            return "sd must not be negative";
        return "";
    case DistributionKind::TruncatedNormal:
        if (!finite({mean, sd, low, high}))
            return "mean, sd, low and high must be finite numbers";
        if (!(sd > 0.0))
            return "sd must be > 0";
        if (!(low < high))
            return "low must be below high";
        // Beyond ~37 sd both bounds map to the same Phi: no mass to draw from.
        if (phi((high - mean) / sd) - phi((low - mean) / sd) < 1e-12)
            return "[low, high] holds no probability of the parent normal (more than 7 sd from the mean)";
        return "";
    case DistributionKind::Uniform:
        if (!finite({low, high}))
            return "low and high must be finite numbers";
        if (low > high)
            return "low must not be above high";
        return "";
    case DistributionKind::Triangular:
        if (!finite({low, mode, high}))
            return "low, mode and high must be finite numbers";
        if (!(low <= mode && mode <= high))
            return "low <= mode <= high is required";
        return "";
    }
    return "unknown distribution";
}

bool Distribution::varies() const
{
    switch (kind) {
    case DistributionKind::Normal:
    case DistributionKind::LogNormal:
    case DistributionKind::TruncatedNormal:
        return sd > 0.0;
    case DistributionKind::Uniform:
    case DistributionKind::Triangular:
        return high > low;
    }
    return false;
}

double Distribution::quantile(double p) const
{
    p = openUnit(p);
    switch (kind) {
    case DistributionKind::Normal:
        if (!(sd > 0.0))
            return mean;
        return boost::math::quantile(boost::math::normal_distribution<double>(mean, sd), p);
    case DistributionKind::TruncatedNormal: {
        // Inverse CDF of the normal restricted to [low, high]: the parent's
        // quantile of a p rescaled into [Phi(a), Phi(b)].
        const boost::math::normal_distribution<double> n(mean, sd);
        const double pa = boost::math::cdf(n, low), pb = boost::math::cdf(n, high);
        return std::clamp(boost::math::quantile(n, openUnit(pa + p * (pb - pa))), low, high);
    }
    case DistributionKind::Uniform:
        if (!(high > low))
            return low;
        return boost::math::quantile(boost::math::uniform_distribution<double>(low, high), p);
    case DistributionKind::LogNormal:
        if (!(sd > 0.0))
            return std::exp(mean);
        return boost::math::quantile(boost::math::lognormal_distribution<double>(mean, sd), p);
    case DistributionKind::Triangular:
        if (!(high > low))
            return low;
        return boost::math::quantile(boost::math::triangular_distribution<double>(low, mode, high), p);
    }
    return mean;
}

double Distribution::fromStandardNormal(double z) const
{
    if (kind == DistributionKind::Normal)
        return mean + sd * z;
    if (kind == DistributionKind::LogNormal)
        return std::exp(mean + sd * z);
    return quantile(phi(z));
}

std::string InputCorrelation::problem() const
{
    const Eigen::Index n = static_cast<Eigen::Index>(names.size());
    if (matrix.rows() != n || matrix.cols() != n)
        return "the correlation matrix is " + std::to_string(matrix.rows()) + " x " + std::to_string(matrix.cols()) +
            " for " + std::to_string(n) + " inputs";
    for (Eigen::Index i = 0; i < n; ++i) {
        if (std::fabs(matrix(i, i) - 1.0) > 1e-12)
            return "the correlation of input '" + names[static_cast<std::size_t>(i)] + "' with itself must be 1";
        for (Eigen::Index j = 0; j < i; ++j) {
            const std::string pair =
                "'" + names[static_cast<std::size_t>(i)] + "' and '" + names[static_cast<std::size_t>(j)] + "'";
            if (!std::isfinite(matrix(i, j)) || std::fabs(matrix(i, j) - matrix(j, i)) > 1e-12)
                return "the correlation of " + pair + " differs between the two halves of the matrix";
            if (std::fabs(matrix(i, j)) > 1.0)
                return "the correlation of " + pair + " is outside [-1, 1]";
        }
        for (Eigen::Index j = 0; j < i; ++j)
            if (names[static_cast<std::size_t>(i)] == names[static_cast<std::size_t>(j)])
                return "input '" + names[static_cast<std::size_t>(i)] + "' is listed twice";
    }
    // The smallest leading block that is not positive definite names the
    // inputs whose correlations contradict each other (e.g. a,b = 0.9,
    // b,c = 0.9, a,c = -0.9).
    for (Eigen::Index k = 1; k <= n; ++k) {
        Eigen::LLT<Eigen::MatrixXd> llt(matrix.topLeftCorner(k, k));
        bool ok = llt.info() == Eigen::Success;
        if (ok) {
            const Eigen::MatrixXd l = llt.matrixL();
            for (Eigen::Index i = 0; i < k; ++i)
                ok = ok && l(i, i) > 1e-10;
        }
        if (!ok) {
            std::string list;
            for (Eigen::Index i = 0; i < k; ++i)
                list += (i ? ", '" : "'") + names[static_cast<std::size_t>(i)] + "'";
            return "the correlations among inputs " + list +
                " are not positive definite (no set of random inputs can have them)";
        }
    }
    return "";
}

Eigen::MatrixXd InputCorrelation::cholesky() const
{
    const std::string p = problem();
    if (!p.empty())
        throw std::invalid_argument(p);
    Eigen::LLT<Eigen::MatrixXd> llt(matrix);
    return llt.matrixL();
}

} // namespace simcore
