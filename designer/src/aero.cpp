#include "designer/aero.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <cstdio>

#include "designer/geometry.h"

namespace designer {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kSoundSpeed = 340.294;     // m/s, sea-level standard atmosphere
constexpr double kKinViscosity = 1.4607e-5; // m^2/s, same
double sq(double v) { return v * v; }

/// Slope dr/dx of a profile at its aft end (x = L), one-sided.
double aftSlope(NoseShape shape, double param, double length, double r0, double r1)
{
    const double h = length * 1e-4;
    return (profileRadius(shape, param, length, r0, r1, length)
            - profileRadius(shape, param, length, r0, r1, length - h)) / h;
}

/// Pressure drag of a forebody (nose cone or expanding transition) on its
/// own frontal area (A_aft - A_fore). Subsonic: 0.8 sin^2 of the angle at
/// the joint with the body (zero for tangent shapes); supersonic: the cone
/// formula 2.1 sin^2(phi) + 0.5 sin(phi)/sqrt(M^2 - 1) with the equivalent
/// half angle phi = atan((r1 - r0)/L); linear blend between M 0.8 and 1.3.
double forebodyPressure(NoseShape shape, double param, double length, double r0, double r1, double mach)
{
    if (length <= 0) return stagnationDrag(mach);
    const double joint = std::atan(std::max(0.0, aftSlope(shape, param, length, r0, r1)));
    const double sub = 0.8 * sq(std::sin(joint));
    auto super = [&](double m) {
        const double phi = std::atan((r1 - r0) / length);
        const double shapeFactor = shape == NoseShape::Haack ? 0.85 : 1.0;
        return shapeFactor * (2.1 * sq(std::sin(phi)) + 0.5 * std::sin(phi) / std::sqrt(m * m - 1.0));
    };
    if (mach <= 0.8) return sub;
    if (mach >= 1.3) return super(mach);
    const double w = (mach - 0.8) / 0.5;
    return (1 - w) * sub + w * super(1.3);
}

/// Fraction of the MAC at which a fin's CP lies (0.25 subsonic, the
/// supersonic value (AR beta - 0.67)/(2 AR beta - 1) above M 2, linear
/// between).
double finCpFraction(double mach, double aspectRatio)
{
    if (mach <= 0.5) return 0.25;
    auto sup = [&](double m) {
        const double b = std::sqrt(m * m - 1.0);
        const double arb = aspectRatio * b;
        return std::clamp((arb - 0.67) / (2.0 * arb - 1.0), 0.25, 0.5);
    };
    if (mach >= 2.0) return sup(mach);
    const double w = (mach - 0.5) / 1.5;
    return (1 - w) * 0.25 + w * sup(2.0);
}

/// Leading-edge pressure drag of a rounded edge (OpenRocket).
double roundedLeadingEdge(double mach)
{
    if (mach < 0.9) return std::pow(1.0 - mach * mach, -0.417) - 1.0;
    if (mach < 1.0) return 1.0 - 1.785 * (mach - 0.9);
    return 1.214 - 0.502 / sq(mach) + 0.1095 / sq(sq(mach));
}

struct BodyInfo {
    double top = 0.0;
};
} // namespace

double skinFriction(double re, double mach, double roughness, double length, bool perfectFinish)
{
    double cf;
    if (re < 1e4) {
        cf = perfectFinish ? 1.33e-2 : 1.48e-2;
    } else if (perfectFinish && re < 5.39e5) {
        cf = 1.328 / std::sqrt(re);
    } else {
        cf = 1.0 / sq(1.50 * std::log(re) - 5.6);
        if (perfectFinish) cf -= 1700.0 / re;
    }
    // Compressibility: subsonic 1 - 0.1 M^2, supersonic (1 + 0.15 M^2)^-0.58.
    const double c1 = 1.0 - 0.1 * mach * mach;
    const double c2 = 1.0 / std::pow(1.0 + 0.15 * mach * mach, 0.58);
    if (mach < 0.9) cf *= c1;
    else if (mach < 1.1) cf *= (c2 * (mach - 0.9) + c1 * (1.1 - mach)) / 0.2;
    else cf *= c2;
    // Roughness-limited value with its own compressibility correction.
    if (roughness > 0 && length > 0) {
        const double r1 = 1.0 - 0.1 * mach * mach;
        const double r2 = 1.0 / (1.0 + 0.18 * mach * mach);
        double rc;
        if (mach < 0.9) rc = r1;
        else if (mach < 1.1) rc = (r2 * (mach - 0.9) + r1 * (1.1 - mach)) / 0.2;
        else rc = r2;
        cf = std::max(cf, 0.032 * std::pow(roughness / length, 0.2) * rc);
    }
    return cf;
}

