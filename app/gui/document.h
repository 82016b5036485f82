#pragma once
// The open project: the rocket design and the flight conditions, owned by a
// QObject with a QUndoStack. Views read through the const getters and
// change the model ONLY through the set* functions, which push undoable
// commands (as the Tiled editor does); the apply* functions are for the
// commands themselves.
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <QVector>

#include "model.h"
#include "rocketmodel.h"

namespace app {

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    QUndoStack* undoStack() { return &mUndo; }

    const SiteSettings& site() const { return mSite; }
    const simcore::AtmosphereSpec& atmosphere() const { return mAtmosphere; }
    const simcore::WindProfile& wind() const { return mWind; }
    const UncertaintySettings& uncertainty() const { return mUncertainty; }
    const QVector<Scenario>& scenarios() const { return mScenarios; }
    const RocketDesign& rocket() const { return mRocket; }

    /// Undoable edits. `mergeKey` != 0: consecutive edits with the same key
    /// merge into one undo step (a spin box being dragged).
    void setSite(const SiteSettings& s, const QString& text, int mergeKey = 0);
    void setAtmosphere(const simcore::AtmosphereSpec& a, const QString& text);
    void setWind(const simcore::WindProfile& w, const QString& text, int mergeKey = 0);
    void setUncertainty(const UncertaintySettings& u, const QString& text, int mergeKey = 0);
    void setScenarios(const QVector<Scenario>& s, const QString& text, int mergeKey = 0);
    void setRocket(const RocketDesign& r, const QString& text, int mergeKey = 0);

    /// Used by the undo commands (and by loading): no undo entry.
    void applySite(const SiteSettings& s);
    void applyAtmosphere(const simcore::AtmosphereSpec& a);
    void applyWind(const simcore::WindProfile& w);
    void applyUncertainty(const UncertaintySettings& u);
    void applyScenarios(const QVector<Scenario>& s);
    void applyRocket(const RocketDesign& r);

    QString filePath() const { return mFilePath; }
    void setFilePath(const QString& path);
    bool isModified() const { return !mUndo.isClean(); }
    /// A display name: the file's name, or "Untitled".
    QString displayName() const;

    /// Replace everything (new document or a loaded file); clears the undo
    /// stack and marks the document clean.
    void reset(const RocketDesign& rocket, const SiteSettings& site, const simcore::AtmosphereSpec& atm,
        const simcore::WindProfile& wind, const UncertaintySettings& unc, const QVector<Scenario>& scenarios,
        const QString& path);

    /// The nominal simulation case of the base scenario (or of `scenario`
    /// if >= 0). Throws std::runtime_error with the reason when the design
    /// cannot be flown (no motor, no tables).
    simcore::SimulationCase simulationCase(int scenario = -1) const;
    /// The uncertainty of the base case or of a scenario.
    UncertaintySettings uncertaintyFor(int scenario) const;

signals:
    void siteChanged();
    void atmosphereChanged();
    void windChanged();
    void uncertaintyChanged();
    void scenariosChanged();
    void rocketChanged();
    /// Any part changed.
    void modelChanged();
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);
    /// Everything replaced (reset).
    void documentReset();

private:
    QUndoStack mUndo;
    SiteSettings mSite;
    simcore::AtmosphereSpec mAtmosphere;
    simcore::WindProfile mWind;
    UncertaintySettings mUncertainty;
    QVector<Scenario> mScenarios;
    RocketDesign mRocket;
    QString mFilePath;
};

} // namespace app
