// GUI test: load the original system's wind profiles (XML) and a CSV
// profile into the launch tab, check the table and the chart, edit a cell,
// add and remove levels, undo; a malformed file is reported with its name
// and line and leaves the profile alone.
#include <QtTest>

#include <QApplication>
#include <QChartView>
#include <QLineSeries>
#include <QPushButton>
#include <QTableView>
#include <QUndoStack>

#include "document.h"
#include "guiapp.h"
#include "launchtab.h"
#include "mainwindow.h"
#include "windtablemodel.h"

using namespace app;

class TestWindProfile : public QObject {
    Q_OBJECT

    static QList<QLineSeries*> series(LaunchTab* t)
    {
        QList<QLineSeries*> out;
        for (auto* s : t->windChart()->chart()->series())
            out << qobject_cast<QLineSeries*>(s);
        return out;
    }

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName("RocketrySimulatorTest");
        QStandardPaths::setTestModeEnabled(true);
    }

    void loadOriginalXml()
    {
        MainWindow w;
        w.setProperty("noDialogs", true);
        w.show();
        LaunchTab* t = w.launchTab();
        QString error;
        QVERIFY2(
            t->loadWindFile(ROCKETSIM_TEST_DATA_DIR "/crs/Atmospheres/wpSrtherly01.xml", &error), qPrintable(error));
        const auto& wind = w.document()->wind();
        QCOMPARE(wind.name, std::string("wpSrtherly01"));
        QTableView* table = t->windTable();
        QCOMPARE(table->model()->rowCount(), int(wind.altitude.size()));
        QVERIFY(wind.altitude.size() >= 5);
        // Row 1 of the table is the file's second level.
        const QModelIndex alt = table->model()->index(1, WindTableModel::Altitude);
        QCOMPARE(table->model()->data(alt, Qt::EditRole).toDouble(), wind.altitude[1]);
        const QModelIndex north = table->model()->index(1, WindTableModel::North);
        QCOMPARE(table->model()->data(north, Qt::EditRole).toDouble(), wind.north[1]);
        // The chart shows east, north and vertical against altitude.
        const auto s = series(t);
        QCOMPARE(s.size(), 3);
        QCOMPARE(s[1]->count(), int(wind.altitude.size()));
        QCOMPARE(s[1]->at(1), QPointF(wind.north[1], wind.altitude[1]));
        // The file has 39 levels; its north component (the original's YWind) is
        // -13.5 m/s at 2210 m, as in the file.
        QCOMPARE(wind.altitude.size(), std::size_t(39));
        QVERIFY(std::abs(wind.altitude[11] - 2210.0) < 1e-9);
        QVERIFY(std::abs(wind.north[11] + 13.5) < 0.01);
        // Undo returns to the default (light northerly) profile.
        w.document()->undoStack()->undo();
        QCOMPARE(w.document()->wind().name, std::string("wpNtherly01"));
        QCOMPARE(series(t)[1]->count(), 7);
    }

    void loadCsvEditUndo()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("wind.csv");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("# balloon sounding\naltitude_m,speed_mps,direction_deg\n0,0,0\n500,5,270\n1500,10,180\n");
        f.close();
        MainWindow w;
        w.setProperty("noDialogs", true);
        w.show();
        LaunchTab* t = w.launchTab();
        QString error;
        QVERIFY2(t->loadWindFile(path, &error), qPrintable(error));
        const auto& wind = w.document()->wind();
        QCOMPARE(wind.altitude.size(), std::size_t(3));
        // 5 m/s from 270 deg (a westerly): east = 5 sin 270 = -5, north = 0.
        QVERIFY(std::abs(wind.east[1] + 5.0) < 1e-9);
        QVERIFY(std::abs(wind.north[1]) < 1e-9);
        // From the south at 10 m/s: north = 10 cos 180 = -10.
        QVERIFY(std::abs(wind.north[2] + 10.0) < 1e-9);

        // Edit a cell through the view's model as the delegate does.
        QAbstractItemModel* m = t->windTable()->model();
        QVERIFY(m->setData(m->index(2, WindTableModel::East), 3.5));
        QCOMPARE(w.document()->wind().east[2], 3.5);
        // An altitude edited below another level re-sorts the levels.
        QVERIFY(m->setData(m->index(2, WindTableModel::Altitude), 250.0));
        QCOMPARE(w.document()->wind().altitude, (std::vector<double>{0.0, 250.0, 500.0}));
        QCOMPARE(w.document()->wind().east[1], 3.5);
        // Non-numbers and duplicate altitudes are refused.
        QVERIFY(!m->setData(m->index(1, WindTableModel::Altitude), "abc"));
        QVERIFY(!m->setData(m->index(1, WindTableModel::Altitude), 500.0));
        // Add a level after row 1 with the button: halfway up.
        t->windTable()->setCurrentIndex(m->index(1, 0));
        t->findChild<QPushButton*>("addWindLevel")->click();
        QCOMPARE(w.document()->wind().altitude, (std::vector<double>{0.0, 250.0, 375.0, 500.0}));
        t->windTable()->setCurrentIndex(m->index(0, 0));
        t->findChild<QPushButton*>("removeWindLevel")->click();
        QCOMPARE(w.document()->wind().altitude.size(), std::size_t(3));
        // Four undos: remove, add, sort edit, east edit -> the CSV as loaded.
        for (int i = 0; i < 4; ++i)
            w.document()->undoStack()->undo();
        QCOMPARE(w.document()->wind().altitude, (std::vector<double>{0.0, 500.0, 1500.0}));
        QVERIFY(std::abs(w.document()->wind().east[1] + 5.0) < 1e-9);
    }

    void malformedFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("bad.csv");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("altitude_m,east_mps,north_mps\n0,0,0\n100,abc,1\n");
        f.close();
        MainWindow w;
        w.setProperty("noDialogs", true);
        const auto before = w.document()->wind();
        QString error;
        QVERIFY(!w.launchTab()->loadWindFile(path, &error));
        QVERIFY2(error.contains("bad.csv") && error.contains(":3"), qPrintable(error));
        QCOMPARE(w.document()->wind().altitude, before.altitude);
        QVERIFY(!w.document()->isModified());
    }
};

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    app::prepareApplication();
    QApplication a(argc, argv);
    TestWindProfile t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_wind_profile.moc"
