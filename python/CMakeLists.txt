# The Python module cgal_bof (pybind11). Built into build/.../python (importable from there with
# PYTHONPATH), installed by `cmake --install` into the interpreter's site-packages. Header-only
# against CGAL_bof, so it does not need the static CGAL_bof::compiled to be position-independent.
pybind11_add_module(cgal_bof_python cgal_bof_module.cpp)
set_target_properties(cgal_bof_python PROPERTIES OUTPUT_NAME cgal_bof LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cgal_bof_python PRIVATE CGAL_bof)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE CGAL_BOF_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(CGAL_BOF_PYTHON_INSTALL_DIR "${CGAL_BOF_PYTHON_SITE}" CACHE PATH "Where cmake --install puts the Python module")
install(TARGETS cgal_bof_python LIBRARY DESTINATION ${CGAL_BOF_PYTHON_INSTALL_DIR} COMPONENT python)

if(CGAL_BOF_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE cgal_bof_no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(cgal_bof_no_pytest EQUAL 0)
    add_test(NAME python_tests COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_tests PROPERTIES TIMEOUT 900
                         ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};CGAL_BOF_DATA_DIR=${CGAL_BOF_DATA_DIR}")
    # The examples of examples/python, on the data (as the C++ search_your_meshes example): an ant
    # of shrec10_nonrigid never indexed finds an ant of shrec10_subset25 first.
    set(bof_subset ${CGAL_BOF_DATA_DIR}/shrec10_subset25/meshes)
    set(bof_ant ${CGAL_BOF_DATA_DIR}/shrec10_nonrigid/meshes/T44.off)
    set(bof_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}")
    if(EXISTS ${bof_subset} AND EXISTS ${bof_ant})
      add_test(NAME example_python_index_folder
               COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/index_folder.py ${bof_subset} ${bof_ant}
                       ${CMAKE_CURRENT_BINARY_DIR}/example_index_folder.bofidx)
      set_tests_properties(example_python_index_folder PROPERTIES TIMEOUT 600 ENVIRONMENT "${bof_env}"
                           PASS_REGULAR_EXPRESSION "T44\\.off  1  T(8|24|37|39|42)  ")
      execute_process(COMMAND ${Python3_EXECUTABLE} -c "import matplotlib" RESULT_VARIABLE cgal_bof_no_matplotlib
                      OUTPUT_QUIET ERROR_QUIET)
      if(cgal_bof_no_matplotlib EQUAL 0)
        add_test(NAME example_python_plot_curves
                 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/plot_curves.py ${bof_ant}
                         ${CMAKE_CURRENT_BINARY_DIR}/example_plot_curves.png)
        set_tests_properties(example_python_plot_curves PROPERTIES TIMEOUT 300 ENVIRONMENT "${bof_env}"
                             PASS_REGULAR_EXPRESSION "T44\\.off: [0-9]+ curves, levels 1\\.\\.")
      else()
        message(STATUS "CGAL_bof: python3-matplotlib missing, examples/python/plot_curves.py is not run")
      endif()
    endif()
  else()
    message(STATUS "CGAL_bof: python3-pytest or python3-numpy missing, the Python tests are not run")
  endif()
endif()
