#include "designer/model/material.h"

#include <algorithm>
#include <cctype>

namespace designer {

namespace {
bool equalsNoCase(const std::string& a, const std::string& b)
{
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
        return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
    });
}
} // namespace

const std::vector<Material>& builtinMaterials()
{
    // Densities as in OpenRocket's built-in material database.
    static const std::vector<Material> table = {
        {"Acrylic", MaterialType::Bulk, 1190},
        {"Aluminum", MaterialType::Bulk, 2700},
        {"Aluminium 6061", MaterialType::Bulk, 2700},
        {"ABS", MaterialType::Bulk, 1050},
        {"Balsa", MaterialType::Bulk, 170},
        {"Basswood", MaterialType::Bulk, 500},
        {"Birch", MaterialType::Bulk, 670},
        {"Birch plywood", MaterialType::Bulk, 630},
        {"Blue tube", MaterialType::Bulk, 1300},
        {"Brass", MaterialType::Bulk, 8600},
        {"Cardboard", MaterialType::Bulk, 680},
        {"Carbon fiber", MaterialType::Bulk, 1780},
        {"Cork", MaterialType::Bulk, 240},
        {"Depron (XPS)", MaterialType::Bulk, 40},
        {"Fiberglass", MaterialType::Bulk, 1850},
        {"Kraft phenolic", MaterialType::Bulk, 950},
        {"Maple", MaterialType::Bulk, 755},
        {"Nylon", MaterialType::Bulk, 1150},
        {"Paper (office)", MaterialType::Bulk, 820},
        {"PETG", MaterialType::Bulk, 1270},
        {"Pine", MaterialType::Bulk, 530},
        {"PLA", MaterialType::Bulk, 1250},
        {"Polycarbonate (Lexan)", MaterialType::Bulk, 1200},
        {"Polystyrene", MaterialType::Bulk, 1050},
        {"PVC", MaterialType::Bulk, 1390},
        {"Spruce", MaterialType::Bulk, 450},
        {"Steel", MaterialType::Bulk, 7850},
        {"Styrofoam (generic EPS)", MaterialType::Bulk, 20},
        {"Titanium", MaterialType::Bulk, 4500},
        {"Quantum tubing", MaterialType::Bulk, 1050},
        {"Ripstop nylon", MaterialType::Surface, 0.067},
        {"Mylar", MaterialType::Surface, 0.021},
        {"Polyethylene (thin)", MaterialType::Surface, 0.015},
        {"Polyethylene (heavy)", MaterialType::Surface, 0.040},
        {"Silk", MaterialType::Surface, 0.060},
        {"Paper (office)", MaterialType::Surface, 0.080},
        {"Cellophane", MaterialType::Surface, 0.018},
        {"Cr\xc3\xaape paper", MaterialType::Surface, 0.025},
        {"Elastic cord (round 2 mm, 1/16 in)", MaterialType::Line, 0.0018},
        {"Elastic cord (flat 6 mm, 1/4 in)", MaterialType::Line, 0.0043},
        {"Elastic cord (flat 12 mm, 1/2 in)", MaterialType::Line, 0.008},
        {"Braided nylon (2 mm, 1/16 in)", MaterialType::Line, 0.001},
        {"Braided nylon (3 mm, 1/8 in)", MaterialType::Line, 0.0035},
        {"Tubular nylon (11 mm, 7/16 in)", MaterialType::Line, 0.013},
        {"Tubular nylon (14 mm, 9/16 in)", MaterialType::Line, 0.016},
        {"Tubular nylon (25 mm, 1 in)", MaterialType::Line, 0.029},
        {"Kevlar (1.6 mm)", MaterialType::Line, 0.0023},
    };
    return table;
}

std::optional<Material> findMaterial(const std::string& name, MaterialType type)
{
    for (const Material& m : builtinMaterials())
        if (m.type == type && equalsNoCase(m.name, name))
            return m;
    return std::nullopt;
}

Material defaultBulkMaterial() { return {"Cardboard", MaterialType::Bulk, 680}; }
Material defaultSurfaceMaterial() { return {"Ripstop nylon", MaterialType::Surface, 0.067}; }
Material defaultLineMaterial() { return {"Elastic cord (round 2 mm, 1/16 in)", MaterialType::Line, 0.0018}; }

const char* materialTypeName(MaterialType t)
{
    switch (t) {
    case MaterialType::Bulk:
        return "bulk";
    case MaterialType::Surface:
        return "surface";
    case MaterialType::Line:
        return "line";
    }
    return "bulk";
}

std::optional<MaterialType> materialTypeFromName(const std::string& s)
{
    if (s == "bulk")
        return MaterialType::Bulk;
    if (s == "surface")
        return MaterialType::Surface;
    if (s == "line")
        return MaterialType::Line;
    return std::nullopt;
}

} // namespace designer
