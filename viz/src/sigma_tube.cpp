#include "viz/sigma_tube.h"

#include "simcore/statistics/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <vtkCellArray.h>
#include <vtkContourFilter.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStripper.h>

namespace viz {

namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Smallest standard deviation of a covariance (sqrt of its least eigenvalue).
double minSigmaOf(const Eigen::Matrix3d& c)
{
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c, Eigen::EigenvaluesOnly);
    return std::sqrt(std::max(0.0, es.eigenvalues()(0)));
}

} // namespace

SigmaTube::SigmaTube(const SigmaTubeData& data, double minSigma) : mK(data.k)
{
    if (data.mean.size() != data.covariance.size())
        throw std::invalid_argument("sigma tube: " + std::to_string(data.mean.size()) + " mean points but " +
            std::to_string(data.covariance.size()) + " covariance blocks");
    if (!(data.k > 0.0) || !std::isfinite(data.k))
        throw std::invalid_argument("sigma tube: k must be a positive number of standard deviations");
    if (data.mean.empty())
        return;

    const Eigen::Matrix3d floor = Eigen::Matrix3d::Identity() * (minSigma * minSigma);
    std::vector<Eigen::Matrix3d> cov(data.covariance.size());
    for (size_t i = 0; i < cov.size(); ++i) {
        if (!finite(data.mean[i]) || !data.covariance[i].allFinite())
            throw std::invalid_argument(
                "sigma tube: mean point " + std::to_string(i) + " or its covariance is not finite");
        // Symmetrise: the statistics may hand over round-off asymmetry.
        cov[i] = 0.5 * (data.covariance[i] + data.covariance[i].transpose()) + floor;
    }

    auto addPart = [this](const Eigen::Vector3d& c, const Eigen::Matrix3d& s) {
        // A singular block (no dispersion along some axis) cannot be inverted:
        // lift it by a millimetre so that the region keeps zero width there.
        Eigen::Matrix3d m = s;
        if (minSigmaOf(m) < 1e-3)
            m += Eigen::Matrix3d::Identity() * 1e-6;
        Ellipsoid e;
        e.centre = c;
        e.inverse = m.inverse();
        e.halfAxis = m.diagonal().cwiseMax(0.0).cwiseSqrt();
        mParts.push_back(e);
    };

    // Interpolate Cholesky factors, as simcore::SigmaTube's membership test
    // does, so that the drawn surface is the region the statistics count.
    std::vector<Eigen::Matrix3d> chol(cov.size());
    for (size_t i = 0; i < cov.size(); ++i) {
        Eigen::LLT<Eigen::Matrix3d> llt(cov[i] + Eigen::Matrix3d::Identity() * 1e-9);
        chol[i] = llt.info() == Eigen::Success ? Eigen::Matrix3d(llt.matrixL())
                                               : Eigen::Matrix3d(Eigen::Matrix3d::Identity() * 1e-3);
    }
    addPart(data.mean[0], cov[0]);
    for (size_t i = 1; i < data.mean.size(); ++i) {
        // Enough intermediate ellipsoids that consecutive ones overlap by at
        // least half their smallest k-sigma radius; the cap bounds the cost
        // where the dispersion is tiny (near the rail).
        const double step = (data.mean[i] - data.mean[i - 1]).norm();
        const double r = mK * std::max(1e-3, std::min(minSigmaOf(cov[i]), minSigmaOf(cov[i - 1])));
        const int n = std::clamp(static_cast<int>(std::ceil(step / (0.5 * r))), 1, 48);
        for (int s = 1; s <= n; ++s) {
            const double t = static_cast<double>(s) / n;
            const Eigen::Matrix3d l = (1 - t) * chol[i - 1] + t * chol[i];
            addPart((1 - t) * data.mean[i - 1] + t * data.mean[i], l * l.transpose());
        }
    }
}

double SigmaTube::distance(const Eigen::Vector3d& p, double cap) const
{
    double best2 = cap * cap;
    for (const Ellipsoid& e : mParts) {
        const Eigen::Vector3d d = p - e.centre;
        // Cheap reject by the bounding box of the ellipsoid at the current best.
        const double b = std::sqrt(best2);
        if (std::abs(d.x()) > b * e.halfAxis.x() || std::abs(d.y()) > b * e.halfAxis.y() ||
            std::abs(d.z()) > b * e.halfAxis.z())
            continue;
        best2 = std::min(best2, d.dot(e.inverse * d));
    }
    return std::sqrt(best2);
}

