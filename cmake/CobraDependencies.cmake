# Every dependency comes from Debian 12 packages (see scripts/install-deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)          # Debian ships no version file: no version argument.
find_package(draco REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_path(COBRA_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)   # glTF in (header-only: src/io/gltf/gltf_document.cpp
                                                              # compiles its implementation)
find_package(Spectra REQUIRED)             # partial eigen-solves of long segments
find_package(OpenMP REQUIRED)              # threads (deterministic tiles, see src/common/parallel.hpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
