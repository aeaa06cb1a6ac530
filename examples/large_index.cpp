// An index of a large collection in bounded memory (manual, "Past one machine"): train on a seeded
// sample, describe, encode and drop the other models one per thread, then search it with an HNSW
// graph when FAISS is built in. The same call runs on the ranks of an MPI run with
// CGAL_bof::Mpi_communicator() as the last argument (what `mpirun -n R bof index` does).
//   large_index                 (the synthetic dataset, 7 classes x 6 poses, written to large_index_data/)
#include <CGAL_bof/Datasets/make_synthetic_dataset.h>
#include <CGAL_bof/Index/build_shape_index.h>
#if CGAL_BOF_HAS_FAISS
#include <CGAL_bof/Index/Hnsw_search.h>
#endif

#include <algorithm>
#include <iostream>

int main()
{
  try
  {
    const CGAL_bof::Synthetic_dataset ds = CGAL_bof::make_synthetic_dataset("large_index_data");
    std::vector<CGAL_bof::Index_source> sources;                 // a file, the name the index gives it, a label
    for(const auto& m : ds.models) sources.push_back({m.file, m.stem, m.class_name});

    CGAL_bof::Index_build_options options;
    options.methods = {"bof", "shapedna"};
    options.train_sample = 14;                                   // train on 14 of the 42 models (default 500)
    options.seed = 1;
    CGAL_bof::Index_build_report report;
    CGAL_bof::Shape_index index = CGAL_bof::build_shape_index(sources, options, &report);
    std::cout << index.size() << " models indexed, trained on " << report.trained_on << ", " << report.failures.size()
              << " left out\n";

    // a model outside the sample, described as a query: its own vector is its nearest
    std::size_t outside = 0;
    while(std::count(report.sample_models.begin(), report.sample_models.end(), outside)) ++outside;
    std::cout << "query: " << sources[outside].name << " (" << sources[outside].label << ")\n";
    const CGAL_bof::Shape_description q = CGAL_bof::describe_shape_file(sources[outside].file, index.description_options());
    const std::vector<float> x = index.encoder(0).encode(q);
    for(const CGAL_bof::Index_match& m : index.query_vector(x, 3))
      std::cout << "exact:  " << m.name << " (" << m.label << ")  " << m.distance << "\n";
#if CGAL_BOF_HAS_FAISS
    const CGAL_bof::Hnsw_search graph = CGAL_bof::Hnsw_search::build(index, 0);
    index.set_search_structure(0, CGAL_bof::Hnsw_search::kind, graph.bytes()); // saved with the index
    for(const CGAL_bof::Index_match& m : graph.query_vector(index, 0, x, 3))
      std::cout << "HNSW:   " << m.name << " (" << m.label << ")  " << m.distance << "\n";
#endif
    index.save("large.bofidx");
  }
  catch(const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
