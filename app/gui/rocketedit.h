#pragma once
// Structural edits of a designer::Rocket value (used by the design tab's
// undo commands): find the child list of a stage or component, take a
// component out, insert one where the designer's containment rules allow.
#include <optional>
#include <vector>

#include "designer/model/components.h"

namespace app {

/// The list holding the children of `parentId` (a stage's body components
/// or a component's children); nullptr if no such id.
std::vector<designer::Component>* childList(designer::Rocket& r, designer::ComponentId parentId);
/// Is `id` a stage?
bool isStage(const designer::Rocket& r, designer::ComponentId id);
/// The id of the stage or component holding `id` (0 if none).
designer::ComponentId parentOf(const designer::Rocket& r, designer::ComponentId id);
/// Index of `id` within its parent's list (-1 if none).
int rowOf(const designer::Rocket& r, designer::ComponentId id);
/// May `parentId` (stage or component) hold a component of `kind`?
bool canHold(const designer::Rocket& r, designer::ComponentId parentId, designer::ComponentKind kind);
/// Remove and return the component `id`.
std::optional<designer::Component> takeComponent(designer::Rocket& r, designer::ComponentId id);
/// Insert at `row` (-1 = end) of `parentId`; false if the rules forbid it.
bool insertComponent(designer::Rocket& r, designer::ComponentId parentId, int row, designer::Component c);
/// Move `id` under `parentId` at `row`; false (rocket unchanged) if not allowed
/// (also when moving a component into its own subtree).
bool moveComponent(designer::Rocket& r, designer::ComponentId id, designer::ComponentId parentId, int row);
/// Where a new component of `kind` goes when `selected` is selected: the
/// selection itself if it can hold it, else its parent (after it), else the
/// first stage. Returns {parent, row}; parent 0 = nowhere.
std::pair<designer::ComponentId, int> placeFor(
    const designer::Rocket& r, designer::ComponentId selected, designer::ComponentKind kind);

} // namespace app
