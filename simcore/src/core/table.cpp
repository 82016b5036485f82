#include "simcore/core/table.h"

#include <algorithm>

namespace simcore {

std::size_t findInterval(const std::vector<double>& x, double xq)
{
    const std::size_t n = x.size();
    if (n < 2 || xq <= x.front())
        return 0;
    if (xq >= x[n - 2])
        return n - 2;
    auto it = std::upper_bound(x.begin(), x.end(), xq);
    return static_cast<std::size_t>(it - x.begin()) - 1;
}

double Table1D::eval(double xq) const
{
    const std::size_t n = y.size();
    if (n == 0)
        return 0.0;
    if (n == 1 || xq <= x.front())
        return y.front();
    if (xq >= x.back())
        return y.back();
    const std::size_t i = findInterval(x, xq);
    const double f = (xq - x[i]) / (x[i + 1] - x[i]);
    return y[i] + f * (y[i + 1] - y[i]);
}

double Table1D::eval(double xq, std::size_t* hint) const
{
    const std::size_t n = y.size();
    if (n == 0)
        return 0.0;
    if (n == 1 || xq <= x.front())
        return y.front();
    if (xq >= x.back())
        return y.back();
    std::size_t i = *hint < n - 1 ? *hint : 0;
    // Walk from the hint: consecutive queries in a flight move by at most a
    // few intervals, so this is usually O(1).
    while (i + 1 < n - 1 && xq >= x[i + 1])
        ++i;
    while (i > 0 && xq < x[i])
        --i;
    *hint = i;
    const double f = (xq - x[i]) / (x[i + 1] - x[i]);
    return y[i] + f * (y[i + 1] - y[i]);
}

double Table2D::eval(double xq, double yq) const
{
    const std::size_t nx = x.size(), ny = y.size();
    if (z.empty())
        return 0.0;
    auto axis = [](const std::vector<double>& a, double q, std::size_t& i, double& f) {
        if (a.size() < 2 || q <= a.front()) {
            i = 0;
            f = 0.0;
            return;
        }
        if (q >= a.back()) {
            i = a.size() - 2;
            f = 1.0;
            return;
        }
        i = findInterval(a, q);
        f = (q - a[i]) / (a[i + 1] - a[i]);
    };
    std::size_t i = 0, j = 0;
    double fx = 0.0, fy = 0.0;
    axis(x, xq, i, fx);
    axis(y, yq, j, fy);
    const std::size_t i1 = nx > 1 ? i + 1 : i, j1 = ny > 1 ? j + 1 : j;
    const double z00 = z[i * ny + j], z01 = z[i * ny + j1];
    const double z10 = z[i1 * ny + j], z11 = z[i1 * ny + j1];
    return (1 - fx) * ((1 - fy) * z00 + fy * z01) + fx * ((1 - fy) * z10 + fy * z11);
}

} // namespace simcore
