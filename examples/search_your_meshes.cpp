// Search your own meshes (README, first section): index every mesh of a folder with the default
// method, keep the index in a file, and ask it for the 5 nearest models of meshes it has never seen.
//   search_your_meshes MESH_DIR QUERY_MESH...
#include <CGAL_bof/Datasets/read_dataset.h>
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/describe_shape.h>

#include <iostream>

int main(int argc, char** argv)
{
  if(argc < 3) return (std::cerr << "usage: search_your_meshes MESH_DIR QUERY_MESH...\n"), 2;
  try
  {
    std::vector<CGAL_bof::Shape_description> models;                                // describe each model once ...
    for(const std::string& file : CGAL_bof::find_mesh_files(argv[1]))              // .off .ply .obj .stl, recursively
      try { models.push_back(CGAL_bof::describe_shape_file(file)); }
      catch(const CGAL_bof::Invalid_input& e) { std::cerr << "skipped: " << e.what() << "\n"; }
    CGAL_bof::Shape_index::build(models, {"bof"}).save("my_meshes.bofidx");        // ... train once, keep it
    const CGAL_bof::Shape_index index = CGAL_bof::Shape_index::load("my_meshes.bofidx");
    for(int q = 2; q < argc; ++q)                                                   // meshes never seen
    {
      const std::vector<CGAL_bof::Index_match> found = index.query(CGAL_bof::describe_shape_file(argv[q]), 5);
      for(std::size_t r = 0; r < found.size(); ++r)
        std::cout << argv[q] << "  " << r + 1 << "  " << found[r].name << "  " << found[r].distance << "\n";
    }
  }
  catch(const std::exception& e) // a bad folder or query, no usable mesh: named, with the reason
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
