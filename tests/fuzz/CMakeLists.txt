# libFuzzer targets (clang only): configure a separate build with
#   CC=clang-14 CXX=clang++-14 cmake -DHAMSTRIP_BUILD_FUZZERS=ON ...
# scripts/fuzz.sh does that and runs each target for a bounded time.
add_executable(fuzz_core fuzz_core.cpp)
target_link_libraries(fuzz_core PRIVATE hamstrip::core)
target_link_options(fuzz_core PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_mesh_reader fuzz_mesh_reader.cpp)
target_link_libraries(fuzz_mesh_reader PRIVATE hamstrip_io hamstrip::core)
target_link_options(fuzz_mesh_reader PRIVATE -fsanitize=fuzzer)
