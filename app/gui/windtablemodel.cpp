#include "windtablemodel.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "document.h"

namespace app {

namespace {

std::vector<double>* column(simcore::WindProfile& w, int c)
{
    switch (c) {
    case WindTableModel::Altitude:
        return &w.altitude;
    case WindTableModel::East:
        return &w.east;
    case WindTableModel::North:
        return &w.north;
    default:
        return &w.up;
    }
}

/// Keep the levels in increasing altitude (the core interpolates on it).
void sortLevels(simcore::WindProfile& w)
{
    const std::size_t n = w.altitude.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return w.altitude[a] < w.altitude[b]; });
    auto permute = [&](std::vector<double>& v) {
        if (v.size() != n)
            return;
        std::vector<double> out(n);
        for (std::size_t i = 0; i < n; ++i)
            out[i] = v[order[i]];
        v = std::move(out);
    };
    permute(w.altitude);
    permute(w.east);
    permute(w.north);
    permute(w.up);
    permute(w.density);
    permute(w.temperature);
}

/// Make the optional columns as long as the altitude column.
void padColumns(simcore::WindProfile& w)
{
    const std::size_t n = w.altitude.size();
    w.east.resize(n, 0.0);
    w.north.resize(n, 0.0);
    w.up.resize(n, 0.0);
}

} // namespace

WindTableModel::WindTableModel(Document* doc, QObject* parent) : QAbstractTableModel(parent), mDoc(doc)
{
    auto reset = [this] {
        beginResetModel();
        endResetModel();
    };
    connect(doc, &Document::windChanged, this, reset);
}

int WindTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(mDoc->wind().altitude.size());
}

int WindTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant WindTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || (role != Qt::DisplayRole && role != Qt::EditRole))
        return {};
    simcore::WindProfile w = mDoc->wind();
    padColumns(w);
    const double v = (*column(w, index.column()))[std::size_t(index.row())];
    if (role == Qt::EditRole)
        return v;
    return QString::number(v, 'f', index.column() == Altitude ? 1 : 2);
}

bool WindTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (!index.isValid() || role != Qt::EditRole)
        return false;
    bool ok = false;
    const double v = value.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return false;
    simcore::WindProfile w = mDoc->wind();
    padColumns(w);
    if (index.column() == Altitude) {
        if (v < 0.0)
            return false;
        for (std::size_t i = 0; i < w.altitude.size(); ++i)
            if (int(i) != index.row() && w.altitude[i] == v)
                return false; // two levels at one altitude
    }
    (*column(w, index.column()))[std::size_t(index.row())] = v;
    sortLevels(w);
    mDoc->setWind(w, tr("Edit wind level"));
    return true;
}

QVariant WindTableModel::headerData(int section, Qt::Orientation o, int role) const
{
    if (o == Qt::Vertical) {
        if (role == Qt::DisplayRole)
            return section + 1;
        return {};
    }
    if (role == Qt::DisplayRole) {
        switch (section) {
        case Altitude:
            return tr("Altitude (m)");
        case East:
            return tr("East (m/s)");
        case North:
            return tr("North (m/s)");
        case Up:
            return tr("Vertical (m/s)");
        }
    } else if (role == Qt::ToolTipRole) {
        switch (section) {
        case Altitude:
            return tr("Altitude above the launch site, metres");
        case East:
            return tr("Eastward component of the vector the wind blows FROM, m/s");
        case North:
            return tr("Northward component of the vector the wind blows FROM, m/s");
        case Up:
            return tr("Vertical component, m/s");
        }
    }
    return {};
}

Qt::ItemFlags WindTableModel::flags(const QModelIndex& index) const
{
    return QAbstractTableModel::flags(index) | Qt::ItemIsEditable;
}

void WindTableModel::insertLevel(int row)
{
    simcore::WindProfile w = mDoc->wind();
    padColumns(w);
    const int n = int(w.altitude.size());
    if (row < 0 || row >= n)
        row = n - 1;
    double alt = 0.0, e = 0.0, no = 0.0, up = 0.0;
    if (n > 0) {
        const auto r = std::size_t(row);
        if (row + 1 < n) {
            alt = 0.5 * (w.altitude[r] + w.altitude[r + 1]);
            e = 0.5 * (w.east[r] + w.east[r + 1]);
            no = 0.5 * (w.north[r] + w.north[r + 1]);
            up = 0.5 * (w.up[r] + w.up[r + 1]);
        } else {
            alt = w.altitude[r] + 500.0;
            e = w.east[r];
            no = w.north[r];
            up = w.up[r];
        }
    }
    const auto at = std::size_t(row + 1);
    w.altitude.insert(w.altitude.begin() + long(at), alt);
    w.east.insert(w.east.begin() + long(at), e);
    w.north.insert(w.north.begin() + long(at), no);
    w.up.insert(w.up.begin() + long(at), up);
    // Density / temperature columns no longer match: drop them (the
    // atmosphere model supplies both).
    w.density.clear();
    w.temperature.clear();
    mDoc->setWind(w, tr("Add wind level"));
}

void WindTableModel::removeLevel(int row)
{
    simcore::WindProfile w = mDoc->wind();
    padColumns(w);
    if (row < 0 || row >= int(w.altitude.size()))
        return;
    const long r = row;
    w.altitude.erase(w.altitude.begin() + r);
    w.east.erase(w.east.begin() + r);
    w.north.erase(w.north.begin() + r);
    w.up.erase(w.up.begin() + r);
    w.density.clear();
    w.temperature.clear();
    mDoc->setWind(w, tr("Remove wind level"));
}

} // namespace app
