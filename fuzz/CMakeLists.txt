# libFuzzer targets (clang). Configure with: -DCOBRA_BUILD_FUZZERS=ON -DCMAKE_CXX_COMPILER=clang++
foreach(target decode_stream read_pc2 read_mdd read_obj read_gltf roundtrip)
  add_executable(${target}_fuzzer ${target}_fuzzer.cpp)
  target_link_libraries(${target}_fuzzer PRIVATE cobra_internal)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(cobra_fuzz_corpus make_corpus.cpp)
target_link_libraries(cobra_fuzz_corpus PRIVATE cobra_internal cobra_procedural)
