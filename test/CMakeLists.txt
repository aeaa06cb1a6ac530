find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per stage (compile time: every TU instantiates CGAL + Eigen + Spectra).
function(bof_add_test name)
  set(sources ${ARGN})
  foreach(s IN LISTS sources)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${s})
      return()
    endif()
  endforeach()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE CGAL_bof::CGAL_bof GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_definitions(${name} PRIVATE
    BOF_DATA_DIR_DEFAULT="${CGAL_BOF_DATA_DIR}"
    BOF_REFERENCE_DIR_DEFAULT="${CGAL_BOF_REFERENCE_DIR}"
    BOF_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

bof_add_test(test_preparation test_preparation.cpp)
bof_add_test(test_spectral test_spectral.cpp)
bof_add_test(test_genericity test_genericity.cpp)
bof_add_test(test_level_curves test_level_curves.cpp)
bof_add_test(test_datasets test_datasets.cpp)
bof_add_test(test_synthetic test_synthetic.cpp)
bof_add_test(test_curve_distance test_curve_distance.cpp)
bof_add_test(test_vocabulary test_vocabulary.cpp)
bof_add_test(test_retrieval test_retrieval.cpp)
bof_add_test(test_baselines test_baselines.cpp)
bof_add_test(test_partial test_partial.cpp)
bof_add_test(test_benchmark_cli test_benchmark_cli.cpp)

# The installed package works for a consumer project (find_package + target_link_libraries).
add_test(NAME InstalledPackageBuildsConsumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_check
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_consumer.cmake)
set_tests_properties(InstalledPackageBuildsConsumer PROPERTIES TIMEOUT 600)
