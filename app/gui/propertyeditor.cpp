#include "propertyeditor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "designer/physics/geometry.h"
#include "document.h"

namespace app {

using namespace designer;

QString kindDisplayName(ComponentKind k)
{
    switch (k) {
    case ComponentKind::NoseCone:
        return PropertyEditor::tr("Nose cone");
    case ComponentKind::BodyTube:
        return PropertyEditor::tr("Body tube");
    case ComponentKind::Transition:
        return PropertyEditor::tr("Transition");
    case ComponentKind::TrapezoidalFinSet:
        return PropertyEditor::tr("Trapezoidal fin set");
    case ComponentKind::EllipticalFinSet:
        return PropertyEditor::tr("Elliptical fin set");
    case ComponentKind::FreeformFinSet:
        return PropertyEditor::tr("Freeform fin set");
    case ComponentKind::TubeFinSet:
        return PropertyEditor::tr("Tube fin set");
    case ComponentKind::LaunchLug:
        return PropertyEditor::tr("Launch lug");
    case ComponentKind::RailButton:
        return PropertyEditor::tr("Rail button");
    case ComponentKind::InnerTube:
        return PropertyEditor::tr("Inner tube");
    case ComponentKind::Coupler:
        return PropertyEditor::tr("Coupler");
    case ComponentKind::CenteringRing:
        return PropertyEditor::tr("Centring ring");
    case ComponentKind::Bulkhead:
        return PropertyEditor::tr("Bulkhead");
    case ComponentKind::EngineBlock:
        return PropertyEditor::tr("Engine block");
    case ComponentKind::Parachute:
        return PropertyEditor::tr("Parachute");
    case ComponentKind::Streamer:
        return PropertyEditor::tr("Streamer");
    case ComponentKind::ShockCord:
        return PropertyEditor::tr("Shock cord");
    case ComponentKind::MassComponent:
        return PropertyEditor::tr("Mass component");
    }
    return {};
}

PropertyEditor::PropertyEditor(Document* doc, QWidget* parent) : QWidget(parent), mDoc(doc)
{
    auto* layout = new QVBoxLayout(this);
    mTitle = new QLabel;
    mTitle->setObjectName("propertyTitle");
    layout->addWidget(mTitle);
    auto* holder = new QWidget;
    mForm = new QFormLayout(holder);
    mForm->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(holder);
    layout->addStretch(1);
    connect(doc, &Document::rocketChanged, this, [this] {
        const Rocket& r = mDoc->rocket();
        const bool stage =
            std::any_of(r.stages.begin(), r.stages.end(), [this](const Stage& st) { return st.id == mId; });
        if (stage) // a stage's fields are few: rebuild, after the edit that caused it has returned
            QMetaObject::invokeMethod(
                this, [this] { rebuild(); }, Qt::QueuedConnection);
        else if (!findComponent(r, mId))
            setComponent(0);
        else
            refreshValues();
    });
    rebuild();
}

void PropertyEditor::setComponent(ComponentId id)
{
    if (id == mId && id != 0)
        return;
    mId = id;
    rebuild();
}

void PropertyEditor::edit(const std::function<void(Component&)>& change, const QString& text, int field)
{
    if (mRebuilding)
        return;
    designer::Rocket d = mDoc->rocket();
    Component* c = findComponent(d, mId);
    if (!c)
        return;
    const Component before = *c;
    change(*c);
    if (*c == before)
        return;
    // Merge consecutive edits of the same field of the same component.
    mDoc->setRocket(d, text, int(mId % 1000) * 100 + field + 1);
}

void PropertyEditor::editStage(const std::function<void(Stage&)>& change, const QString& text, int field)
{
    if (mRebuilding)
        return;
    designer::Rocket d = mDoc->rocket();
    for (Stage& st : d.stages)
        if (st.id == mId) {
            const Stage before = st;
            change(st);
            if (st == before)
                return;
            mDoc->setRocket(d, text, int(mId % 1000) * 100 + 90 + field);
            return;
        }
}

void PropertyEditor::buildStageEditor(const Stage& stage)
{
    const Rocket& r = mDoc->rocket();
    int index = 0;
    while (r.stages[std::size_t(index)].id != stage.id)
        ++index;
    const bool top = index == 0, bottom = index + 1 == int(r.stages.size());
    mTitle->setText(tr("<b>Stage %1 of %2</b> (stage 1 is the top stage, the last one burns first)")
                        .arg(index + 1)
                        .arg(r.stages.size()));
    auto* name = new QLineEdit(QString::fromStdString(stage.name));
    name->setObjectName("stageName");
    name->setToolTip(tr("Name of the stage"));
    connect(name, &QLineEdit::editingFinished, this, [this, name] {
        const std::string n = name->text().trimmed().toStdString();
        if (!n.empty())
            editStage([&](Stage& st) { st.name = n; }, tr("Rename stage"), 0);
    });
    mForm->addRow(tr("Name:"), name);
    if (!top) {
        auto* ev = new QComboBox;
        ev->setObjectName("stageSeparation");
        ev->addItems({tr("At burnout"), tr("At motor ejection"), tr("At a time after ignition"), tr("Never")});
        ev->setToolTip(tr("When this stage separates from the one above"));
        ev->setCurrentIndex(int(stage.separationEvent));
        connect(ev, &QComboBox::activated, this, [this](int i) {
            editStage([i](Stage& st) { st.separationEvent = SeparationEvent(i); }, tr("Change separation"), 1);
        });
        mForm->addRow(tr("Separation:"), ev);
        auto* delay = new QDoubleSpinBox;
        delay->setObjectName("stageSeparationDelay");
        delay->setRange(0, 600);
        delay->setDecimals(2);
        delay->setSuffix(tr(" s"));
        delay->setToolTip(tr("Delay after the separation event (after ignition for 'At a time'), seconds"));
        delay->setKeyboardTracking(false);
        delay->setValue(stage.separationDelay);
        connect(delay, &QDoubleSpinBox::valueChanged, this, [this](double v) {
            editStage([v](Stage& st) { st.separationDelay = v; }, tr("Change separation delay"), 2);
        });
        mForm->addRow(tr("Separation delay:"), delay);
    }
    if (!bottom) {
        auto* ign = new QDoubleSpinBox;
        ign->setObjectName("stageIgnitionDelay");
        ign->setRange(0, 600);
        ign->setDecimals(2);
        ign->setSuffix(tr(" s"));
        ign->setToolTip(tr("Delay from the separation of the stage below to this stage's ignition, seconds"));
        ign->setKeyboardTracking(false);
        ign->setValue(stage.ignitionDelay);
        connect(ign, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { editStage([v](Stage& st) { st.ignitionDelay = v; }, tr("Change ignition delay"), 3); });
        mForm->addRow(tr("Ignition delay:"), ign);
    }
}

void PropertyEditor::addNumber(const QString& objectName, const QString& label, const QString& unit, double scale,
    double min, double max, int decimals, const QString& tip, std::function<double(const Component&)> get,
    std::function<void(Component&, double)> set)
{
    auto* s = new QDoubleSpinBox;
    s->setObjectName(objectName);
    s->setRange(min, max);
    s->setDecimals(decimals);
    if (!unit.isEmpty())
        s->setSuffix(QLatin1Char(' ') + unit);
    s->setToolTip(unit.isEmpty() ? tip : tr("%1 (%2)").arg(tip, unit));
    s->setKeyboardTracking(false);
    s->setSingleStep(decimals == 0 ? 1.0 : std::pow(10.0, -std::min(decimals, 1)));
    const int field = mFieldCount++;
    connect(s, &QDoubleSpinBox::valueChanged, this, [this, set, scale, label, field](double v) {
        edit([&](Component& c) { set(c, v / scale); }, tr("Change %1").arg(label), field);
    });
    mRefreshers.push_back([s, get, scale](const Component& c) {
        const QSignalBlocker b(s);
        s->setValue(get(c) * scale);
    });
    mForm->addRow(label + QLatin1Char(':'), s);
}

void PropertyEditor::addChoice(const QString& objectName, const QString& label, const QStringList& options,
    const QString& tip, std::function<int(const Component&)> get, std::function<void(Component&, int)> set)
{
    auto* b = new QComboBox;
    b->setObjectName(objectName);
    b->addItems(options);
    b->setToolTip(tip);
    const int field = mFieldCount++;
    connect(b, &QComboBox::activated, this, [this, set, label, field](int i) {
        edit([&](Component& c) { set(c, i); }, tr("Change %1").arg(label), field);
    });
    mRefreshers.push_back([b, get](const Component& c) {
        const QSignalBlocker bl(b);
        b->setCurrentIndex(get(c));
    });
    mForm->addRow(label + QLatin1Char(':'), b);
}

void PropertyEditor::addCheck(const QString& objectName, const QString& label, const QString& tip,
    std::function<bool(const Component&)> get, std::function<void(Component&, bool)> set)
{
    auto* b = new QCheckBox(label);
    b->setObjectName(objectName);
    b->setToolTip(tip);
    const int field = mFieldCount++;
    connect(b, &QCheckBox::toggled, this, [this, set, label, field](bool on) {
        edit([&](Component& c) { set(c, on); }, tr("Change %1").arg(label), field);
    });
    mRefreshers.push_back([b, get](const Component& c) {
        const QSignalBlocker bl(b);
        b->setChecked(get(c));
    });
    mForm->addRow(QString(), b);
}

void PropertyEditor::refreshValues()
{
    const Component* c = findComponent(mDoc->rocket(), mId);
    if (!c)
        return;
    mRebuilding = true;
    for (auto& r : mRefreshers)
        r(*c);
    mRebuilding = false;
}

void PropertyEditor::rebuild()
{
    mRebuilding = true;
    while (mForm->rowCount() > 0)
        mForm->removeRow(0);
    mRefreshers.clear();
    mFieldCount = 0;
    for (const Stage& st : mDoc->rocket().stages)
        if (st.id == mId) {
            buildStageEditor(st);
            mRebuilding = false;
            return;
        }
    const Component* comp = findComponent(mDoc->rocket(), mId);
    if (!comp) {
        mTitle->setText(tr("Select a component to edit its properties."));
        mRebuilding = false;
        return;
    }
    mTitle->setText(tr("<b>%1</b>").arg(kindDisplayName(comp->kind())));
    const QString mm = tr("mm"), g = tr("g"), deg = tr("°"), m = tr("m"), s = tr("s");

    // Name.
    auto* name = new QLineEdit;
    name->setObjectName("propName");
    name->setToolTip(tr("Name of the component"));
    connect(name, &QLineEdit::editingFinished, this, [this, name] {
        const std::string n = name->text().trimmed().toStdString();
        if (!n.empty())
            edit([&](Component& c) { c.name = n; }, tr("Rename component"), 999);
    });
    mRefreshers.push_back([name](const Component& c) {
        const QSignalBlocker b(name);
        name->setText(QString::fromStdString(c.name));
    });
    mForm->addRow(tr("Name:"), name);

    // Position.
    const bool body = isExternalBody(comp->kind());
    if (!body) {
        addChoice(
            "propPlacement", tr("Position relative to"),
            {tr("Top of the parent"), tr("Middle of the parent"), tr("Bottom of the parent"), tr("After the previous"),
                tr("Nose tip (absolute)")},
            tr("How the offset is measured"), [](const Component& c) { return int(c.placement.method); },
            [](Component& c, int i) { c.placement.method = AxialMethod(i); });
    }
    addNumber(
        "propOffset", tr("Offset"), mm, 1000, -10000, 10000, 1, tr("Axial offset, aft positive"),
        [](const Component& c) { return c.placement.offset; }, [](Component& c, double v) { c.placement.offset = v; });

    // Material: the built-in list of the component's material type.
    {
        auto* box = new QComboBox;
        box->setObjectName("propMaterial");
        box->setToolTip(tr("Material (density)"));
        const MaterialType type = comp->material.type;
        std::vector<Material> mats;
        for (const Material& mat : builtinMaterials())
            if (mat.type == type)
                mats.push_back(mat);
        const QString unit = type == MaterialType::Bulk ? tr("kg/m³")
            : type == MaterialType::Surface             ? tr("kg/m²")
                                                        : tr("kg/m");
        for (const Material& mat : mats)
            box->addItem(tr("%1 (%2 %3)").arg(QString::fromStdString(mat.name)).arg(mat.density).arg(unit));
        connect(box, &QComboBox::activated, this, [this, mats](int i) {
            if (i >= 0 && i < int(mats.size()))
                edit([&](Component& c) { c.material = mats[std::size_t(i)]; }, tr("Change material"), 998);
        });
        mRefreshers.push_back([box, mats](const Component& c) {
            const QSignalBlocker b(box);
            for (std::size_t i = 0; i < mats.size(); ++i)
                if (mats[i].name == c.material.name)
                    box->setCurrentIndex(int(i));
        });
        if (!mats.empty())
            mForm->addRow(tr("Material:"), box);
    }

    const QStringList shapes{
        tr("Conical"), tr("Ogive"), tr("Ellipsoid"), tr("Parabolic"), tr("Power series"), tr("Haack")};
    const QStringList events{
        tr("At apogee"), tr("At altitude"), tr("Delay after apogee"), tr("Motor ejection"), tr("Never")};

    switch (comp->kind()) {
    case ComponentKind::NoseCone:
        addChoice(
            "propShape", tr("Shape"), shapes, tr("Profile of the nose cone"),
            [](const Component& c) { return int(c.as<NoseCone>()->shape); },
            [](Component& c, int i) { c.as<NoseCone>()->shape = NoseShape(i); });
        addNumber(
            "propShapeParameter", tr("Shape parameter"), QString(), 1, 0, 1, 3, tr("Shape parameter (0..1)"),
            [](const Component& c) { return c.as<NoseCone>()->shapeParameter; },
            [](Component& c, double v) { c.as<NoseCone>()->shapeParameter = v; });
        addNumber(
            "propLength", tr("Length"), mm, 1000, 1, 10000, 1, tr("Length of the nose cone"),
            [](const Component& c) { return c.as<NoseCone>()->length; },
            [](Component& c, double v) { c.as<NoseCone>()->length = v; });
        addNumber(
            "propBaseRadius", tr("Base radius"), mm, 1000, 1, 2000, 2, tr("Radius at the aft end"),
            [](const Component& c) { return c.as<NoseCone>()->baseRadius; },
            [](Component& c, double v) { c.as<NoseCone>()->baseRadius = v; });
        addNumber(
            "propThickness", tr("Wall thickness"), mm, 1000, 0, 100, 2, tr("Wall thickness"),
            [](const Component& c) { return c.as<NoseCone>()->thickness; },
            [](Component& c, double v) { c.as<NoseCone>()->thickness = v; });
        addNumber(
            "propShoulderLength", tr("Shoulder length"), mm, 1000, 0, 1000, 1, tr("Length of the shoulder"),
            [](const Component& c) { return c.as<NoseCone>()->shoulderLength; },
            [](Component& c, double v) { c.as<NoseCone>()->shoulderLength = v; });
        break;
    case ComponentKind::BodyTube:
        addNumber(
            "propLength", tr("Length"), mm, 1000, 1, 20000, 1, tr("Length of the tube"),
            [](const Component& c) { return c.as<BodyTube>()->length; },
            [](Component& c, double v) { c.as<BodyTube>()->length = v; });
        addNumber(
            "propOuterRadius", tr("Outer radius"), mm, 1000, 1, 2000, 2, tr("Outer radius of the tube"),
            [](const Component& c) { return c.as<BodyTube>()->outerRadius; },
            [](Component& c, double v) { c.as<BodyTube>()->outerRadius = v; });
        addNumber(
            "propThickness", tr("Wall thickness"), mm, 1000, 0, 100, 2, tr("Wall thickness"),
            [](const Component& c) { return c.as<BodyTube>()->thickness; },
            [](Component& c, double v) { c.as<BodyTube>()->thickness = v; });
        break;
    case ComponentKind::Transition:
        addChoice(
            "propShape", tr("Shape"), shapes, tr("Profile of the transition"),
            [](const Component& c) { return int(c.as<Transition>()->shape); },
            [](Component& c, int i) { c.as<Transition>()->shape = NoseShape(i); });
        addNumber(
            "propLength", tr("Length"), mm, 1000, 1, 10000, 1, tr("Length of the transition"),
            [](const Component& c) { return c.as<Transition>()->length; },
            [](Component& c, double v) { c.as<Transition>()->length = v; });
        addNumber(
            "propForeRadius", tr("Fore radius"), mm, 1000, 0, 2000, 2, tr("Radius at the fore end"),
            [](const Component& c) { return c.as<Transition>()->foreRadius; },
            [](Component& c, double v) { c.as<Transition>()->foreRadius = v; });
        addNumber(
            "propAftRadius", tr("Aft radius"), mm, 1000, 0, 2000, 2, tr("Radius at the aft end"),
            [](const Component& c) { return c.as<Transition>()->aftRadius; },
            [](Component& c, double v) { c.as<Transition>()->aftRadius = v; });
        addNumber(
            "propThickness", tr("Wall thickness"), mm, 1000, 0, 100, 2, tr("Wall thickness"),
            [](const Component& c) { return c.as<Transition>()->thickness; },
            [](Component& c, double v) { c.as<Transition>()->thickness = v; });
        break;
    case ComponentKind::TrapezoidalFinSet:
        addNumber(
            "propFinCount", tr("Number of fins"), QString(), 1, 1, 8, 0, tr("Fins in the set"),
            [](const Component& c) { return double(c.as<TrapezoidalFinSet>()->fins.count); },
            [](Component& c, double v) { c.as<TrapezoidalFinSet>()->fins.count = int(std::lround(v)); });
        addNumber(
            "propRootChord", tr("Root chord"), mm, 1000, 1, 5000, 1, tr("Chord at the body"),
            [](const Component& c) { return c.as<TrapezoidalFinSet>()->rootChord; },
            [](Component& c, double v) { c.as<TrapezoidalFinSet>()->rootChord = v; });
        addNumber(
            "propTipChord", tr("Tip chord"), mm, 1000, 0, 5000, 1, tr("Chord at the tip"),
            [](const Component& c) { return c.as<TrapezoidalFinSet>()->tipChord; },
            [](Component& c, double v) { c.as<TrapezoidalFinSet>()->tipChord = v; });
        addNumber(
            "propSpan", tr("Height"), mm, 1000, 1, 5000, 1, tr("Span of one fin, root to tip"),
            [](const Component& c) { return c.as<TrapezoidalFinSet>()->span; },
            [](Component& c, double v) { c.as<TrapezoidalFinSet>()->span = v; });
        addNumber(
            "propSweep", tr("Sweep length"), mm, 1000, -5000, 5000, 1,
            tr("Root leading edge to tip leading edge, aft positive"),
            [](const Component& c) { return c.as<TrapezoidalFinSet>()->sweepLength; },
            [](Component& c, double v) { c.as<TrapezoidalFinSet>()->sweepLength = v; });
        addNumber(
            "propFinThickness", tr("Thickness"), mm, 1000, 0.1, 100, 2, tr("Fin thickness"),
            [](const Component& c) { return c.as<TrapezoidalFinSet>()->fins.thickness; },
            [](Component& c, double v) { c.as<TrapezoidalFinSet>()->fins.thickness = v; });
        addNumber(
            "propCant", tr("Cant"), deg, 1, -15, 15, 2, tr("Cant angle of the fins"),
            [](const Component& c) { return c.as<TrapezoidalFinSet>()->fins.cantDeg; },
            [](Component& c, double v) { c.as<TrapezoidalFinSet>()->fins.cantDeg = v; });
        break;
    case ComponentKind::EllipticalFinSet:
        addNumber(
            "propFinCount", tr("Number of fins"), QString(), 1, 1, 8, 0, tr("Fins in the set"),
            [](const Component& c) { return double(c.as<EllipticalFinSet>()->fins.count); },
            [](Component& c, double v) { c.as<EllipticalFinSet>()->fins.count = int(std::lround(v)); });
        addNumber(
            "propRootChord", tr("Root chord"), mm, 1000, 1, 5000, 1, tr("Chord at the body"),
            [](const Component& c) { return c.as<EllipticalFinSet>()->rootChord; },
            [](Component& c, double v) { c.as<EllipticalFinSet>()->rootChord = v; });
        addNumber(
            "propSpan", tr("Height"), mm, 1000, 1, 5000, 1, tr("Span of one fin, root to tip"),
            [](const Component& c) { return c.as<EllipticalFinSet>()->span; },
            [](Component& c, double v) { c.as<EllipticalFinSet>()->span = v; });
        break;
    case ComponentKind::TubeFinSet:
        addNumber(
            "propFinCount", tr("Number of fins"), QString(), 1, 1, 12, 0, tr("Tubes in the set"),
            [](const Component& c) { return double(c.as<TubeFinSet>()->count); },
            [](Component& c, double v) { c.as<TubeFinSet>()->count = int(std::lround(v)); });
        addNumber(
            "propLength", tr("Length"), mm, 1000, 1, 5000, 1, tr("Length of the tubes"),
            [](const Component& c) { return c.as<TubeFinSet>()->length; },
            [](Component& c, double v) { c.as<TubeFinSet>()->length = v; });
        addNumber(
            "propOuterRadius", tr("Outer radius"), mm, 1000, 1, 500, 2, tr("Outer radius of the tubes"),
            [](const Component& c) { return c.as<TubeFinSet>()->outerRadius; },
            [](Component& c, double v) { c.as<TubeFinSet>()->outerRadius = v; });
        break;
    case ComponentKind::LaunchLug:
        addNumber(
            "propLength", tr("Length"), mm, 1000, 1, 5000, 1, tr("Length of the lug"),
            [](const Component& c) { return c.as<LaunchLug>()->length; },
            [](Component& c, double v) { c.as<LaunchLug>()->length = v; });
        addNumber(
            "propOuterRadius", tr("Outer radius"), mm, 1000, 0.5, 100, 2, tr("Outer radius of the lug"),
            [](const Component& c) { return c.as<LaunchLug>()->outerRadius; },
            [](Component& c, double v) { c.as<LaunchLug>()->outerRadius = v; });
        break;
    case ComponentKind::InnerTube:
        addNumber(
            "propLength", tr("Length"), mm, 1000, 1, 5000, 1, tr("Length of the tube"),
            [](const Component& c) { return c.as<InnerTube>()->length; },
            [](Component& c, double v) { c.as<InnerTube>()->length = v; });
        addNumber(
            "propOuterRadius", tr("Outer radius"), mm, 1000, 0.5, 1000, 2, tr("Outer radius of the tube"),
            [](const Component& c) { return c.as<InnerTube>()->outerRadius; },
            [](Component& c, double v) { c.as<InnerTube>()->outerRadius = v; });
        addNumber(
            "propThickness", tr("Wall thickness"), mm, 1000, 0, 100, 2, tr("Wall thickness"),
            [](const Component& c) { return c.as<InnerTube>()->thickness; },
            [](Component& c, double v) { c.as<InnerTube>()->thickness = v; });
        break;
    case ComponentKind::Coupler:
    case ComponentKind::CenteringRing:
    case ComponentKind::Bulkhead:
    case ComponentKind::EngineBlock:
        addNumber(
            "propLength", tr("Length"), mm, 1000, 0.1, 5000, 1, tr("Axial length"),
            [](const Component& c) { return componentLength(c); },
            [](Component& c, double v) {
                std::visit(
                    [v](auto& d) {
                        if constexpr (requires { d.length; })
                            d.length = v;
                    },
                    c.data);
            });
        break;
    case ComponentKind::Parachute:
        addNumber(
            "propDiameter", tr("Diameter"), mm, 1000, 10, 20000, 0, tr("Canopy diameter"),
            [](const Component& c) { return c.as<designer::Parachute>()->diameter; },
            [](Component& c, double v) { c.as<designer::Parachute>()->diameter = v; });
        addNumber(
            "propCd", tr("Drag coefficient"), QString(), 1, 0.1, 3, 2, tr("Drag coefficient on the canopy area"),
            [](const Component& c) { return c.as<designer::Parachute>()->cd; },
            [](Component& c, double v) { c.as<designer::Parachute>()->cd = v; });
        addChoice(
            "propDeploy", tr("Deploys"), events, tr("When the canopy opens"),
            [](const Component& c) { return int(c.as<designer::Parachute>()->deploy.event); },
            [](Component& c, int i) { c.as<designer::Parachute>()->deploy.event = DeployEvent(i); });
        addNumber(
            "propDeployAltitude", tr("Deployment altitude"), m, 1, 0, 30000, 0,
            tr("Altitude above the launch site (for 'At altitude')"),
            [](const Component& c) { return c.as<designer::Parachute>()->deploy.altitude; },
            [](Component& c, double v) { c.as<designer::Parachute>()->deploy.altitude = v; });
        addNumber(
            "propDeployDelay", tr("Deployment delay"), s, 1, 0, 600, 1, tr("Delay after the event"),
            [](const Component& c) { return c.as<designer::Parachute>()->deploy.delay; },
            [](Component& c, double v) { c.as<designer::Parachute>()->deploy.delay = v; });
        break;
    case ComponentKind::Streamer:
        addNumber(
            "propLength", tr("Strip length"), mm, 1000, 10, 20000, 0, tr("Length of the strip"),
            [](const Component& c) { return c.as<Streamer>()->stripLength; },
            [](Component& c, double v) { c.as<Streamer>()->stripLength = v; });
        addNumber(
            "propWidth", tr("Strip width"), mm, 1000, 1, 5000, 0, tr("Width of the strip"),
            [](const Component& c) { return c.as<Streamer>()->stripWidth; },
            [](Component& c, double v) { c.as<Streamer>()->stripWidth = v; });
        break;
    case ComponentKind::MassComponent:
        addNumber(
            "propMass", tr("Mass"), g, 1000, 0, 1e6, 1, tr("Mass of the component"),
            [](const Component& c) { return c.as<MassComponent>()->mass; },
            [](Component& c, double v) { c.as<MassComponent>()->mass = v; });
        addNumber(
            "propLength", tr("Length"), mm, 1000, 0, 5000, 1, tr("Axial extent"),
            [](const Component& c) { return c.as<MassComponent>()->length; },
            [](Component& c, double v) { c.as<MassComponent>()->length = v; });
        break;
    case ComponentKind::ShockCord:
        addNumber(
            "propCordLength", tr("Cord length"), mm, 1000, 0, 50000, 0, tr("Length of the cord"),
            [](const Component& c) { return c.as<ShockCord>()->cordLength; },
            [](Component& c, double v) { c.as<ShockCord>()->cordLength = v; });
        break;
    default:
        break;
    }

    // Motor mount (body and inner tubes).
    if (motorMountOf(*comp)) {
        addCheck(
            "propMotorMount", tr("Motor mount"), tr("This tube holds a motor"),
            [](const Component& c) { return motorMountOf(c)->isMotorMount; },
            [](Component& c, bool on) { motorMountOf(c)->isMotorMount = on; });
        auto* motorLabel = new QLabel;
        motorLabel->setObjectName("propMotorLabel");
        auto* choose = new QPushButton(tr("Choose motor…"));
        choose->setObjectName("chooseMotor");
        choose->setToolTip(tr("Pick a motor from the motor database"));
        connect(choose, &QPushButton::clicked, this, [this] { emit chooseMotorRequested(mId); });
        mRefreshers.push_back([motorLabel, choose](const Component& c) {
            const MotorMount* mnt = motorMountOf(c);
            choose->setEnabled(mnt->isMotorMount);
            motorLabel->setText(mnt->motor.designation.empty()
                    ? tr("(no motor)")
                    : tr("%1 %2").arg(QString::fromStdString(mnt->motor.manufacturer),
                          QString::fromStdString(mnt->motor.designation)));
        });
        mForm->addRow(tr("Motor:"), motorLabel);
        mForm->addRow(QString(), choose);
        addNumber(
            "propMotorDelay", tr("Ejection delay"), s, 1, -1, 60, 1,
            tr("Ejection charge delay after burnout (negative = plugged)"),
            [](const Component& c) { return motorMountOf(c)->motor.delay; },
            [](Component& c, double v) { motorMountOf(c)->motor.delay = v; });
        addNumber(
            "propOverhang", tr("Motor overhang"), mm, 1000, -1000, 1000, 1,
            tr("Length the motor sticks out of the aft end"),
            [](const Component& c) { return motorMountOf(c)->overhang; },
            [](Component& c, double v) { motorMountOf(c)->overhang = v; });
    }

    // Mass override.
    addCheck(
        "propOverrideMass", tr("Override mass"), tr("Use the mass below instead of the computed one"),
        [](const Component& c) { return c.massOverride.overrideMass; },
        [](Component& c, bool on) { c.massOverride.overrideMass = on; });
    addNumber(
        "propOverrideMassValue", tr("Mass override"), g, 1000, 0, 1e6, 1, tr("Mass used when the override is on"),
        [](const Component& c) { return c.massOverride.mass; },
        [](Component& c, double v) { c.massOverride.mass = v; });

    mRebuilding = false;
    refreshValues();
}

} // namespace app
