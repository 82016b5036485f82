#pragma once
// Launch & atmosphere tab (the paper's Figure 3): launch site, rail,
// atmosphere model and the wind profile (table + chart).
#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QTableView;
class QChartView;
class QLineSeries;
class QValueAxis;
class QLabel;

namespace app {

class Document;
class WindTableModel;

class LaunchTab : public QWidget {
    Q_OBJECT
public:
    explicit LaunchTab(Document* doc, QWidget* parent = nullptr);

    QTableView* windTable() const { return mWindTable; }
    WindTableModel* windModel() const { return mWindModel; }
    QChartView* windChart() const { return mChartView; }
    /// Load a wind profile file (original WindProfile XML or CSV) into the
    /// document; returns false and sets `error` on failure.
    bool loadWindFile(const QString& path, QString* error);

public slots:
    void chooseWindFile();
    void addWindLevel();
    void removeWindLevel();

private:
    void refreshSite();
    void refreshAtmosphere();
    void refreshChart();
    QDoubleSpinBox* addSpin(const QString& objectName, double min, double max, int decimals, const QString& suffix,
        const QString& tip, int key, double step = 1.0);
    void siteFieldEdited(int key, double value);

    Document* mDoc;
    QDoubleSpinBox *mAltitude, *mEast, *mNorth, *mLatitude, *mLongitude, *mRail, *mDeclination, *mAzimuth, *mMaxTime;
    QComboBox* mAtmosphere;
    QComboBox* mMassFlow; ///< FlightSettings::massFlow
    QTableView* mWindTable;
    WindTableModel* mWindModel;
    QChartView* mChartView;
    QLineSeries *mEastSeries, *mNorthSeries, *mUpSeries;
    QValueAxis *mSpeedAxis, *mAltAxis;
    QLabel* mWindName;
};

} // namespace app
