# simcore: pure C++20 flight core, Monte Carlo engine and statistics.
# Links only Eigen, tinyxml2, nlohmann-json and the header-only Boost.Math (plus the thread library): no Qt, no VTK.
file(GLOB_RECURSE SIMCORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(simcore STATIC ${SIMCORE_SOURCES})
target_include_directories(simcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(simcore PUBLIC Eigen3::Eigen tinyxml2::tinyxml2 Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json Boost::headers)
set_target_properties(simcore PROPERTIES AUTOMOC OFF POSITION_INDEPENDENT_CODE ON)
# The version, from the project VERSION; only src/core/version.cpp includes it.
configure_file(${CMAKE_SOURCE_DIR}/cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/rocketsim_version.h @ONLY)
target_include_directories(simcore PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
