// The bof_benchmark command line (DESIGN.md §5): bad input is reported and never crashes it, and a
// normal run writes results.json with the keys of DESIGN.md and one PSB matrix per method.
//
// Each test runs the executable (BOF_BENCHMARK_EXE, set by test/CMakeLists.txt when the target
// bof_benchmark exists; the tests skip otherwise) on a tiny dataset written into a temporary
// folder: procedural meshes (spheres with two or four limbs, ~640 vertices), so that nothing
// depends on ../shared/data, except the last test, which links a few SHREC'10 meshes from there
// (skipped without the data). Set BOF_KEEP_TEST_FILES=1 to keep the temporary folders.
//
// This translation unit includes no CGAL header (compile time): it only writes files, runs a
// process and reads what it wrote.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_process.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// ------------------------------------------------------------------ JSON (nlohmann-json)

// Ordered, so that the tests see the keys in the order bof_benchmark wrote them. Lookups go
// through at(), which throws (a test failure naming the key) for a missing key.
typedef nlohmann::ordered_json Json;

std::vector<std::string> keys(const Json& j)
{
  std::vector<std::string> k;
  for(const auto& item : j.items()) k.push_back(item.key());
  return k;
}

std::string read_text(const fs::path& file)
{
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& file, const std::string& text)
{
  std::ofstream out(file, std::ios::binary);
  out << text;
}

// ------------------------------------------------------------------ procedural meshes

typedef std::array<double, 3> Point;
typedef std::array<std::size_t, 3> Triangle;

// Icosphere: the icosahedron subdivided `levels` times, projected on the unit sphere.
void icosphere(int levels, std::vector<Point>& pts, std::vector<Triangle>& tris)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  pts = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  tris = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
          {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
          {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for(int l = 0; l < levels; ++l)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      pts.push_back({(pts[a][0] + pts[b][0]) / 2, (pts[a][1] + pts[b][1]) / 2, (pts[a][2] + pts[b][2]) / 2});
      return mid[key] = pts.size() - 1;
    };
    std::vector<Triangle> next;
    for(const Triangle& f : tris)
    {
      const std::size_t a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    tris.swap(next);
  }
  for(Point& p : pts)
  {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for(double& x : p) x /= n;
  }
}

