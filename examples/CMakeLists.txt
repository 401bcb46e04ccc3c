# Builds the examples against an installed cobra: cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.16)
project(cobra_examples LANGUAGES C CXX)
find_package(cobra REQUIRED)

add_executable(play_stream play_stream.c)          # C, through the C ABI of the shared library
target_link_libraries(play_stream PRIVATE cobra::cobra_shared)

add_executable(roundtrip roundtrip.cpp)            # C++, the C++ API of the static library
set_target_properties(roundtrip PROPERTIES CXX_STANDARD 17)
target_link_libraries(roundtrip PRIVATE cobra::cobra)
