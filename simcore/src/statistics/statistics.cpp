#include "simcore/statistics/statistics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace simcore {

// ============================================================ alignment

namespace {

/// Phase segments of a track: the index of the first point of each run of
/// equal phase.
std::vector<std::size_t> phaseStarts(const Track& t)
{
    std::vector<std::size_t> s{0};
    for (std::size_t i = 1; i < t.points.size(); ++i)
        if (t.points[i].phase != t.points[i - 1].phase)
            s.push_back(i);
    return s;
}

/// Position at time tq, linear between points, held outside.
Eigen::Vector3d positionAt(const Track& t, double tq, std::size_t& hint)
{
    const auto& p = t.points;
    if (tq <= p.front().time)
        return {p.front().east, p.front().north, p.front().altitude};
    if (tq >= p.back().time)
        return {p.back().east, p.back().north, p.back().altitude};
    if (hint >= p.size() - 1 || p[hint].time > tq)
        hint = 0;
    while (hint + 1 < p.size() - 1 && p[hint + 1].time <= tq)
        ++hint;
    const TrackPoint& a = p[hint];
    const TrackPoint& b = p[hint + 1];
    const double dt = b.time - a.time;
    const double f = dt > 0.0 ? (tq - a.time) / dt : 1.0;
    return {
        a.east + f * (b.east - a.east), a.north + f * (b.north - a.north), a.altitude + f * (b.altitude - a.altitude)};
}

} // namespace

AlignedEnsemble alignTracks(const TrackSet& set, const AlignmentOptions& opt)
{
    const int m = std::max(2, opt.points);
    // The stage and the nominal track.
    std::string stage = opt.stage;
    const Track* nominal = nullptr;
    for (const Track& t : set.tracks)
        if (t.run == opt.nominalRun && (stage.empty() || t.stage == stage) && t.points.size() >= 2) {
            nominal = &t;
            break;
        }
    if (!nominal)
        for (const Track& t : set.tracks)
            if ((stage.empty() || t.stage == stage) && t.points.size() >= 2) {
                nominal = &t;
                break;
            }
    if (!nominal)
        throw std::invalid_argument(stage.empty() ? "statistics: no track with at least two points"
                                                  : "statistics: no track of stage '" + stage + "'");
    stage = nominal->stage;

    AlignedEnsemble a;
    a.points = m;
    a.stage = stage;
    a.tau.resize(static_cast<std::size_t>(m));
    for (int j = 0; j < m; ++j)
        a.tau[static_cast<std::size_t>(j)] = static_cast<double>(j) / (m - 1);

    // The nominal's normalised phase-change times: the time cues.
    const auto nomStarts = phaseStarts(*nominal);
    const double nt0 = nominal->points.front().time;
    const double nT = std::max(1e-12, nominal->points.back().time - nt0);
    a.phaseTau.push_back(0.0);
    for (std::size_t k = 1; k < nomStarts.size(); ++k)
        a.phaseTau.push_back(std::clamp((nominal->points[nomStarts[k]].time - nt0) / nT, 0.0, 1.0));
    a.phaseTau.push_back(1.0);

    std::vector<const Track*> use;
    for (const Track& t : set.tracks)
        if (t.stage == stage && t.points.size() >= 2)
            use.push_back(&t);
    a.data.resize(static_cast<Eigen::Index>(use.size()), 3 * m);
    a.runs.reserve(use.size());

    std::vector<double> knotT, knotTau;
    for (std::size_t n = 0; n < use.size(); ++n) {
        const Track& t = *use[n];
        a.runs.push_back(t.run);
        const auto st = phaseStarts(t);
        // Piecewise-linear map tau -> time through the shared phase changes.
        const std::size_t shared = std::min(st.size(), nomStarts.size());
        knotT.assign({t.points.front().time});
        knotTau.assign({0.0});
        for (std::size_t k = 1; k < shared; ++k) {
            knotT.push_back(std::max(knotT.back(), t.points[st[k]].time));
            knotTau.push_back(std::max(knotTau.back(), a.phaseTau[k]));
        }
        knotT.push_back(std::max(knotT.back(), t.points.back().time));
        knotTau.push_back(1.0);

        std::size_t hint = 0, seg = 0;
        for (int j = 0; j < m; ++j) {
            const double tau = a.tau[static_cast<std::size_t>(j)];
            while (seg + 2 < knotTau.size() && knotTau[seg + 1] < tau)
                ++seg;
            const double w = knotTau[seg + 1] - knotTau[seg];
            const double f = w > 0.0 ? std::clamp((tau - knotTau[seg]) / w, 0.0, 1.0) : 1.0;
            const double time = knotT[seg] + f * (knotT[seg + 1] - knotT[seg]);
            const Eigen::Vector3d p = positionAt(t, time, hint);
            a.data(static_cast<Eigen::Index>(n), j) = p.x();
            a.data(static_cast<Eigen::Index>(n), m + j) = p.y();
            a.data(static_cast<Eigen::Index>(n), 2 * m + j) = p.z();
        }
    }
    return a;
}

