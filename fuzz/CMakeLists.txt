# libFuzzer targets for the readers of CGAL_bof: a standalone project (not part of the top-level
# build), configured with clang++ by scripts/fuzz.sh:
#   CXX=clang++ cmake -S fuzz -B build/fuzz -G Ninja && cmake --build build/fuzz
# Targets (one per reader; see the comment at the top of each source):
#   fuzz_mesh_off, fuzz_mesh_ply, fuzz_mesh_obj, fuzz_mesh_stl   read_triangle_mesh -> Laplacian -> eigenbasis
#   fuzz_classification                                          read_cla / read_classes_csv / read_dataset
#   fuzz_eigenbasis_cache                                        read_eigenbasis / Eigenbasis_cache
#   fuzz_run_cache                                               bof_benchmark run cache: curves and method entries
#   fuzz_index                                                   Shape_index::load (the index file)
#   make_seed_corpus                                             writes the seed corpora and dictionaries
# CGAL and Eigen assertions stay ON (no NDEBUG, no CGAL_NDEBUG): they signal bugs.
cmake_minimum_required(VERSION 3.16)
project(CGAL_bof_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang++ (libFuzzer): configure with CXX=clang++")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# No build type: the flags below are the whole story (a Release build type would add -DNDEBUG).
set(CMAKE_BUILD_TYPE "" CACHE STRING "" FORCE)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Spectra REQUIRED CONFIG)

include_directories(${CMAKE_CURRENT_SOURCE_DIR}/../include)

set(BOF_FUZZ_SANITIZERS "address,undefined" CACHE STRING "sanitizers besides libFuzzer (empty for none)")
set(bof_common_options -g -O1 -fno-omit-frame-pointer -Wall -Wno-unused-parameter)
set(bof_sanitize_compile "")
set(bof_sanitize_link "")
if(BOF_FUZZ_SANITIZERS)
  # UBSan stops at the first report (-fno-sanitize-recover) so that libFuzzer records the input.
  set(bof_sanitize_compile -fsanitize=${BOF_FUZZ_SANITIZERS} -fno-sanitize-recover=all)
  set(bof_sanitize_link -fsanitize=${BOF_FUZZ_SANITIZERS})
endif()

function(bof_fuzz_link target)
  target_link_libraries(${target} PRIVATE CGAL::CGAL Eigen3::Eigen Spectra::Spectra)
endfunction()

# The mesh targets share one compiled body; the entry point is compiled per format.
add_library(bof_fuzz_mesh OBJECT fuzz_mesh.cpp)
target_compile_options(bof_fuzz_mesh PRIVATE ${bof_common_options} ${bof_sanitize_compile} -fsanitize=fuzzer-no-link)
bof_fuzz_link(bof_fuzz_mesh)

foreach(format off ply obj stl)
  add_executable(fuzz_mesh_${format} fuzz_mesh_format.cpp $<TARGET_OBJECTS:bof_fuzz_mesh>)
  target_compile_definitions(fuzz_mesh_${format} PRIVATE BOF_FUZZ_MESH_FORMAT="${format}")
  target_compile_options(fuzz_mesh_${format} PRIVATE ${bof_common_options} ${bof_sanitize_compile} -fsanitize=fuzzer)
  target_link_options(fuzz_mesh_${format} PRIVATE ${bof_sanitize_link} -fsanitize=fuzzer)
  bof_fuzz_link(fuzz_mesh_${format})
endforeach()

foreach(target fuzz_classification fuzz_eigenbasis_cache fuzz_run_cache fuzz_index)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${bof_common_options} ${bof_sanitize_compile} -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE ${bof_sanitize_link} -fsanitize=fuzzer)
  bof_fuzz_link(${target})
endforeach()

# The seed generator is an ordinary program.
add_executable(make_seed_corpus make_seed_corpus.cpp)
target_compile_options(make_seed_corpus PRIVATE -O1 -Wall)
bof_fuzz_link(make_seed_corpus)