// A sphere with `limbs` limbs (radial bumps) in fixed directions, perturbed per model by `seed`:
// directions jittered, lengths within ±15%.
std::string limbed_sphere_off(int limbs, unsigned seed)
{
  static const double dirs[4][3] = {{1, 0, 0}, {-1, 0.1, 0}, {0, 1, 0.2}, {0.1, -0.3, -1}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::array<double, 3>> d(limbs);
  std::vector<double> len(limbs);
  for(int k = 0; k < limbs; ++k)
  {
    double n = 0;
    for(int c = 0; c < 3; ++c) { d[k][c] = dirs[k][c] + 0.1 * u(rng); n += d[k][c] * d[k][c]; }
    for(int c = 0; c < 3; ++c) d[k][c] /= std::sqrt(n);
    len[k] = 1.6 * (1.0 + 0.15 * u(rng));
  }
  std::vector<Point> pts;
  std::vector<Triangle> tris;
  icosphere(3, pts, tris);
  for(Point& p : pts)
  {
    double r = 1;
    for(int k = 0; k < limbs; ++k)
    {
      const double c = p[0] * d[k][0] + p[1] * d[k][1] + p[2] * d[k][2];
      if(c > 0.9) r += len[k] * std::sqrt((c - 0.9) / 0.1);
    }
    for(double& x : p) x *= r;
  }
  std::ostringstream s;
  s.precision(10);
  s << "OFF\n" << pts.size() << ' ' << tris.size() << " 0\n";
  for(const Point& p : pts) s << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(const Triangle& t : tris) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return s.str();
}

// A .cla file: classes in order, each with its ids.
std::string cla_text(const std::vector<std::pair<std::string, std::vector<std::string>>>& classes)
{
  std::size_t n = 0;
  for(const auto& c : classes) n += c.second.size();
  std::ostringstream s;
  s << "PSB 1\n" << classes.size() << ' ' << n << "\n";
  for(const auto& c : classes)
  {
    s << "\n" << c.first << " 0 " << c.second.size() << "\n";
    for(const std::string& id : c.second) s << id << "\n";
  }
  return s.str();
}

using bof_test::shell_quote;

bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// ------------------------------------------------------------------ the fixture

using bof_test::Run_result;

class BenchmarkCli : public ::testing::Test
{
protected:
  void SetUp() override
  {
#ifndef BOF_BENCHMARK_EXE
    GTEST_SKIP() << "BOF_BENCHMARK_EXE is not defined (bof_benchmark is not built in this configuration)";
#else
    exe_ = BOF_BENCHMARK_EXE;
    if(!fs::is_regular_file(exe_)) GTEST_SKIP() << "bof_benchmark not found at " << exe_;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("bof_cli_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
#endif
  }
  void TearDown() override
  {
    if(!dir_.empty() && std::getenv("BOF_KEEP_TEST_FILES") == nullptr)
    {
      std::error_code ec;
      fs::remove_all(dir_, ec);
    }
  }

  // A dataset folder DIR/name with meshes/ holding `models` (stem → OFF text).
  fs::path make_dataset(const std::string& name, const std::map<std::string, std::string>& models, const std::string& cla)
  {
    const fs::path d = dir_ / name;
    fs::create_directories(d / "meshes");
    for(const auto& [stem, text] : models) write_text(d / "meshes" / (stem + ".off"), text);
    write_text(d / (name + ".cla"), cla);
    return d;
  }

  // Two classes of procedural meshes: "twolimbs" T1..T<n2>, "fourlimbs" T<n2+1>..T<n2+n4>.
  std::map<std::string, std::string> procedural_models(int n2, int n4) const
  {
    std::map<std::string, std::string> m;
    for(int i = 1; i <= n2 + n4; ++i) m["T" + std::to_string(i)] = limbed_sphere_off(i <= n2 ? 2 : 4, 17u * i + 3u);
    return m;
  }
  // The dataset of the normal runs: "tiny", twolimbs T1..T3 + fourlimbs T4..T6.
  fs::path make_two_class_dataset()
  {
    return make_dataset("tiny", procedural_models(3, 3), cla_text({{"twolimbs", ids(1, 3)}, {"fourlimbs", ids(4, 6)}}));
  }
  static std::vector<std::string> ids(int first, int last)
  {
    std::vector<std::string> v;
    for(int i = first; i <= last; ++i) v.push_back(std::to_string(i));
    return v;
  }

  Run_result run(const std::string& arguments) const { return bof_test::run_program(exe_, arguments); }

  std::string exe_;
  fs::path dir_;
};

// The scores of a convention: every key present and a number in [0, 1].
void expect_scores(const Json& j, const std::vector<std::string>& keys, const std::string& where)
{
  ASSERT_TRUE(j.is_object()) << where;
  for(const std::string& k : keys)
  {
    ASSERT_TRUE(j.contains(k)) << where << " lacks \"" << k << "\"";
    ASSERT_TRUE(j.at(k).is_number()) << where << "." << k;
    EXPECT_GE(j.at(k).get<double>(), 0.0) << where << "." << k;
    EXPECT_LE(j.at(k).get<double>(), 1.0) << where << "." << k;
  }
}

// A PSB matrix: 4·n² bytes of finite float32, zero diagonal, non-negative.
void expect_psb_matrix(const fs::path& file, std::size_t n)
{
  ASSERT_TRUE(fs::is_regular_file(file)) << file;
  ASSERT_EQ(fs::file_size(file), 4 * n * n) << file;
  std::ifstream in(file, std::ios::binary);
  std::vector<float> d(n * n);
  in.read(reinterpret_cast<char*>(d.data()), static_cast<std::streamsize>(4 * n * n));
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
    {
      const float x = d[i * n + j];
      ASSERT_TRUE(std::isfinite(x)) << file << " (" << i << ", " << j << ")";
      EXPECT_GE(x, 0.0f) << file << " (" << i << ", " << j << ")";
      if(i == j)
      {
        EXPECT_NEAR(x, 0.0f, 1e-6f) << file << " diagonal " << i;
      }
    }
}

} // namespace

// ------------------------------------------------------------------ errors

TEST_F(BenchmarkCli, MissingDatasetFolderFailsNamingTheFolder)
{
  const fs::path missing = dir_ / "no_such_dataset";
  const fs::path out = dir_ / "out";
  const Run_result r = run("--dataset " + shell_quote(missing.string()) + " --methods shapedna --quiet --out " +
                           shell_quote(out.string()));
  ASSERT_TRUE(r.exited) << "killed by signal " << r.code << "\n" << r.output;
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, missing.string())) << r.output;
  EXPECT_TRUE(contains(r.output, "does not exist")) << r.output;
  EXPECT_FALSE(fs::exists(out / "results.json"));
}

TEST_F(BenchmarkCli, UnknownMethodIsAUsageErrorListingTheKnownOnes)
{
  const fs::path d = make_dataset("tiny", procedural_models(3, 0), cla_text({{"twolimbs", ids(1, 3)}}));
  const fs::path out = dir_ / "out";
  const Run_result r = run("--dataset " + shell_quote(d.string()) + " --methods shapedna,frobnicate --quiet --out " +
                           shell_quote(out.string()));
  ASSERT_TRUE(r.exited) << "killed by signal " << r.code << "\n" << r.output;
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "unknown method 'frobnicate'")) << r.output;
  for(const char* m : {"bof", "bof-paper", "shapedna", "hks-bof"}) EXPECT_TRUE(contains(r.output, m)) << m << "\n" << r.output;
  EXPECT_FALSE(fs::exists(out / "results.json"));
  // A known method with a bad option names the option and what is wrong with it.
  for(const std::pair<const char*, const char*> bad : {std::pair<const char*, const char*>{"hks-bof:hscale=0.5", "hscale=R >= 1"},
                                                       {"hks-bof:colour=2", "unknown key or value 'colour=2'"},
                                                       {"bof:hscale=0.5", "hscale must be a finite number >= 1"},
                                                       {"bof:htol=2", "htol must be in [0, 1]"}})
  {
    const Run_result rb = run("--dataset " + shell_quote(d.string()) + " --methods " + bad.first + " --quiet --out " +
                              shell_quote(out.string()));
    ASSERT_TRUE(rb.exited) << rb.output;
    EXPECT_NE(rb.code, 0) << rb.output;
    EXPECT_TRUE(contains(rb.output, std::string("bad method '") + bad.first + "'")) << rb.output;
    EXPECT_TRUE(contains(rb.output, bad.second)) << rb.output;
  }
}

