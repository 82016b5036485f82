// GUI test: the scenarios tab. Add the paper's three variations, fly the
// base case and every scenario with one click each (queued in the
// background), then compare the 1-sigma regions as in the paper's Table 5.
#include <QtTest>

#include <QApplication>
#include <QCheckBox>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QUndoStack>

#include "document.h"
#include "guiapp.h"
#include "mainwindow.h"
#include "runner.h"
#include "scenariostab.h"
#include "uncertaintytab.h"

using namespace app;

class TestScenarios : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("RocketrySimulatorTest");
        QStandardPaths::setTestModeEnabled(true);
    }

    void paperScenariosRunAndCompare()
    {
        MainWindow w;
        w.setProperty("noDialogs", true);
        w.show();
        QString error;
        QVERIFY2(w.openFile(ROCKETSIM_TEST_DATA_DIR "/crs/SimulationInput.xml", &error), qPrintable(error));
        w.uncertaintyTab()->findChild<QSpinBox*>("runs")->setValue(60);
        ScenariosTab* s = w.scenariosTab();
        s->findChild<QPushButton*>("paperScenarios")->click();
        QCOMPARE(w.document()->scenarios().size(), std::size_t(3));
        QCOMPARE(s->list()->count(), 3);
        // Pressing it again adds nothing: the names are taken.
        s->findChild<QPushButton*>("paperScenarios")->click();
        QCOMPARE(w.document()->scenarios().size(), std::size_t(3));
        const designer::Scenario& wind = w.document()->scenarios()[0];
        QVERIFY(wind.overrideWind);
        QCOMPARE(wind.wind.name, std::string("wpSrtherly01"));
        QVERIFY(w.document()->scenarios()[1].parachuteFailure);
        QCOMPARE(w.document()->uncertaintyFor(2).thrust.sigma, 0.05);
        QCOMPARE(w.document()->ensemble().runs, 60L); // the base case's, for every scenario
        // The cases differ as asked.
        QVERIFY(w.document()->flightCase(1).settings.ballisticFailure);
        QVERIFY(!w.document()->flightCase(-1).settings.ballisticFailure);
        QCOMPARE(w.document()->flightCase(0).wind.name, std::string("wpSrtherly01"));

        // Toggle parachute failure off and on through the editor: two undo steps.
        s->list()->setCurrentRow(1);
        auto* chute = s->findChild<QCheckBox*>("scenarioChuteFailure");
        QVERIFY(chute->isChecked());
        chute->click();
        QVERIFY(!w.document()->scenarios()[1].parachuteFailure);
        w.document()->undoStack()->undo();
        QVERIFY(w.document()->scenarios()[1].parachuteFailure);

        QSignalSpy finished(w.runner(), &SimulationRunner::jobFinished);
        w.runEnsemble();
        s->findChild<QPushButton*>("runAllScenarios")->click();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 4, 300000);
        QTRY_VERIFY(!w.runner()->isRunning());
        for (const auto& args : finished) {
            const auto o = args.at(0).value<RunOutcomePtr>();
            QCOMPARE(o->ensembleResult.completed, 60L); // runs in all, as rocketsim-cli --runs 60
        }
        s->compare(true);
        QTableWidget* t = s->comparisonTable();
        QCOMPARE(t->rowCount(), 9); // three scenarios x blocks of 100, 50, 20 m
        for (int r = 0; r < t->rowCount(); ++r) {
            const double removed = t->item(r, 3)->text().remove(" %").toDouble();
            const double unchanged = t->item(r, 4)->text().remove(" %").toDouble();
            QVERIFY2(std::abs(removed + unchanged - 100.0) < 0.11, qPrintable(QString::number(removed + unchanged)));
        }
        // The 5 % thrust scenario changes the region less than the southerly wind.
        auto unchangedOf = [&](const QString& name, const QString& block) {
            for (int r = 0; r < t->rowCount(); ++r)
                if (t->item(r, 0)->text() == name && t->item(r, 1)->text() == block)
                    return t->item(r, 4)->text().remove(" %").toDouble();
            return -1.0;
        };
        QVERIFY(unchangedOf("Thrust 5 %", "100") > unchangedOf("Southerly wind", "100"));
        QVERIFY(unchangedOf("Southerly wind", "100") >= 0.0);
    }
};

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    app::prepareApplication();
    QApplication a(argc, argv);
    TestScenarios t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_scenarios.moc"
