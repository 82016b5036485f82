#pragma once
// Probability distributions of an ensemble's uncertain inputs, and the
// correlation between inputs.
//
// Every input is drawn from ONE standard normal z of its own reproducible
// stream (simcore::Rng), mapped to the distribution through its quantile
// function: x = F^-1(Phi(z)) (a normal is exactly mean + sd z). Correlated
// inputs correlate their z through the Cholesky factor of the correlation
// matrix before the mapping (a Gaussian copula: the marginals stay exactly
// as specified; for normal inputs the matrix is the Pearson correlation,
// for others the correlation of their normal scores).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace simcore {

enum class DistributionKind {
    Normal,          ///< mean, sd
    TruncatedNormal, ///< mean, sd of the parent normal, restricted to [low, high]
    Uniform,         ///< [low, high]
    LogNormal,       ///< ln x ~ N(mu = mean, sigma = sd): mean and sd are of the LOG
    Triangular       ///< low, mode, high
};

/// "normal", "truncated_normal", "uniform", "lognormal", "triangular".
const char* distributionKindName(DistributionKind k);
/// Inverse of distributionKindName; false for an unknown name.
bool distributionKindFromName(const std::string& name, DistributionKind& out);

struct Distribution {
    DistributionKind kind = DistributionKind::Normal;
    double mean = 0.0; ///< Normal, TruncatedNormal; LogNormal: mu of ln x
    double sd = 0.0;   ///< Normal, TruncatedNormal; LogNormal: sigma of ln x
    double low = 0.0;  ///< TruncatedNormal, Uniform, Triangular
    double high = 0.0; ///< TruncatedNormal, Uniform, Triangular
    double mode = 0.0; ///< Triangular

    static Distribution normal(double mean, double sd);
    static Distribution truncatedNormal(double mean, double sd, double low, double high);
    static Distribution uniform(double low, double high);
    static Distribution logNormal(double mu, double sigma);
    static Distribution triangular(double low, double mode, double high);

    /// "" if the parameters are usable, else what is wrong ("sd must be > 0", ...).
    std::string problem() const;
    /// False when every draw is the same value (sd = 0, low = high).
    bool varies() const;
    /// The p-quantile, p in (0, 1).
    double quantile(double p) const;
    /// The value for the standard-normal score z: quantile(Phi(z)); exact
    /// mean + sd z for a normal.
    double fromStandardNormal(double z) const;
    /// The value drawn when the input does not vary (the median).
    double median() const { return quantile(0.5); }
};

/// Correlation between named inputs. `names` index the rows/columns of
/// `matrix` (symmetric, unit diagonal, positive definite).
struct InputCorrelation {
    std::vector<std::string> names;
    Eigen::MatrixXd matrix;
    bool empty() const { return names.empty(); }
    /// "" if usable, else a message naming the inputs at fault (asymmetric
    /// pair, |r| > 1, or the first group of inputs whose correlations are
    /// not positive definite).
    std::string problem() const;
    /// Lower Cholesky factor L (L L^T = matrix); throws std::invalid_argument
    /// with problem() if the matrix is not usable.
    Eigen::MatrixXd cholesky() const;
};

} // namespace simcore
