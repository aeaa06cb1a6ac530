# The bof command (the retrieval engine on the command line), installed with the package.
find_package(CLI11 2 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
add_executable(bof bof.cpp)
target_link_libraries(bof PRIVATE ${CGAL_BOF_LINK_TARGET} CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS bof RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
