#pragma once
// The program's version, e.g. "0.1.0": the top-level CMakeLists.txt's
// project VERSION, the one place it is written. `rocketsim --version`,
// `rocketsim-cli --version` and the files the programs write use it.

namespace simcore {

/// The project version ("MAJOR.MINOR.PATCH").
const char* version();

} // namespace simcore
