// The 3-D model of a designed rocket: body components revolved about the
// axis from their outer profiles, fin sets as plates of their thickness.
// Frame: the rocket axis is +z (nose up), the tail at z = 0.
#include <cmath>

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkLinearExtrusionFilter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkRotationalExtrusionFilter.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include "designer/model/components.h"
#include "designer/physics/geometry.h"
#include "scene_impl.h"

namespace viz {

namespace {

// A profile polyline (radius, z) revolved about the z axis.
vtkSmartPointer<vtkPolyData> revolve(const std::vector<std::pair<double, double>>& profile)
{
    auto pts = vtkSmartPointer<vtkPoints>::New();
    auto line = vtkSmartPointer<vtkCellArray>::New();
    line->InsertNextCell(static_cast<vtkIdType>(profile.size()));
    for (const auto& [r, z] : profile)
        line->InsertCellPoint(pts->InsertNextPoint(r, 0.0, z));
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(pts);
    pd->SetLines(line);
    auto rev = vtkSmartPointer<vtkRotationalExtrusionFilter>::New();
    rev->SetInputData(pd);
    rev->SetResolution(48);
    rev->SetAngle(360.0);
    rev->CappingOff();
    auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
    tri->SetInputConnection(rev->GetOutputPort());
    auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
    normals->SetInputConnection(tri->GetOutputPort());
    normals->SetFeatureAngle(50.0);
    normals->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->DeepCopy(normals->GetOutput());
    return out;
}

// One fin: its planform (x aft of the root leading edge, y outward from the
// root) at body radius R, root leading edge at height zLead, turned to
// angle theta about the axis, extruded to its thickness.
vtkSmartPointer<vtkPolyData> finPlate(
    const std::vector<std::pair<double, double>>& planform, double R, double zLead, double theta, double thickness)
{
    const double c = std::cos(theta), s = std::sin(theta);
    auto pts = vtkSmartPointer<vtkPoints>::New();
    auto poly = vtkSmartPointer<vtkCellArray>::New();
    poly->InsertNextCell(static_cast<vtkIdType>(planform.size()));
    // Start half a thickness to one side so that the extrusion is centred.
    const double ox = s * thickness / 2, oy = -c * thickness / 2;
    for (const auto& [x, y] : planform)
        poly->InsertCellPoint(pts->InsertNextPoint((R + y) * c + ox, (R + y) * s + oy, zLead - x));
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(pts);
    pd->SetPolys(poly);
    auto ext = vtkSmartPointer<vtkLinearExtrusionFilter>::New();
    ext->SetInputData(pd);
    ext->SetExtrusionTypeToVectorExtrusion();
    ext->SetVector(-s * thickness, c * thickness, 0.0);
    ext->CappingOn();
    auto tri = vtkSmartPointer<vtkTriangleFilter>::New();
    tri->SetInputConnection(ext->GetOutputPort());
    tri->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->DeepCopy(tri->GetOutput());
    return out;
}

std::vector<std::pair<double, double>> planformOf(const designer::Component& comp)
{
    std::vector<std::pair<double, double>> p;
    if (const auto* t = comp.as<designer::TrapezoidalFinSet>()) {
        p = {{0, 0}, {t->sweepLength, t->span}, {t->sweepLength + t->tipChord, t->span}, {t->rootChord, 0}};
    } else if (const auto* e = comp.as<designer::EllipticalFinSet>()) {
        // Half ellipse over the root chord.
        for (int i = 0; i <= 24; ++i) {
            const double a = M_PI * i / 24.0;
            p.emplace_back(e->rootChord * (1 - std::cos(a)) / 2, e->span * std::sin(a));
        }
    } else if (const auto* f = comp.as<designer::FreeformFinSet>()) {
        for (const auto& q : f->points)
            p.emplace_back(q.x, q.y);
    }
    return p;
}

const designer::FinCommon* finCommon(const designer::Component& comp)
{
    if (const auto* t = comp.as<designer::TrapezoidalFinSet>())
        return &t->fins;
    if (const auto* e = comp.as<designer::EllipticalFinSet>())
        return &e->fins;
    if (const auto* f = comp.as<designer::FreeformFinSet>())
        return &f->fins;
    return nullptr;
}

} // namespace

long EnsembleScene::setRocket(const designer::Rocket& rocket)
{
    const double L = designer::rocketLength(rocket);
    auto body = vtkSmartPointer<vtkAppendPolyData>::New();
    auto nose = vtkSmartPointer<vtkAppendPolyData>::New();
    auto fins = vtkSmartPointer<vtkAppendPolyData>::New();
    int nBody = 0, nNose = 0, nFins = 0;
    for (const designer::PlacedComponent& pc : designer::layoutRocket(rocket)) {
        const designer::Component& c = *pc.component;
        const double zTop = L - pc.top;
        std::vector<std::pair<double, double>> profile;
        if (const auto* n = c.as<designer::NoseCone>()) {
            // Fine steps near the tip where the profile curves most.
            for (int i = 0; i <= 40; ++i) {
                const double x = n->length * std::pow(i / 40.0, 1.5);
                profile.emplace_back(
                    designer::profileRadius(n->shape, n->shapeParameter, n->length, 0.0, n->baseRadius, x), zTop - x);
            }
            nose->AddInputData(revolve(profile));
            ++nNose;
            continue;
        }
        if (const auto* b = c.as<designer::BodyTube>()) {
            profile = {
                {0.0, zTop}, {b->outerRadius, zTop}, {b->outerRadius, zTop - b->length}, {0.0, zTop - b->length}};
        } else if (const auto* t = c.as<designer::Transition>()) {
            profile.emplace_back(0.0, zTop);
            for (int i = 0; i <= 24; ++i) {
                const double x = t->length * i / 24.0;
                profile.emplace_back(
                    designer::profileRadius(t->shape, t->shapeParameter, t->length, t->foreRadius, t->aftRadius, x),
                    zTop - x);
            }
            profile.emplace_back(0.0, zTop - t->length);
        } else if (const designer::FinCommon* fc = finCommon(c)) {
            const auto planform = planformOf(c);
            if (planform.size() < 3 || fc->count < 1)
                continue;
            const double R = pc.parent ? designer::aftRadius(*pc.parent) : designer::maxBodyRadius(rocket);
            for (int i = 0; i < fc->count; ++i) {
                const double theta = (fc->rotationDeg + 360.0 * i / fc->count) * M_PI / 180.0;
                fins->AddInputData(finPlate(planform, R, zTop, theta, std::max(fc->thickness, 1e-4)));
                ++nFins;
            }
            continue;
        } else {
            continue; // internal components are not visible from outside
        }
        if (pc.depth == 0) {
            body->AddInputData(revolve(profile));
            ++nBody;
        }
    }
    auto take = [](vtkAppendPolyData* a, int n) {
        auto pd = vtkSmartPointer<vtkPolyData>::New();
        if (n == 0)
            return pd;
        a->Update();
        pd->DeepCopy(a->GetOutput());
        return pd;
    };
    d->rocketBody = take(body, nBody);
    d->rocketNose = take(nose, nNose);
    d->rocketFins = take(fins, nFins);
    d->resetPending = true;
    d->touch();
    return static_cast<long>(
        d->rocketBody->GetNumberOfPolys() + d->rocketNose->GetNumberOfPolys() + d->rocketFins->GetNumberOfPolys());
}

} // namespace viz