// ============================================================ moments

Eigen::Matrix3d makePositiveDefinite(const Eigen::Matrix3d& c, double floor, double rel)
{
    const Eigen::Matrix3d s = 0.5 * (c + c.transpose());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(s);
    Eigen::Vector3d l = es.eigenvalues();
    const double lmax = std::max(0.0, l.maxCoeff());
    const double f = std::max(floor, 0.0) + std::max(rel, 0.0) * lmax;
    for (int i = 0; i < 3; ++i)
        l[i] = std::max(l[i], f);
    return es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
}

TrajectoryStatistics computeStatistics(const AlignedEnsemble& a, const StatisticsOptions& opt)
{
    TrajectoryStatistics st;
    const int m = a.points;
    const long n = a.size();
    if (n < 1)
        throw std::invalid_argument("statistics: empty ensemble");
    st.points = m;
    st.count = n;
    st.tau = a.tau;
    st.phaseTau = a.phaseTau;
    st.mean.assign(static_cast<std::size_t>(m), Eigen::Vector3d::Zero());
    st.populationCovariance.assign(static_cast<std::size_t>(m), Eigen::Matrix3d::Zero());
    st.sampleCovariance.assign(static_cast<std::size_t>(m), Eigen::Matrix3d::Zero());
    st.covariance.resize(static_cast<std::size_t>(m));

    const Eigen::RowVectorXd mu = a.data.colwise().mean();
    for (int j = 0; j < m; ++j)
        st.mean[static_cast<std::size_t>(j)] = {mu[j], mu[m + j], mu[2 * m + j]};
    // Two-pass (centred) sums: no cancellation for tracks kilometres away
    // from the origin with metre-sized spread.
    for (long r = 0; r < n; ++r)
        for (int j = 0; j < m; ++j) {
            const Eigen::Vector3d d = a.point(r, j) - st.mean[static_cast<std::size_t>(j)];
            st.populationCovariance[static_cast<std::size_t>(j)].noalias() += d * d.transpose();
        }
    for (int j = 0; j < m; ++j) {
        Eigen::Matrix3d& s = st.populationCovariance[static_cast<std::size_t>(j)];
        if (n > 1)
            st.sampleCovariance[static_cast<std::size_t>(j)] = s / static_cast<double>(n - 1);
        s /= static_cast<double>(n);
        const Eigen::Matrix3d& use =
            opt.sampleCovariance && n > 1 ? st.sampleCovariance[static_cast<std::size_t>(j)] : s;
        st.covariance[static_cast<std::size_t>(j)] = makePositiveDefinite(use, opt.eigenFloor, opt.relativeEigenFloor);
    }
    if (opt.fullCovariance) {
        const Eigen::MatrixXd c = a.data.rowwise() - mu;
        st.fullCovariance = (c.transpose() * c) / static_cast<double>(n);
    }
    return st;
}

TrajectoryStatistics trajectoryStatistics(const TrackSet& set, const AlignmentOptions& al, const StatisticsOptions& opt)
{
    return computeStatistics(alignTracks(set, al), opt);
}

// ============================================================ ellipsoids and tube

