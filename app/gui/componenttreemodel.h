#pragma once
// Tree model of the document's rocket: stages at the top level, body
// components under them, children below. Drag and drop moves components
// where the designer's containment rules allow; every change is an undoable
// document edit.
#include <QAbstractItemModel>

#include "designer/model/components.h"

namespace app {

class Document;

class ComponentTreeModel : public QAbstractItemModel {
    Q_OBJECT
public:
    static constexpr const char* kMime = "application/x-rocketsim-component-id";
    explicit ComponentTreeModel(Document* doc, QObject* parent = nullptr);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    Qt::DropActions supportedDropActions() const override;
    QStringList mimeTypes() const override;
    QMimeData* mimeData(const QModelIndexList& indexes) const override;
    bool canDropMimeData(
        const QMimeData* data, Qt::DropAction action, int row, int column, const QModelIndex& parent) const override;
    bool dropMimeData(
        const QMimeData* data, Qt::DropAction action, int row, int column, const QModelIndex& parent) override;

    designer::ComponentId idOf(const QModelIndex& index) const;
    QModelIndex indexOf(designer::ComponentId id) const;

private:
    Document* mDoc;
};

} // namespace app
