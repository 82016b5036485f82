#include "motordialog.h"

#include "chartutil.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QSplitter>
#include <QTableWidget>
#include <QValueAxis>
#include <QVBoxLayout>
#include <cmath>
#include <set>

#include "designer/motors/motor.h"

namespace app {

MotorDialog::MotorDialog(const designer::MotorDatabase& db, QWidget* parent) : QDialog(parent), mDb(db)
{
    setObjectName("motorDialog");
    setWindowTitle(tr("Choose a motor"));
    auto* layout = new QVBoxLayout(this);
    auto* filters = new QHBoxLayout;
    mSearch = new QLineEdit;
    mSearch->setObjectName("motorSearch");
    mSearch->setPlaceholderText(tr("Search designation…"));
    mSearch->setToolTip(tr("Part of the designation, e.g. C6 or K660"));
    mManufacturer = new QComboBox;
    mManufacturer->setObjectName("motorManufacturer");
    mManufacturer->setToolTip(tr("Manufacturer"));
    mDiameter = new QComboBox;
    mDiameter->setObjectName("motorDiameter");
    mDiameter->setToolTip(tr("Motor diameter, mm"));
    mClass = new QComboBox;
    mClass->setObjectName("motorClass");
    mClass->setToolTip(tr("Impulse class (NAR/CAR)"));
    std::set<std::string> mfr;
    std::set<int> dia;
    std::vector<std::string> classes;
    for (const auto& m : db.motors()) {
        mfr.insert(m.manufacturer);
        dia.insert(int(std::lround(m.curve.diameter * 1000)));
        if (std::find(classes.begin(), classes.end(), m.impulseClass) == classes.end())
            classes.push_back(m.impulseClass);
    }
    std::sort(classes.begin(), classes.end(), [](const std::string& a, const std::string& b) {
        // Fractional classes first, then by letter.
        auto rank = [](const std::string& c) { return c.find('/') != std::string::npos ? std::string("0") + c : c; };
        if (a.size() != b.size() && a.find('/') == std::string::npos && b.find('/') == std::string::npos)
            return a.size() < b.size();
        return rank(a) < rank(b);
    });
    mManufacturer->addItem(tr("All manufacturers"));
    for (const auto& m : mfr)
        mManufacturer->addItem(QString::fromStdString(m));
    mDiameter->addItem(tr("All diameters"), 0);
    for (int d : dia)
        mDiameter->addItem(tr("%1 mm").arg(d), d);
    mClass->addItem(tr("All classes"));
    for (const auto& c : classes)
        mClass->addItem(QString::fromStdString(c));
    filters->addWidget(mSearch, 1);
    filters->addWidget(mManufacturer);
    filters->addWidget(mDiameter);
    filters->addWidget(mClass);
    layout->addLayout(filters);

    auto* split = new QSplitter(Qt::Horizontal);
    mTable = new QTableWidget(0, 6);
    mTable->setObjectName("motorTable");
    mTable->setHorizontalHeaderLabels({tr("Manufacturer"), tr("Designation"), tr("Class"), tr("Diameter (mm)"),
        tr("Total impulse (N s)"), tr("Burn time (s)")});
    mTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    mTable->setSelectionMode(QAbstractItemView::SingleSelection);
    mTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mTable->verticalHeader()->hide();
    mTable->verticalHeader()->setDefaultSectionSize(mTable->fontMetrics().height() + 8);
    split->addWidget(mTable);
    auto* right = new QWidget;
    auto* rightLayout = new QVBoxLayout(right);
    auto* chart = new QChart;
    chart->setTitle(tr("Thrust curve"));
    chart->legend()->hide();
    mChart = new QChartView(chart);
    mChart->setObjectName("motorCurveChart");
    mChart->setRenderHint(QPainter::Antialiasing);
    mChart->setMinimumSize(320, 240);
    mDetails = new QLabel;
    mDetails->setObjectName("motorDetails");
    mDetails->setWordWrap(true);
    rightLayout->addWidget(mChart, 1);
    rightLayout->addWidget(mDetails);
    split->addWidget(right);
    layout->addWidget(split, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(mTable, &QTableWidget::cellDoubleClicked, this, &QDialog::accept);
    connect(mSearch, &QLineEdit::textChanged, this, &MotorDialog::applyFilter);
    connect(mManufacturer, &QComboBox::currentIndexChanged, this, &MotorDialog::applyFilter);
    connect(mDiameter, &QComboBox::currentIndexChanged, this, &MotorDialog::applyFilter);
    connect(mClass, &QComboBox::currentIndexChanged, this, &MotorDialog::applyFilter);
    connect(mTable, &QTableWidget::itemSelectionChanged, this, &MotorDialog::showCurve);
    resize(1000, 560);
    applyFilter();
}

int MotorDialog::visibleCount() const { return int(mShown.size()); }

const designer::MotorEntry* MotorDialog::selected() const
{
    const int row = mTable->currentRow();
    return row >= 0 && row < int(mShown.size()) ? mShown[std::size_t(row)] : nullptr;
}

void MotorDialog::selectByName(const QString& manufacturer, const QString& name)
{
    for (std::size_t i = 0; i < mShown.size(); ++i)
        if (QString::fromStdString(mShown[i]->commonName).compare(name, Qt::CaseInsensitive) == 0 &&
            (manufacturer.isEmpty() ||
                QString::fromStdString(mShown[i]->manufacturer).compare(manufacturer, Qt::CaseInsensitive) == 0)) {
            mTable->selectRow(int(i));
            return;
        }
}

void MotorDialog::applyFilter()
{
    designer::MotorQuery q;
    if (mManufacturer->currentIndex() > 0)
        q.manufacturer = mManufacturer->currentText().toStdString();
    if (mDiameter->currentIndex() > 0)
        q.diameter = mDiameter->currentData().toInt() / 1000.0;
    if (mClass->currentIndex() > 0)
        q.impulseClass = mClass->currentText().toStdString();
    const QString text = mSearch->text().trimmed();
    mShown.clear();
    for (const auto* m : mDb.search(q))
        if (text.isEmpty() || QString::fromStdString(m->curve.designation).contains(text, Qt::CaseInsensitive) ||
            QString::fromStdString(m->commonName).contains(text, Qt::CaseInsensitive))
            mShown.push_back(m);
    mTable->setSortingEnabled(false);
    mTable->setRowCount(int(mShown.size()));
    for (std::size_t i = 0; i < mShown.size(); ++i) {
        const auto& m = *mShown[i];
        const int r = int(i);
        mTable->setItem(r, 0, new QTableWidgetItem(QString::fromStdString(m.manufacturer)));
        mTable->setItem(r, 1, new QTableWidgetItem(QString::fromStdString(m.curve.designation)));
        mTable->setItem(r, 2, new QTableWidgetItem(QString::fromStdString(m.impulseClass)));
        mTable->setItem(r, 3, new QTableWidgetItem(QString::number(m.curve.diameter * 1000, 'f', 0)));
        mTable->setItem(r, 4, new QTableWidgetItem(QString::number(m.totalImpulse, 'f', 1)));
        mTable->setItem(r, 5, new QTableWidgetItem(QString::number(m.burnTime, 'f', 2)));
    }
    if (!mShown.empty())
        mTable->selectRow(0);
    showCurve();
}

void MotorDialog::showCurve()
{
    QChart* chart = mChart->chart();
    clearChart(chart);
    const designer::MotorEntry* m = selected();
    if (!m) {
        mDetails->setText(tr("No motor matches."));
        return;
    }
    auto* s = new QLineSeries;
    double tmax = 0.1, fmax = 1;
    for (std::size_t i = 0; i < m->curve.time.size(); ++i) {
        s->append(m->curve.time[i], m->curve.thrust[i]);
        tmax = std::max(tmax, m->curve.time[i]);
        fmax = std::max(fmax, m->curve.thrust[i]);
    }
    chart->addSeries(s);
    auto* ax = new QValueAxis;
    ax->setTitleText(tr("Time (s)"));
    ax->setRange(0, tmax * 1.05);
    auto* ay = new QValueAxis;
    ay->setTitleText(tr("Thrust (N)"));
    ay->setRange(0, fmax * 1.1);
    chart->addAxis(ax, Qt::AlignBottom);
    chart->addAxis(ay, Qt::AlignLeft);
    s->attachAxis(ax);
    s->attachAxis(ay);
    mDetails->setText(tr("%1 %2: class %3, total impulse %4 N s, average thrust %5 N, burn time %6 s, "
                         "loaded mass %7 g, propellant %8 g, %9 × %10 mm")
                          .arg(QString::fromStdString(m->manufacturer), QString::fromStdString(m->curve.designation),
                              QString::fromStdString(m->impulseClass))
                          .arg(m->totalImpulse, 0, 'f', 1)
                          .arg(m->averageThrust, 0, 'f', 1)
                          .arg(m->burnTime, 0, 'f', 2)
                          .arg(m->curve.loadedMass * 1000, 0, 'f', 1)
                          .arg((m->curve.loadedMass - m->curve.dryMass) * 1000, 0, 'f', 1)
                          .arg(m->curve.diameter * 1000, 0, 'f', 0)
                          .arg(m->curve.length * 1000, 0, 'f', 0));
}

} // namespace app