// DESIGN.md §5: "a .cla naming a mesh that does not exist ... [is a] clear error with a non-zero
// exit code" (the dataset is rejected before any computation; nothing is written).
TEST_F(BenchmarkCli, ClaNamingAMissingMeshFailsNamingTheModel)
{
  const fs::path d = make_dataset("tiny", procedural_models(3, 1),
                                  cla_text({{"twolimbs", ids(1, 3)}, {"fourlimbs", {"4", "999"}}}));
  const fs::path out = dir_ / "out";
  const Run_result r = run("--dataset " + shell_quote(d.string()) + " --methods shapedna --quiet --out " +
                           shell_quote(out.string()));
  ASSERT_TRUE(r.exited) << "killed by signal " << r.code << "\n" << r.output;
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "'999'")) << r.output;
  EXPECT_TRUE(contains(r.output, "tiny.cla")) << r.output;
  EXPECT_TRUE(contains(r.output, "mesh")) << r.output;
  EXPECT_FALSE(fs::exists(out / "results.json"));
}

TEST_F(BenchmarkCli, EmptyClassFailsNamingTheClass)
{
  const fs::path d = make_dataset("tiny", procedural_models(3, 0), cla_text({{"twolimbs", ids(1, 3)}, {"nothing", {}}}));
  const Run_result r = run("--dataset " + shell_quote(d.string()) + " --methods shapedna --quiet --out " +
                           shell_quote((dir_ / "out").string()));
  ASSERT_TRUE(r.exited) << "killed by signal " << r.code << "\n" << r.output;
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "'nothing'")) << r.output;
  EXPECT_TRUE(contains(r.output, "empty")) << r.output;
}

// DESIGN.md §5: an unreadable or degenerate mesh is reported by name with the reason and skipped;
// the run completes on the others and the summary says how many were skipped.
TEST_F(BenchmarkCli, GarbageMeshesAreReportedWithTheirReasonAndSkipped)
{
  std::map<std::string, std::string> models = procedural_models(3, 1);
  const std::string good_t1 = models["T1"];
  models["T5"] = "this is not a mesh\n";                          // not an OFF file
  models["T6"] = "";                                              // empty file
  models["T7"] = good_t1.substr(0, good_t1.size() / 3);           // truncated
  models["T8"] = "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";  // NaN coordinate
  models["T9"] = "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n";    // zero area
  const fs::path d = make_dataset("tiny", models, cla_text({{"twolimbs", ids(1, 3)}, {"fourlimbs", ids(4, 9)}}));
  const fs::path out = dir_ / "out";
  const Run_result r = run("--dataset " + shell_quote(d.string()) + " --methods shapedna --quiet --out " +
                           shell_quote(out.string()));
  ASSERT_TRUE(r.exited) << "killed by signal " << r.code << "\n" << r.output;
  ASSERT_EQ(r.code, 0) << r.output;
  // The reason of each, as one of a few words (the exact wording belongs to read_triangle_mesh()).
  const std::map<std::string, std::vector<std::string>> reasons = {{"T5", {"OFF header", "parse", "malformed"}},
                                                                   {"T6", {"empty"}},
                                                                   {"T7", {"truncated"}},
                                                                   {"T8", {"non-finite", "nan"}},
                                                                   {"T9", {"area"}}};
  auto gives_reason = [&](const std::string& stem, const std::string& text) {
    for(const std::string& w : reasons.at(stem))
      if(contains(text, w)) return true;
    return false;
  };
  for(const auto& entry : reasons)
  {
    // one line per skipped model, naming the model, its file and the reason
    const std::string& stem = entry.first;
    const std::string file = (d / "meshes" / (stem + ".off")).string();
    std::istringstream lines(r.output);
    std::string line;
    bool found = false;
    while(std::getline(lines, line))
      if(contains(line, "skipped " + stem + " ") && contains(line, file) && gives_reason(stem, line)) found = true;
    EXPECT_TRUE(found) << stem << " not reported with its file and reason:\n" << r.output;
  }
  EXPECT_TRUE(contains(r.output, "(5 skipped)")) << r.output;

  Json j;
  ASSERT_NO_THROW(j = Json::parse(read_text(out / "results.json")));
  EXPECT_EQ(j.at("models").get<double>(), 4);
  ASSERT_TRUE(j.at("skipped").is_array());
  ASSERT_EQ(j.at("skipped").size(), 5u);
  for(const Json& s : j.at("skipped"))
  {
    ASSERT_TRUE(reasons.count(s.at("model").get<std::string>())) << s.at("model").get<std::string>();
    EXPECT_TRUE(contains(s.at("file").get<std::string>(), s.at("model").get<std::string>() + ".off"));
    EXPECT_TRUE(gives_reason(s.at("model").get<std::string>(), s.at("reason").get<std::string>())) << s.at("reason").get<std::string>();
  }
  expect_scores(j.at("methods").at("shapedna").at("psb"), {"nn", "ft", "st", "e", "dcg"}, "shapedna.psb");
  expect_psb_matrix(out / "shapedna.matrix", 4);
  // the classification of the evaluated models, for psbTable
  ASSERT_TRUE(fs::is_regular_file(out / "evaluated.cla"));
  const std::string cla = read_text(out / "evaluated.cla");
  EXPECT_TRUE(contains(cla, "twolimbs 0 3")) << cla;
  EXPECT_TRUE(contains(cla, "fourlimbs 0 1")) << cla;
}

