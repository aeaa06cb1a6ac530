# The Python module cgal_bof (pybind11). Built into build/.../python (importable from there with
# PYTHONPATH), installed by `cmake --install` into the interpreter's site-packages. Header-only
# against CGAL_bof, so it does not need the static CGAL_bof::compiled to be position-independent.
pybind11_add_module(cgal_bof_python cgal_bof_module.cpp)
set_target_properties(cgal_bof_python PROPERTIES OUTPUT_NAME cgal_bof LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cgal_bof_python PRIVATE CGAL_bof)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE CGAL_BOF_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(CGAL_BOF_PYTHON_INSTALL_DIR "${CGAL_BOF_PYTHON_SITE}" CACHE PATH "Where cmake --install puts the Python module")
install(TARGETS cgal_bof_python LIBRARY DESTINATION ${CGAL_BOF_PYTHON_INSTALL_DIR})

if(CGAL_BOF_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE cgal_bof_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(cgal_bof_no_pytest EQUAL 0)
    add_test(NAME python_tests COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_tests PROPERTIES TIMEOUT 900
                         ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};CGAL_BOF_DATA_DIR=${CGAL_BOF_DATA_DIR}")
  else()
    message(STATUS "CGAL_bof: python3-pytest or python3-numpy missing, the Python tests are not run")
  endif()
endif()
