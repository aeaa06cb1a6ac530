// Search your own meshes (README, first section): index every mesh of a folder with the default
// method, keep the index in a file, and ask it for the 5 nearest models of meshes it has never seen.
//   search_your_meshes MESH_DIR QUERY_MESH...
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/describe_shape.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

int main(int argc, char** argv)
{
  if(argc < 3) return (std::cerr << "usage: search_your_meshes MESH_DIR QUERY_MESH...\n"), 2;
  std::vector<std::filesystem::path> files;
  for(const auto& f : std::filesystem::recursive_directory_iterator(argv[1]))
    if(f.path().extension() == ".off" || f.path().extension() == ".ply" || f.path().extension() == ".obj")
      files.push_back(f.path());
  std::sort(files.begin(), files.end());
  std::vector<CGAL_bof::Shape_description> models;   // describe each model once ...
  for(const auto& f : files)
    try { models.push_back(CGAL_bof::describe_shape_file(f.string())); }
    catch(const CGAL_bof::Invalid_input& e) { std::cerr << "skipped: " << e.what() << "\n"; }
  CGAL_bof::Shape_index::build(models, {"bof"}).save("my_meshes.bofidx");       // ... train once, keep it
  const CGAL_bof::Shape_index index = CGAL_bof::Shape_index::load("my_meshes.bofidx");
  for(int q = 2; q < argc; ++q)                                                  // meshes never seen
  {
    const std::vector<CGAL_bof::Index_match> found = index.query(CGAL_bof::describe_shape_file(argv[q]), 5);
    for(std::size_t r = 0; r < found.size(); ++r)
      std::cout << std::filesystem::path(argv[q]).filename().string() << "  " << r + 1 << "  " << found[r].name << "  " << found[r].distance << "\n";
  }
}
