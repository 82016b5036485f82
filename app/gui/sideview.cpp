#include "sideview.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <cmath>

#include "designer/physics/geometry.h"
#include "document.h"

namespace app {

using namespace designer;

SideView::SideView(Document* doc, QWidget* parent) : QWidget(parent), mDoc(doc)
{
    setObjectName("sideView");
    setToolTip(tr("Side view: blue circle = centre of gravity, red circle = centre of pressure"));
    setAutoFillBackground(true);
    setBackgroundRole(QPalette::Base);
    connect(doc, &Document::rocketChanged, this, qOverload<>(&QWidget::update));
}

void SideView::setSelected(ComponentId id)
{
    mSelected = id;
    update();
}

void SideView::setFigures(const DesignFigures& f)
{
    mFigures = f;
    update();
}

void SideView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const Rocket& r = mDoc->rocket();
    const double length = rocketLength(r);
    const double radius = maxBodyRadius(r);
    if (length <= 0.0 || radius <= 0.0) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect(), Qt::AlignCenter,
            mDoc->hasImportedTables()
                ? tr("Vehicle tables imported from %1 (no component design)").arg(mDoc->importedFrom())
                : tr("Empty design: add a nose cone and a body tube."));
        return;
    }
    const auto placed = layoutRocket(r);
    // Fin span can exceed the body radius: include it in the vertical extent.
    double maxY = radius;
    for (const auto& pc : placed) {
        FinGeometry fg;
        if (finGeometry(*pc.component, &fg))
            maxY = std::max(maxY, radius + fg.span);
    }
    const double margin = 30;
    mScale = std::min((width() - 2 * margin) / length, (height() - 2 * margin - 20) / (2 * maxY));
    mX0 = (width() - mScale * length) / 2;
    mY0 = height() / 2.0 - 10;
    auto X = [&](double x) { return mX0 + mScale * x; };
    auto Y = [&](double y) { return mY0 - mScale * y; };

    const QColor bodyFill(235, 235, 245), line(40, 40, 60), selected(255, 150, 0);
    for (const auto& pc : placed) {
        const Component& c = *pc.component;
        const bool sel = c.id == mSelected;
        QPen pen(sel ? selected : line, sel ? 2.5 : 1.2);
        p.setPen(pen);
        const double top = pc.top, len = pc.length;
        if (isExternalBody(c.kind())) {
            QPainterPath path;
            const int n = 40;
            auto radiusAt = [&](double x) {
                if (auto* nc = c.as<NoseCone>())
                    return profileRadius(nc->shape, nc->shapeParameter, nc->length, 0.0, nc->baseRadius, x);
                if (auto* tn = c.as<Transition>())
                    return profileRadius(tn->shape, tn->shapeParameter, tn->length, tn->foreRadius, tn->aftRadius, x);
                return foreRadius(c);
            };
            path.moveTo(X(top), Y(0));
            for (int i = 0; i <= n; ++i) {
                const double x = len * i / n;
                path.lineTo(X(top + x), Y(radiusAt(x)));
            }
            path.lineTo(X(top + len), Y(0));
            for (int i = n; i >= 0; --i) {
                const double x = len * i / n;
                path.lineTo(X(top + x), Y(-radiusAt(x)));
            }
            path.closeSubpath();
            p.setBrush(sel ? QColor(255, 225, 180) : bodyFill);
            p.drawPath(path);
        } else if (isFinSet(c.kind())) {
            FinGeometry fg;
            const double rootR = pc.parent ? aftRadius(*pc.parent) : radius;
            p.setBrush(sel ? QColor(255, 210, 150) : QColor(200, 210, 230));
            if (auto* t = c.as<TrapezoidalFinSet>()) {
                for (int side : {1, -1}) {
                    QPolygonF poly;
                    poly << QPointF(X(top), Y(side * rootR))
                         << QPointF(X(top + t->sweepLength), Y(side * (rootR + t->span)))
                         << QPointF(X(top + t->sweepLength + t->tipChord), Y(side * (rootR + t->span)))
                         << QPointF(X(top + t->rootChord), Y(side * rootR));
                    p.drawPolygon(poly);
                }
            } else if (finGeometry(c, &fg)) {
                for (int side : {1, -1})
                    p.drawRect(QRectF(
                        QPointF(X(top), Y(side * rootR)), QPointF(X(top + fg.rootChord), Y(side * (rootR + fg.span)))));
            } else if (auto* tf = c.as<TubeFinSet>()) {
                for (int side : {1, -1})
                    p.drawRect(QRectF(QPointF(X(top), Y(side * rootR)),
                        QPointF(X(top + tf->length), Y(side * (rootR + 2 * tf->outerRadius)))));
            }
        } else {
            // Internal components and recovery: dashed outlines.
            double rOut = innerRadius(c);
            if (auto* it = c.as<InnerTube>())
                rOut = it->outerRadius;
            else if (auto* pa = c.as<designer::Parachute>())
                rOut = pa->packedRadius;
            else if (auto* mc = c.as<MassComponent>())
                rOut = mc->radius;
            else if (pc.parent && rOut <= 0)
                rOut = innerRadius(*pc.parent);
            if (rOut <= 0 && pc.parent)
                rOut = 0.8 * innerRadius(*pc.parent);
            if (c.kind() == ComponentKind::LaunchLug) {
                const double br = pc.parent ? foreRadius(*pc.parent) : radius;
                const double h = 2 * c.as<LaunchLug>()->outerRadius;
                p.setBrush(QColor(180, 180, 180));
                p.drawRect(QRectF(QPointF(X(top), Y(br)), QPointF(X(top + std::max(len, 0.005)), Y(br + h))));
                continue;
            }
            if (auto* rb = c.as<RailButton>()) {
                const double br = pc.parent ? foreRadius(*pc.parent) : radius;
                p.setBrush(QColor(180, 180, 180));
                for (int i = 0; i < std::max(1, rb->count); ++i) {
                    const double x = top + i * rb->spacing;
                    p.drawRect(QRectF(QPointF(X(x), Y(br)), QPointF(X(x + rb->outerDiameter), Y(br + rb->height))));
                }
                continue;
            }
            QPen dash(sel ? selected : QColor(90, 90, 120), sel ? 2.0 : 1.0, Qt::DashLine);
            p.setPen(dash);
            p.setBrush(isRecovery(c.kind()) ? QColor(255, 120, 120, 60) : QColor(120, 120, 200, 30));
            p.drawRect(QRectF(QPointF(X(top), Y(rOut)), QPointF(X(top + std::max(len, 0.002)), Y(-rOut))));
        }
    }

    // CG and CP markers.
    auto marker = [&](double x, const QColor& c, const QString& label, bool cross) {
        const QPointF at(X(x), Y(0));
        p.setPen(QPen(c, 2));
        p.setBrush(Qt::white);
        p.drawEllipse(at, 8, 8);
        if (cross) {
            p.setBrush(c);
            p.drawPie(QRectF(at.x() - 8, at.y() - 8, 16, 16), 0, 90 * 16);
            p.drawPie(QRectF(at.x() - 8, at.y() - 8, 16, 16), 180 * 16, 90 * 16);
        } else {
            p.setBrush(c);
            p.drawEllipse(at, 3, 3);
        }
        p.setPen(c);
        p.drawText(QPointF(at.x() - 20, height() - 8), label);
    };
    if (mFigures.valid) {
        marker(mFigures.cg, QColor(20, 60, 200), tr("CG %1 mm").arg(mFigures.cg * 1000, 0, 'f', 0), true);
        marker(mFigures.cp, QColor(210, 30, 30), tr("CP %1 mm").arg(mFigures.cp * 1000, 0, 'f', 0), false);
    }
    // Scale bar: 100 mm.
    p.setPen(QPen(line, 1));
    const double bar = length > 2.0 ? 0.5 : 0.1;
    p.drawLine(QPointF(10, 12), QPointF(10 + mScale * bar, 12));
    p.drawText(QPointF(14 + mScale * bar, 16), tr("%1 mm").arg(bar * 1000, 0, 'f', 0));
}

void SideView::mousePressEvent(QMouseEvent* e)
{
    const Rocket& r = mDoc->rocket();
    const double x = (e->position().x() - mX0) / mScale;
    const double y = std::abs((mY0 - e->position().y()) / mScale);
    ComponentId best = 0;
    int bestDepth = -1;
    for (const auto& pc : layoutRocket(r)) {
        if (x < pc.top || x > pc.top + pc.length)
            continue;
        const double rad = isExternalBody(pc.component->kind())
            ? std::max(foreRadius(*pc.component), aftRadius(*pc.component))
            : maxBodyRadius(r) * 2;
        if (y <= rad && pc.depth >= bestDepth) {
            best = pc.component->id;
            bestDepth = pc.depth;
        }
    }
    if (best)
        emit componentClicked(best);
}

} // namespace app
