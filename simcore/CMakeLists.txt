# simcore: pure C++20 flight core, Monte Carlo engine, statistics and the
# weather readers. Links Eigen, tinyxml2, nlohmann-json and the header-only
# Boost.Math (plus the thread library), and for the weather files ecCodes
# (GRIB) and the netCDF C library, for the WGS84 Earth GeographicLib: no Qt, no VTK.
file(GLOB_RECURSE SIMCORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(simcore STATIC ${SIMCORE_SOURCES})
target_include_directories(simcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(simcore PUBLIC Eigen3::Eigen tinyxml2::tinyxml2 Threads::Threads
  PRIVATE eccodes netCDF::netcdf nlohmann_json::nlohmann_json Boost::headers PkgConfig::GEOGRAPHICLIB)
set_target_properties(simcore PROPERTIES AUTOMOC OFF POSITION_INDEPENDENT_CODE ON)
# The version, from the project VERSION; only src/core/version.cpp includes it.
configure_file(${CMAKE_SOURCE_DIR}/cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/rocketsim_version.h @ONLY)
target_include_directories(simcore PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
