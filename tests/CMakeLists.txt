find_package(GTest REQUIRED)
include(GoogleTest)

# The hostile-stream table, shared by the suite and by cobra_write_bad_streams (for the WebAssembly decoder's tests).
add_library(cobra_bad_streams STATIC bad_streams.cpp)
target_link_libraries(cobra_bad_streams PUBLIC cobra_internal cobra_procedural)
cobra_target_warnings(cobra_bad_streams)
add_executable(cobra_write_bad_streams write_bad_streams.cpp)
target_link_libraries(cobra_write_bad_streams PRIVATE cobra_bad_streams nlohmann_json::nlohmann_json)
cobra_target_warnings(cobra_write_bad_streams)

add_executable(cobra_tests
  io_test.cpp
  basis_refit_test.cpp
  pca_test.cpp
  dense_product_test.cpp
  symmetric_eigen_test.cpp
  basis_coder_test.cpp
  entropy_test.cpp
  connectivity_test.cpp
  vertex_map_test.cpp
  traversal_test.cpp
  half_edge_mesh_test.cpp
  codec_test.cpp
  tools_test.cpp
  real_data_test.cpp
  bad_input_test.cpp
  c_api_test.cpp
  rate_control_test.cpp
  metrics_test.cpp
  segments_test.cpp
  streaming_decoder_test.cpp
  clips_test.cpp
  gltf_samples_test.cpp
  gltf_bake_test.cpp
  attributes_test.cpp
  gltf_output_test.cpp
  join_test.cpp
  clusters_test.cpp
)
target_link_libraries(cobra_tests PRIVATE cobra_internal cobra_procedural cobra_bad_streams GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(cobra_tests PRIVATE
  COBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  COBRA_ENC_PATH="$<TARGET_FILE:cobra_enc>"
  COBRA_DEC_PATH="$<TARGET_FILE:cobra_dec>"
  COBRA_CAT_PATH="$<TARGET_FILE:cobra_cat>")
add_dependencies(cobra_tests cobra_enc cobra_dec cobra_cat)
cobra_target_warnings(cobra_tests)
gtest_discover_tests(cobra_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
