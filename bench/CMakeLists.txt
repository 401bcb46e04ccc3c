find_package(benchmark REQUIRED)
find_package(meshoptimizer REQUIRED)

# cobra_bench(NAME SOURCES... LIBS ...): a benchmark binary reading COBRA_DATA beside the source tree.
function(cobra_bench name)
  cmake_parse_arguments(BENCH "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${BENCH_SOURCES})
  target_link_libraries(${name} PRIVATE ${BENCH_LIBS})
  target_compile_definitions(${name} PRIVATE COBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  cobra_target_warnings(${name})
endfunction()

cobra_bench(cobra_codec_bench SOURCES codec_bench.cpp LIBS cobra benchmark::benchmark)
cobra_bench(cobra_random_access_bench SOURCES random_access_bench.cpp LIBS cobra benchmark::benchmark)
# Rate-distortion against Draco per frame and meshoptimizer.
cobra_bench(cobra_rd_bench SOURCES rd_bench.cpp peer_codecs.cpp
            LIBS cobra_internal benchmark::benchmark meshoptimizer::meshoptimizer)
cobra_bench(cobra_rate_control_sweep SOURCES rate_control_sweep.cpp LIBS cobra_internal)
# Speed and memory against F and V, the 1000 x 35k clip, and the decode's GEMM bound.
cobra_bench(cobra_scaling_bench SOURCES scaling_bench.cpp LIBS cobra cobra_procedural benchmark::benchmark Eigen3::Eigen)
# The paper's experiments (Table 1, the tripling experiment, the stream shares) as CSV; scripts/study_report.py.
cobra_bench(cobra_study SOURCES study.cpp LIBS cobra_internal)
# Decode speed of given stream files on one thread: the native side of web/bench/web_bench.js.
cobra_bench(cobra_stream_decode_bench SOURCES stream_decode_bench.cpp LIBS cobra benchmark::benchmark)
# Building the traversal plan (the first step of opening a stream), per shared animation.
cobra_bench(cobra_traversal_bench SOURCES traversal_bench.cpp LIBS cobra_internal benchmark::benchmark)
cobra_bench(cobra_coefficient_study SOURCES coefficient_study.cpp LIBS cobra_internal Eigen3::Eigen)
# The encoder's dense kernels (OpenBLAS or Eigen) against Eigen's own: products, Gram tiles, eigen-solves.
cobra_bench(cobra_dense_bench SOURCES dense_bench.cpp LIBS cobra_internal benchmark::benchmark)
target_compile_definitions(cobra_dense_bench PRIVATE EIGEN_DONT_PARALLELIZE)  # Eigen as the library uses it