// ------------------------------------------------------------------ a normal run

// Every method of DESIGN.md §5 that is available, on 6 small procedural models (3 + 3).
TEST_F(BenchmarkCli, TinyRunWritesResultsJsonAndMatricesAsInDesign)
{
  const fs::path d = make_two_class_dataset();
  const fs::path out = dir_ / "out";
  const std::vector<std::string> methods = {"bof", "bof-paper", "shapedna", "hks-bof"};
  std::string list;
  for(const std::string& m : methods) list += (list.empty() ? "" : ",") + m;
  const Run_result r = run("--dataset " + shell_quote(d.string()) + " --methods " + list + " --threads 2 --seed 3 --quiet --out " +
                           shell_quote(out.string()));
  ASSERT_TRUE(r.exited) << "killed by signal " << r.code << "\n" << r.output;
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "tiny: 6 models, 2 classes")) << r.output;
  EXPECT_TRUE(contains(r.output, "Paper convention")) << r.output;
  EXPECT_TRUE(contains(r.output, "PSB convention")) << r.output;
  EXPECT_FALSE(contains(r.output, "skipped")) << r.output;

  Json j;
  ASSERT_NO_THROW(j = Json::parse(read_text(out / "results.json"))) << read_text(out / "results.json");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.at("dataset").get<std::string>(), "tiny");
  EXPECT_EQ(j.at("models").get<double>(), 6);
  EXPECT_EQ(j.at("classes").get<double>(), 2);
  EXPECT_EQ(j.at("threads").get<double>(), 2);
  ASSERT_TRUE(j.at("peak_rss_mb").is_number());
  EXPECT_GT(j.at("peak_rss_mb").get<double>(), 0);
  const Json& seconds = j.at("seconds");
  for(const char* k : {"eigenbasis", "curves", "total"})
  {
    ASSERT_TRUE(seconds.at(k).is_number()) << "seconds." << k;
    EXPECT_GE(seconds.at(k).get<double>(), 0) << "seconds." << k;
  }
  ASSERT_TRUE(j.at("methods").is_object());
  EXPECT_EQ(keys(j.at("methods")), methods);
  for(const std::string& m : methods)
  {
    SCOPED_TRACE(m);
    const Json& jm = j.at("methods").at(m);
    expect_scores(jm.at("psb"), {"nn", "ft", "st", "e", "dcg"}, m + ".psb");
    expect_scores(jm.at("paper"), {"nn", "ft", "st", "e"}, m + ".paper");
    ASSERT_TRUE(jm.at("per_class").is_object());
    EXPECT_EQ(keys(jm.at("per_class")), (std::vector<std::string>{"twolimbs", "fourlimbs"}));
    for(const char* c : {"twolimbs", "fourlimbs"})
    {
      expect_scores(jm.at("per_class").at(c).at("psb"), {"nn", "ft", "st", "e", "dcg"}, m + ".per_class." + c + ".psb");
      expect_scores(jm.at("per_class").at(c).at("paper"), {"nn", "ft", "st", "e"}, m + ".per_class." + c + ".paper");
    }
    for(const char* k : {"descriptors", "vocabulary", "matching"})
    {
      ASSERT_TRUE(jm.at("seconds").at(k).is_number()) << m << ".seconds." << k;
      EXPECT_GE(jm.at("seconds").at(k).get<double>(), 0) << m << ".seconds." << k;
    }
    expect_psb_matrix(out / (m + ".matrix"), 6);
  }
  for(const char* f : {"pr_curves.csv", "pr_curves.svg", "table.md"})
  {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
    EXPECT_GT(fs::file_size(out / f), 0u) << f;
  }
  EXPECT_FALSE(fs::exists(out / "evaluated.cla")); // nothing was skipped
}

// Names are written by a JSON library: a control character is escaped (and read back as itself),
// bytes that are not UTF-8 are replaced by U+FFFD, so results.json always parses.
TEST_F(BenchmarkCli, ResultsJsonIsValidUtf8WithControlCharactersEscaped)
{
  const std::string odd = std::string("odd\x01name\xC3\x28");
  const fs::path d = make_dataset(odd, procedural_models(3, 1), cla_text({{"twolimbs", ids(1, 3)}, {"fourlimbs", ids(4, 4)}}));
  const fs::path out = dir_ / "out";
  const Run_result r = run("--dataset " + shell_quote(d.string()) + " --methods shapedna --quiet --out " + shell_quote(out.string()));
  ASSERT_TRUE(r.exited) << "killed by signal " << r.code << "\n" << r.output;
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string text = read_text(out / "results.json");
  EXPECT_TRUE(contains(text, "odd\\u0001name")) << "the control character is not escaped";
  Json j;
  ASSERT_NO_THROW(j = Json::parse(text)) << text;
  EXPECT_EQ(j.at("dataset").get<std::string>(), "odd\x01name\xEF\xBF\xBD(");
}

