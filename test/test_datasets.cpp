// Dataset folders: .cla / classes.csv readers and writers, the id -> mesh rule, and clear errors.
#include <CGAL_bof/Datasets/read_classification.h>
#include <CGAL_bof/Datasets/read_dataset.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Same rules as test/include/test_meshes.h (not included: it pulls CGAL's mesh processing headers,
// which this test does not need).
std::string data_dir()
{
  if(const char* d = std::getenv("BOF_DATA_DIR")) return d;
#ifdef BOF_DATA_DIR_DEFAULT
  return BOF_DATA_DIR_DEFAULT;
#else
  return "../shared/data";
#endif
}

fs::path scratch_root()
{
#ifdef BOF_BINARY_DIR
  return fs::path(BOF_BINARY_DIR) / "test_scratch" / "datasets";
#else
  return fs::path("test_scratch") / "datasets";
#endif
}

void write_text(const fs::path& file, const std::string& text)
{
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
}

const char* tiny_off = "OFF\n4 4 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";

// A fresh dataset folder `name` with meshes/<stem>.off for every stem.
fs::path make_folder(const std::string& name, const std::vector<std::string>& stems)
{
  const fs::path dir = scratch_root() / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "meshes");
  for(const std::string& s : stems) write_text(dir / "meshes" / (s + ".off"), tiny_off);
  return dir;
}

const char* good_cla = "PSB 1\n2 4\n\ncats 0 2\n1\n2\n\ndogs 0 2\n10\n3\n";

// Expects read_dataset(folder, cla) to throw Invalid_input whose message contains every needle.
void expect_invalid(const fs::path& folder, const std::string& cla, const std::vector<std::string>& needles)
{
  try
  {
    CGAL_bof::read_dataset(folder.string(), cla);
    ADD_FAILURE() << "expected Invalid_input for " << folder << " " << cla;
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    const std::string what = e.what();
    for(const std::string& n : needles) EXPECT_NE(what.find(n), std::string::npos) << "missing '" << n << "' in: " << what;
  }
}

// A malformed .cla in a folder whose meshes are T1 T2 T3 T10: the error names the file and the line.
void expect_bad_cla(const std::string& name, const std::string& cla_text, const std::vector<std::string>& needles)
{
  const fs::path dir = make_folder(name, {"T1", "T2", "T3", "T10"});
  write_text(dir / (name + ".cla"), cla_text);
  std::vector<std::string> all = needles;
  all.push_back(name + ".cla");
  expect_invalid(dir, "", all);
}

} // namespace

// =============================================================================================
// The three real folders
// =============================================================================================

TEST(RealDatasets, Shrec10Subset25Has25ModelsIn5Classes)
{
  const std::string dir = data_dir() + "/shrec10_subset25";
  if(!fs::is_directory(dir)) GTEST_SKIP() << "data not found: " << dir << " (set BOF_DATA_DIR)";
  const CGAL_bof::Dataset d = CGAL_bof::read_dataset(dir);
  EXPECT_EQ(d.name, "shrec10_subset25");
  EXPECT_EQ(fs::path(d.classification_file).filename(), "shrec10_subset25.cla");
  EXPECT_EQ(d.number_of_models(), 25u);
  EXPECT_EQ(d.number_of_classes(), 5u);
  EXPECT_EQ(d.class_names[0], "ants");
  EXPECT_EQ(d.models[0].id, "8");
  EXPECT_EQ(d.models[0].name, "T8");
  EXPECT_EQ(fs::path(d.models[0].mesh_file).filename(), "T8.off");
  EXPECT_TRUE(fs::is_regular_file(d.models[0].mesh_file));
  for(std::size_t s : d.class_sizes()) EXPECT_EQ(s, 5u);
  EXPECT_EQ(d.class_labels()[5], "humans");
  // classes.csv of the same folder gives the same models in the same order
  const CGAL_bof::Dataset c = CGAL_bof::read_dataset(dir, "classes.csv");
  ASSERT_EQ(c.number_of_models(), 25u);
  for(std::size_t i = 0; i < 25; ++i)
  {
    EXPECT_EQ(c.models[i].mesh_file, d.models[i].mesh_file);
    EXPECT_EQ(c.class_labels()[i], d.class_labels()[i]);
  }
}