double baseDrag(double mach)
{
    if (mach <= 1.0) return 0.12 + 0.13 * mach * mach;
    return 0.25 / mach;
}

double stagnationDrag(double mach)
{
    double p;
    if (mach <= 1.0) p = 1.0 + mach * mach / 4.0 + std::pow(mach, 4) / 40.0;
    else p = 1.84 - 0.76 / sq(mach) + 0.166 / std::pow(mach, 4) + 0.035 / std::pow(mach, 6);
    return 0.85 * p;
}

double finCountFactor(int n)
{
    switch (n) {
    case 1: return 0.5;
    case 2: return 1.0;
    case 3: return 1.5;
    case 4: return 2.0;
    case 5: return 0.948 * 2.5;
    case 6: return 0.913 * 3.0;
    case 7: return 0.854 * 3.5;
    case 8: return 0.810 * 4.0;
    default: return n <= 0 ? 0.0 : 0.75 * n / 2.0;
    }
}

double finCnaSingle(double mach, double area, double span, double midChordSweep, double aref)
{
    if (area <= 0 || span <= 0 || aref <= 0) return 0.0;
    auto subsonic = [&](double m) {
        const double beta = std::sqrt(std::max(1e-6, 1.0 - m * m));
        const double k = beta * span * span / (area * std::cos(midChordSweep));
        return 2.0 * kPi * span * span / aref / (1.0 + std::sqrt(1.0 + k * k));
    };
    auto supersonic = [&](double m) {
        const double beta = std::sqrt(m * m - 1.0);
        const double ar = 2.0 * span * span / area;  // aspect ratio of the fin pair
        const double tipLoss = std::max(0.5, 1.0 - 1.0 / (2.0 * ar * beta));
        return 4.0 / beta * tipLoss * area / aref;
    };
    if (mach <= 0.9) return subsonic(mach);
    if (mach >= 1.5) return supersonic(mach);
    const double w = (mach - 0.9) / 0.6;
    return (1 - w) * subsonic(0.9) + w * supersonic(1.5);
}

double alphaDragFactor(double alpha)
{
    // OpenRocket's fit: a cubic from 1 at 0 to 1.3 at 17 deg (flat at both
    // ends), then down to 0 at 90 deg.
    const double a = std::fabs(alpha);
    const double a1 = 17.0 * kPi / 180.0;
    if (a <= a1) {
        const double u = a / a1;
        return 1.0 + 0.3 * (3 * u * u - 2 * u * u * u);
    }
    const double v = std::min(1.0, (a - a1) / (kPi / 2 - a1));
    return 1.3 * (1.0 - (3 * v * v - 2 * v * v * v));
}

