# designer: rocket components, mass properties, aerodynamics, motors and
# design files; turns a design into simcore's vehicle tables. No VTK, no Qt.
file(GLOB_RECURSE DESIGNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(designer STATIC ${DESIGNER_SOURCES})
target_include_directories(designer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(designer PUBLIC simcore PRIVATE ZLIB::ZLIB)
target_compile_definitions(designer PRIVATE ROCKETSIM_RESOURCES_DIR="${ROCKETSIM_RESOURCES_DIR}")
set_target_properties(designer PROPERTIES AUTOMOC OFF POSITION_INDEPENDENT_CODE ON)
