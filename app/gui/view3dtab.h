#pragma once
// 3-D view tab: the ensemble's trajectories, mean trajectory, sigma volume
// and landing ellipses (viz::EnsembleScene), rendered by the viz module.
#include <QWidget>
#include <memory>

#include "runner.h"

class QComboBox;
class QLabel;
class QSpinBox;

namespace viz {
class EnsembleScene;
}

namespace app {

class View3DTab : public QWidget {
    Q_OBJECT
public:
    explicit View3DTab(QWidget* parent = nullptr);
    ~View3DTab() override;

    void setOutcome(const RunOutcomePtr& o);
    /// Render now (normally done when the tab is shown).
    void render();
    QImage image() const;
    QLabel* view() const { return mView; }

protected:
    void showEvent(QShowEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;

private:
    void rebuildScene();
    RunOutcomePtr mOutcome;
    std::unique_ptr<viz::EnsembleScene> mScene;
    QComboBox* mPreset;
    QComboBox* mColour;
    QLabel* mView;
    QLabel* mInfo;
    bool mDirty = true;
};

} // namespace app
