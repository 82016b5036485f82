# viz: VTK scenes of trajectory ensembles and sigma volumes, the Qt widget
# that shows them, and offscreen PNG export. VTK types stay inside this module.
file(GLOB_RECURSE VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# Headers are listed so that AUTOMOC finds the Q_OBJECT classes (ViewWidget).
file(GLOB VIZ_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/viz/*.h)
add_library(viz STATIC ${VIZ_SOURCES} ${VIZ_HEADERS})
set_target_properties(viz PROPERTIES AUTOMOC ON)
target_include_directories(viz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(viz PUBLIC simcore designer Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS viz MODULES ${VTK_LIBRARIES})
