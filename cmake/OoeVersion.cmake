# Bakes the git hash into the build (re-run at every build, so `ooe --version` never lies).
set(OOE_VERSION_HEADER ${PROJECT_BINARY_DIR}/generated/ooe_version.h)
add_custom_target(ooe_version_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${OOE_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/WriteVersion.cmake
  BYPRODUCTS ${OOE_VERSION_HEADER})
