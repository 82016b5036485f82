#include "rocketedit.h"

#include <functional>

namespace app {

using designer::Component;
using designer::ComponentId;
using designer::Rocket;

namespace {

bool inSubtree(const Component& c, ComponentId id)
{
    if (c.id == id)
        return true;
    for (const Component& k : c.children)
        if (inSubtree(k, id))
            return true;
    return false;
}

template <class F> bool visitLists(Rocket& r, F&& f)
{
    // f(list, ownerId) for every child list; stop when f returns true.
    std::function<bool(std::vector<Component>&, ComponentId)> walk = [&](std::vector<Component>& list,
                                                                         ComponentId owner) {
        if (f(list, owner))
            return true;
        for (Component& c : list)
            if (walk(c.children, c.id))
                return true;
        return false;
    };
    for (auto& s : r.stages)
        if (walk(s.components, s.id))
            return true;
    return false;
}

} // namespace

std::vector<Component>* childList(Rocket& r, ComponentId parentId)
{
    for (auto& s : r.stages)
        if (s.id == parentId)
            return &s.components;
    if (Component* c = designer::findComponent(r, parentId))
        return &c->children;
    return nullptr;
}

bool isStage(const Rocket& r, ComponentId id)
{
    for (const auto& s : r.stages)
        if (s.id == id)
            return true;
    return false;
}

ComponentId parentOf(const Rocket& r, ComponentId id)
{
    ComponentId found = 0;
    visitLists(const_cast<Rocket&>(r), [&](std::vector<Component>& list, ComponentId owner) {
        for (const Component& c : list)
            if (c.id == id) {
                found = owner;
                return true;
            }
        return false;
    });
    return found;
}

int rowOf(const Rocket& r, ComponentId id)
{
    for (std::size_t i = 0; i < r.stages.size(); ++i)
        if (r.stages[i].id == id)
            return int(i);
    int row = -1;
    visitLists(const_cast<Rocket&>(r), [&](std::vector<Component>& list, ComponentId) {
        for (std::size_t i = 0; i < list.size(); ++i)
            if (list[i].id == id) {
                row = int(i);
                return true;
            }
        return false;
    });
    return row;
}

bool canHold(const Rocket& r, ComponentId parentId, designer::ComponentKind kind)
{
    if (isStage(r, parentId))
        return designer::canBeInStage(kind);
    const Component* p = designer::findComponent(r, parentId);
    return p && designer::canContain(p->kind(), kind);
}

std::optional<Component> takeComponent(Rocket& r, ComponentId id)
{
    std::optional<Component> out;
    visitLists(r, [&](std::vector<Component>& list, ComponentId) {
        for (auto it = list.begin(); it != list.end(); ++it)
            if (it->id == id) {
                out = std::move(*it);
                list.erase(it);
                return true;
            }
        return false;
    });
    return out;
}

bool insertComponent(Rocket& r, ComponentId parentId, int row, Component c)
{
    if (!canHold(r, parentId, c.kind()))
        return false;
    auto* list = childList(r, parentId);
    if (!list)
        return false;
    if (row < 0 || row > int(list->size()))
        row = int(list->size());
    list->insert(list->begin() + row, std::move(c));
    return true;
}

bool moveComponent(Rocket& r, ComponentId id, ComponentId parentId, int row)
{
    const Component* c = designer::findComponent(r, id);
    if (!c || inSubtree(*c, parentId) || !canHold(r, parentId, c->kind()))
        return false;
    // Moving down within the same list: the removal shifts the target row.
    if (parentOf(r, id) == parentId && row > rowOf(r, id))
        --row;
    Rocket copy = r;
    auto taken = takeComponent(copy, id);
    if (!taken || !insertComponent(copy, parentId, row, std::move(*taken)))
        return false;
    r = std::move(copy);
    return true;
}

std::pair<ComponentId, int> placeFor(const Rocket& r, ComponentId selected, designer::ComponentKind kind)
{
    if (selected && canHold(r, selected, kind))
        return {selected, -1};
    if (selected) {
        const ComponentId p = parentOf(r, selected);
        if (p && canHold(r, p, kind))
            return {p, rowOf(r, selected) + 1};
        // Walk up: e.g. a fin set selected, add a body tube -> the stage.
        ComponentId up = p;
        while (up) {
            const ComponentId pp = parentOf(r, up);
            if (pp && canHold(r, pp, kind))
                return {pp, rowOf(r, up) + 1};
            up = pp;
        }
    }
    // Inside the last body component that can hold it, else the first stage.
    if (!r.stages.empty()) {
        const auto& comps = r.stages.front().components;
        if (designer::canBeInStage(kind))
            return {r.stages.front().id, -1};
        for (auto it = comps.rbegin(); it != comps.rend(); ++it)
            if (designer::canContain(it->kind(), kind))
                return {it->id, -1};
    }
    return {0, -1};
}

} // namespace app
