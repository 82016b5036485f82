#pragma once
// Uncertainty tab: every stochastic input with its sigma and truncation
// (defaults: the paper's Table 4), the stochastic wind model, the number of
// runs and the seed. Also used by the scenario editor for overrides.
#include <QWidget>
#include <functional>

#include "model.h"

class QCheckBox;
class QGridLayout;
class QDoubleSpinBox;
class QSpinBox;
class QLineEdit;

namespace app {

class Document;

/// Edits an UncertaintySettings value; emits edited() with the new value
/// and a merge key (the field) for undo merging. Shows values with setValue().
class UncertaintyEditor : public QWidget {
    Q_OBJECT
public:
    explicit UncertaintyEditor(QWidget* parent = nullptr);
    void setValue(const UncertaintySettings& u);
    const UncertaintySettings& value() const { return mValue; }

signals:
    void edited(const app::UncertaintySettings& u, const QString& text, int key);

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

    UncertaintySettings mValue;
    std::vector<Row> mRows;
    QCheckBox* mWindModel;
    QDoubleSpinBox* mWindScale;
    QSpinBox* mRuns;
    QLineEdit* mSeed;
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
    Document* mDoc;
    UncertaintyEditor* mEditor;
};

} // namespace app
