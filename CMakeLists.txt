cmake_minimum_required(VERSION 3.16)
project(CGAL_bof VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "3D-model retrieval with a bag of closed curves, in CGAL package style")

set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CGAL_BOF_BUILD_TESTS "Build the GoogleTest test executables" ON)
option(CGAL_BOF_BUILD_EXAMPLES "Build the example programs" ON)
option(CGAL_BOF_BUILD_BENCHMARKS "Build bof_benchmark and the Google Benchmark programs" ON)
option(CGAL_BOF_BUILD_TOOLS "Build the bof command (installed with the package)" ON)
option(CGAL_BOF_BUILD_DOC "Add the Doxygen target 'doc'" OFF)
set(CGAL_BOF_BUILD_PYTHON AUTO CACHE STRING
    "Build the Python module cgal_bof (pybind11-dev, python3-dev, python3-numpy): ON, OFF, or AUTO (when pybind11 is found)")
option(CGAL_BOF_USE_CCACHE "Use ccache when it is installed" ON)
set(CGAL_BOF_ARCH "portable" CACHE STRING
    "Instruction set of the project's own programs: portable (x86-64-v2 on x86-64, the compiler's default elsewhere), native (-march=native: fastest, runs only on CPUs like the build machine's), none")
set_property(CACHE CGAL_BOF_ARCH PROPERTY STRINGS portable native none)
option(CGAL_BOF_SEPARATE_COMPILATION "Build the project's examples, tests and benchmarks against CGAL_bof::compiled (the non-template functions compiled once, src/); the installed package is header-only either way" ON)
option(CGAL_BOF_WITH_TBB "Run the parallel loops on oneTBB (Debian libtbb-dev); without it they run on one thread" ON)
option(CGAL_BOF_WITH_MPI "Build `bof index` for mpirun when Boost.MPI is found (Debian libboost-mpi-dev, libopenmpi-dev)" ON)
option(CGAL_BOF_WITH_FAISS "Build the HNSW search of the index when FAISS is found (Debian libfaiss-dev)" ON)

if(CGAL_BOF_USE_CCACHE)
  find_program(CGAL_BOF_CCACHE ccache)
  if(CGAL_BOF_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CGAL_BOF_CCACHE})
  endif()
endif()

# Flags for the project's own targets only (the CGAL_bof INTERFACE target adds none: a user's
# project chooses its own).
include(CheckCXXCompilerFlag)
if(CGAL_BOF_ARCH STREQUAL "native")
  add_compile_options(-march=native)
