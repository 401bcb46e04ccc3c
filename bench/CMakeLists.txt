find_package(benchmark REQUIRED)

add_executable(cobra_codec_bench codec_bench.cpp)
target_link_libraries(cobra_codec_bench PRIVATE cobra benchmark::benchmark)
target_compile_definitions(cobra_codec_bench PRIVATE COBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cobra_target_warnings(cobra_codec_bench)

add_executable(cobra_random_access_bench random_access_bench.cpp)
target_link_libraries(cobra_random_access_bench PRIVATE cobra benchmark::benchmark)
target_compile_definitions(cobra_random_access_bench PRIVATE COBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cobra_target_warnings(cobra_random_access_bench)

# Rate-distortion against Draco per frame and meshoptimizer.
find_package(meshoptimizer REQUIRED)
add_executable(cobra_rd_bench rd_bench.cpp peer_codecs.cpp)
target_link_libraries(cobra_rd_bench PRIVATE cobra_internal benchmark::benchmark meshoptimizer::meshoptimizer)
target_compile_definitions(cobra_rd_bench PRIVATE COBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cobra_target_warnings(cobra_rd_bench)

add_executable(cobra_rate_control_sweep rate_control_sweep.cpp)
target_link_libraries(cobra_rate_control_sweep PRIVATE cobra_internal)
target_compile_definitions(cobra_rate_control_sweep PRIVATE COBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cobra_target_warnings(cobra_rate_control_sweep)

# Speed and memory against F and V, the 1000 x 35k clip, and the decode's GEMM bound.
add_executable(cobra_scaling_bench scaling_bench.cpp)
target_link_libraries(cobra_scaling_bench PRIVATE cobra cobra_procedural benchmark::benchmark Eigen3::Eigen)
target_compile_definitions(cobra_scaling_bench PRIVATE COBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cobra_target_warnings(cobra_scaling_bench)

# The paper's experiments (Table 1, the tripling experiment, the stream shares) as CSV; scripts/study_report.py.
add_executable(cobra_study study.cpp)
target_link_libraries(cobra_study PRIVATE cobra_internal)
target_compile_definitions(cobra_study PRIVATE COBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
cobra_target_warnings(cobra_study)
