# The CTest test install_consumer (cmake/install.cmake): cmake -DBUILD=... -DSOURCE=... -DPREFIX=... -P this file.
# Installs the library and the program into PREFIX, builds examples/consumer against it and runs it, and runs the
# installed rcbf from outside the checkout: it must find its data in PREFIX/share/rcbf.
file(REMOVE_RECURSE ${PREFIX} ${PREFIX}-consumer)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
foreach(component rcbf_dev rcbf_bin)
  run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} --component ${component})
endforeach()
set(sanitize "")
if(SANITIZE)
  set(sanitize "-DCMAKE_CXX_FLAGS=-fsanitize=${SANITIZE}" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${SANITIZE}")
endif()
run(${CMAKE_COMMAND} -S ${SOURCE}/examples/consumer -B ${PREFIX}-consumer -DCMAKE_PREFIX_PATH=${PREFIX}
  -DCMAKE_BUILD_TYPE=Release ${sanitize})
run(${CMAKE_COMMAND} --build ${PREFIX}-consumer -j2)
run(${PREFIX}-consumer/consumer)
message(STATUS "${out}")
# The installed program, in a folder outside any checkout, without RCBF_DATA_DIR.
set(ENV{RCBF_DATA_DIR} "")
execute_process(COMMAND ${PREFIX}/bin/rcbf model --json --model models/compact.urdf WORKING_DIRECTORY /
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\"file\": \"${PREFIX}/share/rcbf/models/compact.urdf\"")
  message(FATAL_ERROR "installed rcbf model (${rc}), expected its data in ${PREFIX}/share/rcbf:\n${out}")
endif()
message(STATUS "installed rcbf read ${PREFIX}/share/rcbf/models/compact.urdf")
