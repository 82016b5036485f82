# viz: VTK scenes of trajectory ensembles and sigma volumes, the Qt widget
# that shows them, and offscreen PNG export. VTK types stay inside this module.
file(GLOB_RECURSE VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(viz STATIC ${VIZ_SOURCES})
target_include_directories(viz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(viz PUBLIC simcore designer Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS viz MODULES ${VTK_LIBRARIES})