// --combined: per query, the first 5 results of every method next to the first ranks of the two
// classes (consistent with them), the table line of the first method, and combined.svg.
TEST_F(BenchmarkCli, CombinedQueriesReportTheirTop5AndWriteTheFigure)
{
  const fs::path d = make_two_class_dataset();
  const fs::path out = dir_ / "out";
  const std::vector<std::string> methods = {"bof", "shapedna"};
  const Run_result r = run("--dataset " + shell_quote(d.string()) + " --methods bof,shapedna --combined --threads 2 --seed 3 --quiet --out " +
                           shell_quote(out.string()));
  ASSERT_TRUE(r.exited) << "killed by signal " << r.code << "\n" << r.output;
  ASSERT_EQ(r.code, 0) << r.output;
  Json j;
  ASSERT_NO_THROW(j = Json::parse(read_text(out / "results.json"))) << read_text(out / "results.json");
  const Json& combined = j.at("combined");
  ASSERT_TRUE(combined.is_array());
  ASSERT_EQ(combined.size(), 2u) << "one query per class";
  for(const Json& q : combined)
  {
    SCOPED_TRACE(q.at("query").get<std::string>());
    ASSERT_EQ(q.at("classes").size(), 2u);
    const std::string ca = q.at("classes").at(0).get<std::string>(), cb = q.at("classes").at(1).get<std::string>();
    EXPECT_NE(ca, cb);
    for(const std::string& m : methods)
    {
      SCOPED_TRACE(m);
      const Json& top = q.at("top5").at(m);
      ASSERT_TRUE(top.is_array());
      ASSERT_EQ(top.size(), 5u);
      std::vector<std::string> names, classes;
      for(const Json& t : top)
      {
        ASSERT_TRUE(t.at("model").is_string());
        EXPECT_FALSE(t.at("model").get<std::string>().empty());
        EXPECT_TRUE(t.at("class").get<std::string>() == "twolimbs" || t.at("class").get<std::string>() == "fourlimbs") << t.at("class").get<std::string>();
        EXPECT_EQ(std::count(names.begin(), names.end(), t.at("model").get<std::string>()), 0) << "listed twice: " << t.at("model").get<std::string>();
        names.push_back(t.at("model").get<std::string>());
        classes.push_back(t.at("class").get<std::string>());
      }
      const Json& ranks = q.at("first_rank").at(m);
      ASSERT_EQ(ranks.size(), 2u);
      for(int c = 0; c < 2; ++c)
      {
        const std::string& cls = c == 0 ? ca : cb;
        const std::size_t rank = static_cast<std::size_t>(ranks.at(static_cast<std::size_t>(c)).get<double>());
        ASSERT_GE(rank, 1u);
        if(rank > 5) continue;
        EXPECT_EQ(classes[rank - 1], cls) << "rank " << rank;
        for(std::size_t pos = 0; pos + 1 < rank; ++pos) EXPECT_NE(classes[pos], cls) << "position " << pos + 1 << " before rank " << rank;
      }
    }
  }
  EXPECT_TRUE(contains(read_text(out / "table.md"), "First 5 results by bof")) << read_text(out / "table.md");
  ASSERT_TRUE(fs::is_regular_file(out / "combined.svg")) << r.output;
  const std::string svg = read_text(out / "combined.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_TRUE(contains(svg, "</svg>"));
  EXPECT_TRUE(contains(svg, "<path")) << "no triangle drawn";
  EXPECT_TRUE(contains(svg, ">query<"));
  EXPECT_LT(svg.size(), 400000u);
}

// icc is a method of DESIGN.md §5; until the build has it, bof_benchmark says so (then skipped).
TEST_F(BenchmarkCli, IccRunWritesItsScoresAndMatrix)
{
  const fs::path d = make_two_class_dataset();
  const fs::path out = dir_ / "out";
  const Run_result r = run("--dataset " + shell_quote(d.string()) + " --methods icc --quiet --out " + shell_quote(out.string()));
  ASSERT_TRUE(r.exited) << "killed by signal " << r.code << "\n" << r.output;
  if(r.code != 0 && contains(r.output, "not available in this build")) GTEST_SKIP() << r.output;
  ASSERT_EQ(r.code, 0) << r.output;
  Json j;
  ASSERT_NO_THROW(j = Json::parse(read_text(out / "results.json")));
  expect_scores(j.at("methods").at("icc").at("psb"), {"nn", "ft", "st", "e", "dcg"}, "icc.psb");
  expect_scores(j.at("methods").at("icc").at("paper"), {"nn", "ft", "st", "e"}, "icc.paper");
  for(const char* k : {"descriptors", "vocabulary", "matching"})
    EXPECT_TRUE(j.at("methods").at("icc").at("seconds").at(k).is_number()) << "icc.seconds." << k;
  expect_psb_matrix(out / "icc.matrix", 6);
}

// The real-data path: a classes.csv over six SHREC'10 meshes of ../shared/data, linked (not
// copied) into the temporary dataset folder.
TEST_F(BenchmarkCli, ClassesCsvOverSharedDataMeshesRuns)
{
  std::string data = std::getenv("BOF_DATA_DIR") ? std::getenv("BOF_DATA_DIR") : "";
#ifdef BOF_DATA_DIR_DEFAULT
  if(data.empty()) data = BOF_DATA_DIR_DEFAULT;
#endif
  const fs::path src = fs::absolute(fs::path(data) / "shrec10_subset25" / "meshes");
  const std::vector<std::pair<std::string, std::string>> models = {
      {"T7", "pliers"}, {"T17", "pliers"}, {"T18", "pliers"}, {"T27", "snakes"}, {"T50", "snakes"}, {"T52", "snakes"}};
  for(const auto& m : models)
    if(!fs::is_regular_file(src / (m.first + ".off"))) GTEST_SKIP() << "data not found: " << src << " (set BOF_DATA_DIR)";
  const fs::path d = dir_ / "shrec_six";
  fs::create_directories(d / "meshes");
  std::string csv = "model,class\n";
  for(const auto& m : models)
  {
    fs::create_symlink(fs::absolute(src / (m.first + ".off")), d / "meshes" / (m.first + ".off"));
    csv += m.first + "," + m.second + "\n";
  }
  write_text(d / "classes.csv", csv);
  const fs::path out = dir_ / "out";
  const Run_result r = run("--dataset " + shell_quote(d.string()) + " --methods shapedna --quiet --out " +
                           shell_quote(out.string()));
  ASSERT_TRUE(r.exited) << "killed by signal " << r.code << "\n" << r.output;
  ASSERT_EQ(r.code, 0) << r.output;
  Json j;
  ASSERT_NO_THROW(j = Json::parse(read_text(out / "results.json")));
  EXPECT_EQ(j.at("models").get<double>(), 6);
  EXPECT_TRUE(contains(j.at("classification").get<std::string>(), "classes.csv"));
  EXPECT_EQ(keys(j.at("methods").at("shapedna").at("per_class")), (std::vector<std::string>{"pliers", "snakes"}));
  expect_scores(j.at("methods").at("shapedna").at("psb"), {"nn", "ft", "st", "e", "dcg"}, "shapedna.psb");
  expect_psb_matrix(out / "shapedna.matrix", 6);
}

// ------------------------------------------------------------------ --resume

// Issue #8: a run interrupted after a few cache entries (--simulate-interrupt exits at once, as a
// kill would, possibly with a half-written temporary file), with one entry then damaged, resumed
// with --resume, gives the matrices and scores of an uninterrupted run bit for bit (partial
// queries included), recomputes the damaged entry and says so; a second --resume reads everything.
TEST_F(BenchmarkCli, ResumedRunGivesResultsIdenticalToAnUninterruptedOne)
{
  const fs::path d = make_two_class_dataset();
  const std::vector<std::string> methods = {"bof", "shapedna", "hks-bof"};
  const std::string common = "--dataset " + shell_quote(d.string()) + " --methods bof,shapedna,hks-bof --partial 0.2 --seed 3 --quiet";
  const fs::path a = dir_ / "uninterrupted", b = dir_ / "resumed";
  const Run_result ra = run(common + " --threads 2 --out " + shell_quote(a.string()));
  ASSERT_TRUE(ra.exited && ra.code == 0) << ra.output;

  // Interrupted after 9 entries: the 6 eigenbases and the curves of 3 models (one thread: exactly
  // 9 entries), no results. The resumed runs use 2 threads (results do not depend on it).
  const Run_result rb = run(common + " --threads 1 --out " + shell_quote(b.string()) + " --simulate-interrupt 9");
  ASSERT_TRUE(rb.exited) << rb.output;
  ASSERT_EQ(rb.code, 3) << rb.output;
  EXPECT_FALSE(fs::exists(b / "results.json"));
  std::vector<fs::path> entries;
  for(const auto& e : fs::directory_iterator(b / "cache"))
    if(e.path().extension() == ".bin") entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  ASSERT_EQ(entries.size(), 9u) << rb.output;
  ASSERT_EQ(entries[2].filename().string().rfind("curves_", 0), 0u) << entries[2];
  {
    // damage one curves entry: one byte in the middle (the other two are read back and used)
    std::fstream f(entries[2], std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(entries[2]) / 2));
    f.put('\x5a');
  }

  auto expect_same_results = [&](const std::string& when) {
    SCOPED_TRACE(when);
    for(const std::string& m : methods)
      EXPECT_EQ(read_text(a / (m + ".matrix")), read_text(b / (m + ".matrix"))) << m << ".matrix differs";
    const Json ja = Json::parse(read_text(a / "results.json"));
    const Json jb = Json::parse(read_text(b / "results.json"));
    for(const std::string& m : methods)
      for(const char* k : {"nn", "ft", "st", "e", "dcg"})
      {
        EXPECT_EQ(ja.at("methods").at(m).at("psb").at(k).get<double>(), jb.at("methods").at(m).at("psb").at(k).get<double>()) << m << " " << k;
        EXPECT_EQ(ja.at("partial").at("ball").at("0.20").at("methods").at(m).at("psb").at(k).get<double>(),
                  jb.at("partial").at("ball").at("0.20").at("methods").at(m).at("psb").at(k).get<double>()) << "partial " << m << " " << k;
      }
    EXPECT_EQ(ja.at("partial").at("ball").at("0.20").at("queries").get<double>(), jb.at("partial").at("ball").at("0.20").at("queries").get<double>());
    return jb;
  };

  const Run_result rc = run(common + " --threads 2 --out " + shell_quote(b.string()) + " --resume");
  ASSERT_TRUE(rc.exited && rc.code == 0) << rc.output;
  EXPECT_TRUE(contains(rc.output, entries[2].filename().string())) << "the damaged entry is not named:\n" << rc.output;
  EXPECT_TRUE(contains(rc.output, "checksum")) << rc.output;
  const Json jc = expect_same_results("after the interruption");
  const Json& cc = jc.at("cache");
  EXPECT_TRUE(cc.at("resumed").get<bool>());
  EXPECT_EQ(cc.at("corrupt_entries").get<double>(), 1);
  EXPECT_EQ(cc.at("eigenbases_read").get<double>(), 6);
  EXPECT_EQ(cc.at("curves_read").get<double>(), 2);     // the 2 intact ones
  EXPECT_GE(cc.at("curves_computed").get<double>(), 4); // the damaged one, the 3 missing ones (and the queries')
  EXPECT_EQ(cc.at("methods_read").get<double>(), 0);
  {
    // One line per query and method: its class, its nearest model, the rank of the first model of its class.
    std::istringstream in(read_text(b / "queries_ball_0.20.tsv"));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "method\tquery\tclass\tnearest\tnearest_class\tfirst_correct_rank");
    std::map<std::string, int> lines;
    while(std::getline(in, line))
    {
      std::vector<std::string> f;
      std::istringstream cells(line);
      for(std::string c; std::getline(cells, c, '\t');) f.push_back(c);
      ASSERT_EQ(f.size(), 6u) << line;
      ++lines[f[0]];
      EXPECT_TRUE(contains(f[1], "-partial")) << line;
      EXPECT_NE(f[3] + "-partial", f[1]) << "the query's own original is excluded: " << line;
      EXPECT_GE(std::stoi(f[5]), 1) << line;
      EXPECT_EQ(f[2] == f[4], f[5] == "1") << line;
    }
    for(const std::string& m : methods)
      EXPECT_EQ(lines[m], jc.at("partial").at("ball").at("0.20").at("queries").get<double>()) << m;
  }

  const Run_result rd = run(common + " --threads 2 --out " + shell_quote(b.string()) + " --resume");
  ASSERT_TRUE(rd.exited && rd.code == 0) << rd.output;
  const Json jd = expect_same_results("after a complete run");
  const Json& cd = jd.at("cache");
  EXPECT_EQ(cd.at("corrupt_entries").get<double>(), 0);
  EXPECT_EQ(cd.at("eigenbases_computed").get<double>(), 0);
  EXPECT_EQ(cd.at("curves_computed").get<double>(), 0);
  EXPECT_EQ(cd.at("methods_computed").get<double>(), 0);
  EXPECT_EQ(cd.at("methods_read").get<double>(), 6); // 3 methods on the database, 3 on database + partial queries

  // Without --resume the cache is rewritten, never read.
  const Run_result re = run(common + " --threads 2 --out " + shell_quote(b.string()));
  ASSERT_TRUE(re.exited && re.code == 0) << re.output;
  const Json je = expect_same_results("without --resume");
  EXPECT_FALSE(je.at("cache").at("resumed").get<bool>());
  EXPECT_EQ(je.at("cache").at("eigenbases_read").get<double>(), 0);
  EXPECT_GE(je.at("cache").at("eigenbases_computed").get<double>(), 6);
}

