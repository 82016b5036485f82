#include "simcore/statistics/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Cholesky>

#include "simcore/core/rng.h"

namespace simcore {

namespace {

double quantileSorted(const std::vector<double>& v, double p)
{
    if (v.empty())
        return FactorSensitivity::kNaN;
    const double pos = p * static_cast<double>(v.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(pos));
    const std::size_t j = std::min(i + 1, v.size() - 1);
    return v[i] + (pos - static_cast<double>(i)) * (v[j] - v[i]);
}

/// Percentile interval of bootstrap replicates (NaNs dropped).
std::pair<double, double> interval(std::vector<double> reps)
{
    reps.erase(std::remove_if(reps.begin(), reps.end(), [](double v) { return !std::isfinite(v); }), reps.end());
    std::sort(reps.begin(), reps.end());
    return {quantileSorted(reps, 0.025), quantileSorted(reps, 0.975)};
}

/// Resample b of n runs (b = 0: the sample itself). Each resample has its
/// own stream, so a resample never depends on how many came before.
void resample(std::uint64_t seed, int b, long n, std::vector<long>& idx)
{
    idx.resize(static_cast<std::size_t>(n));
    if (b == 0) {
        std::iota(idx.begin(), idx.end(), 0L);
        return;
    }
    Rng r(seed, static_cast<std::uint64_t>(b));
    for (long& i : idx)
        i = std::min(n - 1, static_cast<long>(r.uniform() * static_cast<double>(n)));
}

/// Least squares of each standardised output on the standardised columns
/// of the resampled rows: the coefficients (column k of `b`) are the SRCs
/// of output k. ok[k] false when output k has no spread in this resample;
/// returns false when a column has none.
bool fitSrc(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, const std::vector<long>& idx,
    const std::vector<std::vector<Eigen::Index>>& groups, Eigen::MatrixXd& b, Eigen::MatrixXd& shares,
    Eigen::VectorXd& r2, std::vector<char>& ok)
{
    const Eigen::Index n = static_cast<Eigen::Index>(idx.size()), p = x.cols(), m = y.cols();
    Eigen::MatrixXd z(n, p), ys(n, m);
    for (Eigen::Index i = 0; i < n; ++i) {
        z.row(i) = x.row(idx[static_cast<std::size_t>(i)]);
        ys.row(i) = y.row(idx[static_cast<std::size_t>(i)]);
    }
    auto standardise = [&](auto&& col) {
        const double mean = col.mean();
        col.array() -= mean;
        const double sd = std::sqrt(col.squaredNorm() / static_cast<double>(n - 1));
        if (!(sd > 0.0))
            return false;
        col /= sd;
        return true;
    };
    for (Eigen::Index j = 0; j < p; ++j)
        if (!standardise(z.col(j)))
            return false;
    ok.assign(static_cast<std::size_t>(m), 1);
    for (Eigen::Index k = 0; k < m; ++k)
        if (!standardise(ys.col(k))) {
            ok[static_cast<std::size_t>(k)] = 0;
            ys.col(k).setZero();
        }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(z.transpose() * z);
    if (ldlt.info() != Eigen::Success)
        return false;
    b = ldlt.solve(z.transpose() * ys);
    r2.resize(m);
    for (Eigen::Index k = 0; k < m; ++k) {
        const double ss = ys.col(k).squaredNorm();
        r2[k] = ss > 0.0 ? 1.0 - (ys.col(k) - z * b.col(k)).squaredNorm() / ss : FactorSensitivity::kNaN;
        if (!b.col(k).allFinite())
            ok[static_cast<std::size_t>(k)] = 0;
    }
    // A factor's share: the variance of its part of the linear predictor,
    // Var(Z_g b_g) / Var(y) = b_g^T R_gg b_g; b_i^2 for a single column.
    // (The sum of a group's b_j^2 would count the in-sample correlation of
    // its columns twice and can exceed 1.)
    shares.resize(static_cast<Eigen::Index>(groups.size()), m);
    for (std::size_t g = 0; g < groups.size(); ++g)
        for (Eigen::Index k = 0; k < m; ++k) {
            Eigen::VectorXd part = Eigen::VectorXd::Zero(n);
            for (Eigen::Index j : groups[g])
                part += z.col(j) * b(j, k);
            shares(static_cast<Eigen::Index>(g), k) = part.squaredNorm() / static_cast<double>(n - 1);
        }
    return true;
}

/// Bias-corrected correlation ratio of y over the classes `bin` of the
/// resampled rows: (SS_between - (K - 1) MS_within) / SS_total.
double firstOrderIndex(
    const Eigen::Ref<const Eigen::VectorXd>& y, const std::vector<int>& bin, int bins, const std::vector<long>& idx)
{
    std::vector<double> sum(static_cast<std::size_t>(bins), 0.0);
    std::vector<long> count(static_cast<std::size_t>(bins), 0);
    double total = 0.0, total2 = 0.0;
    for (long i : idx) {
        const double v = y[i];
        sum[static_cast<std::size_t>(bin[static_cast<std::size_t>(i)])] += v;
        ++count[static_cast<std::size_t>(bin[static_cast<std::size_t>(i)])];
        total += v;
        total2 += v * v;
    }
    const double n = static_cast<double>(idx.size());
    const double mean = total / n;
    const double ssTotal = total2 - n * mean * mean;
    if (!(ssTotal > 0.0))
        return FactorSensitivity::kNaN;
    double ssBetween = 0.0;
    int k = 0;
    for (int c = 0; c < bins; ++c) {
        if (count[static_cast<std::size_t>(c)] == 0)
            continue;
        ++k;
        const double m = sum[static_cast<std::size_t>(c)] / static_cast<double>(count[static_cast<std::size_t>(c)]);
        ssBetween += static_cast<double>(count[static_cast<std::size_t>(c)]) * (m - mean) * (m - mean);
    }
    const double ssWithin = std::max(0.0, ssTotal - ssBetween);
    const double s = (ssBetween - (k - 1) * ssWithin / std::max(1.0, n - k)) / ssTotal;
    return std::clamp(s, 0.0, 1.0);
}

} // namespace

std::vector<OutputSensitivity> sensitivity(const std::vector<SensitivityFactor>& factors,
    const std::vector<std::vector<double>>& outputs, const SensitivityOptions& opt)
{
    const Eigen::Index m = static_cast<Eigen::Index>(outputs.size());
    const long n = outputs.empty() ? 0 : static_cast<long>(outputs.front().size());
    for (const auto& o : outputs)
        if (static_cast<long>(o.size()) != n)
            return std::vector<OutputSensitivity>(outputs.size());

    // Keep the varying columns; remember which factor each belongs to.
    std::vector<Eigen::VectorXd> cols;
    std::vector<std::vector<Eigen::Index>> factorCols;
    std::vector<FactorSensitivity> kept;
    for (const SensitivityFactor& f : factors) {
        if (f.x.rows() != n)
            continue;
        std::vector<Eigen::Index> mine;
        for (Eigen::Index j = 0; j < f.x.cols(); ++j) {
            const Eigen::VectorXd c = f.x.col(j);
            if (c.size() > 1 && (c.array() != c[0]).any()) {
                mine.push_back(static_cast<Eigen::Index>(cols.size()));
                cols.push_back(c);
            }
        }
        if (mine.empty())
            continue;
        FactorSensitivity fs;
        fs.name = f.name;
        kept.push_back(fs);
        factorCols.push_back(std::move(mine));
    }
    std::vector<OutputSensitivity> out(outputs.size());
    for (OutputSensitivity& o : out) {
        o.runs = n;
        o.factors = kept;
    }
    const Eigen::Index p = static_cast<Eigen::Index>(cols.size());
    if (p == 0 || n < p + 3)
        return out;
    Eigen::MatrixXd x(n, p), y(n, m);
    for (Eigen::Index j = 0; j < p; ++j)
        x.col(j) = cols[static_cast<std::size_t>(j)];
    for (Eigen::Index k = 0; k < m; ++k)
        y.col(k) = Eigen::Map<const Eigen::VectorXd>(outputs[static_cast<std::size_t>(k)].data(), n);

    // Resamples: each costs ~N P^2 for the regression; keep the whole
    // bootstrap near 10^9 operations for very large ensembles.
    const double cost = static_cast<double>(n) * static_cast<double>(p + m) * static_cast<double>(p + 1);
    const int resamples = std::clamp(static_cast<int>(1e9 / cost), std::min(20, opt.bootstrap), opt.bootstrap);

    // First-order classes: equal-count bins of each single-column factor's
    // ranks in the whole sample (2 N^(1/3) of them, 5 to 50).
    const bool firstOrder = n >= opt.minRunsFirstOrder;
    const int bins = std::clamp(static_cast<int>(2.0 * std::cbrt(static_cast<double>(n))), 5, 50);
    const std::size_t nf = kept.size();
    std::vector<std::vector<int>> binOf(nf);
    if (firstOrder)
        for (std::size_t f = 0; f < nf; ++f) {
            if (factorCols[f].size() != 1)
                continue;
            const Eigen::VectorXd& c = cols[static_cast<std::size_t>(factorCols[f][0])];
            std::vector<long> order(static_cast<std::size_t>(n));
            std::iota(order.begin(), order.end(), 0L);
            std::stable_sort(order.begin(), order.end(), [&](long a, long b) { return c[a] < c[b]; });
            binOf[f].resize(static_cast<std::size_t>(n));
            for (long r = 0; r < n; ++r)
                binOf[f][static_cast<std::size_t>(order[static_cast<std::size_t>(r)])] = static_cast<int>(r * bins / n);
        }

    // reps[k][f]: the bootstrap replicates of output k, factor f.
    std::vector<std::vector<std::vector<double>>> shareReps(outputs.size(), std::vector<std::vector<double>>(nf)),
        foReps = shareReps;
    std::vector<long> idx;
    std::vector<char> okOut;
    for (int b = 0; b <= resamples; ++b) {
        resample(opt.seed, b, n, idx);
        Eigen::MatrixXd coef, shares;
        Eigen::VectorXd r2;
        const bool fitted = fitSrc(x, y, idx, factorCols, coef, shares, r2, okOut);
        for (Eigen::Index k = 0; k < m; ++k) {
            const bool ok = fitted && okOut[static_cast<std::size_t>(k)];
            OutputSensitivity& o = out[static_cast<std::size_t>(k)];
            if (b == 0 && ok)
                o.r2 = r2[k];
            for (std::size_t f = 0; f < nf; ++f) {
                double share = FactorSensitivity::kNaN;
                if (ok)
                    share = shares(static_cast<Eigen::Index>(f), k);
                const double fo =
                    binOf[f].empty() ? FactorSensitivity::kNaN : firstOrderIndex(y.col(k), binOf[f], bins, idx);
                if (b == 0) {
                    o.factors[f].share = share;
                    if (ok && factorCols[f].size() == 1)
                        o.factors[f].src = coef(factorCols[f][0], k);
                    o.factors[f].firstOrder = fo;
                } else {
                    shareReps[static_cast<std::size_t>(k)][f].push_back(share);
                    foReps[static_cast<std::size_t>(k)][f].push_back(fo);
                }
            }
        }
    }
    for (std::size_t k = 0; k < out.size(); ++k)
        for (std::size_t f = 0; f < nf; ++f) {
            FactorSensitivity& fs = out[k].factors[f];
            if (std::isfinite(fs.share))
                std::tie(fs.shareLow, fs.shareHigh) = interval(shareReps[k][f]);
            if (std::isfinite(fs.firstOrder))
                std::tie(fs.firstOrderLow, fs.firstOrderHigh) = interval(foReps[k][f]);
        }
    return out;
}

} // namespace simcore
