// Tests of Index/: describe, train, encode, the index, its file.
#include <CGAL_bof/Baselines/shapedna.h>
#include <CGAL_bof/Datasets/read_dataset.h>
#include <CGAL_bof/Index/Shape_index.h>
#include <CGAL_bof/Index/Bof_encoder.h>
#include <CGAL_bof/Index/Description_cache.h>
#include <CGAL_bof/Index/internal/matrix_io.h>
#include <CGAL_bof/Index/describe_shape.h>
#include <CGAL_bof/Index/build_shape_index.h>
#if CGAL_BOF_HAS_FAISS
#include <CGAL_bof/Index/Hnsw_search.h>
#endif
#include <CGAL_bof/Retrieval/bag_of_closed_curves.h>
#include <CGAL_bof/Retrieval/evaluate_retrieval.h>
#include <CGAL_bof/internal/parallel_for.h>

#include <gtest/gtest.h>

#include "test_errors.h"
#include "test_meshes.h"
#include "test_process.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <random>
#include <thread>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace {

namespace bp = CGAL_bof::parameters;
namespace fs = std::filesystem;

// Two models of each class of shrec10_subset25 (10 models), described once.
struct Collection
{
  std::vector<CGAL_bof::Shape_description> descriptions;
  std::vector<std::string> labels;
  std::vector<CGAL_bof::Shape_description> others; // the other 15 models (never trained on)
  std::vector<std::string> other_labels;
};

const Collection& collection()
{
  static const Collection c = [] {
    Collection out;
    const std::string dir = bof_test::data_dir() + "/shrec10_subset25";
    if(!bof_test::file_exists(dir + "/shrec10_subset25.cla")) return out;
    const CGAL_bof::Dataset ds = CGAL_bof::read_dataset(dir);
    std::vector<CGAL_bof::Shape_description> all(ds.number_of_models());
    CGAL_bof::internal::parallel_for(all.size(), 2, [&](std::size_t i) { all[i] = CGAL_bof::describe_shape_file(ds.models[i].mesh_file); });
    const std::vector<std::string> labels = ds.class_labels();
    for(std::size_t c = 0; c < ds.number_of_classes(); ++c)
    {
      const std::vector<std::size_t> m = ds.models_of_class(c);
      for(std::size_t j = 0; j < m.size(); ++j)
      {
        (j < 2 ? out.descriptions : out.others).push_back(all[m[j]]);
        (j < 2 ? out.labels : out.other_labels).push_back(labels[m[j]]);
      }
    }
    return out;
  }();
  return c;
}

// The collection's descriptions as a training set, its first other model as the query, and the
// encoder tests' training options (seed 3, 2 threads).
struct Encoder_setup
{
  std::vector<const CGAL_bof::Shape_description*> training;
  const CGAL_bof::Shape_description& query;
  CGAL_bof::Training_options options;
};

Encoder_setup encoder_setup()
{
  std::vector<const CGAL_bof::Shape_description*> training;
  for(const auto& d : collection().descriptions) training.push_back(&d);
  CGAL_bof::Training_options o;
  o.seed = 3;
  o.number_of_threads = 2;
  return Encoder_setup{training, collection().others.front(), o};
}

#define NEED_DATA()                                                                                           \
  if(collection().descriptions.empty()) GTEST_SKIP() << "data not found: " << bof_test::data_dir() << "/shrec10_subset25"

const CGAL_bof::Shape_index& index_of_all_methods()
{
  static const CGAL_bof::Shape_index index = [] {
    CGAL_bof::Training_options o;
    o.seed = 5;
    o.number_of_threads = 2;
    // without DP in the alignment of the curves to the mean shape (dp=0): 5x faster to train, and
    // every property tested here holds for either setting
    return CGAL_bof::Shape_index::build(collection().descriptions, {"bof:dp=0", "bof-paper:dp=0", "hks-bof", "shapedna"},
                                        collection().labels, o);
  }();
  return index;
}