TEST(RealDatasets, Shrec10NonrigidHas200ModelsIn10ClassesInClaOrder)
{
  const std::string dir = data_dir() + "/shrec10_nonrigid";
  if(!fs::is_directory(dir)) GTEST_SKIP() << "data not found: " << dir << " (set BOF_DATA_DIR)";
  // three .cla files: the one named after the folder is chosen
  const CGAL_bof::Dataset d = CGAL_bof::read_dataset(dir);
  EXPECT_EQ(fs::path(d.classification_file).filename(), "shrec10_nonrigid.cla");
  EXPECT_EQ(d.number_of_models(), 200u);
  EXPECT_EQ(d.number_of_classes(), 10u);
  for(std::size_t s : d.class_sizes()) EXPECT_EQ(s, 20u);
  // .cla order, not id order: ants are listed 8, 146, 148, ...
  EXPECT_EQ(d.models[0].name, "T8");
  EXPECT_EQ(d.models[1].name, "T146");
  EXPECT_EQ(d.models[2].name, "T148");
  EXPECT_EQ(d.models[20].class_index, 1u);
  EXPECT_EQ(d.find_model("146"), 1u);
  EXPECT_EQ(d.find_model("T146"), 1u);
  // an explicit .cla, relative to the folder
  const CGAL_bof::Dataset s = CGAL_bof::read_dataset(dir, "subset25.cla");
  EXPECT_EQ(s.number_of_models(), 25u);
  EXPECT_EQ(s.number_of_classes(), 5u);
  // classes.csv is sorted by id: models are grouped class by class in order of first appearance
  const CGAL_bof::Dataset c = CGAL_bof::read_dataset(dir, dir + "/classes.csv");
  EXPECT_EQ(c.number_of_models(), 200u);
  EXPECT_EQ(c.class_names[0], "humans"); // T0
  EXPECT_EQ(c.models[0].name, "T0");
  const std::vector<std::size_t> idx = c.class_indices();
  EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
}

TEST(RealDatasets, McgillHas457ModelsIn19ClassesAnd255Articulated)
{
  const std::string dir = data_dir() + "/mcgill_3dsb";
  if(!fs::is_directory(dir)) GTEST_SKIP() << "data not found: " << dir << " (set BOF_DATA_DIR)";
  const CGAL_bof::Dataset d = CGAL_bof::read_dataset(dir);
  EXPECT_EQ(fs::path(d.classification_file).filename(), "mcgill_3dsb.cla");
  EXPECT_EQ(d.number_of_models(), 457u);
  EXPECT_EQ(d.number_of_classes(), 19u);
  EXPECT_EQ(d.models[0].name, "b0");
  EXPECT_EQ(d.class_names.back(), "Tables");
  const CGAL_bof::Dataset a = CGAL_bof::read_dataset(dir, "mcgill_articulated.cla");
  EXPECT_EQ(a.number_of_models(), 255u);
  EXPECT_EQ(a.number_of_classes(), 10u);
  EXPECT_EQ(a.class_names[9], "Teddy-bears");
  // the original file has an extra blank line: still valid
  EXPECT_EQ(CGAL_bof::read_dataset(dir, "original_test_full.cla").number_of_models(), 457u);
}

// =============================================================================================
// Folder-level errors
// =============================================================================================

TEST(DatasetErrors, MissingFolderIsAClearError)
{
  const fs::path dir = scratch_root() / "does_not_exist";
  fs::remove_all(dir);
  expect_invalid(dir, "", {dir.string(), "does not exist"});
}

TEST(DatasetErrors, FolderWithoutMeshesIsAClearError)
{
  const fs::path dir = scratch_root() / "no_meshes";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_text(dir / "no_meshes.cla", good_cla);
  expect_invalid(dir, "", {"meshes/"});
}

TEST(DatasetErrors, MissingClassificationIsAClearError)
{
  const fs::path dir = make_folder("no_cla", {"T1"});
  expect_invalid(dir, "", {"no classification file", ".cla", "classes.csv"});
  expect_invalid(dir, "other.cla", {"other.cla", "does not exist"});
}

TEST(DatasetErrors, SeveralClaFilesNeedAnExplicitChoice)
{
  const fs::path dir = make_folder("several_cla", {"T1", "T2", "T3", "T10"});
  write_text(dir / "a.cla", good_cla);
  write_text(dir / "b.cla", good_cla);
  expect_invalid(dir, "", {"several .cla files", "a.cla", "b.cla", "--cla"});
  EXPECT_EQ(CGAL_bof::read_dataset(dir.string(), "b.cla").number_of_models(), 4u);
  EXPECT_EQ(CGAL_bof::read_dataset(dir.string(), (dir / "a.cla").string()).number_of_models(), 4u);
  // a single .cla file is chosen whatever its name
  fs::remove(dir / "b.cla");
  EXPECT_EQ(CGAL_bof::read_dataset(dir.string()).classification_file, (dir / "a.cla").string());
}

