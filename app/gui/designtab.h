#pragma once
// Design tab: the component tree (add, remove, reorder, copy/paste, drag
// and drop under the designer's containment rules), the property editor
// of the selection, the scaled side view with CG/CP markers and the live
// figures (mass, CG, CP, stability margin, length, diameter).
#include <QWidget>
#include <optional>

#include "designer/model/components.h"
#include "designfigures.h"

class QAction;
class QLabel;
class QMenu;
class QToolButton;
class QTreeView;

namespace app {

class Document;
class ComponentTreeModel;
class PropertyEditor;
class SideView;

class DesignTab : public QWidget {
    Q_OBJECT
public:
    explicit DesignTab(Document* doc, QWidget* parent = nullptr);

    QTreeView* tree() const { return mTree; }
    ComponentTreeModel* treeModel() const { return mModel; }
    PropertyEditor* propertyEditor() const { return mEditor; }
    SideView* sideView() const { return mSide; }
    QList<QAction*> editActions() const { return mEditActions; }
    const DesignFigures& figures() const { return mFigures; }
    QString figuresText() const;

    designer::ComponentId selectedId() const;
    void select(designer::ComponentId id);
    /// Add a new component of `kind` where the selection allows (see
    /// placeFor) and select it; returns its id (0 if it fits nowhere).
    designer::ComponentId addComponent(designer::ComponentKind kind);

public slots:
    void removeSelected();
    /// Add a stage below the others (it burns first) and select it.
    void addStage();
    void copySelected();
    void cutSelected();
    void paste();
    void moveSelected(int delta);
    void chooseMotor(designer::ComponentId mountId);

signals:
    void figuresChanged(const QString& text);

private:
    void refreshFigures();
    void updateActions();

    Document* mDoc;
    QTreeView* mTree;
    ComponentTreeModel* mModel;
    PropertyEditor* mEditor;
    SideView* mSide;
    QLabel* mFiguresLabel;
    QMenu* mAddMenu;
    QList<QAction*> mEditActions;
    QAction *mRemove, *mCopy, *mCut, *mPaste, *mUp, *mDown, *mAddStage;
    DesignFigures mFigures;
    designer::ComponentId mPendingSelection = 0;
    static std::optional<designer::Component> sClipboard;
};

} // namespace app