bool Ellipsoid::contains(const Eigen::Vector3d& p) const
{
    const Eigen::Vector3d q = axes.transpose() * (p - centre);
    double s = 0.0;
    for (int i = 0; i < 3; ++i) {
        if (radii[i] <= 0.0)
            return false;
        s += (q[i] / radii[i]) * (q[i] / radii[i]);
    }
    return s <= 1.0;
}

Ellipsoid sigmaEllipsoid(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, double k)
{
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (cov + cov.transpose()));
    Ellipsoid e;
    e.centre = mean;
    for (int i = 0; i < 3; ++i)
        e.radii[i] = k * std::sqrt(std::max(0.0, es.eigenvalues()[i]));
    e.axes = es.eigenvectors();
    return e;
}

SigmaTube::SigmaTube(const TrajectoryStatistics& st, double k, TubeMembership membership)
    : mK(k), mMembership(membership)
{
    mCentre = st.mean;
    mCov = st.covariance;
    for (const Eigen::Matrix3d& c : mCov) {
        Eigen::LLT<Eigen::Matrix3d> llt(c);
        Eigen::Matrix3d l = llt.matrixL();
        if (llt.info() != Eigen::Success)
            l = makePositiveDefinite(c, 1e-6, 1e-9).llt().matrixL();
        mChol.push_back(l);
    }
    for (int j = 0; j + 1 < static_cast<int>(mCentre.size()); ++j) {
        // The swept ellipsoid lies inside the box around both end ellipsoids:
        // half-width along axis i is k sqrt(C_ii).
        Eigen::Vector3d lo, hi;
        for (int i = 0; i < 3; ++i) {
            const double h0 = k * std::sqrt(mCov[j](i, i)), h1 = k * std::sqrt(mCov[j + 1](i, i));
            lo[i] = std::min(mCentre[j][i] - h0, mCentre[j + 1][i] - h1);
            hi[i] = std::max(mCentre[j][i] + h0, mCentre[j + 1][i] + h1);
        }
        mSegLo.push_back(lo);
        mSegHi.push_back(hi);
        if (mMembership == TubeMembership::ConvexHull) {
            const Eigen::Matrix3d& l0 = mChol[static_cast<std::size_t>(j)];
            const Eigen::Matrix3d& l1 = mChol[static_cast<std::size_t>(j) + 1];
            const Eigen::Matrix3d g = l1.triangularView<Eigen::Lower>().solve(l0);
            Eigen::JacobiSVD<Eigen::Matrix3d> svd(g, Eigen::ComputeFullU);
            mHullU.push_back(svd.matrixU());
            mHullSigma.push_back(svd.singularValues());
            mHullE.push_back(
                svd.matrixU().transpose() * l1.triangularView<Eigen::Lower>().solve(mCentre[j + 1] - mCentre[j]));
            const double r0 = std::sqrt(mCov[j].eigenvalues().real().maxCoeff());
            const double r1 = std::sqrt(mCov[j + 1].eigenvalues().real().maxCoeff());
            mHullRadius.push_back(k * std::max(r0, r1));
        }
    }
}

