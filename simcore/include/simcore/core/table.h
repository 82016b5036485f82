#pragma once
// Interpolation tables used by every physical model. Lookups are linear,
// clamped at both ends (hold the first / last value), allocation-free.
#include <cstddef>
#include <vector>

namespace simcore {

/// y(x), x strictly increasing. One point = a constant. Empty = invalid.
struct Table1D {
    std::vector<double> x;
    std::vector<double> y;

    Table1D() = default;
    Table1D(std::vector<double> xs, std::vector<double> ys) : x(std::move(xs)), y(std::move(ys)) {}
    static Table1D constant(double v) { return Table1D({0.0}, {v}); }

    bool empty() const { return y.empty(); }
    std::size_t size() const { return y.size(); }
    /// Linear interpolation, clamped outside [x.front(), x.back()].
    double eval(double xq) const;
    /// Same, starting the search from *hint (updated); for monotone sweeps.
    double eval(double xq, std::size_t* hint) const;
    /// Multiply every y by s.
    void scale(double s)
    {
        for (double& v : y)
            v *= s;
    }
};

/// z(x, y) on a rectangular grid, z stored row-major: z[i * y.size() + j]
/// is the value at (x[i], y[j]). Bilinear, clamped.
struct Table2D {
    std::vector<double> x;
    std::vector<double> y;
    std::vector<double> z;

    bool empty() const { return z.empty(); }
    double eval(double xq, double yq) const;
};

/// Index i with x[i] <= xq < x[i+1], clamped to [0, n-2]; n >= 2.
std::size_t findInterval(const std::vector<double>& x, double xq);

} // namespace simcore
