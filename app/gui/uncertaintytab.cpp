#include "uncertaintytab.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "document.h"

namespace app {

UncertaintyEditor::UncertaintyEditor(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    auto* box = new QGroupBox(tr("Stochastic inputs (normal distributions)"));
    auto* grid = new QGridLayout(box);
    grid->addWidget(new QLabel(tr("<b>Input</b>")), 0, 0);
    grid->addWidget(new QLabel(tr("<b>Sigma</b>")), 0, 1);
    grid->addWidget(new QLabel(tr("<b>Truncated</b>")), 0, 2);
    grid->addWidget(new QLabel(tr("<b>Bound</b>")), 0, 3);
    grid->addWidget(new QLabel(tr("<b>Applied as</b>")), 0, 4);
    using S = simcore::UncertaintySpec;
    const QString x = tr("multiplication, mean 1");
    const QString plus = tr("addition, mean 0");
    int r = 1;
    addRow(grid, r++, "sigmaCd", tr("Drag coefficient"), x,
        tr("Standard deviation of the drag coefficient factor (fraction; 0.2 = 20 %)"), &S::cd, 2);
    addRow(grid, r++, "sigmaCp", tr("Centre of pressure"), x,
        tr("Standard deviation of the centre of pressure factor (fraction)"), &S::cp, 1);
    addRow(grid, r++, "sigmaCn", tr("Normal coefficient"), x,
        tr("Standard deviation of the normal-force coefficient factor (fraction)"), &S::cn, 1);
    addRow(grid, r++, "sigmaFirstChute", tr("First parachute drag"), x,
        tr("Standard deviation of the first canopy's CdA factor (fraction)"), &S::firstChute, 1);
    addRow(grid, r++, "sigmaOtherChutes", tr("Other parachutes drag"), x,
        tr("Standard deviation of the other canopies' CdA factor (fraction)"), &S::otherChutes, 1);
    addRow(grid, r++, "sigmaThrust", tr("Thrust curve"), x,
        tr("Standard deviation of the whole thrust curve factor (fraction; 0.05 = 5 %)"), &S::thrust, 1);
    addRow(grid, r++, "sigmaMass", tr("Mass"), x,
        tr("Standard deviation of the launch mass and inertia factor (fraction)"), &S::mass, 1);
    addRow(grid, r++, "sigmaDeclination", tr("Declination (°)"), plus,
        tr("Standard deviation of the rail declination, degrees"), &S::declinationDeg, 30);
    addRow(grid, r++, "sigmaAzimuth", tr("Azimuth (°)"), plus, tr("Standard deviation of the rail azimuth, degrees"),
        &S::azimuthDeg, 180);
    addRow(grid, r++, "sigmaWindSpeed", tr("Wind speed"), x,
        tr("Standard deviation of a factor on the whole wind profile (fraction)"), &S::windSpeed, 2);
    addRow(grid, r++, "sigmaWindDirection", tr("Wind direction (°)"), plus,
        tr("Standard deviation of a rotation of the whole wind profile, degrees"), &S::windDirectionDeg, 180);
    layout->addWidget(box);

    auto* windBox = new QGroupBox(tr("Stochastic wind model"));
    auto* windForm = new QFormLayout(windBox);
    mWindModel = new QCheckBox(tr("Perturb the wind profile with the original's Gaussian-basis wind model"));
    mWindModel->setObjectName("windModelEnabled");
    mWindModel->setToolTip(tr("W'(h) = PHI(h)(Mu + E sqrt(Lambda) n) per horizontal axis, added to the profile"));
    mWindScale = new QDoubleSpinBox;
    mWindScale->setObjectName("windModelScale");
    mWindScale->setRange(0, 10);
    mWindScale->setDecimals(2);
    mWindScale->setSingleStep(0.1);
    mWindScale->setToolTip(tr("Multiplies the whole wind perturbation (1 = the original)"));
    mWindScale->setKeyboardTracking(false);
    windForm->addRow(mWindModel);
    windForm->addRow(tr("Scale:"), mWindScale);
    layout->addWidget(windBox);
    connect(mWindModel, &QCheckBox::toggled, this, [this](bool on) {
        mValue.wind.enabled = on;
        emitEdit(on ? tr("Enable wind model") : tr("Disable wind model"), 0);
    });
    connect(mWindScale, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        mValue.wind.scale = v;
        emitEdit(tr("Change wind model scale"), 50);
    });

