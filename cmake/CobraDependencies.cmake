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
# The encoder's large products and eigen-solves (src/analysis/dense_product.cpp, symmetric_eigen.cpp) on Debian's
# OpenMP build of OpenBLAS, which picks kernels for the CPU at run time; only that build stays serial inside our
# threads (dense_product.cpp). It runs on GCC's libgomp: with clang's libomp both runtimes would be loaded, so the
# default is on with GCC only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(openblas_default ON)
else()
  set(openblas_default OFF)
endif()
option(COBRA_WITH_OPENBLAS "Run the encoder's dense products on OpenBLAS (libopenblas-openmp-dev)" ${openblas_default})
if(COBRA_WITH_OPENBLAS)
  set(openblas_hints /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-openmp)
  find_library(COBRA_OPENBLAS_LIBRARY openblas HINTS ${openblas_hints} NO_DEFAULT_PATH)
  find_path(COBRA_OPENBLAS_INCLUDE_DIR cblas.h HINTS /usr/include/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-openmp
            NO_DEFAULT_PATH)
  if(NOT COBRA_OPENBLAS_LIBRARY OR NOT COBRA_OPENBLAS_INCLUDE_DIR)
    message(FATAL_ERROR "OpenBLAS (OpenMP build) not found: install libopenblas-openmp-dev, or configure with "
                        "-DCOBRA_WITH_OPENBLAS=OFF to use Eigen's products (4-5x slower encodes on AVX2 machines)")
  endif()
endif()
