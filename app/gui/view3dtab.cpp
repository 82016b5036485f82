#include "view3dtab.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShowEvent>
#include <QTimer>
#include <QVBoxLayout>

#include "simcore/csv.h"
#include "simcore/statistics.h"
#include "viz/statistics_adapter.h"
#include "viz/offscreen.h"
#include "viz/scene.h"

namespace app {

View3DTab::View3DTab(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    auto* bar = new QHBoxLayout;
    bar->addWidget(new QLabel(tr("View:")));
    mPreset = new QComboBox;
    mPreset->setObjectName("viewPreset");
    mPreset->addItems({tr("Isometric"), tr("Side (looking west)"), tr("Top")});
    mPreset->setToolTip(tr("Camera position"));
    bar->addWidget(mPreset);
    bar->addWidget(new QLabel(tr("Colour by:")));
    mColour = new QComboBox;
    mColour->setObjectName("colourMode");
    mColour->addItems({tr("Flight phase"), tr("Time"), tr("Altitude"), tr("Run")});
    bar->addWidget(mColour);
    mInfo = new QLabel(tr("Run a Monte Carlo ensemble to see its trajectories and 1-sigma region."));
    bar->addWidget(mInfo, 1);
    layout->addLayout(bar);
    mView = new QLabel;
    mView->setObjectName("view3d");
    mView->setAlignment(Qt::AlignCenter);
    mView->setMinimumSize(320, 240);
    mView->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
    mView->setToolTip(tr("Trajectories (50 shown), mean trajectory and the 1-sigma volume; east, north, altitude in metres"));
    layout->addWidget(mView, 1);
    auto redraw = [this] {
        mDirty = true;
        if (isVisible())
            render();
    };
    connect(mPreset, &QComboBox::currentIndexChanged, this, redraw);
    connect(mColour, &QComboBox::currentIndexChanged, this, [this, redraw] {
        if (mScene)
            mScene->setColorMode(viz::ColorMode(mColour->currentIndex()));
        redraw();
    });
}

View3DTab::~View3DTab() = default;

void View3DTab::setOutcome(const RunOutcomePtr& o)
{
    if (!o)
        return;
    // The 3-D view shows ensembles; a nominal flight is shown until one exists.
    if (mOutcome && mOutcome->ensemble && !o->ensemble)
        return;
    mOutcome = o;
    mScene.reset();
    mDirty = true;
    if (isVisible())
        render();
}

void View3DTab::rebuildScene()
{
    mScene = std::make_unique<viz::EnsembleScene>();
    const RunOutcome& o = *mOutcome;
    simcore::TrackSet set;
    if (o.ensemble)
        set = o.ensembleResult.trackSet();
    else
        set = simcore::tracksFromResult(0, o.nominal, simcore::LaunchSite{});
    mScene->setTracks(set, 50);
    mScene->setColorMode(viz::ColorMode(mColour->currentIndex()));
    mScene->setTitle(o.label);
    if (o.ensemble) {
        try {
            const auto st = simcore::trajectoryStatistics(set);
            mScene->setMeanTrajectory(st.mean, tr("Mean trajectory"));
            mScene->setSigmaVolume(viz::tubeData(st, 1.0));
        } catch (const std::exception& e) {
            mInfo->setText(tr("No sigma volume: %1").arg(QString::fromStdString(e.what())));
        }
        std::vector<Eigen::Vector2d> pts;
        for (const auto& r : o.ensembleResult.runs)
            if (r.ok() && r.run != 0)
                pts.emplace_back(r.summary.landingEast, r.summary.landingNorth);
        const QColor colours[3] = {QColor(30, 160, 30), QColor(220, 160, 0), QColor(210, 30, 30)};
        for (int k = 1; k <= 3; ++k) {
            viz::GroundOutline g;
            g.points = viz::landingEllipse(pts, k);
            g.colour = colours[k - 1];
            g.label = tr("%1-sigma landing ellipse").arg(k);
            if (!g.points.empty())
                mScene->addGroundOutline(g);
        }
    }
}

void View3DTab::render()
{
    if (!mOutcome) {
        mView->setText(tr("No trajectories yet."));
        return;
    }
    try {
        if (!mScene)
            rebuildScene();
        const QSize size = mView->size() * mView->devicePixelRatioF();
        const QImage img = viz::renderToImage(*mScene, std::max(320, size.width()), std::max(240, size.height()),
                                              viz::ViewPreset(mPreset->currentIndex()));
        QPixmap pm = QPixmap::fromImage(img);
        pm.setDevicePixelRatio(mView->devicePixelRatioF());
        mView->setPixmap(pm);
        mInfo->setText(tr("%1: %n trajectories", nullptr, mScene->trackCount()).arg(mOutcome->label));
        mDirty = false;
    } catch (const std::exception& e) {
        mView->setText(tr("The 3-D view could not be rendered: %1").arg(QString::fromStdString(e.what())));
    }
}

QImage View3DTab::image() const
{
    return mView->pixmap().toImage();
}

void View3DTab::showEvent(QShowEvent* e)
{
    QWidget::showEvent(e);
    if (mDirty)
        QTimer::singleShot(0, this, &View3DTab::render);
}

void View3DTab::resizeEvent(QResizeEvent* e)
{
    QWidget::resizeEvent(e);
    mDirty = true;
    if (isVisible() && mOutcome)
        QTimer::singleShot(100, this, [this] {
            if (mDirty)
                render();
        });
}

} // namespace app