    layout->addStretch(1);
}

void UncertaintyEditor::addRow(QGridLayout* grid, int row, const QString& name, const QString& label,
    const QString& applied, const QString& tip, simcore::NormalInput simcore::UncertaintySpec::*field, double maxSigma)
{
    Row r;
    r.field = field;
    r.sigma = new QDoubleSpinBox;
    r.sigma->setObjectName(name);
    r.sigma->setRange(0, maxSigma);
    r.sigma->setDecimals(3);
    r.sigma->setSingleStep(0.01);
    r.sigma->setToolTip(tip);
    r.sigma->setKeyboardTracking(false);
    r.truncated = new QCheckBox;
    r.truncated->setObjectName(name + "Truncated");
    r.truncated->setToolTip(tr("Reject draws further than the bound from the mean"));
    r.bound = new QDoubleSpinBox;
    r.bound->setObjectName(name + "Bound");
    r.bound->setRange(0.5, 10);
    r.bound->setDecimals(1);
    r.bound->setSuffix(tr(" σ"));
    r.bound->setToolTip(tr("Truncation bound, in standard deviations"));
    r.bound->setKeyboardTracking(false);
    grid->addWidget(new QLabel(label), row, 0);
    grid->addWidget(r.sigma, row, 1);
    grid->addWidget(r.truncated, row, 2);
    grid->addWidget(r.bound, row, 3);
    grid->addWidget(new QLabel(applied), row, 4);
    const int key = row;
    connect(r.sigma, &QDoubleSpinBox::valueChanged, this, [this, field, label, key](double v) {
        (mValue.*field).sigma = v;
        emitEdit(tr("Change sigma of %1").arg(label), key);
    });
    connect(r.truncated, &QCheckBox::toggled, this, [this, field, label](bool on) {
        (mValue.*field).truncated = on;
        emitEdit(tr("Change truncation of %1").arg(label), 0);
    });
    connect(r.bound, &QDoubleSpinBox::valueChanged, this, [this, field, label, key](double v) {
        (mValue.*field).bound = v;
        emitEdit(tr("Change bound of %1").arg(label), 20 + key);
    });
    mRows.push_back(r);
}

void UncertaintyEditor::setWindModelSwitchable(bool on)
{
    mWindSwitchable = on;
    mWindModel->setEnabled(on && mValue.wind.valid());
}

void UncertaintyEditor::setValue(const simcore::UncertaintySpec& u)
{
    mValue = u;
    for (const Row& r : mRows) {
        const simcore::NormalInput& in = u.*(r.field);
        const QSignalBlocker b1(r.sigma), b2(r.truncated), b3(r.bound);
        r.sigma->setValue(in.sigma);
        r.truncated->setChecked(in.truncated);
        r.bound->setValue(in.bound);
        r.bound->setEnabled(in.truncated);
    }
    const QSignalBlocker b1(mWindModel), b2(mWindScale);
    mWindModel->setChecked(u.wind.enabled);
    // Off, the matrices stay (the design file's windModel="none"), so the
    // model can be switched back on.
    mWindModel->setEnabled(mWindSwitchable);
    mWindScale->setValue(u.wind.scale);
}

void UncertaintyEditor::emitEdit(const QString& text, int key) { emit edited(mValue, text, key); }