TEST(DatasetErrors, IdWithoutMeshNamesTheIdAndTheLine)
{
  const fs::path dir = make_folder("missing_mesh", {"T1", "T2", "T10"});
  write_text(dir / "missing_mesh.cla", good_cla); // id 3 (line 10) has no mesh
  expect_invalid(dir, "", {"missing_mesh.cla", "line 10", "'3'", "dogs", "no mesh file"});
}

TEST(DatasetErrors, AmbiguousAndSharedMeshesAreErrors)
{
  {
    const fs::path dir = make_folder("ambiguous", {"T1", "b1", "T2", "T3", "T10"});
    write_text(dir / "ambiguous.cla", good_cla);
    expect_invalid(dir, "", {"'1'", "several mesh files", "T1.off", "b1.off"});
  }
  {
    // ids "1" and "T1" both name T1.off
    const fs::path dir = make_folder("shared", {"T1", "T2"});
    write_text(dir / "shared.cla", "PSB 1\n1 3\nc 0 3\n1\nT1\n2\n");
    expect_invalid(dir, "", {"both map to T1.off", "line 4"});
  }
}

// =============================================================================================
// The id -> mesh rule
// =============================================================================================

TEST(DatasetMapping, IdMapsToEqualStemOrNonDigitPrefixPlusId)
{
  // 1 -> T1, 2 -> x-2 (non-digit prefix), 12 -> 12 (equal stem wins over T12), 3 -> b3;
  // T112 does not match id 12 (its prefix has a digit).
  const fs::path dir = make_folder("mapping", {"T1", "x-2", "12", "T12", "b3", "T112", "unused"});
  write_text(dir / "mapping.cla", "PSB 1\n1 4\nall 0 4\n1\n2\n12\n3\n");
  const CGAL_bof::Dataset d = CGAL_bof::read_dataset(dir.string());
  ASSERT_EQ(d.number_of_models(), 4u);
  EXPECT_EQ(d.models[0].name, "T1");
  EXPECT_EQ(d.models[1].name, "x-2");
  EXPECT_EQ(d.models[2].name, "12");
  EXPECT_EQ(d.models[3].name, "b3");
  // 112 is not found through T112 + "12": id "112" maps to T112, id "0112" to nothing
  write_text(dir / "mapping.cla", "PSB 1\n1 2\nall 0 2\n112\n0112\n");
  expect_invalid(dir, "", {"'0112'", "line 5"});
}

TEST(DatasetMapping, OtherMeshExtensionsAreFound)
{
  const fs::path dir = make_folder("extensions", {});
  write_text(dir / "meshes" / "m1.PLY", "ply");
  write_text(dir / "meshes" / "m2.obj", "v");
  write_text(dir / "meshes" / "notes.txt", "not a mesh");
  write_text(dir / "extensions.cla", "PSB 1\n1 2\nall 0 2\n1\n2\n");
  const CGAL_bof::Dataset d = CGAL_bof::read_dataset(dir.string());
  EXPECT_EQ(fs::path(d.models[0].mesh_file).filename(), "m1.PLY");
  EXPECT_EQ(fs::path(d.models[1].mesh_file).filename(), "m2.obj");
}

// =============================================================================================
// Malformed .cla files: the message names the file and the line
// =============================================================================================

TEST(ClaErrors, BadHeaderGivesLineNumber)
{
  expect_bad_cla("bad_header", "PBS 1\n2 4\n", {"line 1", "PSB 1"});
  expect_bad_cla("bad_format", "\nPSB 3\n2 4\n", {"line 2", "format"});
  expect_bad_cla("bad_counts", "PSB 1\n2 four\n", {"line 2", "numClasses numModels"});
  expect_bad_cla("empty_file", "", {"empty"});
}

TEST(ClaErrors, NonNumericCountGivesLineNumber)
{
  expect_bad_cla("non_numeric", "PSB 1\n2 4\n\ncats 0 two\n1\n2\n", {"line 4", "'two'", "not a non-negative integer"});
  expect_bad_cla("negative", "PSB 1\n2 4\n\ncats 0 -2\n1\n2\n", {"line 4", "'-2'"});
}