bool SigmaTube::hullContains(int j, const Eigen::Vector3d& p) const
{
    const std::size_t js = static_cast<std::size_t>(j);
    const Eigen::Vector3d& c0 = mCentre[js];
    const Eigen::Vector3d& c1 = mCentre[js + 1];
    // Capsule pre-test: the hull lies within max radius of the segment.
    const Eigen::Vector3d seg = c1 - c0;
    const double len2 = seg.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - c0).dot(seg) / len2, 0.0, 1.0) : 0.0;
    if ((p - (c0 + t * seg)).norm() > mHullRadius[js])
        return false;
    // For 0 < s < 1: p in (1-s) E0 + s E1  <=>  min over |u| <= 1 of
    // |A u - b|^2 <= 1 with A = ((1-s)/s) G, b = L1^{-1} (p - c(s)) / (s k),
    // G = L1^{-1} L0 = U S V^T. In U coordinates b -> beta = (a - s e) / (s k)
    // with a = U^T L1^{-1} (p - c0): a trust-region problem in the SVD basis.
    const Eigen::Matrix3d& l1 = mChol[js + 1];
    const Eigen::Vector3d a = mHullU[js].transpose() * l1.triangularView<Eigen::Lower>().solve(p - c0);
    const Eigen::Vector3d& e = mHullE[js];
    const Eigen::Vector3d& sg = mHullSigma[js];
    auto psi = [&](double s) {
        const Eigen::Vector3d beta = (a - s * e) / (s * mK);
        const Eigen::Vector3d sig = sg * ((1.0 - s) / s);
        double n2 = 0.0;
        for (int i = 0; i < 3; ++i)
            n2 += (beta[i] / sig[i]) * (beta[i] / sig[i]);
        if (n2 <= 1.0)
            return 0.0; // A u = b solvable inside the ball
        // |w(lambda)| = 1 with w_i = sig_i beta_i / (sig_i^2 + lambda): decreasing in lambda.
        double lo = 0.0, hi = (sig.array() * beta.array()).matrix().norm();
        for (int it = 0; it < 60; ++it) {
            const double lam = 0.5 * (lo + hi);
            double w2 = 0.0;
            for (int i = 0; i < 3; ++i) {
                const double w = sig[i] * beta[i] / (sig[i] * sig[i] + lam);
                w2 += w * w;
            }
            (w2 > 1.0 ? lo : hi) = lam;
        }
        double q = 0.0;
        for (int i = 0; i < 3; ++i) {
            const double w = sig[i] * beta[i] / (sig[i] * sig[i] + hi);
            q += (sig[i] * w - beta[i]) * (sig[i] * w - beta[i]);
        }
        return q;
    };
    constexpr int kScan = 16;
    double best = 1e300;
    int bi = 1;
    for (int i = 1; i < kScan; ++i) {
        const double v = psi(static_cast<double>(i) / kScan);
        if (v <= 1.0)
            return true;
        if (v < best) {
            best = v;
            bi = i;
        }
    }
    double lo = (bi - 1.0) / kScan, hi = (bi + 1.0) / kScan;
    lo = std::max(lo, 1e-9);
    hi = std::min(hi, 1.0 - 1e-9);
    const double g = 0.6180339887498949;
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = psi(x1), f2 = psi(x2);
    for (int it = 0; it < 30; ++it) {
        if (std::min(f1, f2) <= 1.0)
            return true;
        if (f1 < f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = psi(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = psi(x2);
        }
    }
    return std::min(f1, f2) <= 1.0;
}

namespace {

/// |L^{-1} r|^2 for lower-triangular L.
inline double mahalanobis2(const Eigen::Matrix3d& l, const Eigen::Vector3d& r)
{
    const double y0 = r[0] / l(0, 0);
    const double y1 = (r[1] - l(1, 0) * y0) / l(1, 1);
    const double y2 = (r[2] - l(2, 0) * y0 - l(2, 1) * y1) / l(2, 2);
    return y0 * y0 + y1 * y1 + y2 * y2;
}

} // namespace

bool SigmaTube::segmentContains(int j, const Eigen::Vector3d& p) const
{
    const double k2 = mK * mK;
    const Eigen::Vector3d& lo = mSegLo[static_cast<std::size_t>(j)];
    const Eigen::Vector3d& hi = mSegHi[static_cast<std::size_t>(j)];
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any())
        return false;
    const Eigen::Vector3d& c0 = mCentre[static_cast<std::size_t>(j)];
    const Eigen::Vector3d& c1 = mCentre[static_cast<std::size_t>(j) + 1];
    const Eigen::Matrix3d& l0 = mChol[static_cast<std::size_t>(j)];
    const Eigen::Matrix3d& l1 = mChol[static_cast<std::size_t>(j) + 1];
    auto q = [&](double s) {
        const Eigen::Matrix3d l = (1.0 - s) * l0 + s * l1;
        return mahalanobis2(l, p - ((1.0 - s) * c0 + s * c1));
    };
    // Coarse scan of s, then golden-section refinement around the best
    // sample: q(s) is smooth and, for neighbouring ellipsoids, unimodal.
    constexpr int kScan = 8;
    double best = 1e300;
    int bi = 0;
    for (int i = 0; i <= kScan; ++i) {
        const double v = q(static_cast<double>(i) / kScan);
        if (v <= k2)
            return true;
        if (v < best) {
            best = v;
            bi = i;
        }
    }
    double a = std::max(0.0, (bi - 1.0) / kScan), b = std::min(1.0, (bi + 1.0) / kScan);
    const double g = 0.6180339887498949;
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = q(x1), f2 = q(x2);
    for (int it = 0; it < 20; ++it) {
        if (std::min(f1, f2) <= k2)
            return true;
        if (f1 < f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = q(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = q(x2);
        }
    }
    if (std::min(f1, f2) <= k2)
        return true;
    // The swept ellipsoid lies inside the hull; only the exact mode looks
    // at what lies between the two.
    return mMembership == TubeMembership::ConvexHull && hullContains(j, p);
}

