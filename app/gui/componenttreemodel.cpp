#include "componenttreemodel.h"

#include <QCoreApplication>
#include <QMimeData>

#include "document.h"
#include "rocketedit.h"

namespace app {

using designer::ComponentId;

ComponentTreeModel::ComponentTreeModel(Document* doc, QObject* parent) : QAbstractItemModel(parent), mDoc(doc)
{
    connect(doc, &Document::rocketChanged, this, [this] {
        beginResetModel();
        endResetModel();
    });
}

designer::ComponentId ComponentTreeModel::idOf(const QModelIndex& index) const
{
    return index.isValid() ? ComponentId(index.internalId()) : 0;
}

QModelIndex ComponentTreeModel::index(int row, int column, const QModelIndex& parent) const
{
    if (row < 0 || column != 0)
        return {};
    const designer::Rocket& r = mDoc->rocket();
    if (!parent.isValid()) {
        if (row >= int(r.stages.size()))
            return {};
        return createIndex(row, 0, quintptr(r.stages[std::size_t(row)].id));
    }
    auto* list = childList(const_cast<designer::Rocket&>(r), idOf(parent));
    if (!list || row >= int(list->size()))
        return {};
    return createIndex(row, 0, quintptr((*list)[std::size_t(row)].id));
}

QModelIndex ComponentTreeModel::parent(const QModelIndex& child) const
{
    const designer::Rocket& r = mDoc->rocket();
    const ComponentId id = idOf(child);
    if (!id || isStage(r, id))
        return {};
    const ComponentId p = parentOf(r, id);
    if (!p)
        return {};
    return createIndex(rowOf(r, p), 0, quintptr(p));
}

int ComponentTreeModel::rowCount(const QModelIndex& parent) const
{
    const designer::Rocket& r = mDoc->rocket();
    if (!parent.isValid())
        return int(r.stages.size());
    auto* list = childList(const_cast<designer::Rocket&>(r), idOf(parent));
    return list ? int(list->size()) : 0;
}

int ComponentTreeModel::columnCount(const QModelIndex&) const { return 1; }

QVariant ComponentTreeModel::data(const QModelIndex& index, int role) const
{
    const designer::Rocket& r = mDoc->rocket();
    const ComponentId id = idOf(index);
    if (isStage(r, id)) {
        const auto& s = r.stages[std::size_t(index.row())];
        if (role == Qt::DisplayRole || role == Qt::EditRole)
            return QString::fromStdString(s.name);
        if (role == Qt::ToolTipRole)
            return tr("Stage: holds nose cones, body tubes and transitions");
        return {};
    }
    const designer::Component* c = designer::findComponent(r, id);
    if (!c)
        return {};
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
        return QString::fromStdString(c->name);
    case Qt::ToolTipRole:
        return tr("%1 (%2)").arg(
            QString::fromStdString(c->name), QCoreApplication::translate("designer", designer::kindLabel(c->kind())));
    default:
        return {};
    }
}

bool ComponentTreeModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole)
        return false;
    const QString name = value.toString().trimmed();
    if (name.isEmpty())
        return false;
    designer::Rocket d = mDoc->rocket();
    const ComponentId id = idOf(index);
    for (auto& s : d.stages)
        if (s.id == id)
            s.name = name.toStdString();
    if (auto* c = designer::findComponent(d, id))
        c->name = name.toStdString();
    mDoc->setRocket(d, tr("Rename %1").arg(name));
    return true;
}

Qt::ItemFlags ComponentTreeModel::flags(const QModelIndex& index) const
{
    Qt::ItemFlags f = QAbstractItemModel::flags(index) | Qt::ItemIsDropEnabled;
    if (index.isValid()) {
        f |= Qt::ItemIsEditable;
        if (!isStage(mDoc->rocket(), idOf(index)))
            f |= Qt::ItemIsDragEnabled;
    }
    return f;
}

Qt::DropActions ComponentTreeModel::supportedDropActions() const { return Qt::MoveAction; }

QStringList ComponentTreeModel::mimeTypes() const { return {QString::fromLatin1(kMime)}; }

QMimeData* ComponentTreeModel::mimeData(const QModelIndexList& indexes) const
{
    if (indexes.isEmpty())
        return nullptr;
    auto* m = new QMimeData;
    m->setData(QString::fromLatin1(kMime), QByteArray::number(qulonglong(idOf(indexes.front()))));
    return m;
}

bool ComponentTreeModel::canDropMimeData(
    const QMimeData* data, Qt::DropAction, int, int, const QModelIndex& parent) const
{
    if (!data || !data->hasFormat(QString::fromLatin1(kMime)) || !parent.isValid())
        return false;
    const ComponentId id = data->data(QString::fromLatin1(kMime)).toULongLong();
    const designer::Component* c = designer::findComponent(mDoc->rocket(), id);
    return c && canHold(mDoc->rocket(), idOf(parent), c->kind());
}

bool ComponentTreeModel::dropMimeData(
    const QMimeData* data, Qt::DropAction action, int row, int column, const QModelIndex& parent)
{
    if (!canDropMimeData(data, action, row, column, parent))
        return false;
    const ComponentId id = data->data(QString::fromLatin1(kMime)).toULongLong();
    designer::Rocket d = mDoc->rocket();
    if (!moveComponent(d, id, idOf(parent), row))
        return false;
    const designer::Component* c = designer::findComponent(d, id);
    mDoc->setRocket(d, tr("Move %1").arg(c ? QString::fromStdString(c->name) : QString()));
    // The document reset the model; tell the view nothing is left to remove.
    return false;
}

QModelIndex ComponentTreeModel::indexOf(designer::ComponentId id) const
{
    const designer::Rocket& r = mDoc->rocket();
    if (!id)
        return {};
    const int row = rowOf(r, id);
    if (row < 0)
        return {};
    return createIndex(row, 0, quintptr(id));
}

} // namespace app