TEST(ClaErrors, FewerIdsThanAnnouncedGivesLineNumber)
{
  // cats announces 3 but the next class line comes after 2 ids
  expect_bad_cla("fewer_ids", "PSB 1\n2 4\n\ncats 0 3\n1\n2\ndogs 0 1\n10\n",
                 {"line 7", "class 'cats' (line 4) announces 3 models but lists only 2"});
  // end of file inside the last class
  expect_bad_cla("fewer_at_end", "PSB 1\n2 4\n\ncats 0 2\n1\n2\n\ndogs 0 2\n10\n", {"end of file", "'dogs'", "only 1"});
}

TEST(ClaErrors, MoreIdsThanAnnouncedGivesLineNumber)
{
  expect_bad_cla("more_ids", "PSB 1\n2 4\n\ncats 0 1\n1\n2\ndogs 0 2\n10\n3\n", {"line 6", "'cats'", "lists more"});
  // the last class lists more than it says and the header's total is exceeded
  expect_bad_cla("more_models", "PSB 1\n2 4\n\ncats 0 2\n1\n2\n\ndogs 0 3\n10\n3\n7\n",
                 {"line 11", "announces 4 models"});
  expect_bad_cla("more_after_last", "PSB 1\n2 4\n\ncats 0 2\n1\n2\n\ndogs 0 2\n10\n3\n7\n", {"line 11", "after the last class"});
}

TEST(ClaErrors, ClassAndModelCountsMustMatchTheHeader)
{
  expect_bad_cla("more_classes", "PSB 1\n1 2\n\ncats 0 2\n1\n2\n\ndogs 0 2\n10\n3\n",
                 {"line 8", "announces 1 class,"});
  expect_bad_cla("fewer_classes", "PSB 1\n3 4\n\ncats 0 2\n1\n2\n\ndogs 0 2\n10\n3\n",
                 {"end of file", "announces 3 classes", "defines 2"});
  expect_bad_cla("fewer_models", "PSB 1\n2 5\n\ncats 0 2\n1\n2\n\ndogs 0 2\n10\n3\n",
                 {"announces 5 models", "list 4"});
}

TEST(ClaErrors, EmptyClassIsAnError)
{
  expect_bad_cla("empty_class", "PSB 1\n3 4\n\ncats 0 2\n1\n2\n\nbirds 0 0\n\ndogs 0 2\n10\n3\n",
                 {"line 8", "'birds'", "empty"});
}

TEST(ClaErrors, DuplicatedIdAndClassAreErrors)
{
  expect_bad_cla("duplicate_id", "PSB 1\n2 4\n\ncats 0 2\n1\n2\n\ndogs 0 2\n10\n1\n",
                 {"line 10", "'1'", "already listed at line 5", "'cats'"});
  expect_bad_cla("duplicate_class", "PSB 1\n2 4\n\ncats 0 2\n1\n2\n\ncats 0 2\n10\n3\n",
                 {"line 8", "already defined at line 4"});
  expect_bad_cla("undefined_parent", "PSB 1\n2 4\n\ncats animals 2\n1\n2\n\ndogs 0 2\n10\n3\n",
                 {"line 4", "'animals'", "not a class defined above"});
  expect_bad_cla("two_fields", "PSB 1\n2 4\n\ncats 2\n1\n2\n\ndogs 0 2\n10\n3\n", {"line 4", "3 fields"});
  expect_bad_cla("two_ids_on_a_line", "PSB 1\n2 4\n\ncats 0 2\n1 2\n\ndogs 0 2\n10\n3\n", {"line 5", "one model id per line"});
}

TEST(ClaFormat, BlankLinesCrlfAndParentsAreAccepted)
{
  const fs::path dir = make_folder("crlf", {"T1", "T2", "T3", "T10"});
  write_text(dir / "crlf.cla", "\xEF\xBB\xBFPSB 1\r\n2 4\r\n\r\n\r\ncats 0 2\r\n1\r\n\r\n2\r\n  dogs\tcats 2  \r\n10\r\n3");
  const CGAL_bof::Dataset d = CGAL_bof::read_dataset(dir.string());
  EXPECT_EQ(d.number_of_models(), 4u);
  EXPECT_EQ(d.class_names[1], "dogs");
  const CGAL_bof::Classification c = CGAL_bof::read_cla((dir / "crlf.cla").string());
  EXPECT_EQ(c.classes[1].parent, "cats");
  EXPECT_EQ(c.classes[1].line, 9u);
  EXPECT_EQ(c.classes[1].model_lines[1], 11u);
}

// =============================================================================================
// classes.csv
// =============================================================================================

