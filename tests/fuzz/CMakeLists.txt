# libFuzzer targets (configure with clang and -DROCKETSIM_FUZZ=ON; see
# tests/fuzz/README.md). Every fuzz_*.cpp is one target; its seed corpus is
# tests/fuzz/corpus/<name>/ (filled by scripts/fuzz.sh from tests/data).
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE designer simcore)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
endforeach()

# Writes valid shard / JSON seed inputs (scripts/fuzz.sh runs it).
add_executable(make_shard_seeds make_shard_seeds.cpp)
target_link_libraries(make_shard_seeds PRIVATE simcore)
set_target_properties(make_shard_seeds PROPERTIES AUTOMOC OFF)
