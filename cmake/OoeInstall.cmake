# Install rules and the CMake package (included once, at the end of the top-level CMakeLists.txt):
#
#   cmake --install build --prefix P
#
#   P/bin/ooe
#   P/lib/libooe_<module>.a                     exported as ooe::<module>
#   P/include/ooe/<module>/*.h                  #include <ooe/mapping/semantic_map.h>
#   P/include/ooe/runner/ooe_version.h          the generated version header (beside runner's)
#   P/lib/cmake/ooe/ooeConfig.cmake             find_package(ooe 0.1): the dependencies, then
#   P/lib/cmake/ooe/ooeConfigVersion.cmake        the targets (SameMinorVersion: see below)
#   P/lib/cmake/ooe/ooeTargets[-release].cmake
#
# The libraries are static, so a consumer links their private dependencies too: ooeConfig.cmake
# finds them all (cmake/ooeConfig.cmake.in). The test install.cmake_export builds
# examples/map_a_depth_image against a fresh install (examples/tests/cmake_export_test.sh).

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(OOE_MODULES common sim worlds detection mapping planners scenarios runner analysis)
# Headers of a module that are private to it (not installed; no installed header includes them).
set(OOE_PRIVATE_HEADERS mapping/map_impl.h)
set(OOE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ooe)

set(_ooe_install_targets)
foreach(_m ${OOE_MODULES})
  # ooe_mapping is exported as ooe::mapping (the same name as the build tree's ALIAS).
  set_target_properties(ooe_${_m} PROPERTIES EXPORT_NAME ${_m})
  list(APPEND _ooe_install_targets ooe_${_m})
  # A module's public headers are the *.h at its top level (not tests/, not runner/cli/).
  file(GLOB _headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${_m}/*.h)
  foreach(_private ${OOE_PRIVATE_HEADERS})
    list(REMOVE_ITEM _headers ${PROJECT_SOURCE_DIR}/${_private})
  endforeach()
  # "include", as ooe_common's INSTALL_INTERFACE include directory says.
  install(FILES ${_headers} DESTINATION include/ooe/${_m})
endforeach()
# Found next to the runner headers (a quoted #include looks in the including file's folder first),
# so no extra include directory is exported and a user's own ooe_version.h is never shadowed.
install(FILES ${OOE_VERSION_HEADER} DESTINATION include/ooe/runner)

# Sanitizer builds: the instrumented static libraries need the sanitizer runtime at link time
# (the build tree gets it from add_link_options, which is not exported).
if(OOE_SANITIZE)
  target_link_options(ooe_common INTERFACE $<INSTALL_INTERFACE:-fsanitize=${OOE_SANITIZERS}>)
endif()

install(TARGETS ${_ooe_install_targets} ooe ooe_plugin
        EXPORT ooeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT ooeTargets NAMESPACE ooe:: DESTINATION ${OOE_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ooeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/ooeConfig.cmake
                              INSTALL_DESTINATION ${OOE_INSTALL_CMAKEDIR})
# SameMinorVersion: before 1.0 a minor release may change the API (and the layout of the Config
# structs the static libraries were compiled with), so find_package(ooe 0.1) accepts 0.1.x only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ooeConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ooeConfig.cmake ${PROJECT_BINARY_DIR}/ooeConfigVersion.cmake
        DESTINATION ${OOE_INSTALL_CMAKEDIR})

# Installs this build tree into a temporary prefix and builds examples/map_a_depth_image (and a
# program that links ooe::mapping alone) against it, with this build's compiler and generator.
if(OOE_BUILD_TESTS)
  add_test(NAME install.cmake_export
           COMMAND sh ${PROJECT_SOURCE_DIR}/examples/tests/cmake_export_test.sh
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_COMMAND}
                   ${CMAKE_CXX_COMPILER} "${CMAKE_GENERATOR}" ${CMAKE_MAKE_PROGRAM}
                   ${CMAKE_INSTALL_LIBDIR})
  set_tests_properties(install.cmake_export PROPERTIES TIMEOUT 300 LABELS e2e)
endif()
