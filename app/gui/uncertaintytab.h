#pragma once
// Uncertainty tab: every stochastic input with its sigma and truncation
// (defaults: the paper's Table 4), the stochastic wind model, the number of
// runs and the seed. The editor of the inputs is also used by the scenario
// editor for overrides.
#include <QWidget>
#include <functional>

#include "simcore/ensemble/uncertainty.h"

class QCheckBox;
class QGridLayout;
class QDoubleSpinBox;
class QSpinBox;
class QLineEdit;

namespace app {

class Document;

/// Edits a simcore::UncertaintySpec; emits edited() with the new value and
/// a merge key (the field) for undo merging. Shows values with setValue().
class UncertaintyEditor : public QWidget {
    Q_OBJECT
public:
    explicit UncertaintyEditor(QWidget* parent = nullptr);
    void setValue(const simcore::UncertaintySpec& u);
    const simcore::UncertaintySpec& value() const { return mValue; }
    /// A scenario's editor: the wind model is the base case's (a scenario
    /// may scale it, not switch it).
    void setWindModelSwitchable(bool on);

signals:
    void edited(const simcore::UncertaintySpec& u, const QString& text, int key);

private:
    struct Row {
        QDoubleSpinBox* sigma;
        QCheckBox* truncated;
        QDoubleSpinBox* bound;
        simcore::NormalInput simcore::UncertaintySpec::*field;
    };
    void addRow(QGridLayout* grid, int row, const QString& name, const QString& label, const QString& unit,
        const QString& tip, simcore::NormalInput simcore::UncertaintySpec::*field, double maxSigma);
    void emitEdit(const QString& text, int key);

    simcore::UncertaintySpec mValue;
    std::vector<Row> mRows;
    QCheckBox* mWindModel;
    QDoubleSpinBox* mWindScale;
    bool mWindSwitchable = true;
};

class UncertaintyTab : public QWidget {
    Q_OBJECT
public:
    explicit UncertaintyTab(Document* doc, QWidget* parent = nullptr);
    UncertaintyEditor* editor() const { return mEditor; }

public slots:
    void loadFile();
    void saveFile();
    void restoreDefaults();

private:
    void refresh();

    Document* mDoc;
    UncertaintyEditor* mEditor;
    QSpinBox* mRuns;
    QLineEdit* mSeed;
};

} // namespace app
