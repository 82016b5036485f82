// GUI test: build a model rocket from an empty document through the real
// widgets (the design tab's Add menu, the component tree and the property
// editor), check the live stability margin, then undo everything.
#include <QtTest>

#include <QAction>
#include <QCheckBox>
#include <QPushButton>
#include <QMimeData>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QTableWidget>
#include <QToolButton>
#include <QTreeView>
#include <QUndoStack>

#include "componenttreemodel.h"
#include "designer/model/component_fields.h"
#include "designer/physics/vehicle_tables.h"
#include "designtab.h"
#include "document.h"
#include "guiapp.h"
#include "mainwindow.h"
#include "motordialog.h"
#include "propertyeditor.h"

using namespace app;

/// The editor's object names of designer::fields' fields ("prop" + Key).
struct FieldKeys {
    QStringList keys;
    void add(const designer::Field& f, bool skip = false)
    {
        if (!skip) {
            QString k = QString::fromLatin1(f.key);
            k[0] = k[0].toUpper();
            keys << "prop" + k;
        }
    }
    void num(const designer::Field& f, double&) { add(f); }
    void integer(const designer::Field& f, int&) { add(f); }
    void flag(const designer::Field& f, bool&) { add(f); }
    void text(const designer::Field& f, std::string&) { add(f, true); }
    void points(const designer::Field& f, std::vector<designer::FinPoint>&) { add(f); }
    template <class E, std::size_t N> void choice(const designer::Field& f, E&, const char* const (&)[N]) { add(f); }
};

class TestDesignWorkflow : public QObject {
    Q_OBJECT