TEST(ClassesCsv, IsReadWhenThereIsNoCla)
{
  const fs::path dir = make_folder("csv_only", {"T1", "T2", "T3", "T10"});
  write_text(dir / "classes.csv", "model,class,group\nT10,dogs,a\nT1,cats,a\n\"T3\", dogs ,b\nT2,cats,b\n");
  const CGAL_bof::Dataset d = CGAL_bof::read_dataset(dir.string());
  EXPECT_EQ(fs::path(d.classification_file).filename(), "classes.csv");
  ASSERT_EQ(d.number_of_models(), 4u);
  ASSERT_EQ(d.class_names.size(), 2u);
  EXPECT_EQ(d.class_names[0], "dogs"); // order of first appearance
  // grouped class by class: dogs T10 T3, then cats T1 T2
  EXPECT_EQ(d.models[0].name, "T10");
  EXPECT_EQ(d.models[1].name, "T3");
  EXPECT_EQ(d.models[2].name, "T1");
  EXPECT_EQ(d.models[3].name, "T2");
}

TEST(ClassesCsv, MalformedTablesGiveLineNumbers)
{
  const fs::path dir = make_folder("csv_bad", {"T1", "T2"});
  write_text(dir / "classes.csv", "name,label\nT1,cats\n");
  expect_invalid(dir, "", {"classes.csv", "line 1", "'model' and 'class'"});
  write_text(dir / "classes.csv", "model,class\nT1,cats\nT2\n");
  expect_invalid(dir, "", {"line 3", "1 fields"});
  write_text(dir / "classes.csv", "model,class\nT1,cats\n\nT1,dogs\n");
  expect_invalid(dir, "", {"line 4", "'T1'", "already listed at line 2"});
  write_text(dir / "classes.csv", "model,class\nT1,\n");
  expect_invalid(dir, "", {"line 2", "empty"});
  write_text(dir / "classes.csv", "model,class\nT3,cats\n");
  expect_invalid(dir, "", {"line 2", "'T3'", "no mesh file"});
}

// =============================================================================================
// Writers
// =============================================================================================

TEST(ClassificationWriters, ClaAndCsvRoundTrip)
{
  CGAL_bof::Classification c;
  c.add_class("four_legged", {"0", "1", "2"});
  c.add_class("snake", {"3", "4"});
  const fs::path dir = make_folder("written", {"m0", "m1", "m2", "m3", "m4"});
  CGAL_bof::write_cla((dir / "written.cla").string(), c);
  CGAL_bof::write_classes_csv((dir / "classes.csv").string(), c, "m");
  const CGAL_bof::Dataset d = CGAL_bof::read_dataset(dir.string());
  ASSERT_EQ(d.number_of_models(), 5u);
  EXPECT_EQ(d.class_names[1], "snake");
  EXPECT_EQ(d.models[3].name, "m3");
  const CGAL_bof::Dataset e = CGAL_bof::read_dataset(dir.string(), "classes.csv");
  ASSERT_EQ(e.number_of_models(), 5u);
  for(std::size_t i = 0; i < 5; ++i) EXPECT_EQ(e.models[i].mesh_file, d.models[i].mesh_file);
  // the dataset gives its classification back
  const CGAL_bof::Classification back = d.classification();
  ASSERT_EQ(back.classes.size(), 2u);
  EXPECT_EQ(back.classes[0].models, c.classes[0].models);
  std::ifstream in(dir / "written.cla");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "PSB 1");
}

TEST(ClassificationWriters, RejectUnwritableClassifications)
{
  const std::string file = (scratch_root() / "unwritable.cla").string();
  fs::create_directories(scratch_root());
  CGAL_bof::Classification empty_class;
  empty_class.add_class("a", {});
  EXPECT_THROW(CGAL_bof::write_cla(file, empty_class), CGAL_bof::Invalid_input);
  CGAL_bof::Classification spaces;
  spaces.add_class("two words", {"1"});
  EXPECT_THROW(CGAL_bof::write_cla(file, spaces), CGAL_bof::Invalid_input);
  CGAL_bof::Classification dup;
  dup.add_class("a", {"1"});
  dup.add_class("b", {"1"});
  EXPECT_THROW(CGAL_bof::write_cla(file, dup), CGAL_bof::Invalid_input);
  CGAL_bof::Classification comma;
  comma.add_class("a,b", {"1"});
  EXPECT_THROW(CGAL_bof::write_classes_csv(file, comma), CGAL_bof::Invalid_input);
}
