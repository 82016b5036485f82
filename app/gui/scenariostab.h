#pragma once
// Scenarios tab: named variations of the base case (wind profile,
// parachute failure, any uncertainty), each run with one click or all at
// once, and the comparison of each scenario's 1-sigma region with the base
// case's as the paper's Table 5 (added / removed / unchanged blocks at
// 100, 50 and 20 m).
#include <QFutureWatcher>
#include <QWidget>

#include "designer/model/project.h"
#include "runner.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace app {

class Document;
class UncertaintyEditor;

/// One row of the comparison table.
struct ComparisonRow {
    QString scenario;
    double blockSize = 0.0;
    double added = 0.0, removed = 0.0, unchanged = 0.0; ///< percent of the base case's blocks
    long baseBlocks = 0, otherBlocks = 0;
};

/// Compare two ensembles' 1-sigma regions (k = sigma) at the block sizes.
/// Throws std::exception if a model cannot be fitted.
QVector<ComparisonRow> compareOutcomes(
    const RunOutcome& base, const RunOutcome& other, const QVector<double>& blocks, double k = 1.0);

/// The built-in wind profiles of the original system (resource names,
/// e.g. "wpSrtherly01"), and reading one.
QStringList builtinWindProfiles();
simcore::WindProfile builtinWindProfile(const QString& name);

/// Whether a scenario has uncertainty of its own (input, chute-failure or
/// wind-scale overrides).
bool hasOwnUncertainty(const designer::Scenario& s);
/// `s` with its uncertainty overrides set so that it flies `u` where the
/// nominal project flies `base`: an input is overridden when it differs
/// from the base or was overridden before.
void setScenarioUncertainty(
    designer::Scenario& s, const simcore::UncertaintySpec& base, const simcore::UncertaintySpec& u);

class ScenariosTab : public QWidget {
    Q_OBJECT
public:
    explicit ScenariosTab(Document* doc, QWidget* parent = nullptr);

    QListWidget* list() const { return mList; }
    QTableWidget* comparisonTable() const { return mTable; }
    /// Keep the latest ensemble of each scenario (and of the base case).
    void setOutcome(const RunOutcomePtr& o);
    /// Add the paper's three variations (southerly wind, parachute
    /// failure, 5 % thrust).
    void addPaperScenarios();
    /// Compute the comparison table (in the background); `wait` blocks.
    void compare(bool wait = false);
    bool comparing() const { return mWatcher.isRunning(); }

signals:
    void runRequested(int index);
    void runAllRequested();

private:
    void refreshList();
    void refreshEditor();
    void editCurrent(const std::function<void(designer::Scenario&)>& change, const QString& text, int key = 0);
    int currentIndex() const;

    Document* mDoc;
    QListWidget* mList;
    QLineEdit* mName;
    QCheckBox* mOverrideWind;
    QLabel* mWindLabel;
    QPushButton* mWindButton;
    QCheckBox* mChuteFailure;
    QCheckBox* mOverrideUncertainty;
    UncertaintyEditor* mUncertainty;
    QWidget* mEditorBox;
    QTableWidget* mTable;
    QLabel* mCompareInfo;
    QVector<RunOutcomePtr> mOutcomes;
    QFutureWatcher<QVector<ComparisonRow>> mWatcher;
};

} // namespace app