// --fill-holes: the spectral descriptors of each partial query come from a second eigenbasis, of
// the query with its cut closed; its curves stay those of the cut mesh.
TEST_F(BenchmarkCli, FillHolesGivesTheQueriesASecondEigenbasisAndKeepsTheirCurves)
{
  const fs::path d = make_two_class_dataset();
  const std::string common = "--dataset " + shell_quote(d.string()) + " --methods bof:hks=0,shapedna --partial 0.2 --seed 3 --quiet --threads 2";
  const fs::path a = dir_ / "cut", b = dir_ / "filled";
  const Run_result ra = run(common + " --out " + shell_quote(a.string()));
  ASSERT_TRUE(ra.exited && ra.code == 0) << ra.output;
  const Run_result rb = run(common + " --fill-holes --out " + shell_quote(b.string()));
  ASSERT_TRUE(rb.exited && rb.code == 0) << rb.output;
  const Json ja = Json::parse(read_text(a / "results.json"));
  const Json jb = Json::parse(read_text(b / "results.json"));
  EXPECT_EQ(keys(jb.at("partial")), (std::vector<std::string>{"ball-filled"}));
  EXPECT_TRUE(fs::exists(b / "queries_ball-filled_0.20.tsv"));
  const Json& qa = ja.at("partial").at("ball").at("0.20");
  const Json& qb = jb.at("partial").at("ball-filled").at("0.20");
  ASSERT_EQ(qa.at("queries").get<double>(), 6);
  ASSERT_EQ(qb.at("queries").get<double>(), 6);
  for(const char* k : {"nn", "ft", "st", "e", "dcg"})
    EXPECT_EQ(qa.at("methods").at("bof:hks=0").at("psb").at(k).get<double>(), qb.at("methods").at("bof:hks=0").at("psb").at(k).get<double>())
        << k << ": the curves of a query are those of its cut mesh";
  // 6 database models and 6 queries; with --fill-holes 6 more: the queries with their cut closed.
  EXPECT_EQ(ja.at("cache").at("eigenbases_computed").get<double>(), 12);
  EXPECT_EQ(jb.at("cache").at("eigenbases_computed").get<double>(), 18);
  EXPECT_EQ(jb.at("cache").at("curves_computed").get<double>(), 12);
  EXPECT_GE(qb.at("holes").at("found").get<double>(), 6);
  EXPECT_EQ(qb.at("holes").at("filled").get<double>(), qb.at("holes").at("found").get<double>());
  EXPECT_EQ(qb.at("holes").at("left_open").get<double>(), 0);
  EXPECT_FALSE(qa.contains("holes")) << "no hole count without --fill-holes";
}

