cmake_minimum_required(VERSION 3.21)
# C is enabled because VTK's package config needs MPI::MPI_C (shared/notes/vtk-in-qt6.md).
project(RocketrySimulator VERSION 0.1.0 LANGUAGES C CXX)

option(ROCKETSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROCKETSIM_BUILD_GUI "Build the Qt desktop application (needs Qt 6 Widgets and Charts)" ON)
option(ROCKETSIM_BUILD_VIZ "Build the VTK visualisation module" ON)
option(ROCKETSIM_BUILD_TESTS "Build the test suite" ON)
option(ROCKETSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ROCKETSIM_WITH_MPI "Build MPI sharding of Monte Carlo ensembles when MPI is found" ON)
option(ROCKETSIM_FUZZ "Build libFuzzer targets (needs clang)" OFF)

include(cmake/ProjectSettings.cmake)

add_subdirectory(simcore)
add_subdirectory(designer)
if(ROCKETSIM_BUILD_VIZ)
  add_subdirectory(viz)
endif()
add_subdirectory(app)
if(ROCKETSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