bool SigmaTube::contains(const Eigen::Vector3d& p) const
{
    if (mCentre.size() == 1)
        return mahalanobis2(mChol[0], p - mCentre[0]) <= mK * mK;
    for (int j = 0; j < segments(); ++j)
        if (segmentContains(j, p))
            return true;
    return false;
}

void SigmaTube::bounds(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const
{
    lo.setConstant(1e300);
    hi.setConstant(-1e300);
    for (std::size_t j = 0; j < mSegLo.size(); ++j) {
        lo = lo.cwiseMin(mSegLo[j]);
        hi = hi.cwiseMax(mSegHi[j]);
    }
}

void SigmaTube::segmentBounds(int j, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const
{
    lo = mSegLo[static_cast<std::size_t>(j)];
    hi = mSegHi[static_cast<std::size_t>(j)];
}

Ellipsoid SigmaTube::ellipsoid(int j) const
{
    return sigmaEllipsoid(mCentre[static_cast<std::size_t>(j)], mCov[static_cast<std::size_t>(j)], mK);
}

// ============================================================ polygons and slices

bool Polygon2D::contains(const Eigen::Vector2d& p) const
{
    bool in = false;
    const std::size_t n = vertices.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Eigen::Vector2d& a = vertices[i];
        const Eigen::Vector2d& b = vertices[j];
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double x = (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x();
            if (p.x() < x)
                in = !in;
        }
    }
    return in;
}

double Polygon2D::area() const
{
    double s = 0.0;
    const std::size_t n = vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d& a = vertices[i];
        const Eigen::Vector2d& b = vertices[(i + 1) % n];
        s += a.x() * b.y() - b.x() * a.y();
    }
    return 0.5 * s;
}

