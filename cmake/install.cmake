# Installing rcbf (`cmake --install build --prefix P`, README "Installing"): every `lib` row of cmake/layers.txt but
# the references (tests and bench only) and the bench layer as the static library rcbf::NAME (rcbf::qp,
# rcbf::walking_robot, ...) with
# the dependencies its row lists, rcbf::version, rcbf::rcbf (all of them), the headers, the package config
# (`find_package(rcbf CONFIG REQUIRED)`), the program `rcbf` with its data in P/share/rcbf (found from P/bin by
# rcbf::findDataRoot), and the Python module into the interpreter's site-packages.
# Components: rcbf_dev (headers, libraries, CMake files), rcbf_bin (program and data), rcbf_python (the module).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RCBF_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rcbf)
set(RCBF_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/rcbf)

# The find_package call of each external library an installed layer may list (cmake/layers.txt's `ext` rows).
set(RCBF_FIND_Eigen3::Eigen "Eigen3 3.4 NO_MODULE")
set(RCBF_FIND_yaml-cpp "yaml-cpp")
set(RCBF_FIND_nlohmann_json::nlohmann_json "nlohmann_json")
set(RCBF_FIND_NLopt::nlopt "NLopt")
set(RCBF_FIND_SUNDIALS::cvode_shared "SUNDIALS")
set(RCBF_FIND_SUNDIALS::nvecserial_shared "SUNDIALS")
set(RCBF_FIND_mujoco::mujoco "mujoco")
set(RCBF_FIND_urdfdom::urdfdom_model "urdfdom CONFIG")
set(RCBF_FIND_console_bridge::console_bridge "urdfdom CONFIG")  # urdfdom's config finds console_bridge

set(rcbf_installed rcbf_version)
set_target_properties(rcbf_version PROPERTIES EXPORT_NAME version)
set(rcbf_finds "")
foreach(name IN LISTS RCBF_ROWS)
  if(NOT RCBF_ROW_${name}_KIND STREQUAL "lib" OR name MATCHES "^reference_" OR name STREQUAL "bench")
    continue()
  endif()
  list(APPEND rcbf_installed rcbf_${name})
  set_target_properties(rcbf_${name} PROPERTIES EXPORT_NAME ${name})
  foreach(ext IN LISTS RCBF_ROW_${name}_EXT)
    if(NOT DEFINED RCBF_FIND_${ext})
      message(FATAL_ERROR "cmake/install.cmake: layer ${name} links ${ext}: add its find_package call (RCBF_FIND_${ext})")
    endif()
    list(APPEND rcbf_finds "${RCBF_FIND_${ext}}")
  endforeach()
endforeach()
list(REMOVE_DUPLICATES rcbf_finds)
set(RCBF_FIND_DEPENDENCIES "")
foreach(f IN LISTS rcbf_finds)
  string(APPEND RCBF_FIND_DEPENDENCIES "find_dependency(${f})\n")
endforeach()
list(APPEND rcbf_installed rcbf)

install(TARGETS ${rcbf_installed} EXPORT rcbfTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT rcbf_dev
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/rcbf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT rcbf_dev
  PATTERN reference EXCLUDE PATTERN bench EXCLUDE)
install(FILES ${CMAKE_BINARY_DIR}/generated/rcbf/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rcbf
  COMPONENT rcbf_dev)
install(EXPORT rcbfTargets NAMESPACE rcbf:: DESTINATION ${RCBF_INSTALL_CMAKEDIR} COMPONENT rcbf_dev)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/rcbfConfig.cmake.in ${CMAKE_BINARY_DIR}/rcbfConfig.cmake
  INSTALL_DESTINATION ${RCBF_INSTALL_CMAKEDIR} PATH_VARS RCBF_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/rcbfConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/rcbfConfig.cmake ${CMAKE_BINARY_DIR}/rcbfConfigVersion.cmake
  DESTINATION ${RCBF_INSTALL_CMAKEDIR} COMPONENT rcbf_dev)

install(TARGETS rcbf_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT rcbf_bin)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/models ${CMAKE_SOURCE_DIR}/gaits ${CMAKE_SOURCE_DIR}/config
  DESTINATION ${RCBF_INSTALL_DATADIR} COMPONENT rcbf_bin)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/python/plots DESTINATION ${RCBF_INSTALL_DATADIR}/python COMPONENT rcbf_bin
  PATTERN __pycache__ EXCLUDE)

# The Python module: into the site-packages of the interpreter it was built for (RCBF_PYTHON_INSTALL_DIR sets
# another folder), with rcbf.data_dir beside it naming the installed data folder (python/src/module.cpp reads it).
if(TARGET rcbf_py)
  if(NOT DEFINED RCBF_PYTHON_INSTALL_DIR)
    execute_process(COMMAND ${PYTHON_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
      OUTPUT_VARIABLE rcbf_site OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(RCBF_PYTHON_INSTALL_DIR ${rcbf_site} CACHE PATH "where cmake --install puts the Python module")
  endif()
  install(TARGETS rcbf_py LIBRARY DESTINATION ${RCBF_PYTHON_INSTALL_DIR} COMPONENT rcbf_python)
  install(CODE "file(WRITE \"\$ENV{DESTDIR}${RCBF_PYTHON_INSTALL_DIR}/rcbf.data_dir\" \"\${CMAKE_INSTALL_PREFIX}/${RCBF_INSTALL_DATADIR}\\n\")"
    COMPONENT rcbf_python)
endif()

# The installed tree as a dependency: install rcbf_dev and rcbf_bin into build/install-test, build
# examples/consumer against it and run it, and run the installed rcbf on its own data (cmake/test_install.cmake).
if(RCBF_BUILD_TESTS)
  # A sanitizer build installs instrumented libraries: the consumer is built with the same sanitizers (their runtime).
  add_test(NAME install_consumer COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
    -DSOURCE=${CMAKE_SOURCE_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/install-test "-DSANITIZE=${RCBF_SANITIZE}"
    -P ${CMAKE_SOURCE_DIR}/cmake/test_install.cmake)
  set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 900)
endif()
