# The manual (user manual + reference manual), built by Doxygen only: no compiler run of the
# library. Enabled by -DCGAL_BOF_BUILD_DOC=ON in the top-level CMakeLists.txt:
#   cmake -S . -B build/doc -G Ninja -DCGAL_BOF_BUILD_DOC=ON -DCGAL_BOF_BUILD_TESTS=OFF \
#         -DCGAL_BOF_BUILD_EXAMPLES=OFF -DCGAL_BOF_BUILD_BENCHMARKS=OFF
#   cmake --build build/doc --target doc       # -> build/doc/doc/html/index.html
# Any Doxygen warning (undocumented public entity, broken reference) fails the target.
# Debian packages: doxygen, graphviz (scripts/bootstrap.sh --with-doc installs them).

find_package(Doxygen 1.9 OPTIONAL_COMPONENTS dot)
if(NOT DOXYGEN_FOUND)
  message(FATAL_ERROR "CGAL_BOF_BUILD_DOC=ON needs Doxygen >= 1.9 (Debian: doxygen graphviz; "
                      "run scripts/bootstrap.sh --with-doc)")
endif()

# Headers that other work in progress is still writing; they are kept out of the manual until
# their comments build without warning. Remove a line to put the header in the manual.
set(CGAL_BOF_DOC_EXCLUDE_FILES)

set(CGAL_BOF_DOC_MATHJAX_RELPATH "https://cdn.jsdelivr.net/npm/mathjax@2" CACHE STRING
    "Where the manual's HTML loads MathJax 2 from (e.g. /usr/share/javascript/mathjax with Debian's libjs-mathjax, for offline reading)")

# Values substituted in Doxyfile.in.
set(CGAL_BOF_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
set(CGAL_BOF_DOC_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
set(CGAL_BOF_DOC_EXCLUDE "")
foreach(f IN LISTS CGAL_BOF_DOC_EXCLUDE_FILES)
  string(APPEND CGAL_BOF_DOC_EXCLUDE " \"${f}\"")
endforeach()
if(TARGET Doxygen::dot)
  set(CGAL_BOF_DOC_HAVE_DOT YES)
  get_filename_component(CGAL_BOF_DOC_DOT_PATH "${DOXYGEN_DOT_EXECUTABLE}" DIRECTORY)
else()
  set(CGAL_BOF_DOC_HAVE_DOT NO)
  set(CGAL_BOF_DOC_DOT_PATH "")
endif()

# parameters.h includes the X-macro list CGAL_bof/internal/parameters_interface.h, which lives in
# an excluded internal/ folder; Doxygen resolves the #include to this empty stub instead.
set(CGAL_BOF_DOC_STUB_DIR "${CMAKE_CURRENT_BINARY_DIR}/doxygen_stubs")
file(WRITE "${CGAL_BOF_DOC_STUB_DIR}/CGAL_bof/internal/parameters_interface.h"
     "// Empty stand-in for Doxygen (see doc/Doxyfile.in); never compiled.\n")

configure_file(Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)

add_custom_target(doc
  COMMAND Doxygen::doxygen "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
  COMMAND ${CMAKE_COMMAND} -E echo "CGAL_bof manual: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  COMMENT "Building the CGAL_bof manual with Doxygen (warnings are errors)"
  VERBATIM)