double median_off_diagonal(const Eigen::MatrixXd& D)
{
  std::vector<double> v;
  for(Eigen::Index i = 0; i < D.rows(); ++i)
    for(Eigen::Index j = 0; j < D.cols(); ++j)
      if(i != j) v.push_back(D(i, j));
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string read_bytes(const fs::path& p)
{
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_bytes(const fs::path& p, const std::string& b)
{
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(b.data(), std::streamsize(b.size()));
}

// Whether the bof command was built with FAISS (its tests' builds match: CGAL_BOF_HAS_FAISS).
bool have_faiss()
{
#if CGAL_BOF_HAS_FAISS
  return true;
#else
  return false;
#endif
}

fs::path temp_dir(const std::string& name)
{
  const fs::path d = fs::temp_directory_path() / ("cgal_bof_test_index_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

} // namespace

TEST(ShapeDescription, HoldsTheEigenbasisAndTheCurvesOfTheFile)
{
  NEED_DATA();
  for(const auto& d : collection().descriptions)
  {
    EXPECT_FALSE(d.name.empty());
    EXPECT_EQ(d.basis.size(), 100u) << d.name;
    EXPECT_EQ(d.basis.number_of_vertices(), d.preparation.vertices) << d.name;
    EXPECT_GT(d.curves.size(), 20u) << d.name;
    EXPECT_EQ(d.curve_statistics.curves, d.curves.size()) << d.name;
    EXPECT_GE(d.number_of_feature_points, 2u) << d.name;
  }
}

TEST(ShapeDescription, ATargetVertexCountSimplifiesTheMeshBeforeTheSpectralStage)
{
  NEED_DATA();
  const std::string file = bof_test::data_dir() + "/shrec10_subset25/meshes/T8.off";
  const CGAL_bof::Shape_description d = CGAL_bof::describe_shape_file(file, CGAL_bof::parameters::target_vertices(500));
  EXPECT_EQ(d.preparation.vertices_before_simplification, 1002u);
  EXPECT_NEAR(double(d.preparation.vertices), 500.0, 15.0);
  EXPECT_EQ(d.basis.number_of_vertices(), d.preparation.vertices);
  EXPECT_EQ(d.basis.size(), 100u);
  EXPECT_GT(d.curves.size(), 20u);
  // The default is the mesh as read.
  EXPECT_EQ(CGAL_bof::describe_shape_file(file).preparation.vertices, 1002u);
}

TEST(ShapeDescription, UnreadableFileIsAnErrorNamingIt)
{
  const fs::path d = temp_dir("describe");
  write_bytes(d / "broken.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n");
  bof_test::expect_invalid_input([&] { CGAL_bof::describe_shape_file((d / "broken.off").string()); }, {"broken.off"});
  bof_test::expect_invalid_input([&] { CGAL_bof::describe_shape_file((d / "missing.off").string()); }, {"missing.off"});
}

TEST(DescriptionCache, StoredDescriptionsComeBackIdenticalAndBadEntriesAreNotUsed)
{
  NEED_DATA();
  const fs::path d = temp_dir("description_cache");
  const CGAL_bof::Description_cache cache((d / "cache").string());
  const CGAL_bof::Shape_description& a = collection().descriptions[3];
  const std::uint64_t key = 0x1234abcd;
  cache.store(key, a);
  CGAL_bof::Shape_description b;
  ASSERT_EQ(cache.load(key, b), CGAL_bof::Eigenbasis_cache_status::LOADED);
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.preparation.vertices, a.preparation.vertices);
  EXPECT_EQ(b.preparation.scale_factor, a.preparation.scale_factor);
  EXPECT_EQ(b.basis.eigenvalues(), a.basis.eigenvalues());
  EXPECT_EQ(b.basis.eigenvectors(), a.basis.eigenvectors());
  EXPECT_EQ(b.basis.mass(), a.basis.mass());
  EXPECT_EQ(b.number_of_feature_points, a.number_of_feature_points);
  EXPECT_EQ(b.curve_statistics.curves_per_level, a.curve_statistics.curves_per_level);
  ASSERT_EQ(b.curves.size(), a.curves.size());
  for(std::size_t i = 0; i < a.curves.size(); ++i)
  {
    EXPECT_EQ(b.curves[i].samples(), a.curves[i].samples());
    EXPECT_EQ(b.curves[i].level, a.curves[i].level);
    EXPECT_EQ(b.curves[i].relative_length, a.curves[i].relative_length);
  }
  // so the encodings are the same
  EXPECT_EQ(index_of_all_methods().encoder(0).encode(b), index_of_all_methods().encoder(0).encode(a));

  // A description whose spectral descriptors come from another eigenbasis (a partial model with
  // its holes filled): the spectral basis is kept by the cache, and the spectral methods encode
  // it, not the basis of the curves.
  CGAL_bof::Shape_description c = a;
  c.spectral_basis = collection().descriptions[7].basis;
  cache.store(key + 100, c);
  CGAL_bof::Shape_description e;
  ASSERT_EQ(cache.load(key + 100, e), CGAL_bof::Eigenbasis_cache_status::LOADED);
  EXPECT_EQ(e.spectral().eigenvalues(), collection().descriptions[7].basis.eigenvalues());
  EXPECT_EQ(e.spectral().eigenvectors(), collection().descriptions[7].basis.eigenvectors());
  EXPECT_EQ(e.basis.eigenvalues(), a.basis.eigenvalues());
  EXPECT_EQ(b.spectral_basis.number_of_vertices(), 0u);
  for(const char* spectral_method : {"shapedna", "hks-bof"})
  {
    const CGAL_bof::Shape_encoder& enc = index_of_all_methods().encoder(index_of_all_methods().find_method(spectral_method));
    EXPECT_EQ(enc.encode(e), enc.encode(collection().descriptions[7])) << spectral_method;
    EXPECT_NE(enc.encode(e), enc.encode(a)) << spectral_method;
  }
  // bof: the curve half from the curves (those of a), the HKS half from the spectral basis
  const CGAL_bof::Shape_encoder& bof = index_of_all_methods().encoder(index_of_all_methods().find_method("bof:dp=0"));
  const std::vector<float> xe = bof.encode(e), xa = bof.encode(a), x7 = bof.encode(collection().descriptions[7]);
  const std::size_t hks = 64, curve_half = xe.size() - hks;
  EXPECT_TRUE(std::equal(xe.begin(), xe.begin() + std::ptrdiff_t(curve_half), xa.begin()));
  EXPECT_TRUE(std::equal(xe.begin() + std::ptrdiff_t(curve_half), xe.end(), x7.begin() + std::ptrdiff_t(curve_half)));
  EXPECT_FALSE(std::equal(xe.begin() + std::ptrdiff_t(curve_half), xe.end(), xa.begin() + std::ptrdiff_t(curve_half)));

  const std::string bytes = read_bytes(cache.path(key));
  CGAL_bof::Shape_description untouched;
  untouched.name = "untouched";
  std::string damaged = bytes;
  damaged[damaged.size() / 2] ^= 0x10;
  write_bytes(cache.path(key), damaged);
  EXPECT_EQ(cache.load(key, untouched), CGAL_bof::Eigenbasis_cache_status::CORRUPT);
  write_bytes(cache.path(key), bytes.substr(0, bytes.size() * 2 / 3));
  std::string why;
  EXPECT_EQ(cache.load(key, untouched, &why), CGAL_bof::Eigenbasis_cache_status::CORRUPT);
  EXPECT_NE(why.find("truncated"), std::string::npos) << why;
  write_bytes(cache.path(key + 1), bytes); // an entry under another key's name
  EXPECT_EQ(cache.load(key + 1, untouched), CGAL_bof::Eigenbasis_cache_status::STALE);
  EXPECT_EQ(cache.load(key + 2, untouched), CGAL_bof::Eigenbasis_cache_status::MISSING);
  EXPECT_EQ(untouched.name, "untouched");

  // the key follows the bytes of the file and the name
  write_bytes(d / "m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const std::uint64_t k1 = CGAL_bof::Description_cache::key_of_file((d / "m.off").string(), "m");
  EXPECT_EQ(CGAL_bof::Description_cache::key_of_file((d / "m.off").string(), "m"), k1);
  EXPECT_NE(CGAL_bof::Description_cache::key_of_file((d / "m.off").string(), "n"), k1);
  write_bytes(d / "m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 2 0\n3 0 1 2\n");
  EXPECT_NE(CGAL_bof::Description_cache::key_of_file((d / "m.off").string(), "m"), k1);
  bof_test::expect_invalid_input([&] { CGAL_bof::Description_cache::key_of_file((d / "none.off").string(), "none"); }, {"none.off"});
}

// The index's vectors reproduce the batch methods: L1 (L2) on them is the distance matrix of
// compute_bof_distance_matrix() and of the baselines on the same collection and seed, to float
// precision.
TEST(ShapeIndex, VectorDistancesAreTheBatchMethodsDistances)
{
  NEED_DATA();
  const CGAL_bof::Shape_index& index = index_of_all_methods();
  const Collection& c = collection();
  std::vector<std::vector<CGAL_bof::Closed_curve_3>> curves;
  std::vector<const CGAL_bof::Laplace_beltrami_eigenbasis*> bases;
  for(const auto& d : c.descriptions)
  {
    curves.push_back(d.curves);
    bases.push_back(&d.basis);
  }
  const auto np = bp::random_seed(5u).number_of_threads(std::size_t(2));
  std::vector<Eigen::MatrixXd> batch;
  CGAL_bof::Bof_configuration bof = CGAL_bof::Bof_configuration::library_default(), paper = CGAL_bof::Bof_configuration::paper();
  bof.reparametrization = paper.reparametrization = false;
  CGAL_bof::Bof_shared_work shared; // one tangent embedding for both
  batch.push_back(CGAL_bof::compute_bof_distance_matrix(curves, bases, bof, np, &shared));
  batch.push_back(CGAL_bof::compute_bof_distance_matrix(curves, bases, paper, np, &shared));
  batch.push_back(CGAL_bof::compute_hks_distance_matrix(bases, CGAL_bof::build_hks_vocabulary(bases, np)));
  std::vector<Eigen::VectorXd> dna;
  for(const auto* b : bases) dna.push_back(CGAL_bof::compute_shapedna(*b));
  batch.push_back(CGAL_bof::compute_distance_matrix(dna, bp::histogram_distance(CGAL_bof::Shapedna_distance())));
  ASSERT_EQ(index.number_of_methods(), 4u);
  for(std::size_t m = 0; m < 4; ++m)
  {
    SCOPED_TRACE(index.encoder(m).specification());
    const Eigen::MatrixXd D = index.distance_matrix(m, 2);
    const double scale = median_off_diagonal(batch[m]);
    ASSERT_GT(scale, 0);
    EXPECT_LT((D - batch[m]).cwiseAbs().maxCoeff(), 1e-5 * scale);
  }
}

// A model outside the training set is encoded by aligning its curves to the trained mean shape:
// done for a training model, it gives back its training vector (to the rounding of the two paths)
// and the model is its own nearest neighbour at distance ~0.
TEST(ShapeIndex, EncodingATrainingModelAgainGivesItsVectorAndItIsItsOwnNearestNeighbour)
{
  NEED_DATA();
  const CGAL_bof::Shape_index& index = index_of_all_methods();
  for(std::size_t m = 0; m < index.number_of_methods(); ++m)
  {
    const CGAL_bof::Shape_encoder& e = index.encoder(m);
    SCOPED_TRACE(e.specification());
    const double scale = median_off_diagonal(index.distance_matrix(m));
    for(std::size_t i = 0; i < index.size(); ++i)
    {
      const auto top = index.query(collection().descriptions[i], 2, m, 2);
      ASSERT_EQ(top.size(), 2u);
      EXPECT_EQ(top[0].index, i) << index.names()[i];
      EXPECT_LT(top[0].distance, 1e-4 * scale) << index.names()[i];
      EXPECT_GT(top[1].distance, top[0].distance);
      EXPECT_EQ(top[0].label, collection().labels[i]);
    }
  }
}

// Queries never trained on: the models of the training classes are found (nearest neighbour of
// the right class for most of the 15 other models of shrec10_subset25), with bof.
TEST(ShapeIndex, ModelsNeverSeenFindTheirClass)
{
  NEED_DATA();
  const CGAL_bof::Shape_index& index = index_of_all_methods();
  std::size_t right = 0;
  for(std::size_t q = 0; q < collection().others.size(); ++q)
    right += index.query(collection().others[q], 1, 0)[0].label == collection().other_labels[q];
  std::cout << "bof, out of sample: " << right << " of " << collection().others.size() << " nearest neighbours of the right class"
            << std::endl;
  EXPECT_GE(right, 12u);
}

TEST(ShapeIndex, QueryDoesNotDependOnTheNumberOfThreads)
{
  NEED_DATA();
  const CGAL_bof::Shape_index& index = index_of_all_methods();
  for(const auto& d : collection().others)
  {
    const auto a = index.query(d, 10, 0, 1), b = index.query(d, 10, 0, 2);
    ASSERT_EQ(a.size(), b.size());
    for(std::size_t j = 0; j < a.size(); ++j)
    {
      EXPECT_EQ(a[j].index, b[j].index);
      EXPECT_EQ(a[j].distance, b[j].distance);
    }
  }
}

TEST(ShapeIndex, SavedAndLoadedIndexAnswersTheSameAndIsWrittenAgainByteForByte)
{
  NEED_DATA();
  const CGAL_bof::Shape_index& index = index_of_all_methods();
  const fs::path d = temp_dir("roundtrip");
  index.save((d / "a.bofidx").string());
  const CGAL_bof::Shape_index back = CGAL_bof::Shape_index::load((d / "a.bofidx").string());
  ASSERT_EQ(back.size(), index.size());
  ASSERT_EQ(back.number_of_methods(), index.number_of_methods());
  EXPECT_EQ(back.names(), index.names());
  EXPECT_EQ(back.labels(), index.labels());
  for(std::size_t m = 0; m < index.number_of_methods(); ++m)
  {
    EXPECT_EQ(back.encoder(m).specification(), index.encoder(m).specification());
    EXPECT_EQ(back.encoder(m).dimension(), index.encoder(m).dimension());
    for(const auto& q : collection().others)
    {
      const std::vector<float> x = index.encoder(m).encode(q), y = back.encoder(m).encode(q);
      EXPECT_EQ(x, y) << index.encoder(m).specification() << " " << q.name;
    }
  }
  back.save((d / "b.bofidx").string());
  EXPECT_EQ(read_bytes(d / "a.bofidx"), read_bytes(d / "b.bofidx"));
  for(const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(ShapeIndex, AddedModelsAreFoundAndTheTrainedStateIsUnchanged)
{
  NEED_DATA();
  CGAL_bof::Shape_index index = index_of_all_methods();
  const std::size_t n = index.size();
  for(std::size_t q = 0; q < 3; ++q) index.add(collection().others[q], collection().other_labels[q]);
  ASSERT_EQ(index.size(), n + 3);
  for(std::size_t m = 0; m < index.number_of_methods(); ++m)
  {
    const auto top = index.query(collection().others[1], 1, m);
    EXPECT_EQ(top[0].index, n + 1) << index.encoder(m).specification();
    EXPECT_EQ(top[0].distance, 0.0);
    EXPECT_EQ(top[0].name, collection().others[1].name);
  }
  // a model a method cannot encode (no curve): an error naming it, the index unchanged
  CGAL_bof::Shape_description bad = collection().others[4];
  bad.name = "curveless";
  bad.curves.clear();
  bof_test::expect_invalid_input([&] { index.add(bad); }, {"curveless", "no closed curve"});
  EXPECT_EQ(index.size(), n + 3);
}

TEST(ShapeIndex, DamagedTruncatedAndOtherVersionFilesAreErrorsNamingTheFileAndTheSection)
{
  NEED_DATA();
  const fs::path d = temp_dir("damage");
  const fs::path good = d / "good.bofidx";
  index_of_all_methods().save(good.string());
  const std::string bytes = read_bytes(good);
  const fs::path bad = d / "bad.bofidx";

  auto expect_error = [&](const std::string& b, std::initializer_list<const char*> parts) {
    write_bytes(bad, b);
    const std::string message = bof_test::expect_invalid_input([&] { CGAL_bof::Shape_index::load(bad.string()); }, parts);
    EXPECT_NE(message.find("bad.bofidx"), std::string::npos) << message;
  };
  // a byte changed in the middle of each section's payload
  for(const char* tag : {"INFO", "NAME", "METH", "VECS"})
  {
    const std::size_t at = bytes.find(tag);
    ASSERT_NE(at, std::string::npos);
    std::uint64_t n = 0;
    std::memcpy(&n, bytes.data() + at + 4, 8);
    std::string b = bytes;
    b[at + 12 + n / 2] ^= 0x40;
    expect_error(b, {tag, "checksum"});
  }
  // truncated anywhere
  for(std::size_t cut : {std::size_t(4), std::size_t(20), bytes.size() / 3, bytes.size() / 2, bytes.size() - 9, bytes.size() - 1})
    expect_error(bytes.substr(0, cut), {});
  expect_error(bytes.substr(0, bytes.size() / 2), {"truncated"});
  // another format version
  std::string v = bytes;
  v[8] = 3;
  expect_error(v, {"format version 3"});
  // not an index
  expect_error("hello, world", {"not a CGAL_bof index"});
  bof_test::expect_invalid_input([&] { CGAL_bof::Shape_index::load((d / "missing.bofidx").string()); }, {"missing.bofidx", "cannot be opened"});
  // the good file is still good
  EXPECT_EQ(CGAL_bof::Shape_index::load(good.string()).size(), index_of_all_methods().size());
}

// Found by fuzz_index: an empty matrix announced with 2^40 rows made the reader walk them (a hang).
TEST(IndexFile, AnEmptyMatrixOfImpossibleDimensionsIsRefusedAtOnce)
{
  CGAL_bof::internal::Byte_writer w;
  w.put(std::uint64_t(1) << 40);
  w.put(std::uint64_t(0));
  CGAL_bof::internal::Byte_reader r(w.bytes().data(), w.bytes().size());
  CGAL_bof::internal::Row_matrix m;
  std::string why;
  EXPECT_FALSE(CGAL_bof::internal::get_matrix(r, m, "centres", why));
  EXPECT_NE(why.find("impossible dimensions"), std::string::npos) << why;
}

TEST(ShapeIndex, MethodsWithoutAVectorFormAndUnknownMethodsAreClearErrors)
{
  NEED_DATA();
  const auto& c = collection();
  bof_test::expect_invalid_input([&] { CGAL_bof::Shape_index::build(c.descriptions, {"bof:dist=chi2"}); }, {"bof:dist=chi2", "vector metric"});
  bof_test::expect_invalid_input([&] { CGAL_bof::Shape_index::build(c.descriptions, {"bof:hscale=2"}); }, {"bof:hscale=2", "pairwise"});
  bof_test::expect_invalid_input([&] { CGAL_bof::Shape_index::build(c.descriptions, {"hks-bof:htol=0.2"}); }, {"hks-bof:htol=0.2"});
  bof_test::expect_invalid_input([&] { CGAL_bof::Shape_index::build(c.descriptions, {"icc"}); }, {"icc", "unknown method", "bof-paper"});
  bof_test::expect_invalid_input([&] { CGAL_bof::Shape_index::build(c.descriptions, {"bof:k=zero"}); }, {"bof:k=zero"});
  bof_test::expect_invalid_input([&] { CGAL_bof::Shape_index::build(c.descriptions, {"shapedna", "shapedna"}); }, {"twice"});
  bof_test::expect_invalid_input([&] { CGAL_bof::Shape_index::build(c.descriptions, {"shapedna"}, {"a", "b"}); }, {"labels"});
}

namespace {

// A method of a user's own, registered without touching the library, with a trained state: the
// number of closed curves of a model divided by the mean number over the training set, L2.
class Curve_count_encoder : public CGAL_bof::Shape_encoder
{
public:
  explicit Curve_count_encoder(double mean) : m_mean(mean) {}
  std::string method() const override { return "curve-count"; }
  std::string specification() const override { return "curve-count"; }
  CGAL_bof::Vector_metric metric() const override { return CGAL_bof::Vector_metric::L2; }
  std::size_t dimension() const override { return 1; }
  bool needs_curves() const override { return true; }
  std::vector<float> encode(const CGAL_bof::Shape_description& d) const override { return {float(d.curves.size() / m_mean)}; }
  void write(CGAL_bof::internal::Byte_writer& w) const override { w.put(m_mean); }
  double mean() const { return m_mean; }

private:
  double m_mean;
};

} // namespace

// A user's curve aligner (Bof_stages): the library's own aligner passed as a user's gives the
// library's method bit for bit; a counting aligner sees every training curve and every encoded
// curve; another aligner gives another method, named by the stages, read back only with them.
namespace {
struct Counting_aligner
{
  std::shared_ptr<std::atomic<std::size_t>> calls = std::make_shared<std::atomic<std::size_t>>(0);
  CGAL_bof::Elastic_closed_curve_distance distance{CGAL_bof::parameters::use_reparametrization(false)};
  void align_to(const CGAL_bof::Srv_matrix& t, const CGAL_bof::Srv_matrix& q, CGAL_bof::Curve_alignment& out,
                CGAL_bof::Elastic_alignment_workspace& ws) const
  {
    ++*calls;
    distance.align_to(t, q, out, ws);
  }
};
struct Identity_aligner // no alignment at all
{
  void align_to(const CGAL_bof::Srv_matrix& t, const CGAL_bof::Srv_matrix& q, CGAL_bof::Curve_alignment& out,
                CGAL_bof::Elastic_alignment_workspace&) const
  {
    out.aligned_srv = q;
    CGAL_bof::project_to_closed_srv(out.aligned_srv);
    out.inner_product = std::clamp(CGAL_bof::srv_inner_product(t, out.aligned_srv), -1.0, 1.0);
    out.distance = std::acos(out.inner_product);
  }
};
} // namespace

TEST(BofStages, AUserCurveAlignerReplacesTheElasticAlignmentEverywhere)
{
  NEED_DATA();
  std::vector<const CGAL_bof::Shape_description*> training; // the 10 training models, 2 per class
  for(const auto& d : collection().descriptions) training.push_back(&d);
  const CGAL_bof::Shape_description& query = collection().others.front(); // never trained on
  CGAL_bof::Training_options o;
  o.seed = 5;
  o.number_of_threads = 2;
  const auto library = CGAL_bof::Bof_encoder::train(training, "bof:dp=0", o);

  CGAL_bof::Bof_stages same;
  Counting_aligner counting;
  same.aligner = CGAL_bof::Curve_aligner(counting);
  // under the library's name it would be read back with the library's aligner: refused
  EXPECT_THROW(CGAL_bof::Bof_encoder::train(training, "bof:dp=0", o, nullptr, same), CGAL_bof::Invalid_input);
  same.method = "bof";
  EXPECT_THROW(CGAL_bof::Bof_encoder::train(training, "bof:dp=0", o, nullptr, same), CGAL_bof::Invalid_input);
  EXPECT_THROW(CGAL_bof::register_bof_method(same, "named bof"), CGAL_bof::Invalid_input); // the registry too
  same.method = "bof:x";
  EXPECT_THROW(CGAL_bof::register_bof_method(same, "a ':' in the name"), CGAL_bof::Invalid_input);
  same.method = "bof-counted";
  const std::size_t refused = *counting.calls;
  EXPECT_EQ(refused, 0u) << "refused before any work";
  const auto wrapped = CGAL_bof::Bof_encoder::train(training, "bof:dp=0", o, nullptr, same);
  EXPECT_EQ(wrapped->training_vectors(), library->training_vectors());
  EXPECT_EQ(wrapped->specification(), "bof-counted:dp=0");
  std::size_t curves = 0;
  for(const auto* d : training) curves += d->curves.size();
  const std::size_t after_training = *counting.calls;
  EXPECT_GT(after_training, curves); // the Karcher mean's sample, then every training curve
  EXPECT_EQ(wrapped->encode(query), library->encode(query));
  EXPECT_EQ(*counting.calls, after_training + query.curves.size());

  CGAL_bof::Bof_stages none;
  none.method = "bof-unaligned";
  none.aligner = CGAL_bof::Curve_aligner(Identity_aligner());
  const auto unaligned = CGAL_bof::Bof_encoder::train(training, "bof:dp=0", o, nullptr, none);
  EXPECT_EQ(unaligned->method(), "bof-unaligned");
  EXPECT_EQ(unaligned->specification(), "bof-unaligned:dp=0");
  EXPECT_NE(unaligned->training_vectors(), library->training_vectors());
  CGAL_bof::internal::Byte_writer w;
  unaligned->write(w);
  const std::string bytes = w.finish();
  std::string why;
  CGAL_bof::internal::Byte_reader r1(bytes.data(), bytes.size()), r2(bytes.data(), bytes.size());
  const auto back = CGAL_bof::Bof_encoder::read(r1, why, none);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(back->specification(), "bof-unaligned:dp=0");
  EXPECT_EQ(back->encode(query), unaligned->encode(query));
  const auto without_stages = CGAL_bof::Bof_encoder::read(r2, why); // the elastic aligner again
  ASSERT_TRUE(without_stages) << why;
  EXPECT_NE(without_stages->encode(query), unaligned->encode(query));
}

// The quantiser stage: the library's Keyshape_quantizer given as a user's quantiser reproduces
// the library's vectors bit for bit (fused with the HKS half, soft or hard, with or without
// bands); a counting quantiser is trained once on every training curve and asked once per model;
// another quantiser gives another method, whose trained state the index file keeps and which is
// read back only with its stages; a damaged state is refused with the reason.
namespace {
struct Counting_quantizer
{
  std::shared_ptr<std::atomic<std::size_t>> trained_rows = std::make_shared<std::atomic<std::size_t>>(0),
                                            histograms = std::make_shared<std::atomic<std::size_t>>(0);
  CGAL_bof::Keyshape_quantizer q;
  void train(const CGAL_bof::Curve_coordinates& x, const std::vector<int>& l, const CGAL_bof::Quantizer_training& how)
  {
    *trained_rows += std::size_t(x.rows());
    q.train(x, l, how);
  }
  std::size_t dimension() const { return q.dimension(); }
  Eigen::VectorXd histogram(const CGAL_bof::Curve_coordinates& x, const std::vector<int>& l) const
  {
    ++*histograms;
    return q.histogram(x, l);
  }
  void write(std::ostream& out) const { q.write(out); }
  void read(std::istream& in) { q.read(in); }
};
struct Band_mean_quantizer // per level band: the number of curves and the mean of their coordinates
{
  Eigen::Index d = 0;
  std::size_t bands = 5;
  void train(const CGAL_bof::Curve_coordinates& x, const std::vector<int>&, const CGAL_bof::Quantizer_training&) { d = x.cols(); }
  std::size_t dimension() const { return bands * std::size_t(d + 1); }
  Eigen::VectorXd histogram(const CGAL_bof::Curve_coordinates& x, const std::vector<int>& levels) const
  {
    Eigen::VectorXd h = Eigen::VectorXd::Zero(Eigen::Index(dimension()));
    for(Eigen::Index i = 0; i < x.rows(); ++i)
    {
      const Eigen::Index b = Eigen::Index(std::min<std::size_t>(bands - 1, std::size_t(levels[std::size_t(i)] - 1) * bands / 25));
      h[b * (d + 1)] += 1;
      h.segment(b * (d + 1) + 1, d) += x.row(i).transpose();
    }
    for(std::size_t b = 0; b < bands; ++b)
      if(h[Eigen::Index(b) * (d + 1)] > 0) h.segment(Eigen::Index(b) * (d + 1) + 1, d) /= h[Eigen::Index(b) * (d + 1)];
    return h;
  }
  void write(std::ostream& out) const { out << "band-mean " << d << ' ' << bands; }
  void read(std::istream& in)
  {
    std::string tag;
    if(!(in >> tag >> d >> bands) || tag != "band-mean" || d < 1 || bands < 1) throw std::runtime_error("bad band-mean state");
  }
};
} // namespace

TEST(BofStages, AUserQuantizerReplacesTheWordsAndTheVotes)
{
  NEED_DATA();
  const auto& [training, query, o] = encoder_setup();
  std::size_t curves = 0;
  for(const auto* d : training) curves += d->curves.size();
  for(const std::string options : {":dp=0", ":dp=0:soft=0:bands=1", ":dp=0:hks=0:k=12"})
  {
    CGAL_bof::Bof_shared_work shared; // the library's and the user's quantiser on one embedding
    const auto library = CGAL_bof::Bof_encoder::train(training, "bof" + options, o, &shared);
    CGAL_bof::Bof_stages stages;
    Counting_quantizer counting;
    stages.quantizer = CGAL_bof::Curve_quantizer(counting);
    EXPECT_THROW(CGAL_bof::Bof_encoder::train(training, "bof" + options, o, &shared, stages), CGAL_bof::Invalid_input);
    stages.method = "bof-quantized";
    const auto wrapped = CGAL_bof::Bof_encoder::train(training, "bof" + options, o, &shared, stages);
    EXPECT_EQ(*counting.trained_rows, curves) << options;
    EXPECT_EQ(*counting.histograms, training.size()) << options;
    EXPECT_EQ(wrapped->dimension(), library->dimension()) << options;
    EXPECT_EQ(wrapped->training_vectors(), library->training_vectors()) << options;
    EXPECT_EQ(wrapped->encode(query), library->encode(query)) << options;
    EXPECT_EQ(*counting.histograms, training.size() + 1) << options;
    EXPECT_EQ(wrapped->specification(), "bof-quantized" + options);
    EXPECT_EQ(wrapped->vocabulary().size(), 0u) << "the k-means words are the quantiser's, not computed twice";
  }

  CGAL_bof::Bof_stages band;
  band.method = "bof-band-mean";
  band.quantizer = CGAL_bof::Curve_quantizer(Band_mean_quantizer());
  const auto mine = CGAL_bof::Bof_encoder::train(training, "bof:dp=0", o, nullptr, band);
  const auto library = CGAL_bof::Bof_encoder::train(training, "bof:dp=0", o);
  EXPECT_EQ(mine->quantizer().dimension(), 5 * std::size_t(library->vocabulary().dimension() + 1));
  EXPECT_EQ(mine->dimension() - mine->quantizer().dimension(), library->dimension() - library->vocabulary().size() * library->configuration().histogram.number_of_level_bands);
  EXPECT_NE(mine->encode(query), library->encode(query));
  CGAL_bof::internal::Byte_writer w;
  mine->write(w);
  const std::string bytes = w.finish();
  std::string why;
  CGAL_bof::internal::Byte_reader r1(bytes.data(), bytes.size()), r2(bytes.data(), bytes.size());
  const auto back = CGAL_bof::Bof_encoder::read(r1, why, band);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(back->encode(query), mine->encode(query));
  EXPECT_FALSE(CGAL_bof::Bof_encoder::read(r2, why)) << "without its quantiser the vocabulary has no words";
  // the quantiser's state damaged (the file checksum would catch a flipped byte; this is a
  // quantiser that refuses what it reads)
  const std::size_t at = bytes.rfind("band-mean");
  ASSERT_NE(at, std::string::npos);
  std::string damaged = bytes;
  damaged[at + 6] = 'x';
  CGAL_bof::internal::Byte_reader r3(damaged.data(), damaged.size());
  EXPECT_FALSE(CGAL_bof::Bof_encoder::read(r3, why, band));
  EXPECT_NE(why.find("quantiser"), std::string::npos) << why;
}

// The library's other curve encodings (enc=): trained by the encoder, their state kept in the
// index file and read back from the specification alone; a training model encodes to its
// training vector; a quantiser of one's own and enc= together are refused.
TEST(BofEncodings, AnEncodingOtherThanTheWordsIsSavedWithTheIndexAndReadFromItsSpecification)
{
  NEED_DATA();
  const auto& [training, query, o] = encoder_setup();
  CGAL_bof::Bof_shared_work shared;
  const auto words = CGAL_bof::Bof_encoder::train(training, "bof:dp=0", o, &shared);
  const std::size_t d = std::size_t(words->vocabulary().dimension());
  const std::pair<std::string, std::size_t> specs[] = {
      {"bof:dp=0:enc=words+fisher:enck=4", 25 * 32 + 2 * 4 * d},
      {"bof:dp=0:hks=0:enc=vlad:enck=4:encbands=5", 5 * 4 * d},
      {"bof:dp=0:hks=0:enc=pyramid", (1 + 5 + 25) * 32},
      {"bof:dp=0:hks=0:enc=bandwords:enck=4:encbands=5", 5 * 4 * 5},
      {"bof:dp=0:hks=0:lsigma=1", 25 * 32},
      {"bof:dp=0:hks=0:enc=words+pairs:enck=4", 25 * 32 + 4 * 4}};
  for(const auto& [spec, dimension] : specs)
  {
    const auto e = CGAL_bof::Bof_encoder::train(training, spec, o, &shared);
    ASSERT_TRUE(e->quantizer()) << spec;
    EXPECT_EQ(e->quantizer().dimension(), dimension) << spec;
    const std::vector<float> x0 = e->encode(*training[0]);
    ASSERT_EQ(x0.size(), e->training_vectors()[0].size());
    for(std::size_t k = 0; k < x0.size(); ++k) ASSERT_NEAR(x0[k], e->training_vectors()[0][k], 1e-5) << spec << ", " << k;
    CGAL_bof::internal::Byte_writer w;
    e->write(w);
    const std::string bytes = w.bytes();
    std::string why;
    CGAL_bof::internal::Byte_reader r(bytes.data(), bytes.size());
    const auto back = CGAL_bof::Bof_encoder::read(r, why);
    ASSERT_TRUE(back) << why;
    EXPECT_EQ(back->encode(query), e->encode(query)) << spec;
    EXPECT_EQ(back->specification(), spec);
  }
  CGAL_bof::Bof_stages own;
  own.method = "bof-own";
  own.quantizer = CGAL_bof::Curve_quantizer(CGAL_bof::Keyshape_quantizer());
  bof_test::expect_invalid_input([&] { CGAL_bof::Bof_encoder::train(training, "bof:dp=0:enc=fisher", o, nullptr, own); },
                                 {"replaces the encoding"});
}

// The alignment to the mean shape is part of the trained state: bof refines the best seed
// candidate (polish=best), bof-paper every candidate; a state without the flag (written before
// it existed) is read as it was trained, every candidate refined; the two alignments give
// different vectors.
TEST(BofEncodings, TheAlignmentOfTheCurvesIsRecordedAndOlderStatesKeepTheirs)
{
  NEED_DATA();
  const auto& [training, query, o] = encoder_setup();
  EXPECT_FALSE(CGAL_bof::Bof_configuration::library_default().polish_every_candidate);
  EXPECT_TRUE(CGAL_bof::Bof_configuration::paper().polish_every_candidate);
  const auto best = CGAL_bof::Bof_encoder::train(training, "bof:hks=0", o);
  const auto each = CGAL_bof::Bof_encoder::train(training, "bof:hks=0:polish=each", o);
  EXPECT_NE(best->encode(query), each->encode(query));
  CGAL_bof::internal::Byte_writer w;
  each->write(w);
  std::string bytes = w.bytes();
  std::string why;
  {
    CGAL_bof::internal::Byte_reader r(bytes.data(), bytes.size());
    const auto back = CGAL_bof::Bof_encoder::read(r, why);
    ASSERT_TRUE(back) << why;
    EXPECT_TRUE(back->configuration().polish_every_candidate);
    EXPECT_EQ(back->encode(query), each->encode(query));
  }
  // the same state without its last byte, as written before the flag, under the spec "bof:hks=0"
  CGAL_bof::internal::Byte_writer w2;
  best->write(w2);
  const std::string best_bytes = w2.bytes();
  ASSERT_EQ(best_bytes.back(), '\0');
  std::string old = best_bytes.substr(0, best_bytes.size() - 1);
  CGAL_bof::internal::Byte_reader r(old.data(), old.size());
  const auto back = CGAL_bof::Bof_encoder::read(r, why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(back->specification(), "bof:hks=0");
  EXPECT_TRUE(back->configuration().polish_every_candidate) << "an older state was trained refining every candidate";
  std::string bad = best_bytes;
  bad.back() = 7;
  CGAL_bof::internal::Byte_reader rb(bad.data(), bad.size());
  EXPECT_FALSE(CGAL_bof::Bof_encoder::read(rb, why));
  EXPECT_NE(why.find("alignment"), std::string::npos) << why;
}

TEST(MethodRegistry, AUserMethodIsTrainedSavedAndLoadedLikeTheLibrarysOwn)
{
  NEED_DATA();
  CGAL_bof::Method_entry e;
  e.train = [](const std::vector<const CGAL_bof::Shape_description*>& t, const std::string&, const CGAL_bof::Training_options&) {
    double n = 0;
    for(const auto* d : t) n += double(d->curves.size());
    return std::make_shared<const Curve_count_encoder>(n / double(t.size()));
  };
  e.read = [](CGAL_bof::internal::Byte_reader& r, std::string& why) -> std::shared_ptr<const CGAL_bof::Shape_encoder> {
    double mean = 0;
    if(!r.get(mean) || !(mean > 0)) return (why = "bad mean"), nullptr;
    return std::make_shared<const Curve_count_encoder>(mean);
  };
  CGAL_bof::Method_registry::instance().add("curve-count", e);
  const auto names = CGAL_bof::Method_registry::instance().names();
  EXPECT_NE(std::find(names.begin(), names.end(), "curve-count"), names.end());
  const CGAL_bof::Shape_index index = CGAL_bof::Shape_index::build(collection().descriptions, {"curve-count", "shapedna"});
  const fs::path d = temp_dir("custom");
  index.save((d / "i.bofidx").string());
  const CGAL_bof::Shape_index back = CGAL_bof::Shape_index::load((d / "i.bofidx").string());
  EXPECT_EQ(back.encoder(0).method(), "curve-count");
  // the trained state came back: the same mean, hence the same vectors
  EXPECT_EQ(dynamic_cast<const Curve_count_encoder&>(back.encoder(0)).mean(),
            dynamic_cast<const Curve_count_encoder&>(index.encoder(0)).mean());
  EXPECT_EQ(back.encoder(0).encode(collection().others[0]), index.encoder(0).encode(collection().others[0]));
  EXPECT_EQ(back.query(collection().descriptions[3], 1, 0)[0].index, index.query(collection().descriptions[3], 1, 0)[0].index);
  bof_test::expect_invalid_input([&] { CGAL_bof::Method_registry::instance().add("a:b", e); }, {"a:b"});
}

// The bof command: index a folder (recursively, labels from a .cla), info, query (text and JSON),
// add, describe; bad input is an error naming the file, never a crash.
TEST(BofCommand, IndexInfoQueryAddAndDescribeWorkAndBadInputIsNamed)
{
#ifndef BOF_EXE
  GTEST_SKIP() << "the bof command is not built in this configuration";
#else
  const std::string dir = bof_test::data_dir() + "/shrec10_subset25";
  if(!bof_test::file_exists(dir + "/shrec10_subset25.cla")) GTEST_SKIP() << "data not found: " << dir;
  using bof_test::shell_quote;
  const fs::path d = temp_dir("cli");
  const std::string idx = (d / "subset.bofidx").string();
  auto bof = [](const std::string& args) { return bof_test::run_program(BOF_EXE, args); };

  const std::string index_args = "index " + shell_quote(dir + "/meshes") + " --methods hks-bof,shapedna --labels " +
                                 shell_quote(dir + "/shrec10_subset25.cla") + " --threads 2 --cache " + shell_quote((d / "cache").string());
  auto r = bof(index_args + " -o " + shell_quote(idx));
  ASSERT_TRUE(r.exited && r.code == 0) << r.output;
  EXPECT_NE(r.output.find("25 models"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 of 25 read"), std::string::npos) << r.output;
  // again, from the description cache: every description read, the same index byte for byte
  r = bof(index_args + " -o " + shell_quote((d / "again.bofidx").string()));
  ASSERT_TRUE(r.exited && r.code == 0) << r.output;
  EXPECT_NE(r.output.find("25 of 25 read"), std::string::npos) << r.output;
  EXPECT_EQ(read_bytes(d / "again.bofidx"), read_bytes(idx));

  r = bof("info " + shell_quote(idx) + " --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto info = nlohmann::json::parse(r.output);
  EXPECT_EQ(info.at("models").get<int>(), 25);
  EXPECT_EQ(info.at("target_vertices").get<int>(), 0);
  EXPECT_EQ(info.at("methods").at(0).at("search").get<std::string>(), "exact");
  EXPECT_EQ(info.at("labelled").get<int>(), 25);
  EXPECT_EQ(info.at("classes").get<int>(), 5);
  EXPECT_EQ(info.at("methods").size(), 2u);

  // a model of the index queried with itself: first answer, distance 0, its class
  const CGAL_bof::Dataset ds = CGAL_bof::read_dataset(dir);
  const std::string q = ds.models[7].mesh_file;
  r = bof_test::run_program(BOF_EXE, "query " + shell_quote(idx) + " " + shell_quote(q) + " -k 3 --json", false);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto answer = nlohmann::json::parse(r.output);
  const auto& m = answer.at("queries").at(0).at("matches");
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m.at(0).at("name").get<std::string>(), ds.models[7].name);
  EXPECT_EQ(m.at(0).at("distance").get<double>(), 0.0);
  EXPECT_EQ(m.at(0).at("label").get<std::string>(), ds.class_names[ds.models[7].class_index]);
  EXPECT_EQ(answer.at("method").get<std::string>(), "hks-bof");
  r = bof("query " + shell_quote(idx) + " " + shell_quote(q) + " --method shapedna -k 1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(ds.models[7].name), std::string::npos) << r.output;

  // add one mesh (a bad one beside it: reported, the good one added)
  write_bytes(d / "bad.off", "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n");
  r = bof("add " + shell_quote(idx) + " " + shell_quote(q) + " " + shell_quote((d / "bad.off").string()) + " --label extra");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("bad.off"), std::string::npos) << r.output;
  EXPECT_EQ(CGAL_bof::Shape_index::load(idx).size(), 26u);

  // describe: the files for viewers
  r = bof("describe " + shell_quote(q) + " --out " + shell_quote((d / "desc").string()));
  ASSERT_EQ(r.code, 0) << r.output;
  for(const char* suffix : {"_prepared.off", "_mapping.ply", "_curves.obj", "_description.json"})
    EXPECT_TRUE(fs::exists(d / "desc" / (ds.models[7].name + suffix))) << suffix;

  // an index of simplified meshes, trained on a sample, with HNSW graphs: recorded, and a query
  // is simplified the same way (a model of the index is found at distance 0 only then)
  const std::string small = (d / "small.bofidx").string();
  r = bof("index " + shell_quote(dir + "/meshes") + " -o " + shell_quote(small) +
          " --methods shapedna --target-vertices 400 --train-sample 10 --search " + (have_faiss() ? "hnsw" : "exact") + " --threads 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("trained on 10 (a sample)"), std::string::npos) << r.output;
  const auto small_info = nlohmann::json::parse(bof("info " + shell_quote(small) + " --json").output);
  EXPECT_EQ(small_info.at("target_vertices").get<int>(), 400);
  EXPECT_EQ(small_info.at("methods").at(0).at("search").get<std::string>(), have_faiss() ? "faiss-hnsw" : "exact");
  for(const char* search : {"exact", "auto"})
  {
    r = bof_test::run_program(BOF_EXE, "query " + shell_quote(small) + " " + shell_quote(q) + " -k 2 --json --search " + search, false);
    ASSERT_EQ(r.code, 0) << r.output;
    const auto a = nlohmann::json::parse(r.output);
    EXPECT_EQ(a.at("search").get<std::string>(), std::string(search) == "auto" && have_faiss() ? "hnsw" : "exact");
    EXPECT_EQ(a.at("queries").at(0).at("matches").at(0).at("name").get<std::string>(), ds.models[7].name);
    EXPECT_EQ(a.at("queries").at(0).at("matches").at(0).at("distance").get<double>(), 0.0);
  }
  if(!have_faiss())
  {
    r = bof("query " + shell_quote(small) + " " + shell_quote(q) + " --search hnsw");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.output.find("without it"), std::string::npos) << r.output;
  }

  // errors: a usage error is 2, a bad index or method names the file
  EXPECT_EQ(bof("query").code, 2);
  write_bytes(d / "junk.bofidx", "junk");
  r = bof("info " + shell_quote((d / "junk.bofidx").string()));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("junk.bofidx"), std::string::npos) << r.output;
  r = bof("query " + shell_quote(idx) + " " + shell_quote(q) + " --method bof");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("has no method 'bof'"), std::string::npos) << r.output;
  r = bof("index " + shell_quote(dir + "/meshes") + " -o " + shell_quote((d / "x.bofidx").string()) + " --methods icc");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("unknown method"), std::string::npos) << r.output;
#endif
}

TEST(BofCommand, AnIndexRunKilledInTheMiddleLeavesThePreviousIndexAndItsDescriptionsAreReused)
{
#ifndef BOF_EXE
  GTEST_SKIP() << "the bof command is not built in this configuration";
#else
  const std::string dir = bof_test::data_dir() + "/shrec10_subset25";
  if(!bof_test::file_exists(dir + "/shrec10_subset25.cla")) GTEST_SKIP() << "data not found: " << dir;
  using bof_test::shell_quote;
  const fs::path d = temp_dir("cli_killed");
  const std::string idx = (d / "subset.bofidx").string(), cache = (d / "cache").string();
  // the previous index: ShapeDNA only, without the cache
  auto r = bof_test::run_program(BOF_EXE, "index " + shell_quote(dir + "/meshes") + " -o " + shell_quote(idx) +
                                              " --methods shapedna --threads 2 --quiet");
  ASSERT_TRUE(r.exited && r.code == 0) << r.output;
  const std::string previous = read_bytes(idx);
  // a new index of the same file with another method, killed (SIGKILL) once 3 descriptions are
  // in the cache (or after 60 s). It is killed while describing, before anything is written to
  // the index file: the test checks that the index file is not touched until the end and that the
  // descriptions survive; the write itself (temporary file + rename) is not interrupted here.
  const std::string run = shell_quote(BOF_EXE) + " index " + shell_quote(dir + "/meshes") + " -o " + shell_quote(idx) +
                          " --methods shapedna,hks-bof --threads 1 --quiet --cache " + shell_quote(cache);
  const std::string script = run + " & pid=$!; i=0; while [ $(ls " + shell_quote(cache) +
                             " 2>/dev/null | grep -c '^description_.*bin$') -lt 3 ] && [ $i -lt 1200 ]; do sleep 0.05; "
                             "i=$((i+1)); done; kill -9 $pid; wait $pid; echo status=$?";
  r = bof_test::run_program("/bin/sh", "-c " + shell_quote(script));
  ASSERT_NE(r.output.find("status=137"), std::string::npos) << "not killed: " << r.output;
  EXPECT_EQ(read_bytes(idx), previous) << "the killed run changed the index file";
  std::size_t entries = 0;
  for(const auto& e : fs::directory_iterator(cache)) entries += e.path().extension() == ".bin" ? 1 : 0;
  ASSERT_GE(entries, 3u);
  // run again: what the killed run described is read from the cache, the index is complete
  r = bof_test::run_program(BOF_EXE, "index " + shell_quote(dir + "/meshes") + " -o " + shell_quote(idx) +
                                         " --methods shapedna,hks-bof --threads 2 --cache " + shell_quote(cache));
  ASSERT_TRUE(r.exited && r.code == 0) << r.output;
  const std::string read = std::to_string(entries) + " of 25 read";
  EXPECT_NE(r.output.find(read), std::string::npos) << "expected '" << read << "' in: " << r.output;
  const CGAL_bof::Shape_index index = CGAL_bof::Shape_index::load(idx);
  EXPECT_EQ(index.size(), 25u);
  EXPECT_EQ(index.number_of_methods(), 2u);
#endif
}

// ---------------------------------------------------------------- build_shape_index()
namespace {

// An IndexCommunicator of threads of this process: the ranks of an MPI run without MPI, so that the
// sharding of build_shape_index() is tested in every build.
class Thread_group_communicator
{
public:
  struct Shared
  {
    explicit Shared(std::size_t n) : ranks(n), slots(n) {}
    const std::size_t ranks;
    std::mutex mutex;
    std::condition_variable cv;
    std::size_t arrived = 0, generation = 0;
    std::vector<std::string> slots;
    std::string broadcast;
  };
  Thread_group_communicator(std::shared_ptr<Shared> s, std::size_t rank) : m_s(std::move(s)), m_rank(rank) {}
  std::size_t rank() const { return m_rank; }
  std::size_t size() const { return m_s->ranks; }
  std::vector<std::string> gather(std::string& bytes) const
  {
    m_s->slots[m_rank] = std::move(bytes);
    barrier();
    std::vector<std::string> out;
    if(m_rank == 0) out.swap(m_s->slots);
    barrier();
    if(m_rank == 0) m_s->slots.resize(out.size());
    barrier();
    return out;
  }
  void broadcast(std::string& bytes) const
  {
    if(m_rank == 0) m_s->broadcast = bytes;
    barrier();
    if(m_rank != 0) bytes = m_s->broadcast;
    barrier();
  }

private:
  void barrier() const
  {
    std::unique_lock<std::mutex> lock(m_s->mutex);
    const std::size_t g = m_s->generation;
    if(++m_s->arrived == m_s->ranks)
    {
      m_s->arrived = 0;
      ++m_s->generation;
      m_s->cv.notify_all();
    }
    else
      m_s->cv.wait(lock, [&] { return m_s->generation != g; });
  }
  std::shared_ptr<Shared> m_s;
  std::size_t m_rank;
};

// build_shape_index() on `ranks` threads playing the ranks; rank 0's index and report.
CGAL_bof::Shape_index build_on_ranks(const std::vector<CGAL_bof::Index_source>& sources, const CGAL_bof::Index_build_options& o,
                                     std::size_t ranks, CGAL_bof::Index_build_report& report)
{
  auto shared = std::make_shared<Thread_group_communicator::Shared>(ranks);
  std::vector<CGAL_bof::Shape_index> out(ranks);
  std::vector<CGAL_bof::Index_build_report> reports(ranks);
  std::vector<std::string> errors(ranks);
  std::vector<std::thread> threads;
  for(std::size_t r = 0; r < ranks; ++r)
    threads.emplace_back([&, r] {
      try
      {
        out[r] = CGAL_bof::build_shape_index(sources, o, &reports[r], Thread_group_communicator(shared, r));
      }
      catch(const std::exception& e)
      {
        errors[r] = e.what();
      }
    });
  for(auto& t : threads) t.join();
  for(std::size_t r = 0; r < ranks; ++r)
  {
    if(!errors[r].empty()) throw CGAL_bof::Invalid_input("rank " + std::to_string(r), errors[r]);
    if(r > 0) EXPECT_EQ(out[r].size(), 0u) << "only rank 0 returns the index";
  }
  report = reports[0];
  return std::move(out[0]);
}

// The meshes of shrec10_subset25 as sources (named and labelled as `bof index` names them).
std::vector<CGAL_bof::Index_source> subset_sources()
{
  std::vector<CGAL_bof::Index_source> out;
  const CGAL_bof::Dataset ds = CGAL_bof::read_dataset(bof_test::data_dir() + "/shrec10_subset25");
  const std::vector<std::string> labels = ds.class_labels();
  for(std::size_t i = 0; i < ds.number_of_models(); ++i)
    out.push_back({ds.models[i].mesh_file, fs::path(ds.models[i].mesh_file).stem().string(), labels[i]});
  return out;
}

std::string saved_bytes(const CGAL_bof::Shape_index& index, const std::string& name)
{
  const fs::path f = fs::temp_directory_path() / ("cgal_bof_test_index_" + name + ".bofidx");
  index.save(f.string());
  return read_bytes(f);
}

} // namespace

TEST(BuildShapeIndex, TheTrainingSampleIsSeededSortedWithoutRepeatsAndTheWholeCollectionWhenSmall)
{
  namespace bi = CGAL_bof::internal::build_index;
  const std::vector<std::size_t> a = bi::training_sample(1000, 50, 7), b = bi::training_sample(1000, 50, 7), c = bi::training_sample(1000, 50, 8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  ASSERT_EQ(a.size(), 50u);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_EQ(std::adjacent_find(a.begin(), a.end()), a.end());
  EXPECT_LT(a.back(), 1000u);
  EXPECT_GT(a.back() - a.front(), 500u) << "drawn over the whole collection, not its start";
  for(std::size_t count : {std::size_t(0), std::size_t(20), std::size_t(25)})
  {
    const std::vector<std::size_t> all = bi::training_sample(20, count, 3);
    ASSERT_EQ(all.size(), 20u);
    for(std::size_t i = 0; i < 20; ++i) EXPECT_EQ(all[i], i);
  }
}

TEST(BuildShapeIndex, WithTheWholeCollectionAsSampleItIsShapeIndexBuildOfTheSameDescriptions)
{
  NEED_DATA();
  // the ten models of index_of_all_methods(), as files
  std::vector<CGAL_bof::Index_source> sources;
  for(const auto& s : subset_sources())
    for(const auto& d : collection().descriptions)
      if(d.name == s.name) sources.push_back(s);
  ASSERT_EQ(sources.size(), collection().descriptions.size());
  std::sort(sources.begin(), sources.end(), [&](const auto& a, const auto& b) {
    auto pos = [&](const std::string& n) {
      for(std::size_t i = 0; i < collection().descriptions.size(); ++i)
        if(collection().descriptions[i].name == n) return i;
      return std::size_t(0);
    };
    return pos(a.name) < pos(b.name);
  });
  CGAL_bof::Index_build_options o;
  o.methods = {"bof:dp=0", "shapedna"};
  o.seed = 5;
  o.number_of_threads = 2;
  o.train_sample = 0;
  CGAL_bof::Index_build_report rep;
  const CGAL_bof::Shape_index built = CGAL_bof::build_shape_index(sources, o, &rep);
  EXPECT_EQ(rep.trained_on, sources.size());
  EXPECT_EQ(rep.indexed, sources.size());
  EXPECT_TRUE(rep.failures.empty());
  const CGAL_bof::Shape_index& reference = index_of_all_methods();
  for(const std::string& spec : o.methods)
  {
    const std::size_t m = built.find_method(spec), r = reference.find_method(spec);
    ASSERT_LT(m, built.number_of_methods());
    const std::size_t D = built.encoder(m).dimension();
    for(std::size_t i = 0; i < built.size(); ++i)
      EXPECT_TRUE(std::equal(built.vector(m, i), built.vector(m, i) + D, reference.vector(r, i))) << spec << ", model " << i;
  }
  EXPECT_EQ(built.labels(), reference.labels());
}

TEST(BuildShapeIndex, ThreeRanksGiveTheIndexOfOneByteForByteAndTheSampleBoundsTraining)
{
  NEED_DATA();
  const std::vector<CGAL_bof::Index_source> sources = subset_sources();
  CGAL_bof::Index_build_options o;
  o.methods = {"bof:dp=0", "shapedna"};
  o.seed = 3;
  o.train_sample = 8;
  o.number_of_threads = 2;
  CGAL_bof::Index_build_report one, three;
  const CGAL_bof::Shape_index a = CGAL_bof::build_shape_index(sources, o, &one);
  o.number_of_threads = 1;
  const CGAL_bof::Shape_index b = build_on_ranks(sources, o, 3, three);
  EXPECT_EQ(saved_bytes(a, "one_rank"), saved_bytes(b, "three_ranks"));
  EXPECT_EQ(one.sample, 8u);
  EXPECT_EQ(one.trained_on, 8u);
  EXPECT_EQ(one.indexed, sources.size());
  EXPECT_EQ(three.ranks, 3u);
  EXPECT_EQ(three.indexed, sources.size());
  // a model outside the sample is encoded as a model never seen: its own nearest neighbour
  const std::vector<std::size_t> sample = CGAL_bof::internal::build_index::training_sample(sources.size(), 8, 3);
  std::size_t outside = 0;
  while(std::binary_search(sample.begin(), sample.end(), outside)) ++outside;
  const CGAL_bof::Shape_description d = CGAL_bof::describe_shape_file(sources[outside].file);
  const auto top = a.query(d, 1, 0);
  ASSERT_EQ(top.size(), 1u);
  EXPECT_EQ(top[0].index, outside);
  EXPECT_EQ(top[0].distance, 0.0);
}

TEST(BuildShapeIndex, AnUnusableMeshIsLeftOutAndNamedTheOthersAreIndexedAndTheCacheResumesTheRun)
{
  NEED_DATA();
  const fs::path dir = temp_dir("build_bad");
  std::vector<CGAL_bof::Index_source> sources;
  const std::vector<CGAL_bof::Index_source> all = subset_sources();
  for(std::size_t i = 0; i < 5; ++i) sources.push_back(all[i * 5]);
  write_bytes(dir / "broken.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n");
  write_bytes(dir / "flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  sources.insert(sources.begin() + 1, CGAL_bof::Index_source{(dir / "broken.off").string(), "broken", ""});
  sources.push_back({(dir / "flat.off").string(), "flat", ""});
  CGAL_bof::Index_build_options o;
  o.methods = {"shapedna"};
  o.train_sample = 3;
  o.number_of_threads = 2;
  o.cache = (dir / "cache").string();
  for(std::size_t ranks : {std::size_t(1), std::size_t(2)})
  {
    CGAL_bof::Index_build_report rep;
    const CGAL_bof::Shape_index index = build_on_ranks(sources, o, ranks, rep);
    EXPECT_EQ(index.size(), 5u);
    EXPECT_EQ(rep.indexed, 5u);
    ASSERT_EQ(rep.failures.size(), 2u);
    EXPECT_EQ(rep.failures[0].source, 1u);
    EXPECT_NE(rep.failures[0].reason.find("broken.off"), std::string::npos) << rep.failures[0].reason;
    EXPECT_EQ(rep.failures[1].file, (dir / "flat.off").string());
    EXPECT_NE(rep.failures[1].reason.find("flat.off"), std::string::npos) << rep.failures[1].reason;
    for(std::size_t i = 0; i < index.size(); ++i) EXPECT_NE(index.names()[i], "broken");
    // the first run computed every description, the second (two ranks) read them all
    EXPECT_EQ(rep.cache_reads, ranks == 1 ? 0u : 5u);
  }
  // nothing to train on: an error on every rank
  o.train_sample = 0;
  const std::vector<CGAL_bof::Index_source> bad(sources.begin() + 1, sources.begin() + 2);
  CGAL_bof::Index_build_report rep;
  bof_test::expect_invalid_input([&] { build_on_ranks(bad, o, 2, rep); }, {"no model of the training sample"});
  o.methods = {"no-such-method"};
  bof_test::expect_invalid_input([&] { build_on_ranks(sources, o, 2, rep); }, {"no-such-method"});
}

TEST(ShapeIndex, VersionOneFilesAreReadAndDescriptionOptionsAndSearchStructuresAreSaved)
{
  NEED_DATA();
  CGAL_bof::Shape_index index = index_of_all_methods();
  index.set_description_options(CGAL_bof::Description_options{700});
  index.set_search_structure(1, "user-kind", std::string("\0\1\2", 3));
  const std::string bytes = saved_bytes(index, "v2");
  const fs::path f = fs::temp_directory_path() / "cgal_bof_test_index_v2.bofidx";
  const CGAL_bof::Shape_index back = CGAL_bof::Shape_index::load(f.string());
  EXPECT_EQ(back.description_options().target_vertices, 700u);
  EXPECT_EQ(back.search_structure_kind(0), "");
  EXPECT_EQ(back.search_structure_kind(1), "user-kind");
  EXPECT_EQ(back.search_structure(1), std::string("\0\1\2", 3));
  // the same file in format 1: without the DESC and SRCH sections
  std::string v1 = bytes.substr(0, 16);
  v1[8] = 1;
  for(std::size_t at = 16; at < bytes.size();)
  {
    std::uint64_t n = 0;
    std::memcpy(&n, bytes.data() + at + 4, 8);
    const std::string tag = bytes.substr(at, 4);
    if(tag != "DESC" && tag != "SRCH") v1 += bytes.substr(at, 20 + n);
    at += 20 + n;
  }
  const fs::path g = fs::temp_directory_path() / "cgal_bof_test_index_v1.bofidx";
  write_bytes(g, v1);
  const CGAL_bof::Shape_index old = CGAL_bof::Shape_index::load(g.string());
  EXPECT_EQ(old.size(), index.size());
  EXPECT_EQ(old.description_options().target_vertices, 0u);
  for(std::size_t m = 0; m < old.number_of_methods(); ++m)
  {
    EXPECT_EQ(old.search_structure_kind(m), "");
    const std::size_t D = old.encoder(m).dimension();
    EXPECT_TRUE(std::equal(old.vector(m, 3), old.vector(m, 3) + D, index.vector(m, 3)));
  }
  // an index assembled from parts checks them
  std::vector<std::shared_ptr<const CGAL_bof::Shape_encoder>> enc{std::make_shared<Curve_count_encoder>(2.0)};
  bof_test::expect_invalid_input([&] { CGAL_bof::Shape_index(enc, {{1.f, 2.f, 3.f}}, {"a", "b"}); }, {"3 values for 2 models"});
  bof_test::expect_invalid_input([&] { CGAL_bof::Shape_index(enc, {{1.f, NAN}}, {"a", "b"}); }, {"not finite"});
  EXPECT_EQ(CGAL_bof::Shape_index(enc, {{1.f, 2.f}}, {"a", "b"}).labels().size(), 2u);
}

#if CGAL_BOF_HAS_FAISS
namespace {

// An index of N clustered random vectors of dimension D under `metric` (a method that only has
// vectors: it encodes nothing).
class Vectors_only_encoder : public CGAL_bof::Shape_encoder
{
public:
  Vectors_only_encoder(std::size_t D, CGAL_bof::Vector_metric metric) : m_D(D), m_metric(metric) {}
  std::string method() const override { return "vectors"; }
  std::string specification() const override { return "vectors"; }
  CGAL_bof::Vector_metric metric() const override { return m_metric; }
  std::size_t dimension() const override { return m_D; }
  bool needs_curves() const override { return false; }
  std::vector<float> encode(const CGAL_bof::Shape_description&) const override { return std::vector<float>(m_D, 0.f); }
  void write(CGAL_bof::internal::Byte_writer& w) const override
  {
    w.put(std::uint64_t(m_D));
    w.put(std::uint32_t(m_metric));
  }
  static void register_method()
  {
    CGAL_bof::Method_entry e;
    e.train = [](const std::vector<const CGAL_bof::Shape_description*>&, const std::string&, const CGAL_bof::Training_options&)
        -> std::shared_ptr<const CGAL_bof::Shape_encoder> { throw CGAL_bof::Invalid_input("vectors", "not trainable"); };
    e.read = [](CGAL_bof::internal::Byte_reader& r, std::string& why) -> std::shared_ptr<const CGAL_bof::Shape_encoder> {
      std::uint64_t D = 0;
      std::uint32_t metric = 0;
      if(!r.get(D) || !r.get(metric) || metric > 1) return (why = "bad state"), nullptr;
      return std::make_shared<Vectors_only_encoder>(std::size_t(D), CGAL_bof::Vector_metric(metric));
    };
    e.summary = "test vectors";
    CGAL_bof::Method_registry::instance().add("vectors", e);
  }

private:
  std::size_t m_D;
  CGAL_bof::Vector_metric m_metric;
};

std::vector<float> clustered_vectors(std::size_t N, std::size_t D, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.f, 1.f);
  std::vector<float> centres(40 * D), out(N * D);
  for(float& c : centres) c = 4.f * g(rng);
  for(std::size_t i = 0; i < N; ++i)
    for(std::size_t j = 0; j < D; ++j) out[i * D + j] = centres[(i % 40) * D + j] + g(rng);
  return out;
}

CGAL_bof::Shape_index vector_index(std::size_t N, std::size_t D, CGAL_bof::Vector_metric metric)
{
  std::vector<std::string> names(N);
  for(std::size_t i = 0; i < N; ++i) names[i] = "v" + std::to_string(i);
  return CGAL_bof::Shape_index({std::make_shared<Vectors_only_encoder>(D, metric)}, {clustered_vectors(N, D, 1)}, names);
}

} // namespace

TEST(HnswSearch, AtLargeEfSearchTheTopTenIsExactSearchsAndRecallIsHighAtTheDefault)
{
  for(CGAL_bof::Vector_metric metric : {CGAL_bof::Vector_metric::L1, CGAL_bof::Vector_metric::L2})
  {
    const std::size_t N = 3000, D = 48;
    const CGAL_bof::Shape_index index = vector_index(N, D, metric);
    const CGAL_bof::Hnsw_search h = CGAL_bof::Hnsw_search::build(index, 0);
    EXPECT_EQ(h.size(), N);
    const std::vector<float> queries = clustered_vectors(100, D, 2);
    std::size_t found = 0;
    for(std::size_t q = 0; q < 100; ++q)
    {
      const std::vector<float> x(queries.begin() + std::ptrdiff_t(q * D), queries.begin() + std::ptrdiff_t((q + 1) * D));
      const auto exact = index.query_vector(x, 10, 0, 1);
      const auto wide = h.query_vector(index, 0, x, 10, N);
      ASSERT_EQ(wide.size(), 10u);
      for(std::size_t j = 0; j < 10; ++j)
      {
        EXPECT_EQ(wide[j].index, exact[j].index) << "query " << q << ", rank " << j;
        EXPECT_EQ(wide[j].distance, exact[j].distance);
      }
      const auto fast = h.query_vector(index, 0, x, 10);
      for(const auto& a : fast)
        for(const auto& e : exact) found += a.index == e.index;
    }
    // a hard case (40 clusters of 75 points with noise of the clusters' spread in 48 dimensions):
    // 0.94 at the default efSearch here; a broken graph or metric gives far less
    EXPECT_GE(found, 900u) << "recall@10 at the default efSearch: " << found / 1000.0;
  }
}

TEST(HnswSearch, TheGraphIsDeterministicKeptWithTheIndexAndExtendedByAddedModels)
{
  const std::size_t N = 800, D = 16;
  CGAL_bof::Shape_index index = vector_index(N, D, CGAL_bof::Vector_metric::L1);
  const std::string a = CGAL_bof::Hnsw_search::build(index, 0).bytes(), b = CGAL_bof::Hnsw_search::build(index, 0).bytes();
  EXPECT_EQ(a, b) << "the same vectors give the same graph";
  index.set_search_structure(0, CGAL_bof::Hnsw_search::kind, a);
  Vectors_only_encoder::register_method();
  const std::string saved = saved_bytes(index, "hnsw");
  const CGAL_bof::Shape_index back = CGAL_bof::Shape_index::load((fs::temp_directory_path() / "cgal_bof_test_index_hnsw.bofidx").string());
  EXPECT_EQ(CGAL_bof::Hnsw_search::from_index(back, 0).bytes(), a);
  // an index grown without its graph: the graph inserts the new models when read
  std::vector<float> grown(index.vector(0, 0), index.vector(0, 0) + N * D);
  std::vector<std::string> names = index.names();
  for(std::size_t i = 0; i < 50; ++i)
  {
    for(std::size_t j = 0; j < D; ++j) grown.push_back(100.f + float(i) + float(j));
    names.push_back("new" + std::to_string(i));
  }
  CGAL_bof::Shape_index bigger({std::make_shared<Vectors_only_encoder>(D, CGAL_bof::Vector_metric::L1)}, {grown}, names);
  bigger.set_search_structure(0, CGAL_bof::Hnsw_search::kind, a);
  const CGAL_bof::Hnsw_search h = CGAL_bof::Hnsw_search::from_index(bigger, 0);
  EXPECT_EQ(h.size(), N + 50);
  const std::vector<float> x(bigger.vector(0, N + 7), bigger.vector(0, N + 7) + D);
  EXPECT_EQ(h.query_vector(bigger, 0, x, 1)[0].name, "new7");
  // errors: no graph, another kind, damaged bytes, a vector of another length
  bof_test::expect_invalid_input([&] { CGAL_bof::Hnsw_search::from_index(vector_index(10, D, CGAL_bof::Vector_metric::L1), 0); }, {"no faiss-hnsw"});
  bigger.set_search_structure(0, CGAL_bof::Hnsw_search::kind, a.substr(0, a.size() / 2));
  bof_test::expect_invalid_input([&] { CGAL_bof::Hnsw_search::from_index(bigger, 0); }, {"HNSW graph cannot be read"});
  bof_test::expect_invalid_input([&] { h.query_vector(index, 0, std::vector<float>(3, 0.f), 1); }, {"3 values"});
}
#endif