namespace {

/// Boundary loops of the tube's slice at h over the box [lo, hi] using the
/// segments `segs` only (marching squares), appended to `out`.
void sliceGrid(const SigmaTube& tube, double h, const std::vector<int>& segs, Eigen::Vector2d lo, Eigen::Vector2d hi,
    double resolution, std::vector<Polygon2D>& out)
{
    const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
    const double r = resolution > 0.0 ? resolution : std::max(extent / 150.0, 1e-3);
    // One cell of margin so that every loop closes inside the grid.
    lo.array() -= r;
    hi.array() += r;
    const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / r)) + 1;
    const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / r)) + 1;
    if (static_cast<long long>(nx) * ny > 25'000'000LL)
        throw std::invalid_argument("tubeSlice: resolution too fine for the slice's extent");
    std::vector<char> in(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0);
    for (int iy = 0; iy < ny; ++iy)
        for (int ix = 0; ix < nx; ++ix) {
            const Eigen::Vector3d p(lo.x() + ix * r, lo.y() + iy * r, h);
            for (int j : segs)
                if (tube.segmentContains(j, p)) {
                    in[static_cast<std::size_t>(iy) * nx + ix] = 1;
                    break;
                }
        }
    auto inside = [&](int ix, int iy) {
        return ix >= 0 && iy >= 0 && ix < nx && iy < ny && in[static_cast<std::size_t>(iy) * nx + ix];
    };
    // Marching squares with edge midpoints: each boundary crossing is keyed
    // by its grid edge; segments are chained into closed loops.
    // Edge id: horizontal edge (ix,iy)-(ix+1,iy) -> 2*(iy*nx+ix), vertical -> +1.
    auto hEdge = [&](int ix, int iy) { return 2LL * (static_cast<long long>(iy) * nx + ix); };
    auto vEdge = [&](int ix, int iy) { return 2LL * (static_cast<long long>(iy) * nx + ix) + 1; };
    auto edgePoint = [&](long long e) {
        const long long c = e / 2;
        const int ix = static_cast<int>(c % nx), iy = static_cast<int>(c / nx);
        if (e % 2 == 0)
            return Eigen::Vector2d(lo.x() + (ix + 0.5) * r, lo.y() + iy * r);
        return Eigen::Vector2d(lo.x() + ix * r, lo.y() + (iy + 0.5) * r);
    };
    std::map<long long, std::vector<long long>> adj;
    auto link = [&](long long a, long long b) {
        adj[a].push_back(b);
        adj[b].push_back(a);
    };
    for (int iy = 0; iy + 1 < ny; ++iy)
        for (int ix = 0; ix + 1 < nx; ++ix) {
            const bool a = inside(ix, iy), b = inside(ix + 1, iy), c = inside(ix + 1, iy + 1), d = inside(ix, iy + 1);
            const int code = (a ? 1 : 0) | (b ? 2 : 0) | (c ? 4 : 0) | (d ? 8 : 0);
            if (code == 0 || code == 15)
                continue;
            const long long eb = hEdge(ix, iy), et = hEdge(ix, iy + 1), el = vEdge(ix, iy), er = vEdge(ix + 1, iy);
            switch (code) {
            case 1:
            case 14:
                link(el, eb);
                break;
            case 2:
            case 13:
                link(eb, er);
                break;
            case 4:
            case 11:
                link(er, et);
                break;
            case 8:
            case 7:
                link(et, el);
                break;
            case 3:
            case 12:
                link(el, er);
                break;
            case 6:
            case 9:
                link(eb, et);
                break;
            case 5:
                link(el, et);
                link(eb, er);
                break; // saddle: keep the corners apart
            case 10:
                link(el, eb);
                link(er, et);
                break;
            default:
                break;
            }
        }
    std::map<long long, bool> used;
    for (const auto& [start, _] : adj) {
        if (used[start])
            continue;
        Polygon2D poly;
        long long prev = -1, cur = start;
        for (;;) {
            used[cur] = true;
            poly.vertices.push_back(edgePoint(cur));
            long long next = -1;
            for (long long nb : adj[cur])
                if (nb != prev && !used[nb]) {
                    next = nb;
                    break;
                }
            if (next < 0)
                break;
            prev = cur;
            cur = next;
        }
        if (poly.vertices.size() >= 3)
            out.push_back(std::move(poly));
    }
}

} // namespace

std::vector<Polygon2D> tubeSlice(const SigmaTube& tube, double h, double resolution)
{
    std::vector<Polygon2D> out;
    if (tube.segments() < 1)
        return out;
    // Runs of consecutive segments whose box reaches h (ascent, descent, ...)
    // each get a grid of their own, so a narrow ascent cross-section is
    // resolved as finely as a wide descent one; runs whose boxes overlap
    // share one grid (their union must be traced together).
    struct Group {
        std::vector<int> segs;
        Eigen::Vector2d lo{1e300, 1e300}, hi{-1e300, -1e300};
    };
    std::vector<Group> groups;
    int prev = -2;
    for (int j = 0; j < tube.segments(); ++j) {
        Eigen::Vector3d a, b;
        tube.segmentBounds(j, a, b);
        if (h < a.z() || h > b.z())
            continue;
        if (j != prev + 1 || groups.empty())
            groups.emplace_back();
        Group& g = groups.back();
        g.segs.push_back(j);
        g.lo = g.lo.cwiseMin(a.head<2>());
        g.hi = g.hi.cwiseMax(b.head<2>());
        prev = j;
    }
    auto overlap = [](const Group& x, const Group& y) {
        return !(x.hi.x() < y.lo.x() || y.hi.x() < x.lo.x() || x.hi.y() < y.lo.y() || y.hi.y() < x.lo.y());
    };
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < groups.size() && !merged; ++i)
            for (std::size_t k = i + 1; k < groups.size() && !merged; ++k)
                if (overlap(groups[i], groups[k])) {
                    groups[i].segs.insert(groups[i].segs.end(), groups[k].segs.begin(), groups[k].segs.end());
                    groups[i].lo = groups[i].lo.cwiseMin(groups[k].lo);
                    groups[i].hi = groups[i].hi.cwiseMax(groups[k].hi);
                    groups.erase(groups.begin() + static_cast<long>(k));
                    merged = true;
                }
    }
    for (const Group& g : groups)
        sliceGrid(tube, h, g.segs, g.lo, g.hi, resolution, out);
    return out;
}

