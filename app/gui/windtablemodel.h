#pragma once
// Table model over the document's wind profile: altitude, east, north and
// vertical components. Edits go to the document as undoable commands.
#include <QAbstractTableModel>

namespace app {

class Document;

class WindTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Altitude, East, North, Up, ColumnCount };
    explicit WindTableModel(Document* doc, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;

    /// Insert a level after `row` (-1: at the end), halfway to the next one
    /// or 500 m above the last.
    void insertLevel(int row);
    void removeLevel(int row);

private:
    Document* mDoc;
};

} // namespace app
