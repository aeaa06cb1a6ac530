# One small program per use case; each is also a listing of the manual. With the tests, each runs
# once as the test example_<name>, on its synthetic inputs (no file argument), with TEST_ARGS:
# the examples that make figures of the manual write them too (--svg), in examples/example_runs.
function(bof_add_example name)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 bof_example "NO_TEST" "" "TEST_ARGS")
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${CGAL_BOF_LINK_TARGET})
  if(CGAL_BOF_BUILD_TESTS AND NOT bof_example_NO_TEST)
    set(run_dir ${CMAKE_CURRENT_BINARY_DIR}/example_runs)
    file(MAKE_DIRECTORY ${run_dir})
    add_test(NAME example_${name} COMMAND ${name} ${bof_example_TEST_ARGS} WORKING_DIRECTORY ${run_dir})
    set_tests_properties(example_${name} PROPERTIES TIMEOUT 600)
  endif()
endfunction()

bof_add_example(quick_start)
bof_add_example(laplace_beltrami_eigenbasis TEST_ARGS --svg synthetic)
bof_add_example(closed_curves)
bof_add_example(elastic_curve_distance TEST_ARGS --svg synthetic)
bof_add_example(bag_of_features_retrieval)
bof_add_example(pipeline_polyhedron)
bof_add_example(partial_queries)
bof_add_example(keyshape_vocabulary TEST_ARGS --svg synthetic)
bof_add_example(mesh_preparation TEST_ARGS --svg synthetic)
bof_add_example(bag_of_features_histograms TEST_ARGS --svg synthetic)
bof_add_example(shapedna_spectra TEST_ARGS --svg synthetic)
bof_add_example(shape_index)
bof_add_example(user_curve_aligner)
bof_add_example(user_curve_quantizer)
bof_add_example(large_index)
if(CGAL_BOF_HAS_FAISS)
  target_link_libraries(large_index PRIVATE CGAL_bof::FAISS_support)
endif()
if(CGAL_BOF_BUILD_TESTS)
  # a model outside the training sample is its own nearest, exactly and through the graph
  set_tests_properties(example_large_index PROPERTIES PASS_REGULAR_EXPRESSION "query: (S[0-9]+) [^\n]*\nexact:  S[0-9]+ \\([a-z]+\\)  0\n")
endif()
if(CGAL_BOF_BUILD_TESTS)
  # a pliers never seen finds pliers first, with the library's quantiser and with VLAD
  set_tests_properties(example_user_curve_quantizer PROPERTIES PASS_REGULAR_EXPRESSION
                       "pliers4, bof \\([0-9]+ values\\):  pliers[0-9] [^\n]*\npliers4, bof-vlad:k=8 \\([0-9]+ values\\):  pliers[0-9] ")
endif()
# Search your own meshes (README): on shrec10_subset25 with two models of shrec10_nonrigid it has
# never seen, an ant (T44) and a teddy (T100); passes if each one's nearest model is of its class
# (the ants and the teddies of shrec10_subset25). Without the data it is built, not run.
set(bof_subset ${CGAL_BOF_DATA_DIR}/shrec10_subset25/meshes)
set(bof_nonrigid ${CGAL_BOF_DATA_DIR}/shrec10_nonrigid/meshes)
if(EXISTS ${bof_subset} AND EXISTS ${bof_nonrigid}/T44.off AND EXISTS ${bof_nonrigid}/T100.off)
  bof_add_example(search_your_meshes TEST_ARGS ${bof_subset} ${bof_nonrigid}/T44.off ${bof_nonrigid}/T100.off)
  if(CGAL_BOF_BUILD_TESTS)
    set_tests_properties(example_search_your_meshes PROPERTIES
                         PASS_REGULAR_EXPRESSION "T44\\.off  1  T(8|24|37|39|42)  [^\n]*\n[^\n]*T44[^\n]*\n[^\n]*\n[^\n]*\n[^\n]*\n[^\n]*T100\\.off  1  T(10|13|29|33|34)  "
                         FAIL_REGULAR_EXPRESSION "skipped|usage|cannot|terminate")
  endif()
else()
  bof_add_example(search_your_meshes NO_TEST)
  message(STATUS "examples: search_your_meshes is not run as a test: ${CGAL_BOF_DATA_DIR} lacks shrec10_subset25 or shrec10_nonrigid")
endif()
