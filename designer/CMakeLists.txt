# designer: rocket components, mass properties, aerodynamics, motors and
# design files; turns a design into simcore's vehicle tables. No VTK, no Qt.
file(GLOB_RECURSE DESIGNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(designer STATIC ${DESIGNER_SOURCES})
target_include_directories(designer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(designer PUBLIC simcore PRIVATE PkgConfig::LIBZIP ZLIB::ZLIB)
# Only the data-directory lookup knows the trees and the install layout, so
# that the other objects do not depend on where they are built.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/formats/data_directories.cpp PROPERTIES
  COMPILE_DEFINITIONS "ROCKETSIM_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\";ROCKETSIM_BUILD_DIR=\"${CMAKE_BINARY_DIR}\";ROCKETSIM_INSTALL_PREFIX=\"${CMAKE_INSTALL_PREFIX}\";ROCKETSIM_INSTALL_BINDIR=\"${CMAKE_INSTALL_BINDIR}\";ROCKETSIM_INSTALL_DATADIR=\"${CMAKE_INSTALL_DATADIR}\";ROCKETSIM_INSTALL_DOCDIR=\"${CMAKE_INSTALL_DOCDIR}\"")
set_target_properties(designer PROPERTIES AUTOMOC OFF POSITION_INDEPENDENT_CODE ON)
