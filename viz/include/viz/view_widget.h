#pragma once
// A Qt widget showing an EnsembleScene: a QOpenGLWidget driving a VTK
// render window (Debian's VTK Qt module is Qt 5 only). Mouse: left drag
// orbits, middle drag (or shift+left) pans, wheel / right drag zooms, a
// click without drag picks a trajectory. Keys: r reset, 1 side, 2 top,
// 3 isometric. The widget requests the OpenGL 3.2 core context VTK needs
// for itself; setDefaultSurfaceFormat() makes it the application default
// (call it before the QApplication is created) when other GL widgets
// should share it.
#include <functional>
#include <memory>

#include <QOpenGLWidget>
#include <QPoint>

#include "viz/scene.h"

namespace viz {

class ViewWidget : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit ViewWidget(QWidget* parent = nullptr);
    ~ViewWidget() override;

    /// OpenGL 3.2 core, depth 24, stencil 8, no multisampling (what VTK needs).
    static void setDefaultSurfaceFormat();

    /// The scene to show (not owned; may be shared with an OffscreenView).
    void setScene(EnsembleScene* scene);
    EnsembleScene* scene() const { return mScene; }

    void setView(ViewPreset view);
    void resetCamera();
    /// Run under widget pixel (x, y), -1 if none (renders if needed).
    int pickRun(const QPoint& pos);
    /// Optional: describes a picked run (e.g. its sampled inputs); the text
    /// becomes the tooltip shown at the click.
    void setRunDescriber(std::function<QString(int run)> describe);

signals:
    void trajectoryPicked(int run);

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
    EnsembleScene* mScene = nullptr;
    QPoint mPressPos, mLastPos;
    Qt::MouseButton mButton = Qt::NoButton;
    bool mDragged = false;
    std::function<QString(int)> mDescribe;
};

} // namespace viz
