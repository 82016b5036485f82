#include "document.h"

#include <QFileInfo>
#include <QUndoCommand>
#include <stdexcept>

#include "vehiclebuilder.h"

namespace app {

namespace {

/// Snapshot command: holds the part's value before and after the edit and
/// re-applies either through the document's apply function.
template <class T> class SetPartCommand : public QUndoCommand {
public:
    using Apply = void (Document::*)(const T&);
    SetPartCommand(Document* doc, Apply apply, T before, T after, const QString& text, int id)
        : QUndoCommand(text), mDoc(doc), mApply(apply), mBefore(std::move(before)), mAfter(std::move(after)), mId(id)
    {
    }
    void redo() override { (mDoc->*mApply)(mAfter); }
    void undo() override { (mDoc->*mApply)(mBefore); }
    int id() const override { return mId; }
    bool mergeWith(const QUndoCommand* other) override
    {
        // Only merge edits of the same field (same id, same part type).
        auto* o = dynamic_cast<const SetPartCommand<T>*>(other);
        if (!o || mId <= 0 || o->mApply != mApply)
            return false;
        mAfter = o->mAfter;
        return true;
    }

private:
    Document* mDoc;
    Apply mApply;
    T mBefore, mAfter;
    int mId;
};

int mergeId(int part, int key) { return key > 0 ? part * 100000 + key : -1; }

} // namespace

Document::Document(QObject* parent) : QObject(parent)
{
    mWind = defaultWind();
    connect(&mUndo, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

Document::~Document()
{
    // A dying document tells nobody: clearing the stack changes its clean
    // state, and the owner (the main window, already past its own
    // destructor when Qt deletes its children) must not get a
    // modifiedChanged it would handle as a whole MainWindow (UBSan found
    // that). Commands hold a Document*; clear them before the members go.
    blockSignals(true);
    mUndo.clear();
}

void Document::setSite(const SiteSettings& s, const QString& text, int key)
{
    mUndo.push(new SetPartCommand<SiteSettings>(this, &Document::applySite, mSite, s, text, mergeId(1, key)));
}
void Document::setAtmosphere(const simcore::AtmosphereSpec& a, const QString& text)
{
    mUndo.push(new SetPartCommand<simcore::AtmosphereSpec>(this, &Document::applyAtmosphere, mAtmosphere, a, text, -1));
}
void Document::setWind(const simcore::WindProfile& w, const QString& text, int key)
{
    mUndo.push(new SetPartCommand<simcore::WindProfile>(this, &Document::applyWind, mWind, w, text, mergeId(3, key)));
}
void Document::setUncertainty(const UncertaintySettings& u, const QString& text, int key)
{
    mUndo.push(new SetPartCommand<UncertaintySettings>(
        this, &Document::applyUncertainty, mUncertainty, u, text, mergeId(4, key)));
}
void Document::setScenarios(const QVector<Scenario>& s, const QString& text, int key)
{
    mUndo.push(
        new SetPartCommand<QVector<Scenario>>(this, &Document::applyScenarios, mScenarios, s, text, mergeId(5, key)));
}
void Document::setRocket(const RocketDesign& r, const QString& text, int key)
{
    mUndo.push(new SetPartCommand<RocketDesign>(this, &Document::applyRocket, mRocket, r, text, mergeId(6, key)));
}

void Document::applySite(const SiteSettings& s)
{
    mSite = s;
    emit siteChanged();
    emit modelChanged();
}
void Document::applyAtmosphere(const simcore::AtmosphereSpec& a)
{
    mAtmosphere = a;
    emit atmosphereChanged();
    emit modelChanged();
}
void Document::applyWind(const simcore::WindProfile& w)
{
    mWind = w;
    emit windChanged();
    emit modelChanged();
}
void Document::applyUncertainty(const UncertaintySettings& u)
{
    mUncertainty = u;
    emit uncertaintyChanged();
    emit modelChanged();
}
void Document::applyScenarios(const QVector<Scenario>& s)
{
    mScenarios = s;
    emit scenariosChanged();
    emit modelChanged();
}
void Document::applyRocket(const RocketDesign& r)
{
    mRocket = r;
    emit rocketChanged();
    emit modelChanged();
}

void Document::setFilePath(const QString& path)
{
    if (path == mFilePath)
        return;
    mFilePath = path;
    emit filePathChanged(path);
}

QString Document::displayName() const { return mFilePath.isEmpty() ? tr("Untitled") : QFileInfo(mFilePath).fileName(); }

void Document::reset(const RocketDesign& rocket, const SiteSettings& site, const simcore::AtmosphereSpec& atm,
    const simcore::WindProfile& wind, const UncertaintySettings& unc, const QVector<Scenario>& scenarios,
    const QString& path)
{
    mUndo.clear();
    mRocket = rocket;
    mSite = site;
    mAtmosphere = atm;
    mWind = wind;
    mUncertainty = unc;
    mScenarios = scenarios;
    setFilePath(path);
    mUndo.setClean();
    emit documentReset();
    emit rocketChanged();
    emit siteChanged();
    emit atmosphereChanged();
    emit windChanged();
    emit uncertaintyChanged();
    emit scenariosChanged();
    emit modelChanged();
    emit modifiedChanged(false);
}

simcore::SimulationCase Document::simulationCase(int scenario) const
{
    simcore::SimulationCase sc;
    sc.vehicle = buildVehicle(mRocket);
    sc.site = mSite.site;
    sc.atmosphere = mAtmosphere;
    sc.wind = mWind;
    sc.settings.maxTime = mSite.maxTime;
    // The original system's tables mean what its core made of them, dP/dt = F
    // (the regression against its sample holds in that form); a component
    // design's motors are static thrust curves, flown with m dv/dt = F
    // unless the design file chose the momentum form.
    sc.settings.massFlow = mRocket.useImportedTables ? simcore::MassFlowForm::Momentum : mSite.massFlow;
    if (scenario >= 0 && scenario < mScenarios.size()) {
        const Scenario& s = mScenarios[scenario];
        if (s.overrideWind)
            sc.wind = s.wind;
        sc.settings.ballisticFailure = s.parachuteFailure;
    }
    return sc;
}

UncertaintySettings Document::uncertaintyFor(int scenario) const
{
    // A scenario may have its own stochastic inputs; the number of runs and
    // the seed are the base case's (the design file keeps one of each).
    UncertaintySettings u = mUncertainty;
    if (scenario >= 0 && scenario < mScenarios.size() && mScenarios[scenario].overrideUncertainty)
        u.spec = mScenarios[scenario].uncertainty.spec;
    return u;
}

} // namespace app