    QAction* addAction(DesignTab* d, const char* kind)
    {
        auto* button = d->findChild<QToolButton*>("addComponent");
        return button ? button->menu()->findChild<QAction*>(QStringLiteral("add_") + kind) : nullptr;
    }
    // Type a value into a property spin box the way a user does (the
    // spin boxes do not track the keyboard: the edit lands on Enter).
    void setProperty(DesignTab* d, const char* name, double displayValue)
    {
        auto* s = d->propertyEditor()->findChild<QDoubleSpinBox*>(name);
        QVERIFY2(s, name);
        s->setFocus();
        s->selectAll();
        QTest::keyClicks(s, QString::number(displayValue, 'f', s->decimals()).replace('.', s->locale().decimalPoint()));
        QTest::keyClick(s, Qt::Key_Enter);
        QCOMPARE(s->value(), displayValue);
    }
    void selectInTree(DesignTab* d, designer::ComponentId id)
    {
        const QModelIndex i = d->treeModel()->indexOf(id);
        QVERIFY(i.isValid());
        QTreeView* tree = d->tree();
        tree->scrollTo(i);
        const QRect r = tree->visualRect(i);
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, r.center());
        QCOMPARE(d->selectedId(), id);
    }

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("RocketrySimulatorTest");
        QStandardPaths::setTestModeEnabled(true);
    }

    void buildUndoRedo()
    {
        MainWindow w;
        w.setProperty("noDialogs", true);
        w.resize(1280, 820);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        DesignTab* d = w.designTab();
        Document* doc = w.document();
        const designer::Rocket empty = doc->rocket();
        QCOMPARE(d->treeModel()->rowCount(d->treeModel()->index(0, 0)), 0);
        QVERIFY(!d->figures().valid);

        // Nose cone: ogive 100 mm x 12.5 mm radius (24.8 mm tube).
        QAction* nose = addAction(d, "nosecone");
        QVERIFY(nose);
        nose->trigger();
        const designer::ComponentId noseId = d->selectedId();
        QVERIFY(noseId != 0);
        setProperty(d, "propLength", 100.0);
        setProperty(d, "propBaseRadius", 12.4);

        // Body tube 300 mm, same radius, selected stage -> added after the nose.
        selectInTree(d, doc->rocket().stages.front().id);
        addAction(d, "bodytube")->trigger();
        const designer::ComponentId tubeId = d->selectedId();
        QVERIFY(tubeId != noseId);
        setProperty(d, "propLength", 300.0);
        setProperty(d, "propOuterRadius", 12.4);
        QCOMPARE(doc->rocket().stages.front().components.size(), std::size_t(2));

        // Fins inside the tube, at its aft end.
        selectInTree(d, tubeId);
        addAction(d, "trapezoidfinset")->trigger();
        const designer::ComponentId finId = d->selectedId();
        setProperty(d, "propRootChord", 60.0);
        setProperty(d, "propTipChord", 30.0);
        setProperty(d, "propSpan", 45.0);
        setProperty(d, "propSweepLength", 30.0);

        // Motor mount inner tube with a motor from the database.
        selectInTree(d, tubeId);
        addAction(d, "innertube")->trigger();
        const designer::ComponentId mountId = d->selectedId();
        setProperty(d, "propLength", 70.0);
        setProperty(d, "propOuterRadius", 9.5);
        auto* mountBox = d->propertyEditor()->findChild<QCheckBox*>("propMotorMount");
        QVERIFY(mountBox);
        mountBox->click();
        QVERIFY(designer::findComponent(doc->rocket(), mountId)->as<designer::InnerTube>()->mount.isMotorMount);
        // The motor chooser is modal: drive it from a timer.
        bool dialogSeen = false;
        QTimer::singleShot(200, this, [&] {
            for (QWidget* top : QApplication::topLevelWidgets())
                if (auto* dlg = qobject_cast<MotorDialog*>(top)) {
                    dialogSeen = true;
                    QTest::keyClicks(dlg->searchField(), "C6");
                    QVERIFY(dlg->visibleCount() > 0);
                    dlg->selectByName("Estes", "C6");
                    if (!dlg->selected())
                        dlg->table()->selectRow(0);
                    dlg->accept();
                }
        });
        auto* choose = d->propertyEditor()->findChild<QPushButton*>("chooseMotor");
        QVERIFY(choose && choose->isEnabled());
        choose->click();
        QVERIFY(dialogSeen);
        const auto* mount = designer::motorMountOf(*designer::findComponent(doc->rocket(), mountId));
        QVERIFY(!mount->motor.curve.time.empty());
        QVERIFY(QString::fromStdString(mount->motor.designation).startsWith("C6"));

        // Parachute in the tube.
        selectInTree(d, tubeId);
        addAction(d, "parachute")->trigger();
        setProperty(d, "propDiameter", 300.0);

        // Live figures: the label and the figures agree with the designer's own lift-off summary.
        const designer::LiftoffSummary ref = designer::liftoffSummary(doc->rocket());
        QVERIFY(d->figures().valid);
        QCOMPARE(d->figures().margin, ref.margin);
        QCOMPARE(d->figures().mass, ref.mass);
        QVERIFY2(ref.margin > 0.5 && ref.margin < 5.0, qPrintable(QString::number(ref.margin)));
        auto* label = d->findChild<QLabel*>("designFigures");
        QVERIFY(label->text().contains(QString::number(ref.margin, 'f', 2)));
        // Length: 100 mm nose + 300 mm tube.
        QCOMPARE(qRound(d->figures().length * 1000), 400);

        // Bigger fins move the CP aft: the margin shown grows, live.
        const double before = d->figures().margin;
        selectInTree(d, finId);
        setProperty(d, "propSpan", 60.0);
        QVERIFY(d->figures().margin > before);

        // Copy / paste a component and delete it again.
        selectInTree(d, finId);
        const int undoBefore = doc->undoStack()->count();
        d->findChild<QAction*>("copyComponent")->trigger();
        selectInTree(d, tubeId);
        d->findChild<QAction*>("pasteComponent")->trigger();
        QCOMPARE(designer::findComponent(doc->rocket(), tubeId)->children.size(), std::size_t(4));
        d->findChild<QAction*>("removeComponent")->trigger();
        QCOMPARE(designer::findComponent(doc->rocket(), tubeId)->children.size(), std::size_t(3));
        QCOMPARE(doc->undoStack()->count(), undoBefore + 2);

        const double finalMass = designer::liftoffSummary(doc->rocket()).mass;
        QVERIFY(finalMass > ref.mass); // the bigger fins weigh more
        // The document is modified; undo everything through the Edit menu action.
        QVERIFY(doc->isModified());
        QAction* undo = w.findChild<QAction*>("undoAction");
        QVERIFY(undo);
        int steps = 0;
        while (undo->isEnabled()) {
            undo->trigger();
            ++steps;
            QVERIFY(steps < 1000);
        }
        QVERIFY2(steps >= 15, qPrintable(QString::number(steps)));
        QVERIFY(doc->rocket() == empty);
        QVERIFY(!doc->isModified());
        QCOMPARE(d->treeModel()->rowCount(d->treeModel()->index(0, 0)), 0);
        QVERIFY(!d->figures().valid);

        // ... and redo it all: the same rocket again.
        QAction* redo = w.findChild<QAction*>("redoAction");
        while (redo->isEnabled())
            redo->trigger();
        QCOMPARE(designer::liftoffSummary(doc->rocket()).mass, finalMass);
        QVERIFY(doc->isModified());
    }

    void stages()
    {
        MainWindow w;
        w.setProperty("noDialogs", true);
        w.show();
        DesignTab* d = w.designTab();
        Document* doc = w.document();
        d->findChild<QAction*>("addStage")->trigger();
        QCOMPARE(doc->rocket().stages.size(), std::size_t(2));
        const designer::ComponentId booster = doc->rocket().stages.back().id;
        QCOMPARE(d->selectedId(), booster);
        QTRY_VERIFY(d->propertyEditor()->findChild<QDoubleSpinBox*>("stageSeparationDelay"));
        // The bottom stage has no ignition delay (it burns first); the top one no separation.
        QVERIFY(!d->propertyEditor()->findChild<QDoubleSpinBox*>("stageIgnitionDelay"));
        auto* sep = d->propertyEditor()->findChild<QDoubleSpinBox*>("stageSeparationDelay");
        sep->setValue(1.5);
        QCOMPARE(doc->rocket().stages.back().separationDelay, 1.5);
        // A body tube added with the booster selected goes into the booster.
        const designer::ComponentId tube = d->addComponent(designer::ComponentKind::BodyTube);
        QVERIFY(tube);
        QCOMPARE(doc->rocket().stages.back().components.size(), std::size_t(1));
        QCOMPARE(doc->rocket().stages.back().components.front().id, tube);
        // Delete the stage, then undo everything.
        d->select(booster);
        d->findChild<QAction*>("removeComponent")->trigger();
        QCOMPARE(doc->rocket().stages.size(), std::size_t(1));
        while (doc->undoStack()->canUndo())
            doc->undoStack()->undo();
        QCOMPARE(doc->rocket().stages.size(), std::size_t(1));
        QVERIFY(doc->rocket() == designer::makeEmptyRocket());
    }

    void editorShowsEveryField()
    {
        // The design using every part of the format: for every component,
        // the property editor has a widget for each field designer::fields
        // lists (the motor's names are the motor chooser's), and a freeform
        // fin's outline and a nose cone's shoulder are edited through them.
        MainWindow w;
        w.setProperty("noDialogs", true);
        QString error;
        QVERIFY2(w.openFile(ROCKETSIM_TEST_DATA_DIR "/designs/every_field.rsim", &error), qPrintable(error));
        DesignTab* d = w.designTab();
        PropertyEditor* e = d->propertyEditor();
        int checked = 0;
        std::vector<designer::ComponentId> ids;
        std::function<void(const designer::Component&)> collect = [&](const designer::Component& c) {
            ids.push_back(c.id);
            for (const auto& k : c.children)
                collect(k);
        };
        for (const auto& st : w.document()->rocket().stages)
            for (const auto& c : st.components)
                collect(c);
        QVERIFY(ids.size() >= 18);
        for (designer::ComponentId id : ids) {
            e->setComponent(id);
            designer::Component c = *designer::findComponent(w.document()->rocket(), id);
            FieldKeys k;
            std::visit(
                [&k](auto& data) {
                    designer::fields(k, data);
                    if constexpr (requires { data.deploy; })
                        designer::fields(k, data.deploy);
                },
                c.data);
            if (auto* m = designer::motorMountOf(c))
                designer::fields(k, *m);
            for (const QString& key : k.keys) {
                QVERIFY2(e->findChild<QWidget*>(key), qPrintable(QString::fromStdString(c.name) + ": " + key));
                ++checked;
            }
        }
        QVERIFY(checked > 80);

        // A nose cone's shoulder length (not editable before issue 12).
        for (designer::ComponentId id : ids) {
            const designer::Component* c = designer::findComponent(w.document()->rocket(), id);
            if (c->kind() == designer::ComponentKind::NoseCone) {
                selectInTree(d, id);
                setProperty(d, "propShoulderLength", 42.0);
                QCOMPARE(designer::findComponent(w.document()->rocket(), id)->as<designer::NoseCone>()->shoulderLength,
                    0.042);
            }
            if (c->kind() == designer::ComponentKind::FreeformFinSet) {
                selectInTree(d, id);
                auto* line = e->findChild<QLineEdit*>("propFinPoint");
                QVERIFY(line);
                line->setText("0, 0; 50, 30; 80, 30; 100, 0");
                emit line->editingFinished();
                const std::vector<designer::FinPoint> pts =
                    designer::findComponent(w.document()->rocket(), id)->as<designer::FreeformFinSet>()->points;
                QCOMPARE(pts.size(), std::size_t(4));
                QCOMPARE(pts[1].x, 0.05);
                QCOMPARE(pts[1].y, 0.03);
                w.document()->undoStack()->undo();
                QVERIFY(
                    designer::findComponent(w.document()->rocket(), id)->as<designer::FreeformFinSet>()->points != pts);
            }
        }
    }

    void dragAndDropRules()
    {
        Document doc;
        ComponentTreeModel model(&doc);
        designer::Rocket d = doc.rocket();
        designer::Component tube = designer::makeComponent(designer::ComponentKind::BodyTube);
        designer::Component fins = designer::makeComponent(designer::ComponentKind::TrapezoidalFinSet);
        designer::Component nose = designer::makeComponent(designer::ComponentKind::NoseCone);
        designer::assignFreshIds(tube, d);
        designer::assignFreshIds(fins, d);
        designer::assignFreshIds(nose, d);
        d.stages.front().components = {nose, tube};
        d.stages.front().components[1].children = {fins};
        doc.setRocket(d, "setup");
        const QModelIndex stageIndex = model.index(0, 0);
        const QModelIndex tubeIndex = model.indexOf(tube.id);
        const QModelIndex noseIndex = model.indexOf(nose.id);
        // Fins may not go into a stage, nor into a nose cone...
        std::unique_ptr<QMimeData> finData(model.mimeData({model.indexOf(fins.id)}));
        QVERIFY(!model.canDropMimeData(finData.get(), Qt::MoveAction, -1, 0, stageIndex));
        QVERIFY(model.canDropMimeData(finData.get(), Qt::MoveAction, -1, 0, noseIndex) ==
            designer::canContain(designer::ComponentKind::NoseCone, designer::ComponentKind::TrapezoidalFinSet));
        // ... a body tube may be dropped before the nose (reorder), not into the tube itself.
        std::unique_ptr<QMimeData> tubeData(model.mimeData({tubeIndex}));
        QVERIFY(model.canDropMimeData(tubeData.get(), Qt::MoveAction, 0, 0, stageIndex));
        QVERIFY(!model.canDropMimeData(tubeData.get(), Qt::MoveAction, -1, 0, tubeIndex));
        model.dropMimeData(tubeData.get(), Qt::MoveAction, 0, 0, model.index(0, 0));
        QCOMPARE(doc.rocket().stages.front().components.front().id, tube.id);
        doc.undoStack()->undo();
        QCOMPARE(doc.rocket().stages.front().components.front().id, nose.id);
    }
};

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    app::prepareApplication();
    QApplication a(argc, argv);
    TestDesignWorkflow t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_design_workflow.moc"