elseif(CGAL_BOF_ARCH STREQUAL "portable" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  check_cxx_compiler_flag(-march=x86-64-v2 CGAL_BOF_HAS_X86_64_V2)
  if(CGAL_BOF_HAS_X86_64_V2)
    add_compile_options(-march=x86-64-v2)
  endif()
elseif(NOT CGAL_BOF_ARCH MATCHES "^(portable|none)$")
  message(FATAL_ERROR "CGAL_BOF_ARCH must be portable, native or none (got '${CGAL_BOF_ARCH}')")
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(Spectra 1.0 REQUIRED CONFIG)
find_package(Threads REQUIRED)
# oneTBB: the backend of the parallel layer (internal/parallel_for.h). Optional: without it the
# library builds and every loop runs on the calling thread.
set(CGAL_BOF_HAS_TBB OFF)
if(CGAL_BOF_WITH_TBB)
  find_package(TBB CONFIG QUIET)
  if(TBB_FOUND)
    include(CGAL_TBB_support)
  endif()
  if(TARGET CGAL::TBB_support)
    set(CGAL_BOF_HAS_TBB ON)
  else()
    message(WARNING "CGAL_bof: oneTBB not found (Debian: libtbb-dev); every parallel loop will run on one thread")
  endif()
endif()

# Boost.MPI over Open MPI: the distributed `bof index` (Index/Mpi_communicator.h). Optional.
set(CGAL_BOF_HAS_MPI OFF)
if(CGAL_BOF_WITH_MPI)
  find_package(MPI QUIET COMPONENTS CXX)
  find_package(Boost 1.74 QUIET CONFIG COMPONENTS mpi)
  if(MPI_CXX_FOUND AND TARGET Boost::mpi)
    set(CGAL_BOF_HAS_MPI ON)
    add_library(CGAL_bof_MPI_support INTERFACE)
    add_library(CGAL_bof::MPI_support ALIAS CGAL_bof_MPI_support)
    target_link_libraries(CGAL_bof_MPI_support INTERFACE Boost::mpi MPI::MPI_CXX)
    target_compile_definitions(CGAL_bof_MPI_support INTERFACE CGAL_BOF_HAS_MPI=1)
    set_target_properties(CGAL_bof_MPI_support PROPERTIES EXPORT_NAME MPI_support)
    find_program(CGAL_BOF_MPIEXEC NAMES mpirun mpiexec)
  else()
    message(STATUS "CGAL_bof: Boost.MPI not found (Debian: libboost-mpi-dev libopenmpi-dev openmpi-bin): `bof index` runs on one process")
  endif()
endif()
# FAISS: the approximate (HNSW) search of the index (Index/Hnsw_search.h). Optional.
set(CGAL_BOF_HAS_FAISS OFF)
if(CGAL_BOF_WITH_FAISS)
  find_package(faiss QUIET CONFIG)
  find_package(OpenMP QUIET COMPONENTS CXX)
  if(TARGET faiss AND OpenMP_CXX_FOUND)
    set(CGAL_BOF_HAS_FAISS ON)
    add_library(CGAL_bof_FAISS_support INTERFACE)
    add_library(CGAL_bof::FAISS_support ALIAS CGAL_bof_FAISS_support)
    target_link_libraries(CGAL_bof_FAISS_support INTERFACE faiss OpenMP::OpenMP_CXX)
    target_compile_definitions(CGAL_bof_FAISS_support INTERFACE CGAL_BOF_HAS_FAISS=1)
    set_target_properties(CGAL_bof_FAISS_support PROPERTIES EXPORT_NAME FAISS_support)
  else()
    message(STATUS "CGAL_bof: FAISS not found (Debian: libfaiss-dev): the index searches exactly only")
  endif()
endif()

message(STATUS "CGAL_bof: oneTBB ${CGAL_BOF_HAS_TBB}, MPI ${CGAL_BOF_HAS_MPI}, FAISS ${CGAL_BOF_HAS_FAISS}")

add_library(CGAL_bof INTERFACE)
add_library(CGAL_bof::CGAL_bof ALIAS CGAL_bof)
target_include_directories(CGAL_bof INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(CGAL_bof INTERFACE cxx_std_17)
target_link_libraries(CGAL_bof INTERFACE CGAL::CGAL CGAL::Eigen3_support Spectra::Spectra Threads::Threads)
if(CGAL_BOF_HAS_TBB)
  target_link_libraries(CGAL_bof INTERFACE CGAL::TBB_support)
endif()

# Separate compilation (include/CGAL_bof/config.h): src/ holds one source file per stage, each
# including the *_impl.h files of that stage. Built only when a target links it.
file(GLOB CGAL_BOF_LIBRARY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(CGAL_bof_compiled STATIC EXCLUDE_FROM_ALL ${CGAL_BOF_LIBRARY_SOURCES})
add_library(CGAL_bof::compiled ALIAS CGAL_bof_compiled)
target_link_libraries(CGAL_bof_compiled PUBLIC CGAL_bof)
target_compile_definitions(CGAL_bof_compiled PUBLIC CGAL_BOF_SEPARATE_COMPILATION)
# What the project's own programs link.
if(CGAL_BOF_SEPARATE_COMPILATION)
  set(CGAL_BOF_LINK_TARGET CGAL_bof::compiled)
else()
  set(CGAL_BOF_LINK_TARGET CGAL_bof::CGAL_bof)
endif()

# ---------------------------------------------------------------- install / export
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS CGAL_bof EXPORT CGAL_bofTargets)
# the optional parts' link targets: CGAL_bof::MPI_support (Index/Mpi_communicator.h), CGAL_bof::FAISS_support (Index/Hnsw_search.h)
if(CGAL_BOF_HAS_MPI)
  install(TARGETS CGAL_bof_MPI_support EXPORT CGAL_bofTargets)
endif()
if(CGAL_BOF_HAS_FAISS)
  install(TARGETS CGAL_bof_FAISS_support EXPORT CGAL_bofTargets)
endif()
install(DIRECTORY include/CGAL_bof DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT CGAL_bofTargets NAMESPACE CGAL_bof::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_bof)
configure_package_config_file(cmake/CGAL_bofConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_bofConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_bof)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CGAL_bofConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_bofConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/CGAL_bofConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_bof)

# Where the real benchmark data lives (never copied into the repository).
set(CGAL_BOF_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder holding shrec10_subset25, shrec10_nonrigid, mcgill_3dsb (optional; tests skip without it)")
set(CGAL_BOF_REFERENCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/reference" CACHE PATH
    "Folder holding reference values of an independent implementation (optional)")

if(CGAL_BOF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(CGAL_BOF_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(CGAL_BOF_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(CGAL_BOF_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(CGAL_BOF_BUILD_DOC)
  add_subdirectory(doc)
endif()
if(NOT CGAL_BOF_BUILD_PYTHON STREQUAL "OFF")
  # Debian's interpreter (where python3-numpy, python3-pytest and site-packages are), not the first
  # python3 of PATH (a pyenv or venv one would lack them); another one can be given explicitly.
  if(EXISTS /usr/bin/python3)
    set(cgal_bof_default_python /usr/bin/python3)
  endif()
  set(CGAL_BOF_PYTHON_EXECUTABLE "${cgal_bof_default_python}" CACHE FILEPATH "The Python interpreter of the module (empty: the first python3 found)")
  if(CGAL_BOF_PYTHON_EXECUTABLE)
    set(Python3_EXECUTABLE "${CGAL_BOF_PYTHON_EXECUTABLE}")
    set(PYTHON_EXECUTABLE "${CGAL_BOF_PYTHON_EXECUTABLE}")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development QUIET)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND Python3_FOUND)
    add_subdirectory(python)
  elseif(CGAL_BOF_BUILD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "CGAL_BOF_BUILD_PYTHON=ON needs pybind11 and the Python 3 headers (scripts/bootstrap.sh --with-python)")
  else()
    message(STATUS "CGAL_bof: pybind11 not found, the Python module is not built (scripts/bootstrap.sh --with-python)")
  endif()
endif()
