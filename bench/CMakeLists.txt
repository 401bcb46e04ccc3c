find_package(benchmark REQUIRED)

add_executable(cobra_codec_bench codec_bench.cpp)
target_link_libraries(cobra_codec_bench PRIVATE cobra benchmark::benchmark)
target_compile_definitions(cobra_codec_bench PRIVATE COBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cobra_target_warnings(cobra_codec_bench)
