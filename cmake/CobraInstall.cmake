# cmake --install: headers, libcobra.a (cobra::cobra) and libcobra.so (cobra::cobra_shared), the CMake package
# (find_package(cobra)) and a pkg-config file, and the tools.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS cobra cobra_shared EXPORT cobraTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/cobra DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS cobra_enc cobra_dec cobra_cat cobra_eval cobra_example RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(COBRA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cobra)
install(EXPORT cobraTargets NAMESPACE cobra:: DESTINATION ${COBRA_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/cobraConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/cobraConfig.cmake INSTALL_DESTINATION ${COBRA_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cobraConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cobraConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/cobraConfigVersion.cmake
  DESTINATION ${COBRA_CMAKE_DIR})

set(COBRA_OPENBLAS_LINK "")
if(COBRA_OPENBLAS_LIBRARY)
  get_filename_component(openblas_dir ${COBRA_OPENBLAS_LIBRARY} DIRECTORY)
  set(COBRA_OPENBLAS_LINK "-L${openblas_dir} -lopenblas")
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/cobra.pc.in ${CMAKE_CURRENT_BINARY_DIR}/cobra.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cobra.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
