# libFuzzer targets (LIGHTLAB_FUZZ=ON, clang): cmake --preset fuzz && cmake --build --preset fuzz;
# scripts/fuzz.sh builds them, replays fuzz/corpus/ and fuzzes for a bounded time.
add_executable(lightlab_fuzz_pattern PatternFuzz.cpp)
target_link_libraries(lightlab_fuzz_pattern PRIVATE lightlab_io)

add_executable(lightlab_fuzz_cmdline CommandLineFuzz.cpp)
target_link_libraries(lightlab_fuzz_cmdline PRIVATE lightlab_app)

add_executable(lightlab_fuzz_scene SceneFuzz.cpp)
target_link_libraries(lightlab_fuzz_scene PRIVATE lightlab_io)

add_executable(lightlab_fuzz_address AddressFuzz.cpp)
target_link_libraries(lightlab_fuzz_address PRIVATE lightlab_app)

foreach(target lightlab_fuzz_pattern lightlab_fuzz_cmdline lightlab_fuzz_scene lightlab_fuzz_address)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
