# libcobra: folders follow the data flow (io -> analysis -> coders -> container -> codec), capi/ on top.
# The decoder's half stands alone (it is what the WebAssembly build compiles); the encoder's half needs it too.
set(COBRA_DECODER_SOURCES
  common/checksum.cpp
  common/error.cpp
  io/file_bytes.cpp
  io/temporary_file.cpp
  io/read_only_file.cpp
  io/stream_source.cpp
  coders/entropy/symbol_coder.cpp
  coders/basis/basis_quantisation.cpp
  coders/basis/signal_quantisation.cpp
  coders/basis/lpc_predictor.cpp
  coders/basis/basis_residuals.cpp
  coders/basis/basis_decoder.cpp
  coders/connectivity/draco_mesh.cpp
  coders/connectivity/mesh_neighbours.cpp
  coders/connectivity/vertex_map.cpp
  coders/connectivity/connectivity_decoder.cpp
  coders/coefficients/half_edge_mesh.cpp
  coders/coefficients/traversal_plan.cpp
  coders/coefficients/plan_across_seams.cpp
  coders/coefficients/neighbour_fit.cpp
  coders/coefficients/coefficient_twins.cpp
  coders/coefficients/coefficient_decoder.cpp
  container/container.cpp
  codec/segment_model.cpp
  codec/decoded_segment.cpp
  coders/clusters/cluster_layout.cpp
  coders/clusters/cluster_labels.cpp
  codec/stream_header.cpp
  codec/clip_table.cpp
  codec/mesh_parts.cpp
  coders/attributes/attribute_decoder.cpp
  codec/stream_sections.cpp
  codec/decoder.cpp
  codec/streaming_decoder.cpp
  capi/c_status.cpp
  capi/cobra_c_decode.cpp
)
set(COBRA_ENCODER_SOURCES
  io/animation_io.cpp
  io/animation_validation.cpp
  io/animation_writer.cpp
  io/clip_file.cpp
  io/gltf/gltf_document.cpp
  io/gltf/gltf_accessor.cpp
  io/gltf/gltf_primitive.cpp
  io/gltf/gltf_animation.cpp
  io/gltf/gltf_scene.cpp
  io/gltf/gltf_reader.cpp
  io/gltf/gltf_writer.cpp
  io/obj_file.cpp
  io/obj_sequence.cpp
  io/point_cache.cpp
  io/point_cache_source.cpp
  analysis/dense_product.cpp
  analysis/symmetric_eigen.cpp
  analysis/blocked_products.cpp
  analysis/basis_refit.cpp
  analysis/trajectory_pca.cpp
  analysis/segmentation.cpp
  analysis/vertex_clustering.cpp
  coders/basis/basis_encoder.cpp
  coders/attributes/attribute_encoder.cpp
  coders/connectivity/connectivity_encoder.cpp
  coders/coefficients/coefficient_encoder.cpp
  codec/segment_encoder.cpp
  codec/segment_planner.cpp
  codec/rate_control.cpp
  codec/encoder.cpp
  codec/stream_join.cpp
  metrics/error_metrics.cpp
  metrics/sted.cpp
  capi/cobra_c_encode.cpp
)

if(EMSCRIPTEN)
  # The WebAssembly decoder (web/): the decoder's sources only, single-threaded, xxHash inlined.
  add_library(cobra_decoder STATIC ${COBRA_DECODER_SOURCES})
  target_include_directories(cobra_decoder PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(cobra_decoder PRIVATE Eigen3::Eigen OpenMeshCore draco::draco_static cobra_xxhash_inline)
  target_compile_definitions(cobra_decoder PRIVATE EIGEN_DONT_PARALLELIZE)
  cobra_target_warnings(cobra_decoder)
  # -O3 for the loops every frame or coefficient goes through, -O2 elsewhere (-Os saves 11% of the module but
  # opens streams 2-4x slower). Each file gets exactly one -O (the top-level CMakeLists.txt drops the build type's):
  # emcc lets -Os win over a later -O3.
  set(hot_sources codec/segment_model.cpp coders/coefficients/coefficient_decoder.cpp coders/entropy/symbol_coder.cpp
                  coders/coefficients/half_edge_mesh.cpp coders/coefficients/traversal_plan.cpp coders/coefficients/neighbour_fit.cpp)
  set(cold_sources ${COBRA_DECODER_SOURCES})
  list(REMOVE_ITEM cold_sources ${hot_sources})
  set(COBRA_WASM_COLD_OPTIMISATION -O2 CACHE STRING "Optimisation of the WebAssembly decoder's other sources")
  set_source_files_properties(${hot_sources} PROPERTIES COMPILE_OPTIONS -O3)
  set_source_files_properties(${cold_sources} PROPERTIES COMPILE_OPTIONS ${COBRA_WASM_COLD_OPTIMISATION})
  return()
endif()

add_library(cobra_objects OBJECT ${COBRA_DECODER_SOURCES} ${COBRA_ENCODER_SOURCES})
target_include_directories(cobra_objects
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cobra_objects PRIVATE Eigen3::Eigen Spectra::Spectra OpenMeshCore draco::draco_static
                      PkgConfig::XXHASH OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
if(COBRA_OPENBLAS_LIBRARY)
  target_include_directories(cobra_objects SYSTEM PRIVATE ${COBRA_OPENBLAS_INCLUDE_DIR})
  target_compile_definitions(cobra_objects PRIVATE COBRA_HAVE_OPENBLAS)
endif()
# Eigen must not thread its own products: its blocking then depends on the thread count, and so would our bits.
target_compile_definitions(cobra_objects PRIVATE EIGEN_DONT_PARALLELIZE)
# Hidden by default: only COBRA_EXPORT (C++) and COBRA_API (C) symbols are visible outside the shared library.
set_target_properties(cobra_objects PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
cobra_target_warnings(cobra_objects)

# The static library: the C++ API (include/cobra/cobra.hpp) and the C ABI.
add_library(cobra STATIC $<TARGET_OBJECTS:cobra_objects>)
add_library(cobra::cobra ALIAS cobra)
target_include_directories(cobra PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(cobra PUBLIC OpenMeshCore draco::draco_static OpenMP::OpenMP_CXX
                      $<BUILD_INTERFACE:PkgConfig::XXHASH> $<INSTALL_INTERFACE:xxhash> ${COBRA_OPENBLAS_LIBRARY})

# The shared library: the C ABI and the C++ API; a version script hides every other symbol (Draco and xxHash are
# linked in statically).
add_library(cobra_shared SHARED $<TARGET_OBJECTS:cobra_objects>)
target_include_directories(cobra_shared PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(cobra_shared PRIVATE OpenMeshCore draco::draco_static PkgConfig::XXHASH OpenMP::OpenMP_CXX
                      ${COBRA_OPENBLAS_LIBRARY})
target_link_options(cobra_shared PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/capi/exports.map")
if(NOT COBRA_SANITIZE AND NOT COBRA_BUILD_FUZZERS)  # sanitizer runtimes are only linked into executables
  target_link_options(cobra_shared PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(cobra_shared PROPERTIES OUTPUT_NAME cobra EXPORT_NAME cobra_shared VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                      LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capi/exports.map)

# Internal headers for tests and benchmarks that exercise components directly.
add_library(cobra_internal INTERFACE)
target_include_directories(cobra_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cobra_internal INTERFACE cobra Eigen3::Eigen Spectra::Spectra OpenMeshCore draco::draco_static PkgConfig::XXHASH)
