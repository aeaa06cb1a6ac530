# Installs CGAL_bof into a scratch prefix, then configures, builds and runs a consumer project
# that only uses find_package(CGAL_bof) and the imported target CGAL_bof::CGAL_bof (header-only),
# and checks that its translation units of every public header define no strong CGAL_bof symbol
# (a function or variable that is not inline would be defined again by every file including it).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/lib -G ${GENERATOR}
    -DCGAL_BOF_BUILD_TESTS=OFF -DCGAL_BOF_BUILD_EXAMPLES=OFF -DCGAL_BOF_BUILD_BENCHMARKS=OFF -DCGAL_BOF_BUILD_TOOLS=OFF
    -DCGAL_BOF_BUILD_PYTHON=OFF
    -DCMAKE_INSTALL_PREFIX=${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${WORK_DIR}/lib)
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/consumer -B ${WORK_DIR}/app -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/app)
run(${WORK_DIR}/app/consumer)
file(GLOB_RECURSE all_headers_objects ${WORK_DIR}/app/*all_headers_*.cpp.o)
list(LENGTH all_headers_objects n)
if(n LESS 3) # three of the public headers, and one per optional part the package was built with
  message(FATAL_ERROR "the objects of all_headers_*.cpp (at least 3) were not found under ${WORK_DIR}/app (found ${n})")
endif()
foreach(object IN LISTS all_headers_objects)
  execute_process(COMMAND nm -C --defined-only ${object} RESULT_VARIABLE rc OUTPUT_VARIABLE symbols)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm failed on ${object}")
  endif()
  string(REGEX MATCHALL "[0-9a-f]+ [TDBR] [^\n]*CGAL_bof::[^\n]*" strong "${symbols}")
  if(strong)
    string(REPLACE ";" "\n" strong "${strong}")
    message(FATAL_ERROR "header-only: strong symbols of CGAL_bof in ${object} (a definition without inline / CGAL_BOF_INLINE):\n${strong}")
  endif()
endforeach()
