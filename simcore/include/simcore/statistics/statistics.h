#pragma once
// Trajectory statistics of an ensemble (the paper's section II.D, done with
// the corrections listed in docs/statistics.md):
//  1. time-cue alignment: every track's time is stretched per flight phase
//     so that its phase changes fall at the nominal track's normalised times,
//     then it is resampled at M points tau_j = j / (M - 1) (the 3M vector);
//  2. per-point mean and 3x3 covariance (population /N and sample /(N-1)),
//     each block made positive definite by an eigenvalue floor;
//  3. k-sigma ellipsoids and the sigma tube; landing dispersion ellipses and
//     percentiles; multi-modal detection (clusters); safety probabilities.
// Voxel grids and scenario comparison (Table 5) are in voxel.h.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "simcore/ensemble/ensemble.h"

namespace simcore {

struct EnsembleResult;

// ------------------------------------------------------------ alignment

struct AlignmentOptions {
    int points = 100;   ///< M, resampled points per track (>= 2)
    std::string stage;  ///< ID_STAGE_STR to analyse; "" = the nominal's first track's stage
    int nominalRun = 0; ///< the run whose phase times set the cues (missing -> first track)
};

/// All tracks of one stage, aligned and resampled.
struct AlignedEnsemble {
    int points = 0; ///< M
    std::string stage;
    std::vector<double> tau;      ///< M normalised times
    std::vector<double> phaseTau; ///< the nominal's phase boundaries (normalised; first 0, last 1)
    std::vector<int> runs;        ///< run id of each row
    /// N x 3M, row n = [x_0..x_{M-1}, y_0..y_{M-1}, z_0..z_{M-1}] (the paper's v hat):
    /// x east, y north, z altitude, m.
    Eigen::MatrixXd data;
    long size() const { return static_cast<long>(data.rows()); }
    Eigen::Vector3d point(long n, int j) const { return {data(n, j), data(n, points + j), data(n, 2 * points + j)}; }
};

/// Align and resample. Tracks with fewer than 2 points are skipped. A track
/// with a different number of phases than the nominal is aligned on the
/// phase changes they share, its remaining time stretched over the rest.
/// Throws std::invalid_argument if no track of the stage exists.
AlignedEnsemble alignTracks(const TrackSet& set, const AlignmentOptions& opt = {});

// ------------------------------------------------------------ moments

struct StatisticsOptions {
    bool sampleCovariance = false;    ///< tubes from the sample (/(N-1)) instead of the population (/N) covariance
    bool fullCovariance = false;      ///< also compute the 3M x 3M covariance (costly for large N)
    double eigenFloor = 1e-4;         ///< m^2: every block eigenvalue is at least this ...
    double relativeEigenFloor = 1e-9; ///< ... plus this times the block's largest eigenvalue
};

struct TrajectoryStatistics {
    int points = 0;
    long count = 0; ///< N
    std::vector<double> tau;
    std::vector<double> phaseTau;
    std::vector<Eigen::Vector3d> mean;                 ///< M (east, north, altitude)
    std::vector<Eigen::Matrix3d> populationCovariance; ///< M blocks, /N, raw
    std::vector<Eigen::Matrix3d> sampleCovariance;     ///< M blocks, /(N-1), raw (zero if N < 2)
    std::vector<Eigen::Matrix3d>
        covariance; ///< M blocks used for ellipsoids: the chosen one, eigenvalue-floored (positive definite)
    Eigen::MatrixXd fullCovariance; ///< 3M x 3M population covariance, if asked
};

TrajectoryStatistics computeStatistics(const AlignedEnsemble& a, const StatisticsOptions& opt = {});
/// Convenience: align + statistics.
TrajectoryStatistics trajectoryStatistics(
    const TrackSet& set, const AlignmentOptions& al = {}, const StatisticsOptions& opt = {});

/// Symmetrise and raise eigenvalues to max(lambda, floor + rel * lambda_max).
Eigen::Matrix3d makePositiveDefinite(const Eigen::Matrix3d& c, double floor, double rel);

// ------------------------------------------------------------ ellipsoids and the tube

/// { c + k L u : |u| <= 1 },  L L^T = covariance.
struct Ellipsoid {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d radii = Eigen::Vector3d::Zero();    ///< k sqrt(eigenvalues), ascending
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); ///< columns: unit principal directions
    bool contains(const Eigen::Vector3d& p) const;
};
Ellipsoid sigmaEllipsoid(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov, double k);

/// How SigmaTube decides membership of a point (docs/statistics.md).
enum class TubeMembership {
    /// p is inside if, for some consecutive pair (j, j+1) and some s in
    /// [0, 1], it lies in the ellipsoid of centre (1-s) mu_j + s mu_{j+1}
    /// and Cholesky factor (1-s) L_j + s L_{j+1}, scaled by k. That swept
    /// ellipsoid is contained in the convex hull of the two ellipsoids and
    /// equals it when neighbouring ellipsoids have the same shape. Fast.
    Swept,
    /// The convex hull of each consecutive pair exactly: p is inside if it
    /// lies in (1-s) E_j + s E_{j+1} (Minkowski sum) for some s, decided by
    /// a trust-region solve per s and a search over s. Slower; a superset
    /// of Swept.
    ConvexHull
};

/// The k-sigma tube around the mean track: the union over consecutive
/// points of their ellipsoids' hulls, tested as `membership` says.
class SigmaTube {
public:
    SigmaTube() = default;
    SigmaTube(const TrajectoryStatistics& st, double k, TubeMembership membership = TubeMembership::Swept);
    TubeMembership membership() const { return mMembership; }