void SigmaTube::bounds(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const
{
    Eigen::Vector3d a = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
    Eigen::Vector3d b = -a;
    for (const Ellipsoid& e : mParts) {
        a = a.cwiseMin(e.centre - mK * e.halfAxis);
        b = b.cwiseMax(e.centre + mK * e.halfAxis);
    }
    if (mParts.empty())
        a = b = Eigen::Vector3d::Zero();
    *lo = a;
    *hi = b;
}

FieldGrid SigmaTube::splat(const Eigen::Vector3d& origin, double spacing, int nx, int ny, int nz, double cap) const
{
    FieldGrid g;
    g.origin = origin;
    g.spacing = spacing;
    g.nx = nx;
    g.ny = ny;
    g.nz = nz;
    g.values.assign(static_cast<size_t>(nx) * ny * nz, static_cast<float>(cap));
    for (const Ellipsoid& e : mParts) {
        const Eigen::Vector3d r = cap * e.halfAxis;
        const Eigen::Vector3d a = (e.centre - r - origin) / spacing;
        const Eigen::Vector3d b = (e.centre + r - origin) / spacing;
        const int i0 = std::max(0, static_cast<int>(std::floor(a.x()))),
                  i1 = std::min(nx - 1, static_cast<int>(std::ceil(b.x())));
        const int j0 = std::max(0, static_cast<int>(std::floor(a.y()))),
                  j1 = std::min(ny - 1, static_cast<int>(std::ceil(b.y())));
        const int l0 = std::max(0, static_cast<int>(std::floor(a.z()))),
                  l1 = std::min(nz - 1, static_cast<int>(std::ceil(b.z())));
        for (int l = l0; l <= l1; ++l)
            for (int j = j0; j <= j1; ++j) {
                float* row = &g.values[(static_cast<size_t>(l) * ny + j) * nx];
                for (int i = i0; i <= i1; ++i) {
                    const Eigen::Vector3d d = origin + Eigen::Vector3d(i, j, l) * spacing - e.centre;
                    const float v = static_cast<float>(std::sqrt(d.dot(e.inverse * d)));
                    if (v < row[i])
                        row[i] = v;
                }
            }
    }
    return g;
}

FieldGrid SigmaTube::sampleGrid(double spacing, double cap) const
{
    if (!(spacing > 0.0))
        throw std::invalid_argument("sigma tube: grid spacing must be positive");
    if (mParts.empty())
        return FieldGrid{};
    Eigen::Vector3d lo, hi;
    bounds(&lo, &hi);
    // Cap the extent so that the grid fits in memory whatever the data:
    // beyond 400 cells per axis the spacing grows instead.
    const Eigen::Vector3d ext = hi - lo;
    if (ext.maxCoeff() / spacing > 400.0)
        spacing = ext.maxCoeff() / 400.0;
    return splat(lo - Eigen::Vector3d::Constant(2 * spacing), spacing,
        static_cast<int>(std::ceil(ext.x() / spacing)) + 5, static_cast<int>(std::ceil(ext.y() / spacing)) + 5,
        static_cast<int>(std::ceil(ext.z() / spacing)) + 5, cap);
}

std::vector<Eigen::Vector3d> SigmaTube::blockCentres(double b) const
{
    if (!(b > 0.0))
        throw std::invalid_argument("sigma tube: block size must be positive");
    std::vector<Eigen::Vector3d> out;
    if (mParts.empty())
        return out;
    Eigen::Vector3d lo, hi;
    bounds(&lo, &hi);
    const Eigen::Vector3i a = (lo / b).array().floor().cast<int>();
    const Eigen::Vector3i z = (hi / b).array().floor().cast<int>();
    const Eigen::Vector3i n = z - a + Eigen::Vector3i::Ones();
    if (static_cast<double>(n.x()) * n.y() * n.z() > 2.0e8)
        throw std::invalid_argument("sigma tube: block size " + std::to_string(b) + " m gives too many blocks");
    // The field sampled exactly at the block centres.
    const FieldGrid g =
        splat((a.cast<double>() + Eigen::Vector3d::Constant(0.5)) * b, b, n.x(), n.y(), n.z(), mK + 1.0);
    for (int l = 0; l < g.nz; ++l)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i)
                if (g.at(i, j, l) <= mK)
                    out.push_back(g.origin + Eigen::Vector3d(i, j, l) * b);
    return out;
}

