# libcobra: folders follow the data flow (io -> analysis -> coders -> container -> codec).
add_library(cobra STATIC
  common/checksum.cpp
  common/error.cpp
  io/animation_io.cpp
  io/animation_validation.cpp
  io/file_bytes.cpp
  io/obj_file.cpp
  io/obj_sequence.cpp
  io/point_cache.cpp
  analysis/trajectory_pca.cpp
  coders/entropy/symbol_coder.cpp
  coders/basis/basis_quantisation.cpp
  coders/basis/signal_quantisation.cpp
  coders/basis/basis_encoder.cpp
  coders/basis/basis_decoder.cpp
  coders/connectivity/draco_mesh.cpp
  coders/connectivity/vertex_map.cpp
  coders/connectivity/connectivity_encoder.cpp
  coders/connectivity/connectivity_decoder.cpp
  coders/coefficients/traversal_plan.cpp
  coders/coefficients/coefficient_encoder.cpp
  coders/coefficients/coefficient_decoder.cpp
  container/container.cpp
  codec/segment_model.cpp
  codec/stream_header.cpp
  codec/parameter_choice.cpp
  codec/encoder.cpp
  codec/decoder.cpp
  metrics/error_metrics.cpp
)
add_library(cobra::cobra ALIAS cobra)
target_include_directories(cobra
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cobra PRIVATE Eigen3::Eigen OpenMeshCore draco::draco_static PkgConfig::XXHASH)
target_compile_definitions(cobra PRIVATE _USE_MATH_DEFINES)
set_target_properties(cobra PROPERTIES POSITION_INDEPENDENT_CODE ON)
cobra_target_warnings(cobra)

# Internal headers for tests and benchmarks that exercise components directly.
add_library(cobra_internal INTERFACE)
target_include_directories(cobra_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cobra_internal INTERFACE cobra Eigen3::Eigen OpenMeshCore draco::draco_static PkgConfig::XXHASH)
