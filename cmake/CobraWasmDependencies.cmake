# Dependencies of the WebAssembly decoder. Draco and OpenMesh are Debian's sources compiled with Emscripten into
# COBRA_WASM_PREFIX (scripts/build-wasm.sh); Eigen and xxHash are header-only and come from the host's packages.
set(COBRA_WASM_PREFIX "" CACHE PATH "Install prefix of Draco and OpenMesh built for WebAssembly")
if(NOT COBRA_WASM_PREFIX)
  message(FATAL_ERROR "COBRA_WASM_PREFIX is not set: build the WebAssembly dependencies with scripts/build-wasm.sh")
endif()
list(APPEND CMAKE_FIND_ROOT_PATH "${COBRA_WASM_PREFIX}")
find_package(draco CONFIG REQUIRED)
add_library(draco::draco_static ALIAS draco::draco)
find_package(OpenMesh CONFIG REQUIRED)

find_path(COBRA_EIGEN_INCLUDE_DIR Eigen/Dense PATHS /usr/include/eigen3 NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
find_file(COBRA_XXHASH_HEADER xxhash.h PATHS /usr/include NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
if(NOT COBRA_EIGEN_INCLUDE_DIR OR NOT COBRA_XXHASH_HEADER)
  message(FATAL_ERROR "Eigen and xxHash headers not found (apt-get install libeigen3-dev libxxhash-dev)")
endif()
add_library(Eigen3::Eigen INTERFACE IMPORTED)
target_include_directories(Eigen3::Eigen SYSTEM INTERFACE "${COBRA_EIGEN_INCLUDE_DIR}")
# xxhash.h alone, not the host's /usr/include beside it; compiled inline (XXH_INLINE_ALL), no library.
configure_file("${COBRA_XXHASH_HEADER}" "${CMAKE_BINARY_DIR}/host-headers/xxhash.h" COPYONLY)
add_library(cobra_xxhash_inline INTERFACE)
target_include_directories(cobra_xxhash_inline SYSTEM INTERFACE "${CMAKE_BINARY_DIR}/host-headers")
target_compile_definitions(cobra_xxhash_inline INTERFACE XXH_INLINE_ALL)

# Debian's emscripten runs its JavaScript passes with the machine's node, which must find Debian's node modules
# (acorn) even when the node on PATH is another build.
set_property(GLOBAL PROPERTY RULE_LAUNCH_LINK "${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs")