std::vector<Polyline2D> SigmaTube::slice(double altitude, double spacing) const
{
    std::vector<Polyline2D> out;
    if (mParts.empty() || !(spacing > 0.0))
        return out;
    Eigen::Vector3d lo, hi;
    bounds(&lo, &hi);
    if (altitude < lo.z() || altitude > hi.z())
        return out;
    // A 2-D field on the plane: for each ellipsoid that reaches the plane,
    // splat its distance into the cells of its bounding rectangle.
    const Eigen::Vector2d ext = (hi - lo).head<2>();
    if (std::max(ext.x(), ext.y()) / spacing > 800.0)
        spacing = std::max(ext.x(), ext.y()) / 800.0;
    const Eigen::Vector2d origin = lo.head<2>() - Eigen::Vector2d::Constant(2 * spacing);
    const int nx = static_cast<int>(std::ceil(ext.x() / spacing)) + 5;
    const int ny = static_cast<int>(std::ceil(ext.y() / spacing)) + 5;
    const float cap = static_cast<float>(mK + 1.0);
    std::vector<float> f(static_cast<size_t>(nx) * ny, cap);
    for (const Ellipsoid& e : mParts) {
        if (std::abs(altitude - e.centre.z()) > cap * e.halfAxis.z())
            continue;
        const Eigen::Vector2d r = cap * e.halfAxis.head<2>();
        const int i0 = std::max(0, static_cast<int>(std::floor((e.centre.x() - r.x() - origin.x()) / spacing)));
        const int i1 = std::min(nx - 1, static_cast<int>(std::ceil((e.centre.x() + r.x() - origin.x()) / spacing)));
        const int j0 = std::max(0, static_cast<int>(std::floor((e.centre.y() - r.y() - origin.y()) / spacing)));
        const int j1 = std::min(ny - 1, static_cast<int>(std::ceil((e.centre.y() + r.y() - origin.y()) / spacing)));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                const Eigen::Vector3d d(origin.x() + i * spacing - e.centre.x(),
                    origin.y() + j * spacing - e.centre.y(), altitude - e.centre.z());
                const float v = static_cast<float>(std::sqrt(d.dot(e.inverse * d)));
                float& c = f[static_cast<size_t>(j) * nx + i];
                if (v < c)
                    c = v;
            }
    }

    auto img = vtkSmartPointer<vtkImageData>::New();
    img->SetDimensions(nx, ny, 1);
    img->SetOrigin(origin.x(), origin.y(), 0.0);
    img->SetSpacing(spacing, spacing, 1.0);
    auto arr = vtkSmartPointer<vtkFloatArray>::New();
    arr->SetName("distance");
    arr->SetNumberOfValues(static_cast<vtkIdType>(f.size()));
    for (size_t i = 0; i < f.size(); ++i)
        arr->SetValue(static_cast<vtkIdType>(i), f[i]);
    img->GetPointData()->SetScalars(arr);
    auto contour = vtkSmartPointer<vtkContourFilter>::New();
    contour->SetInputData(img);
    contour->SetValue(0, mK);
    auto strip = vtkSmartPointer<vtkStripper>::New();
    strip->SetInputConnection(contour->GetOutputPort());
    strip->JoinContiguousSegmentsOn();
    strip->Update();
    vtkPolyData* pd = strip->GetOutput();
    vtkCellArray* lines = pd->GetLines();
    lines->InitTraversal();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    while (lines->GetNextCell(n, ids)) {
        Polyline2D pl;
        pl.reserve(static_cast<size_t>(n));
        for (vtkIdType i = 0; i < n; ++i) {
            double p[3];
            pd->GetPoint(ids[i], p);
            pl.emplace_back(p[0], p[1]);
        }
        if (pl.size() >= 2)
            out.push_back(std::move(pl));
    }
    return out;
}

Polyline2D ellipseOutline(const Eigen::Vector2d& m, const Eigen::Matrix2d& cov, double k, int segments)
{
    Polyline2D out;
    if (segments < 3 || !cov.allFinite() || !m.allFinite())
        return out;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(0.5 * (cov + cov.transpose()));
    const Eigen::Vector2d sd = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    for (int i = 0; i <= segments; ++i) {
        const double a = 2.0 * 3.14159265358979323846 * i / segments;
        out.push_back(
            m + k * (es.eigenvectors().col(0) * sd(0) * std::cos(a) + es.eigenvectors().col(1) * sd(1) * std::sin(a)));
    }
    return out;
}

Polyline2D landingEllipse(const std::vector<Eigen::Vector2d>& points, double k, int segments)
{
    if (points.size() < 2)
        return {};
    // simcore's landing statistics (sample covariance, n - 1): the ellipse
    // drawn is the one the summaries report.
    const simcore::LandingStatistics ls = simcore::landingStatistics(points);
    return ellipseOutline(ls.mean, ls.covariance, k, segments);
}

} // namespace viz
