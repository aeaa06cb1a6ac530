find_package(GTest REQUIRED)
include(GoogleTest)

file(RELATIVE_PATH bof_rel_data_dir ${CMAKE_CURRENT_BINARY_DIR} ${CGAL_BOF_DATA_DIR})
file(RELATIVE_PATH bof_rel_reference_dir ${CMAKE_CURRENT_BINARY_DIR} ${CGAL_BOF_REFERENCE_DIR})
file(RELATIVE_PATH bof_rel_binary_dir ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_BINARY_DIR})
if(bof_rel_binary_dir STREQUAL "")
  set(bof_rel_binary_dir ".")
endif()

# One executable per stage (compile time: every TU instantiates CGAL + Eigen + Spectra).
function(bof_add_test name)
  set(sources ${ARGN})
  foreach(s IN LISTS sources)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${s})
      return()
    endif()
  endforeach()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${CGAL_BOF_LINK_TARGET} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  # Paths relative to the folder the tests run in (ctest runs them in this binary folder; BOF_DATA_DIR
  # and BOF_REFERENCE_DIR in the environment override them), so that the compile commands do not
  # depend on where the clone is and ccache can reuse objects across clones.
  target_compile_definitions(${name} PRIVATE
    BOF_DATA_DIR_DEFAULT="${bof_rel_data_dir}"
    BOF_REFERENCE_DIR_DEFAULT="${bof_rel_reference_dir}"
    BOF_BINARY_DIR="${bof_rel_binary_dir}")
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
find_package(nlohmann_json 3 REQUIRED CONFIG)
target_link_libraries(test_benchmark_cli PRIVATE nlohmann_json::nlohmann_json)
bof_add_test(test_fuzz_regressions test_fuzz_regressions.cpp)
bof_add_test(test_index test_index.cpp)
target_link_libraries(test_index PRIVATE nlohmann_json::nlohmann_json)
if(CGAL_BOF_HAS_FAISS)
  target_link_libraries(test_index PRIVATE CGAL_bof::FAISS_support)
endif()
# test_benchmark_cli runs bof_benchmark (BOF_BENCHMARK_EXE; its tests skip without it), test_index
# runs bof (BOF_EXE). The top level adds benchmark/ and tools/ after test/, so whether that target exists is known only at the end of the
# configuration: the wiring is deferred to then (CMake >= 3.19).
function(bof_wire_benchmark_cli_test)
  if(TARGET bof_benchmark AND TARGET test_benchmark_cli)
    target_compile_definitions(test_benchmark_cli PRIVATE BOF_BENCHMARK_EXE="$<TARGET_FILE:bof_benchmark>")
    add_dependencies(test_benchmark_cli bof_benchmark)
  endif()
  if(TARGET bof AND TARGET test_index)
    target_compile_definitions(test_index PRIVATE BOF_EXE="$<TARGET_FILE:bof>")
    add_dependencies(test_index bof)
  endif()
endfunction()
if(CMAKE_VERSION VERSION_LESS 3.19)
  bof_wire_benchmark_cli_test()
else()
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL bof_wire_benchmark_cli_test)
endif()

# `mpirun -n 3 bof index` = `bof index`, byte for byte (when Boost.MPI and mpirun are found).
if(CGAL_BOF_HAS_MPI AND CGAL_BOF_MPIEXEC AND CGAL_BOF_BUILD_TOOLS)
  add_test(NAME BofIndexOnThreeMpiRanksWritesTheIndexOfOneProcess
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_index_test.sh $<TARGET_FILE:bof> ${CGAL_BOF_MPIEXEC} ${CGAL_BOF_DATA_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/mpi_index_test)
endif()

# Every *_impl.h is compiled exactly once into CGAL_bof::compiled (include/CGAL_bof/config.h).
add_test(NAME EveryImplementationFileIsCompiledOnceInTheLibrary
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_separate_compilation.cmake)

# The installed package works for a consumer project (find_package + target_link_libraries).
add_test(NAME InstalledPackageBuildsConsumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_check
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_consumer.cmake)
# COST: ctest -j starts it first, so that its two minutes of compiling overlap the other tests
# instead of ending the run alone.
set_tests_properties(InstalledPackageBuildsConsumer PROPERTIES TIMEOUT 600 COST 10000)
