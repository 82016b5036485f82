#pragma once
// The main window: tabs (design, launch & atmosphere, uncertainty,
// scenarios, results, 3-D view), menus with shortcuts, the background
// runner with a progress bar and a Cancel button in the status bar, recent
// files, language choice, autosave and the unsaved-changes prompt.
#include <QMainWindow>
#include <QPointer>

#include "runner.h"

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTimer;

namespace app {

class Document;
class DesignTab;
class LaunchTab;
class UncertaintyTab;
class ScenariosTab;
class ResultsTab;
class View3DTab;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    Document* document() const { return mDoc; }
    SimulationRunner* runner() const { return mRunner; }
    QTabWidget* tabs() const { return mTabs; }
    DesignTab* designTab() const { return mDesign; }
    LaunchTab* launchTab() const { return mLaunch; }
    UncertaintyTab* uncertaintyTab() const { return mUncertainty; }
    ScenariosTab* scenariosTab() const { return mScenarios; }
    ResultsTab* resultsTab() const { return mResults; }
    QProgressBar* progressBar() const { return mProgress; }
    QPushButton* cancelButton() const { return mCancelButton; }

    /// Open a design (.rsim), an OpenRocket file (.ork) or an original
    /// SimulationInput.xml. Returns false and sets `error` on failure.
    bool openFile(const QString& path, QString* error = nullptr);
    bool saveTo(const QString& path, QString* error = nullptr);
    /// Select a tab by name: design, launch, uncertainty, scenarios, results, 3d.
    bool selectTab(const QString& name);
    /// Switch the user interface language ("en", "de", "fr"): installs the
    /// translator, rebuilds the widgets, remembers the choice.
    void setLanguage(const QString& code, bool remember = true);
    QString language() const { return mLanguage; }
    /// Ask to save unsaved changes; false if the user cancels.
    bool maybeSave();
    /// Path of the crash-recovery file.
    static QString recoveryPath();
    /// If a recovery file exists (the last session crashed), offer to
    /// restore it.
    void offerRecovery();
    /// Write the recovery file now if the document is modified.
    void autosave();

public slots:
    void newDocument();
    void open();
    bool save();
    bool saveAs();
    void importOrk();
    void importCrs();
    void importForeign();
    void exportRasAero();
    void exportSimulationInput();
    void exportCsv();
    void exportOutputXml();
    void exportSummaryJson();
    void exportKml();
    void exportPng();
    void runNominal();
    void runEnsemble();
    void runScenario(int index);
    void runAllScenarios();
    void cancelRun();

protected:
    void closeEvent(QCloseEvent* e) override;

private:
    void buildUi();
    void buildMenus();
    void updateTitle();
    void addRecent(const QString& path);
    void refreshRecentMenu();
    void showError(const QString& title, const QString& message);
    bool enqueueRun(int scenario, bool ensemble);
    RunOutcomePtr currentOutcome(const QString& what);

    Document* mDoc;
    SimulationRunner* mRunner;
    QTabWidget* mTabs = nullptr;
    DesignTab* mDesign = nullptr;
    LaunchTab* mLaunch = nullptr;
    UncertaintyTab* mUncertainty = nullptr;
    ScenariosTab* mScenarios = nullptr;
    ResultsTab* mResults = nullptr;
    QWidget* mView3D = nullptr;
    QProgressBar* mProgress = nullptr;
    QPushButton* mCancelButton = nullptr;
    QLabel* mProgressLabel = nullptr;
    QLabel* mFigures = nullptr;
    QMenu* mRecentMenu = nullptr;
    QTimer* mAutosave = nullptr;
    QString mLanguage = "en";
    QVector<RunOutcomePtr> mOutcomes; ///< survive a UI rebuild (language switch)
};

/// Install the translator for `code` ("en" = none) on the application.
bool installLanguage(const QString& code);

} // namespace app