// The index methods (bof and its vector-form variants, hks-bof, shapedna) encode the partial
// queries against their training on the complete models; the pairwise ones (here the HKS time-scale
// search) still run on the database and the queries together. --held-out K queries complete models
// never seen, with the index methods only.
TEST_F(BenchmarkCli, IndexMethodsQueryOutOfSampleAndPairwiseOnesTransductively)
{
  // 4 models per class: with 2 folds each query has 2 models of its class among the 4 it is ranked against
  const fs::path d = make_dataset("eight", procedural_models(4, 4), cla_text({{"twolimbs", ids(1, 4)}, {"fourlimbs", ids(5, 8)}}));
  const fs::path out = dir_ / "protocols";
  const Run_result r = run("--dataset " + shell_quote(d.string()) + " --methods bof:hks=0,shapedna,hks-bof:hscale=1.25 --partial 0.2 "
                           "--held-out 2 --seed 3 --quiet --threads 2 --out " + shell_quote(out.string()));
  ASSERT_TRUE(r.exited && r.code == 0) << r.output;
  const Json j = Json::parse(read_text(out / "results.json"));
  const Json& q = j.at("partial").at("ball").at("0.20").at("methods");
  EXPECT_EQ(q.at("bof:hks=0").at("protocol").get<std::string>(), "out-of-sample");
  EXPECT_EQ(q.at("shapedna").at("protocol").get<std::string>(), "out-of-sample");
  EXPECT_EQ(q.at("hks-bof:hscale=1.25").at("protocol").get<std::string>(), "transductive");
  EXPECT_TRUE(contains(j.at("methods").at("shapedna").at("configuration").get<std::string>(), "index method")) << j.at("methods").at("shapedna");
  const Json& h = j.at("held_out");
  EXPECT_EQ(h.at("folds").get<int>(), 2);
  EXPECT_EQ(keys(h.at("methods")), (std::vector<std::string>{"bof:hks=0", "shapedna"}));
  for(const char* m : {"bof:hks=0", "shapedna"})
    EXPECT_EQ(h.at("methods").at(m).at("queries").get<int>(), 8) << m; // every model held out once
  EXPECT_TRUE(contains(read_text(out / "table.md"), "Complete models never seen: 2 stratified folds")) << read_text(out / "table.md");
  // --held-out with pairwise methods only is a usage error
  const Run_result u = run("--dataset " + shell_quote(d.string()) + " --methods icc --held-out 2 --quiet --out " +
                           shell_quote((dir_ / "u").string()));
  EXPECT_EQ(u.code, 2) << u.output;
  EXPECT_TRUE(contains(u.output, "--held-out needs")) << u.output;
}