AeroResult computeAero(const Rocket& r, const AeroConditions& cond, StageSelection sel)
{
    AeroResult out;
    const std::vector<PlacedComponent> all = layoutRocket(r);
    const int nStages = static_cast<int>(r.stages.size());
    const double mach = std::max(0.0, cond.mach);

    // Reference: the largest body radius of the selection; length: its extent.
    double rmax = 0.0, xFront = 1e300, xEnd = -1e300;
    std::map<const Component*, double> tops;
    for (const PlacedComponent& p : all) {
        tops[p.component] = p.top;
        if (!sel.includes(p.stage, nStages) || p.depth != 0) continue;
        rmax = std::max({rmax, foreRadius(*p.component), aftRadius(*p.component)});
        xFront = std::min(xFront, p.top);
        xEnd = std::max(xEnd, p.top + p.length);
    }
    if (rmax <= 0.0 || xEnd <= xFront) return out;
    const double aref = kPi * rmax * rmax;
    const double length = xEnd - xFront;
    out.refArea = aref;
    out.refDiameter = 2.0 * rmax;
    out.refLength = length;
    // Reynolds number from Mach at sea level; held at its Mach 0.05 value
    // below (about the rail exit speed of a model rocket) so that the Mach 0
    // entry of a drag table is the low-speed flight value, not Re -> 0.
    const double re = cond.reynolds > 0 ? cond.reynolds
                                        : std::max(0.05, mach) * kSoundSpeed * length / kKinViscosity;
    out.reynolds = re;
    const double cfRocket = skinFriction(re, mach, r.surfaceRoughness, length);
    // OpenRocket's fineness for the body form factor is length / max RADIUS.
    const double fineness = length / rmax;
    const double bodyForm = 1.0 + 1.0 / (2.0 * fineness);
    const double sinA = std::sin(cond.alpha);
    const double liftPerAlpha = std::fabs(cond.alpha) > 1e-9 ? 1.1 * sinA * sinA / cond.alpha : 0.0;

    double prevAft = 0.0;
    double lastAftRadius = 0.0;
    for (const PlacedComponent& p : all) {
        if (!sel.includes(p.stage, nStages)) continue;
        const Component& c = *p.component;
        // A component with its own finish gets its own roughness limit.
        const double cf = c.surfaceRoughness >= 0 ? skinFriction(re, mach, c.surfaceRoughness, length) : cfRocket;
        ComponentAero ca;
        ca.id = c.id;
        ca.name = c.name;
        ca.kind = c.kind();
        ca.stage = p.stage;
        bool relevant = false;
        double cnaMoment = 0.0;

        auto addBody = [&](NoseShape shape, double param, double len, double r0, double r1) {
            relevant = true;
            const ShapeIntegrals si = shapeIntegrals(shape, param, len, r0, r1);
            const double a0 = kPi * r0 * r0, a1 = kPi * r1 * r1;
            // Barrowman: CNa = 2 (A1 - A0)/Aref at xcp = (L A1 - V)/(A1 - A0).
            if (std::fabs(a1 - a0) > 1e-15) {
                const double cna = 2.0 * (a1 - a0) / aref;
                const double xcp = (len * a1 - si.volume) / (a1 - a0);
                ca.cna += cna;
                cnaMoment += cna * (p.top + xcp);
            }
            // Body lift at angle of attack (Galejs): 1.1 Aplan/Aref sin^2(alpha).
            if (liftPerAlpha != 0.0) {
                const double cnl = liftPerAlpha * si.planformArea / aref;
                ca.cna += cnl;
                cnaMoment += cnl * (p.top + si.planformCenter);
            }
            ca.cdFriction = cf * si.wettedArea * bodyForm / aref;
            // Fore face / step handling against the previous body's aft end.
            if (r0 > prevAft) ca.cdPressure += stagnationDrag(mach) * kPi * (r0 * r0 - prevAft * prevAft) / aref;
            else if (r0 < prevAft) ca.cdBase += baseDrag(mach) * kPi * (prevAft * prevAft - r0 * r0) / aref;
            if (r1 > r0) {
                ca.cdPressure += forebodyPressure(shape, param, len, r0, r1, mach) * (a1 - a0) / aref;
            } else if (r1 < r0) {
                // Boattail: a fraction of the base drag on the area lost,
                // 1 for gamma = L/(d0 - d1) < 1 down to 0 at gamma > 3.
                const double gamma = len / (2.0 * (r0 - r1));
                const double f = gamma < 1 ? 1.0 : gamma > 3 ? 0.0 : (3.0 - gamma) / 2.0;
                ca.cdPressure += f * baseDrag(mach) * (a0 - a1) / aref;
            }
            prevAft = r1;
            lastAftRadius = r1;
        };

        if (const NoseCone* n = c.as<NoseCone>()) {
            addBody(n->shape, n->shapeParameter, n->length, 0.0, n->baseRadius);
        } else if (const BodyTube* b = c.as<BodyTube>()) {
            addBody(NoseShape::Conical, 0.0, b->length, b->outerRadius, b->outerRadius);
        } else if (const Transition* t = c.as<Transition>()) {
            addBody(t->shape, t->shapeParameter, t->length, t->foreRadius, t->aftRadius);
        } else if (c.as<TrapezoidalFinSet>() || c.as<EllipticalFinSet>() || c.as<FreeformFinSet>()) {
            FinGeometry g;
            if (finGeometry(c, &g) && g.count > 0) {
                relevant = true;
                const FinCommon* fc = nullptr;
                if (auto* t = c.as<TrapezoidalFinSet>()) fc = &t->fins;
                if (auto* e = c.as<EllipticalFinSet>()) fc = &e->fins;
                if (auto* f = c.as<FreeformFinSet>()) fc = &f->fins;
                double bodyR = 0.0;
                if (p.parent) {
                    const double ptop = tops[p.parent];
                    if (const NoseCone* n = p.parent->as<NoseCone>())
                        bodyR = profileRadius(n->shape, n->shapeParameter, n->length, 0, n->baseRadius,
                                              std::clamp(p.top + g.rootChord / 2 - ptop, 0.0, n->length));
                    else if (const Transition* t = p.parent->as<Transition>())
                        bodyR = profileRadius(t->shape, t->shapeParameter, t->length, t->foreRadius, t->aftRadius,
                                              std::clamp(p.top + g.rootChord / 2 - ptop, 0.0, t->length));
                    else
                        bodyR = aftRadius(*p.parent);
                }
                // Barrowman's fin-body interference factor 1 + r/(s + r).
                const double kfb = 1.0 + bodyR / (g.span + bodyR);
                const double cna = finCnaSingle(mach, g.area, g.span, g.midChordSweep, aref)
                                   * finCountFactor(g.count) * kfb;
                const double ar = 2.0 * g.span * g.span / g.area;
                const double xcp = p.top + g.macLead + g.macLength * finCpFraction(mach, ar);
                ca.cna = cna;
                cnaMoment = cna * xcp;
                ca.cdFriction = cf * (1.0 + 2.0 * g.thickness / std::max(1e-9, g.macLength)) * g.wettedArea
                                * g.count / aref;
                // Leading and trailing edges on the frontal area of the fins.
                const double frontal = g.span * g.thickness * g.count;
                const double leSweep = g.leadingEdgeSweep;
                double le = 0, te = 0;
                switch (fc->crossSection) {
                case FinCrossSection::Square: le = stagnationDrag(mach); te = baseDrag(mach); break;
                case FinCrossSection::Rounded: le = roundedLeadingEdge(mach); te = baseDrag(mach) / 2; break;
                case FinCrossSection::Airfoil: le = roundedLeadingEdge(mach); te = 0.0; break;
                }
                ca.cdPressure = (le * sq(std::cos(leSweep)) + te) * frontal / aref;
            }
        } else if (const TubeFinSet* tf = c.as<TubeFinSet>()) {
            // Approximation: each tube as a flat fin of its diameter in span.
            relevant = true;
            const double bodyR = p.parent ? aftRadius(*p.parent) : 0.0;
            const double span = 2.0 * tf->outerRadius, area = span * tf->length;
            const double cna = finCnaSingle(mach, area, span, 0.0, aref) * finCountFactor(tf->count)
                               * (1.0 + bodyR / (span + bodyR));
            ca.cna = cna;
            cnaMoment = cna * (p.top + tf->length * 0.25);
            const double ri = std::max(0.0, tf->outerRadius - tf->thickness);
            const double wet = 2.0 * kPi * (tf->outerRadius + ri) * tf->length * tf->count;
            ca.cdFriction = cf * wet / aref;
            const double ring = kPi * (sq(tf->outerRadius) - sq(ri)) * tf->count;
            ca.cdPressure = stagnationDrag(mach) * ring / aref;
            ca.cdBase = baseDrag(mach) * ring / aref;
        } else if (const LaunchLug* l = c.as<LaunchLug>()) {
            relevant = true;
            const double ri = std::max(0.0, l->outerRadius - l->thickness);
            const double ring = kPi * (sq(l->outerRadius) - sq(ri));
            ca.cdFriction = cf * 2.0 * kPi * l->outerRadius * l->length / aref;
            ca.cdPressure = stagnationDrag(mach) * ring / aref;
            ca.cdBase = baseDrag(mach) * ring / aref;
        } else if (const RailButton* rb = c.as<RailButton>()) {
            relevant = true;
            // A short cylinder in cross flow: CD ~ 1.2 on its side area,
            // scaled with the stagnation pressure for compressibility.
            const double frontal = rb->outerDiameter * rb->height * std::max(1, rb->count);
            ca.cdPressure = 1.2 * stagnationDrag(mach) / stagnationDrag(0.0) * frontal / aref;
        }
        if (c.cdOverride >= 0.0) {
            relevant = true;
            ca.cdFriction = 0.0;
            ca.cdBase = 0.0;
            ca.cdPressure = c.cdOverride;
        }
        if (!relevant) continue;
        ca.cp = ca.cna != 0.0 ? cnaMoment / ca.cna : 0.0;
        out.components.push_back(ca);
    }

    // Base drag of the aft end; while the motor burns its exhaust fills the
    // part of the base the motor nozzle(s) occupy.
    double baseArea = kPi * lastAftRadius * lastAftRadius;
    if (cond.powerOn) {
        for (const PlacedMotor& m : placedMotors(r, sel))
            baseArea -= kPi * sq(m.curve->diameter / 2.0) * m.copies;
        baseArea = std::max(0.0, baseArea);
    }
    const double cdBaseAft = baseDrag(mach) * baseArea / aref;

    double cnaSum = 0.0, moment = 0.0;
    for (const ComponentAero& ca : out.components) {
        cnaSum += ca.cna;
        moment += ca.cna * ca.cp;
        out.cdFriction += ca.cdFriction;
        out.cdPressure += ca.cdPressure;
        out.cdBase += ca.cdBase;
    }
    out.cdBase += cdBaseAft;
    out.cna = cnaSum;
    out.cp = cnaSum != 0.0 ? moment / cnaSum : 0.0;
    out.cdZeroAlpha = out.cdFriction + out.cdPressure + out.cdBase;
    out.cd = out.cdZeroAlpha * alphaDragFactor(cond.alpha);
    if (r.dragOverride.enabled && !r.dragOverride.cdPowerOff.empty()) {
        const simcore::Table1D& t = cond.powerOn && !r.dragOverride.cdPowerOn.empty() ? r.dragOverride.cdPowerOn
                                                                                       : r.dragOverride.cdPowerOff;
        out.cdZeroAlpha = t.eval(mach);
        out.cd = out.cdZeroAlpha * alphaDragFactor(cond.alpha);
    }
    return out;
}

