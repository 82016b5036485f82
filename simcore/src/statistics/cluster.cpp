#include <algorithm>
#include <cmath>
#include <deque>

#include <Eigen/Eigenvalues>

#include "simcore/statistics/statistics.h"

namespace simcore {

namespace {

struct Split {
    std::vector<long> a, b;
    double d = 0.0;
};

/// Two-means on the rows `idx` of the feature matrix; deterministic
/// start (the row farthest from the centroid, then the row farthest from
/// it), Lloyd iterations to convergence.
Split twoMeans(const Eigen::MatrixXd& f, const std::vector<long>& idx)
{
    Split s;
    const Eigen::Index dim = f.cols();
    Eigen::RowVectorXd centroid = Eigen::RowVectorXd::Zero(dim);
    for (long i : idx)
        centroid += f.row(i);
    centroid /= static_cast<double>(idx.size());
    auto farthest = [&](const Eigen::RowVectorXd& from) {
        long best = idx.front();
        double bd = -1.0;
        for (long i : idx) {
            const double d = (f.row(i) - from).squaredNorm();
            if (d > bd) {
                bd = d;
                best = i;
            }
        }
        return best;
    };
    Eigen::RowVectorXd c0 = f.row(farthest(centroid));
    Eigen::RowVectorXd c1 = f.row(farthest(c0));
    std::vector<char> lab(idx.size(), 0);
    for (int it = 0; it < 100; ++it) {
        bool changed = false;
        Eigen::RowVectorXd s0 = Eigen::RowVectorXd::Zero(dim), s1 = Eigen::RowVectorXd::Zero(dim);
        long n0 = 0, n1 = 0;
        for (std::size_t q = 0; q < idx.size(); ++q) {
            const char l = (f.row(idx[q]) - c1).squaredNorm() < (f.row(idx[q]) - c0).squaredNorm() ? 1 : 0;
            if (l != lab[q] || it == 0)
                changed = true;
            lab[q] = l;
            if (l) {
                s1 += f.row(idx[q]);
                ++n1;
            } else {
                s0 += f.row(idx[q]);
                ++n0;
            }
        }
        if (n0 == 0 || n1 == 0)
            break;
        c0 = s0 / static_cast<double>(n0);
        c1 = s1 / static_cast<double>(n1);
        if (!changed)
            break;
    }
    for (std::size_t q = 0; q < idx.size(); ++q)
        (lab[q] ? s.b : s.a).push_back(idx[q]);
    if (s.a.empty() || s.b.empty())
        return s;
    // Ashman's D of the two groups projected on the line joining the centres.
    const Eigen::RowVectorXd u = (c1 - c0).normalized();
    auto moments = [&](const std::vector<long>& g, double& m, double& v) {
        m = 0.0;
        for (long i : g)
            m += f.row(i).dot(u);
        m /= static_cast<double>(g.size());
        v = 0.0;
        for (long i : g) {
            const double x = f.row(i).dot(u) - m;
            v += x * x;
        }
        v /= static_cast<double>(g.size());
    };
    double m0, v0, m1, v1;
    moments(s.a, m0, v0);
    moments(s.b, m1, v1);
    const double pooled = std::sqrt(0.5 * (v0 + v1));
    s.d = pooled > 0.0 ? std::fabs(m1 - m0) / pooled : (std::fabs(m1 - m0) > 0.0 ? 1e300 : 0.0);
    return s;
}

} // namespace

ClusterResult findClusters(const AlignedEnsemble& a, const ClusterOptions& opt)
{
    ClusterResult res;
    const long n = a.size();
    const int m = a.points;
    if (n == 0)
        return res;
    // PCA basis from at most 2000 rows (every k-th row: deterministic).
    const Eigen::RowVectorXd mu = a.data.colwise().mean();
    const long stride = std::max<long>(1, n / 2000);
    std::vector<long> sub;
    for (long i = 0; i < n; i += stride)
        sub.push_back(i);
    Eigen::MatrixXd c(static_cast<Eigen::Index>(sub.size()), a.data.cols());
    for (std::size_t i = 0; i < sub.size(); ++i)
        c.row(static_cast<Eigen::Index>(i)) = a.data.row(sub[i]) - mu;
    const Eigen::MatrixXd cov = (c.transpose() * c) / static_cast<double>(std::max<std::size_t>(1, sub.size()));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cov);
    const int d = std::clamp(opt.pcaDimensions, 1, static_cast<int>(a.data.cols()));
    const Eigen::MatrixXd basis = es.eigenvectors().rightCols(d); // largest variance directions
    const Eigen::MatrixXd feat = (a.data.rowwise() - mu) * basis;

    const long minSize = std::max<long>(3, static_cast<long>(std::ceil(opt.minFraction * static_cast<double>(n))));
    std::vector<long> all(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i)
        all[static_cast<std::size_t>(i)] = i;
    std::vector<std::vector<long>> done;
    std::deque<std::vector<long>> todo{all};
    while (!todo.empty()) {
        std::vector<long> g = std::move(todo.front());
        todo.pop_front();
        if (static_cast<int>(done.size() + todo.size()) + 1 >= opt.maxClusters ||
            static_cast<long>(g.size()) < 2 * minSize) {
            done.push_back(std::move(g));
            continue;
        }
        Split s = twoMeans(feat, g);
        if (s.d > opt.separation && static_cast<long>(s.a.size()) >= minSize &&
            static_cast<long>(s.b.size()) >= minSize) {
            todo.push_back(std::move(s.a));
            todo.push_back(std::move(s.b));
        } else
            done.push_back(std::move(g));
    }
    std::sort(done.begin(), done.end(), [](const auto& x, const auto& y) { return x.size() > y.size(); });
    for (auto& g : done) {
        Cluster cl;
        std::sort(g.begin(), g.end());
        cl.rows = g;
        cl.meanTrack.assign(static_cast<std::size_t>(m), Eigen::Vector3d::Zero());
        for (long r : g) {
            cl.runs.push_back(a.runs[static_cast<std::size_t>(r)]);
            for (int j = 0; j < m; ++j)
                cl.meanTrack[static_cast<std::size_t>(j)] += a.point(r, j);
        }
        for (auto& p : cl.meanTrack)
            p /= static_cast<double>(g.size());
        res.clusters.push_back(std::move(cl));
    }
    return res;
}

} // namespace simcore