UncertaintyTab::UncertaintyTab(Document* doc, QWidget* parent) : QWidget(parent), mDoc(doc)
{
    auto* layout = new QVBoxLayout(this);
    auto* buttons = new QHBoxLayout;
    auto* load = new QPushButton(tr("Load uncertainty file…"));
    load->setObjectName("loadUncertainty");
    load->setToolTip(tr("Read an original Uncertainty.xml file"));
    auto* save = new QPushButton(tr("Save uncertainty file…"));
    save->setObjectName("saveUncertainty");
    auto* defaults = new QPushButton(tr("Paper defaults"));
    defaults->setObjectName("uncertaintyDefaults");
    defaults->setToolTip(tr("Restore the values of the paper's Table 4"));
    buttons->addWidget(load);
    buttons->addWidget(save);
    buttons->addWidget(defaults);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    mEditor = new UncertaintyEditor;
    layout->addWidget(mEditor, 1);
    auto* runBox = new QGroupBox(tr("Ensemble"));
    auto* runForm = new QFormLayout(runBox);
    mRuns = new QSpinBox;
    mRuns->setObjectName("runs");
    mRuns->setRange(1, 1000000);
    mRuns->setToolTip(
        tr("Number of Monte Carlo runs in all, the nominal flight (run 0) included, as rocketsim-cli --runs N"));
    mRuns->setKeyboardTracking(false);
    mSeed = new QLineEdit;
    mSeed->setObjectName("seed");
    mSeed->setToolTip(tr("Master seed: the same seed gives the same ensemble"));
    mSeed->setValidator(new QRegularExpressionValidator(QRegularExpression("[0-9]{1,19}"), mSeed));
    runForm->addRow(tr("Runs:"), mRuns);
    runForm->addRow(tr("Seed:"), mSeed);
    layout->addWidget(runBox);
    connect(mRuns, &QSpinBox::valueChanged, this, [this](int v) {
        designer::EnsembleSettings e = mDoc->ensemble();
        e.runs = v;
        mDoc->setEnsemble(e, tr("Change number of runs"), 51);
    });
    connect(mSeed, &QLineEdit::editingFinished, this, [this] {
        designer::EnsembleSettings e = mDoc->ensemble();
        const quint64 s = mSeed->text().toULongLong();
        if (s == e.seed)
            return;
        e.seed = s;
        mDoc->setEnsemble(e, tr("Change seed"), 52);
    });

    connect(load, &QPushButton::clicked, this, &UncertaintyTab::loadFile);
    connect(save, &QPushButton::clicked, this, &UncertaintyTab::saveFile);
    connect(defaults, &QPushButton::clicked, this, &UncertaintyTab::restoreDefaults);
    connect(mEditor, &UncertaintyEditor::edited, this,
        [this](
            const simcore::UncertaintySpec& u, const QString& text, int key) { mDoc->setUncertainty(u, text, key); });
    connect(doc, &Document::uncertaintyChanged, this, &UncertaintyTab::refresh);
    refresh();
}

void UncertaintyTab::refresh()
{
    mEditor->setValue(mDoc->uncertainty());
    const QSignalBlocker b1(mRuns), b2(mSeed);
    mRuns->setValue(int(std::min<long>(mDoc->ensemble().runs, mRuns->maximum())));
    mSeed->setText(QString::number(mDoc->ensemble().seed));
}

void UncertaintyTab::loadFile()
{
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Load uncertainty file"), QString(), tr("Uncertainty files (*.xml);;All files (*)"));
    if (path.isEmpty())
        return;
    try {
        const simcore::UncertaintySpec u = simcore::readUncertaintyFile(path.toStdString());
        // Its wind model is the file's (windModel="file" in the design).
        mDoc->setUncertainty(u, tr("Load uncertainty file"), 0,
            u.wind.valid() ? designer::WindModelSource::File : designer::WindModelSource::None, path);
    } catch (const std::exception& e) {
        QMessageBox::critical(
            this, tr("Load uncertainty file"), tr("Cannot load %1:\n%2").arg(path, QString::fromStdString(e.what())));
    }
}

void UncertaintyTab::saveFile()
{
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save uncertainty file"), QStringLiteral("Uncertainty.xml"), tr("Uncertainty files (*.xml)"));
    if (path.isEmpty())
        return;
    try {
        simcore::writeUncertaintyFile(mDoc->uncertainty(), path.toStdString());
    } catch (const std::exception& e) {
        QMessageBox::critical(
            this, tr("Save uncertainty file"), tr("Cannot save %1:\n%2").arg(path, QString::fromStdString(e.what())));
    }
}

void UncertaintyTab::restoreDefaults()
{
    mDoc->setUncertainty(
        simcore::UncertaintySpec::paperDefaults(), tr("Restore paper defaults"), 0, designer::WindModelSource::Paper);
}

} // namespace app
