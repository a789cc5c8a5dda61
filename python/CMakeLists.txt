# The Python package `ooe` (docs/python.md): the extension _ooe (pybind11) and the package's .py
# files, laid out in the build tree as they are installed, so that
#   PYTHONPATH=build/python python3 -c "import ooe"
# works without an install.
set(OOE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/ooe)

# NO_EXTRAS: no LTO (the libraries are not LTO objects) and no stripping.
pybind11_add_module(_ooe MODULE NO_EXTRAS module.cc)
# The whole libraries, as the ooe command links them: the registries' built-ins included.
set(_ooe_py_whole)
foreach(_m common sim worlds detection mapping planners scenarios runner analysis)
  list(APPEND _ooe_py_whole ooe_${_m})
endforeach()
target_link_libraries(_ooe PRIVATE -Wl,--whole-archive ${_ooe_py_whole} -Wl,--no-whole-archive
                                   ooe::runner)
set_target_properties(_ooe PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${OOE_PYTHON_DIR})

file(GLOB OOE_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ooe/*.py)
set(_ooe_py_copies)
foreach(_src ${OOE_PYTHON_SOURCES})
  get_filename_component(_name ${_src} NAME)
  add_custom_command(OUTPUT ${OOE_PYTHON_DIR}/${_name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_src} ${OOE_PYTHON_DIR}/${_name}
                     DEPENDS ${_src} COMMENT "python/ooe/${_name}")
  list(APPEND _ooe_py_copies ${OOE_PYTHON_DIR}/${_name})
endforeach()
add_custom_target(ooe_python ALL DEPENDS ${_ooe_py_copies} _ooe)

# Installed into the interpreter's own site folder under the prefix
# (P/lib/python3/dist-packages/ooe on Debian).
if(NOT DEFINED OOE_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c
            "import sysconfig; print(sysconfig.get_path('purelib', 'deb_system' if 'deb_system' in sysconfig.get_scheme_names() else 'posix_prefix', {'base': '', 'platbase': ''}).lstrip('/'))"
    OUTPUT_VARIABLE OOE_PYTHON_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
install(TARGETS _ooe LIBRARY DESTINATION ${OOE_PYTHON_INSTALL_DIR}/ooe)
install(FILES ${OOE_PYTHON_SOURCES} DESTINATION ${OOE_PYTHON_INSTALL_DIR}/ooe)

if(OOE_BUILD_TESTS)
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;OOE_SOURCE_DIR=${PROJECT_SOURCE_DIR};OOE_BUILD_DIR=${PROJECT_BINARY_DIR}"
    TIMEOUT 600 LABELS python)
endif()
