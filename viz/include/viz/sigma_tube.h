#pragma once
// The k-sigma region around a mean trajectory, as geometry for the viewers:
// a Mahalanobis-distance field whose k-level set is the tube drawn in 3-D,
// cut by constant-altitude planes for the slice charts, and sampled into
// block cells for scenario comparison. Plain C++ (no VTK in this header).
#include <vector>

#include <Eigen/Core>

namespace viz {

/// Plain input of a sigma volume: the mean trajectory and, per mean point,
/// its 3x3 position covariance (m^2), plus the number of standard
/// deviations k of the region (paper: k = 1).
struct SigmaTubeData {
    std::vector<Eigen::Vector3d> mean;       ///< m, ENU from the launch site
    std::vector<Eigen::Matrix3d> covariance; ///< m^2, same length as mean
    double k = 1.0;
};

/// A regular grid of field values (x fastest, then y, then z).
struct FieldGrid {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero(); ///< centre of cell (0,0,0), m
    double spacing = 1.0;                             ///< m
    int nx = 0, ny = 0, nz = 0;
    std::vector<float> values; ///< nx*ny*nz
    float at(int i, int j, int l) const { return values[(static_cast<size_t>(l) * ny + j) * nx + i]; }
};

/// A 2-D closed or open polyline in east/north metres.
using Polyline2D = std::vector<Eigen::Vector2d>;

/// The tube is the union, over consecutive mean points, of the ellipsoids
/// swept between them (mean and Cholesky factor interpolated linearly, the
/// membership rule of simcore::SigmaTube), which lies inside the convex
/// hull of consecutive ellipsoids. This class adds what the viewers need
/// and simcore's membership test does not give: a distance field whose
/// level set is a smooth surface, and its sampling on grids.
class SigmaTube {
public:
    /// `minSigma` (m) is added in quadrature to every covariance so that a
    /// zero-dispersion point (the launch rail) still has a finite tube;
    /// 0 keeps the data as is. Throws std::invalid_argument when mean and
    /// covariance lengths differ, k <= 0 or a value is not finite.
    explicit SigmaTube(const SigmaTubeData& data, double minSigma = 0.0);

    double k() const { return mK; }
    /// Smallest Mahalanobis distance (in standard deviations) of `p` from
    /// any swept ellipsoid's centre, capped at `cap`.
    double distance(const Eigen::Vector3d& p, double cap = 1e9) const;
    bool contains(const Eigen::Vector3d& p) const { return distance(p, mK * 2 + 1) <= mK; }

    /// Axis-aligned bounds of the k-sigma region, m.
    void bounds(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const;

    /// min(distance, cap) on a grid of the given spacing that covers the
    /// region with a margin of two cells. Values are splatted ellipsoid by
    /// ellipsoid (only cells inside each one's bounding box are visited).
    FieldGrid sampleGrid(double spacing, double cap) const;

    /// Centres of the cubic blocks of edge `blockSize` whose centre lies in
    /// the region. Blocks are anchored at the launch site: block (i,j,l)
    /// spans [i*b, (i+1)*b) in each axis, so two scenarios' blocks align.
    std::vector<Eigen::Vector3d> blockCentres(double blockSize) const;

    /// The region's outline at a constant altitude, sampled on a grid of
    /// `spacing` m and contoured at k (polylines, closed where the outline
    /// closes). Empty when the altitude misses the region.
    std::vector<Polyline2D> slice(double altitude, double spacing) const;

private:
    struct Ellipsoid {
        Eigen::Vector3d centre;
        Eigen::Matrix3d inverse;  ///< inverse covariance
        Eigen::Vector3d halfAxis; ///< sqrt of the covariance diagonal (bounding box per sigma)
    };
    FieldGrid splat(const Eigen::Vector3d& origin, double spacing, int nx, int ny, int nz, double cap) const;
    std::vector<Ellipsoid> mParts;
    double mK = 1.0;
};

/// The k-sigma ellipse of a 2-D normal (centre, 2x2 covariance) as a
/// closed polyline of `segments` + 1 points (first repeated last).
Polyline2D ellipseOutline(
    const Eigen::Vector2d& centre, const Eigen::Matrix2d& covariance, double k, int segments = 72);

/// Mean and sample covariance (simcore::landingStatistics) of 2-D landing points; the k-sigma ellipse as a
/// closed polyline of `segments` points. Fewer than 2 points give {}.
Polyline2D landingEllipse(const std::vector<Eigen::Vector2d>& points, double k, int segments = 72);

} // namespace viz