// ============================================================ scalar / landing

double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return std::nan("");
    std::sort(v.begin(), v.end());
    const double pos = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(pos));
    const double f = pos - static_cast<double>(i);
    return i + 1 < v.size() ? v[i] + f * (v[i + 1] - v[i]) : v[i];
}

QuantityStats quantityStats(std::vector<double> v)
{
    QuantityStats q;
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
    q.count = static_cast<long>(v.size());
    if (v.empty()) {
        q.mean = q.std = q.min = q.max = q.p05 = q.p50 = q.p95 = std::nan("");
        return q;
    }
    std::sort(v.begin(), v.end());
    double s = 0.0;
    for (double x : v)
        s += x;
    q.mean = s / static_cast<double>(v.size());
    double ss = 0.0;
    for (double x : v)
        ss += (x - q.mean) * (x - q.mean);
    q.std = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
    q.min = v.front();
    q.max = v.back();
    auto pct = [&](double p) {
        const double pos = p / 100.0 * static_cast<double>(v.size() - 1);
        const std::size_t i = static_cast<std::size_t>(std::floor(pos));
        const double f = pos - static_cast<double>(i);
        return i + 1 < v.size() ? v[i] + f * (v[i + 1] - v[i]) : v[i];
    };
    q.p05 = pct(5);
    q.p50 = pct(50);
    q.p95 = pct(95);
    return q;
}

LandingStatistics landingStatistics(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& origin)
{
    LandingStatistics ls;
    ls.count = static_cast<long>(pts.size());
    if (pts.empty())
        return ls;
    for (const auto& p : pts)
        ls.mean += p;
    ls.mean /= static_cast<double>(pts.size());
    for (const auto& p : pts)
        ls.covariance += (p - ls.mean) * (p - ls.mean).transpose();
    if (pts.size() > 1)
        ls.covariance /= static_cast<double>(pts.size() - 1);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(ls.covariance);
    const Eigen::Vector2d major = es.eigenvectors().col(1); // eigenvalues ascending
    double ang = std::atan2(major.y(), major.x()) * 180.0 / M_PI;
    if (ang <= -90.0)
        ang += 180.0;
    if (ang > 90.0)
        ang -= 180.0;
    double az = 90.0 - ang; // bearing of the same axis
    if (az >= 180.0)
        az -= 180.0;
    if (az < 0.0)
        az += 180.0;
    for (double k : {1.0, 2.0, 3.0}) {
        DispersionEllipse e;
        e.k = k;
        e.semiMajor = k * std::sqrt(std::max(0.0, es.eigenvalues()[1]));
        e.semiMinor = k * std::sqrt(std::max(0.0, es.eigenvalues()[0]));
        e.angleDeg = ang;
        e.azimuthDeg = az;
        e.probability = 1.0 - std::exp(-0.5 * k * k);
        ls.ellipses.push_back(e);
    }
    std::vector<double> e, n, r;
    for (const auto& p : pts) {
        e.push_back(p.x());
        n.push_back(p.y());
        r.push_back((p - origin).norm());
    }
    ls.east = quantityStats(e);
    ls.north = quantityStats(n);
    ls.range = quantityStats(r);
    return ls;
}

std::vector<Eigen::Vector2d> landingPoints(const TrackSet& set, const std::string& stage)
{
    std::vector<Eigen::Vector2d> out;
    std::string s = stage;
    for (const Track& t : set.tracks) {
        if (t.points.empty())
            continue;
        if (s.empty())
            s = t.stage;
        if (t.stage == s)
            out.emplace_back(t.points.back().east, t.points.back().north);
    }
    return out;
}

} // namespace simcore
