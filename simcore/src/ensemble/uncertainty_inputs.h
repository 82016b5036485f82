#pragma once
// Internal: the extension inputs of an UncertaintySpec (UncertainInput,
// InputCorrelation) — their draw and their XML — kept apart from the
// paper's eleven in uncertainty.cpp so that each side reads on its own.
#include <cstdint>
#include <string>

#include "simcore/ensemble/uncertainty.h"

namespace simcore::detail {

/// Draw every UncertaintySpec::inputs entry of one run into in.values and
/// compose the Dispersion-level targets (cd, ..., launcher.azimuth_deg)
/// into in.dispersion. `runSeed` is the run's stream seed.
void drawExtensionInputs(const UncertaintySpec& u, std::uint64_t runSeed, SampledInputs& in);

/// The same elements as XML text, indented for StochasticCoefficients ("" if none).
std::string extensionInputsXml(const UncertaintySpec& u);

} // namespace simcore::detail
