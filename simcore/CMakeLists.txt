# simcore: pure C++20 flight core, Monte Carlo engine and statistics.
# Links only Eigen and tinyxml2 (plus the thread library and the header-only Boost.Math): no Qt, no VTK.
file(GLOB_RECURSE SIMCORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(simcore STATIC ${SIMCORE_SOURCES})
target_include_directories(simcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(simcore PUBLIC Eigen3::Eigen tinyxml2::tinyxml2 Threads::Threads)
target_link_libraries(simcore PRIVATE Boost::headers)
set_target_properties(simcore PROPERTIES AUTOMOC OFF POSITION_INDEPENDENT_CODE ON)