double extraPitchDamping(const AeroResult& a, double cg)
{
    if (a.refLength <= 0) return 0.0;
    double sum = 0.0;
    for (const ComponentAero& c : a.components)
        sum += c.cna * sq(c.cp - cg);
    const double extra = -2.0 * (sum - a.cna * sq(a.cp - cg)) / sq(a.refLength);
    return std::min(0.0, extra);
}

double stabilityMargin(const AeroResult& a, double cg)
{
    return a.refDiameter > 0 ? (a.cp - cg) / a.refDiameter : 0.0;
}

std::vector<DesignWarning> stabilityWarnings(double margin, double tw, double railExit)
{
    std::vector<DesignWarning> w;
    char buf[200];
    if (margin < 0.0) {
        std::snprintf(buf, sizeof buf, "unstable: static margin %.2f calibres (CP ahead of CG)", margin);
        w.push_back({"unstable", buf});
    } else if (margin < 1.0) {
        std::snprintf(buf, sizeof buf, "marginal stability: static margin %.2f calibres (< 1)", margin);
        w.push_back({"marginal", buf});
    }
    if (tw >= 0.0 && tw < 5.0) {
        std::snprintf(buf, sizeof buf, "low thrust-to-weight ratio %.2f (< 5)", tw);
        w.push_back({"low-thrust-to-weight", buf});
    }
    if (railExit >= 0.0 && railExit < 15.0) {
        std::snprintf(buf, sizeof buf, "rail exit speed %.1f m/s (< 15 m/s)", railExit);
        w.push_back({"rail-exit-speed", buf});
    }
    return w;
}

} // namespace designer
