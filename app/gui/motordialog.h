#pragma once
// Motor chooser backed by the motor database: text search, filters by
// manufacturer, diameter and impulse class, a sortable table and a
// thrust-curve preview chart.
#include <QDialog>

#include "designer/motors/motor_database.h"

class QComboBox;
class QLineEdit;
class QTableWidget;
class QChartView;
class QLabel;

namespace app {

class MotorDialog : public QDialog {
    Q_OBJECT
public:
    explicit MotorDialog(const designer::MotorDatabase& db, QWidget* parent = nullptr);
    /// The chosen motor (nullptr if none).
    const designer::MotorEntry* selected() const;
    /// Select the motor with this common name (e.g. "C6") if present.
    void selectByName(const QString& manufacturer, const QString& name);
    QTableWidget* table() const { return mTable; }
    QLineEdit* searchField() const { return mSearch; }
    QComboBox* manufacturerFilter() const { return mManufacturer; }
    QComboBox* classFilter() const { return mClass; }
    QComboBox* diameterFilter() const { return mDiameter; }
    int visibleCount() const;

private:
    void applyFilter();
    void showCurve();

    const designer::MotorDatabase& mDb;
    std::vector<const designer::MotorEntry*> mShown;
    QLineEdit* mSearch;
    QComboBox *mManufacturer, *mDiameter, *mClass;
    QTableWidget* mTable;
    QChartView* mChart;
    QLabel* mDetails;
};

} // namespace app
