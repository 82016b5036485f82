#pragma once
// Scaled 2-D side view of the rocket: the body profile (nose cones, tubes,
// transitions), fins, internal components as outlines, the selected
// component highlighted, and the CG and CP markers.
#include <QWidget>

#include "designer/model/components.h"
#include "designfigures.h"

namespace app {

class Document;

class SideView : public QWidget {
    Q_OBJECT
public:
    explicit SideView(Document* doc, QWidget* parent = nullptr);
    void setSelected(designer::ComponentId id);
    void setFigures(const DesignFigures& f);
    QSize sizeHint() const override { return {700, 220}; }
    QSize minimumSizeHint() const override { return {300, 120}; }

signals:
    void componentClicked(designer::ComponentId id);

protected:
    void paintEvent(QPaintEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;

private:
    Document* mDoc;
    designer::ComponentId mSelected = 0;
    DesignFigures mFigures;
    double mScale = 1.0, mX0 = 0.0, mY0 = 0.0; ///< last paint's transform: px = x0 + scale * x
};

} // namespace app
