# Every tests/<module>/test_*.cpp is one Qt Test program, registered in CTest
# with the module's name as its label. Tests find their data through the
# ROCKETSIM_TEST_DATA_DIR define.
function(rocketsim_add_module_tests module)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    set(target ${module}_${name})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE Qt6::Test ${ARG_LIBS})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_compile_definitions(${target} PRIVATE
      ROCKETSIM_TEST_DATA_DIR="${ROCKETSIM_TEST_DATA_DIR}"
      ROCKETSIM_RESOURCES_DIR="${ROCKETSIM_RESOURCES_DIR}"
      ROCKETSIM_SOURCE_TRANSLATIONS="${CMAKE_SOURCE_DIR}/translations"
      ROCKETSIM_BINARY_DIR="${CMAKE_BINARY_DIR}"
      ROCKETSIM_CLI="$<TARGET_FILE:rocketsim-cli>")
    set_target_properties(${target} PROPERTIES AUTOMOC ON)
    if(module STREQUAL "app" AND TARGET rocketsim)
      # The headless tests run both programs.
      target_compile_definitions(${target} PRIVATE ROCKETSIM_GUI="$<TARGET_FILE:rocketsim>")
      add_dependencies(${target} rocketsim rocketsim-cli)
    endif()
    add_test(NAME ${target} COMMAND ${target})
    set_tests_properties(${target} PROPERTIES LABELS ${module} TIMEOUT 900)
  endforeach()
endfunction()

# ecCodes: the weather tests write their own GRIB files.
rocketsim_add_module_tests(simcore LIBS simcore eccodes)
rocketsim_add_module_tests(designer LIBS designer simcore)
rocketsim_add_module_tests(cli LIBS rocketsim_cli_lib)
if(ROCKETSIM_BUILD_VIZ)
  rocketsim_add_module_tests(viz LIBS viz)
endif()
if(ROCKETSIM_BUILD_GUI AND TARGET rocketsim_gui_lib)
  rocketsim_add_module_tests(app LIBS rocketsim_gui_lib)
endif()

# The installed tree (cmake --install into a scratch prefix): needs every
# installed program built first.
rocketsim_add_module_tests(install LIBS Qt6::Core)
target_compile_definitions(install_test_install PRIVATE ROCKETSIM_CMAKE_COMMAND="${CMAKE_COMMAND}"
  ROCKETSIM_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(install_test_install rocketsim-cli)
if(TARGET rocketsim)
  add_dependencies(install_test_install rocketsim)
  target_compile_definitions(install_test_install PRIVATE ROCKETSIM_HAVE_GUI=1)
endif()

# Sanitizer build: a preload library that keeps dlopen'ed libraries loaded,
# for the leak check of the viz and app tests (see support/no_dlclose.cpp).
if(ROCKETSIM_SANITIZE)
  add_library(rocketsim_no_dlclose SHARED support/no_dlclose.cpp)
endif()

if(ROCKETSIM_BUILD_BENCHMARKS AND benchmark_FOUND)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/bench_*.cpp)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    # ecCodes: bench_weather writes its own GRIB file.
    target_link_libraries(${name} PRIVATE rocketsim_cli_lib benchmark::benchmark eccodes)
    target_compile_definitions(${name} PRIVATE ROCKETSIM_TEST_DATA_DIR="${ROCKETSIM_TEST_DATA_DIR}"
      ROCKETSIM_RESOURCES_DIR="${ROCKETSIM_RESOURCES_DIR}")
    set_target_properties(${name} PROPERTIES AUTOMOC OFF)
  endforeach()
endif()