TEST_F(BenchmarkCli, ResumeWithoutCacheIsAUsageError)
{
  const Run_result r = run("--resume --no-cache --quiet --out " + shell_quote((dir_ / "out").string()));
  ASSERT_TRUE(r.exited) << r.output;
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--no-cache")) << r.output;
}

TEST_F(BenchmarkCli, OptionsTakeTheirValueAfterAnEqualsSignAndBadValuesAreUsageErrors)
{
  const fs::path d = make_dataset("tiny", procedural_models(3, 1), cla_text({{"twolimbs", ids(1, 3)}, {"fourlimbs", ids(4, 4)}}));
  const fs::path out = dir_ / "out";
  const Run_result r = run("--dataset=" + shell_quote(d.string()) + " --methods=shapedna --threads=2 --quiet --out=" +
                           shell_quote(out.string()));
  ASSERT_TRUE(r.exited) << r.output;
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Json::parse(read_text(out / "results.json")).at("threads").get<int>(), 2);
  for(const char* bad : {"--threads=-1", "--threads=two", "--partial-mode=cube", "--frobnicate"})
  {
    const Run_result rb = run(std::string(bad) + " --quiet --out " + shell_quote((dir_ / "bad").string()));
    ASSERT_TRUE(rb.exited) << bad << "\n" << rb.output;
    EXPECT_EQ(rb.code, 2) << bad << "\n" << rb.output;
    EXPECT_TRUE(contains(rb.output, "--help")) << bad << "\n" << rb.output;
  }
}

TEST_F(BenchmarkCli, FillHolesWithoutPartialIsAUsageError)
{
  const Run_result r = run("--fill-holes --quiet --out " + shell_quote((dir_ / "out").string()));
  ASSERT_TRUE(r.exited) << r.output;
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "--fill-holes needs --partial")) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "results.json"));
}