    bool contains(const Eigen::Vector3d& p) const;
    /// Membership against segment j only (points j, j+1).
    bool segmentContains(int j, const Eigen::Vector3d& p) const;
    int segments() const { return static_cast<int>(mCentre.size()) - 1; }
    double k() const { return mK; }
    /// Axis-aligned bounds of the whole tube / of segment j.
    void bounds(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;
    void segmentBounds(int j, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;
    Ellipsoid ellipsoid(int j) const;

private:
    bool hullContains(int j, const Eigen::Vector3d& p) const;

    double mK = 1.0;
    TubeMembership mMembership = TubeMembership::Swept;
    std::vector<Eigen::Vector3d> mCentre;
    /// Per segment, for the exact hull: SVD of G = L_{j+1}^{-1} L_j (U and
    /// singular values), U^T L_{j+1}^{-1} (mu_{j+1} - mu_j), and the radius
    /// of the largest end ellipsoid (capsule pre-test).
    std::vector<Eigen::Matrix3d> mHullU;
    std::vector<Eigen::Vector3d> mHullSigma, mHullE;
    std::vector<double> mHullRadius;
    std::vector<Eigen::Matrix3d> mChol; ///< lower Cholesky factors
    std::vector<Eigen::Matrix3d> mCov;
    std::vector<Eigen::Vector3d> mSegLo, mSegHi;
};

/// A closed polygon in the east-north plane (first vertex not repeated).
struct Polygon2D {
    std::vector<Eigen::Vector2d> vertices;
    bool contains(const Eigen::Vector2d& p) const; ///< even-odd rule
    double area() const;                           ///< signed (counter-clockwise positive)
};

/// Constant-altitude slice of the tube: its boundary as closed loops
/// (marching squares on a grid of `resolution` m; 0 = 1/150 of the slice's
/// extent). Empty if the tube does not reach `altitude`.
std::vector<Polygon2D> tubeSlice(const SigmaTube& tube, double altitude, double resolution = 0.0);

// ------------------------------------------------------------ scalar and landing statistics

struct QuantityStats {
    long count = 0;
    double mean = 0.0, std = 0.0; ///< std: sample (N-1)
    double min = 0.0, max = 0.0;
    double p05 = 0.0, p50 = 0.0, p95 = 0.0;
};
/// Percentiles by linear interpolation between order statistics (type 7).
QuantityStats quantityStats(std::vector<double> v);
double percentile(std::vector<double> v, double p); ///< p in [0, 100]

struct DispersionEllipse {
    double k = 1.0;                          ///< sigmas (Mahalanobis radius)
    double semiMajor = 0.0, semiMinor = 0.0; ///< m
    double angleDeg = 0.0;                   ///< major axis from east, counter-clockwise (towards north), in (-90, 90]
    double azimuthDeg = 0.0;                 ///< the same axis as a bearing: clockwise from north, in [0, 180)
    double probability = 0.0;                ///< 1 - exp(-k^2/2): share of a 2-D normal inside
};

struct LandingStatistics {
    long count = 0;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();       ///< east, north
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero(); ///< sample (N-1)
    std::vector<DispersionEllipse> ellipses;              ///< k = 1, 2, 3
    QuantityStats east, north;
    QuantityStats range; ///< distance from the `origin`, m
};
LandingStatistics landingStatistics(
    const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& origin = Eigen::Vector2d::Zero());
/// Landing points (last point) of the tracks of one stage ("" = first stage seen).
std::vector<Eigen::Vector2d> landingPoints(const TrackSet& set, const std::string& stage = {});

// ------------------------------------------------------------ clusters

struct ClusterOptions {
    int maxClusters = 4;
    double separation = 4.0;   ///< Ashman's D needed to split (modes ~D sigmas apart)
    double minFraction = 0.01; ///< a cluster holds at least this share (and 3 tracks)
    int pcaDimensions = 6;
};
struct Cluster {
    std::vector<int> runs;                  ///< run ids
    std::vector<long> rows;                 ///< rows of the AlignedEnsemble
    std::vector<Eigen::Vector3d> meanTrack; ///< M points
};
struct ClusterResult {
    std::vector<Cluster> clusters; ///< largest first; one cluster = not multi-modal
    bool multiModal() const { return clusters.size() > 1; }
};
/// Bisecting k-means on PCA-reduced aligned tracks: a cluster is split in
/// two while the two halves' Ashman's D along the line joining their centres
/// exceeds `separation` and both halves are big enough.
ClusterResult findClusters(const AlignedEnsemble& a, const ClusterOptions& opt = {});

// ------------------------------------------------------------ safety

struct ProbabilityEstimate {
    long hits = 0, total = 0;
    double p = 0.0;               ///< hits / total
    double low = 0.0, high = 0.0; ///< Wilson score interval
    double confidence = 0.95;
};
/// Wilson score interval for `hits` of `total` at the given confidence.
ProbabilityEstimate wilsonInterval(long hits, long total, double confidence = 0.95);

struct SafetyReport {
    std::vector<ProbabilityEstimate> insideZone; ///< per user polygon: landing inside
    ProbabilityEstimate insideAnyZone;           ///< inside at least one
    ProbabilityEstimate outsideRecovery;         ///< landing outside the recovery area (total = 0 if none given)
};
SafetyReport safetyReport(const std::vector<Eigen::Vector2d>& landings, const std::vector<Polygon2D>& zones,
    const Polygon2D* recoveryArea = nullptr, double confidence = 0.95);

} // namespace simcore
