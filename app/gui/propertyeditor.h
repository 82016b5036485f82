#pragma once
// Property editor of the selected component: name, position, material,
// mass override and every field the design file has for the component's
// kind (designer::fields, designer/model/component_fields.h: one widget per
// field, so a field added there appears here), in display units (mm, g,
// degrees). Edits are pushed to the document as undoable commands
// (consecutive edits of one field merge).
#include <QWidget>
#include <functional>

#include "designer/model/components.h"

class QFormLayout;
class QLabel;

namespace designer {
struct Field;
}

namespace app {

class Document;
struct FieldChoice;

/// Translated name of a component kind.
QString kindDisplayName(designer::ComponentKind k);

class PropertyEditor : public QWidget {
    Q_OBJECT
public:
    explicit PropertyEditor(Document* doc, QWidget* parent = nullptr);
    void setComponent(designer::ComponentId id);
    designer::ComponentId component() const { return mId; }

signals:
    void chooseMotorRequested(designer::ComponentId id);

private:
    void rebuild();
    void addCommonFields(const designer::Component& comp);
    /// One widget per designer::fields field of the component's kind.
    void addKindFields(const designer::Component& comp);
    void addField(const designer::Field& f, int index, double);
    void addField(const designer::Field& f, int index, int);
    void addField(const designer::Field& f, int index, bool);
    void addField(const designer::Field& f, int index, const FieldChoice& choice);
    void addField(const designer::Field& f, int index, const std::vector<designer::FinPoint>& points);
    void addMotorChooser();
    void addMassOverride();
    void buildStageEditor(const designer::Stage& stage);
    void editStage(const std::function<void(designer::Stage&)>& change, const QString& text, int field);
    void refreshValues();
    /// Apply `change` to a copy of the component and push it.
    void edit(const std::function<void(designer::Component&)>& change, const QString& text, int field);
    void addNumber(const QString& objectName, const QString& label, const QString& unit, double scale, double min,
        double max, int decimals, const QString& tip, std::function<double(const designer::Component&)> get,
        std::function<void(designer::Component&, double)> set);
    void addChoice(const QString& objectName, const QString& label, const QStringList& options, const QString& tip,
        std::function<int(const designer::Component&)> get, std::function<void(designer::Component&, int)> set);
    void addCheck(const QString& objectName, const QString& label, const QString& tip,
        std::function<bool(const designer::Component&)> get, std::function<void(designer::Component&, bool)> set);

    Document* mDoc;
    designer::ComponentId mId = 0;
    QFormLayout* mForm;
    QLabel* mTitle;
    std::vector<std::function<void(const designer::Component&)>> mRefreshers;
    int mFieldCount = 0;
    bool mRebuilding = false;
};

} // namespace app
