// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// fuzz_classification: the class-file readers of read_classification.h and the dataset reader of
// read_dataset.h, as bof_benchmark uses them.
//
// Input: the text of a classification file, optionally followed by a line "%%meshes" and one mesh
// file name per line (only [A-Za-z0-9._-], at most 64 names of at most 40 characters); without
// that section the dataset holds a fixed set of meshes (T0.off ... T9.off, 1.off, 12.ply, m3.obj,
// b.stl). Each input is read both as a PSB .cla file and as a classes.csv file:
//   1. read_classification(file) for file = .../x.cla and .../x.csv (read_cla, read_classes_csv);
//   2. when that succeeds: invariants of the result, then a round trip (write_cla /
//      write_classes_csv, read again: same classes, same models in the same order);
//   3. read_dataset(folder) on a folder holding meshes/ (empty mesh files with the given names)
//      and the classification file under the name the folder rule picks (<folder>.cla or
//      classes.csv), then the invariants of the dataset.
// Normal outcomes: a result or CGAL_bof::Invalid_input naming the file (or folder) with a reason;
// everything else aborts.
#include "fuzz_support.h"

#include <CGAL_bof/Datasets/read_classification.h>
#include <CGAL_bof/Datasets/read_dataset.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <system_error>
#include <vector>

namespace {

namespace fs = std::filesystem;
using bof_fuzz::check;
using bof_fuzz::fail;

bool valid_mesh_name(const std::string& s)
{
  if(s.empty() || s.size() > 40 || s == "." || s == "..") return false;
  for(char c : s)
    if(!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-'))
      return false;
  return true;
}

// Splits the input into the classification text and the mesh names.
void split_input(const std::string& all, std::string& text, std::vector<std::string>& meshes)
{
  const std::string marker = "%%meshes";
  std::size_t pos = std::string::npos;
  for(std::size_t p = all.find(marker); p != std::string::npos; p = all.find(marker, p + 1))
    if(p == 0 || all[p - 1] == '\n') { pos = p; break; }
  if(pos == std::string::npos)
  {
    text = all;
    meshes = {"T0.off", "T1.off", "T2.off", "T3.off", "T4.off", "T5.off", "T6.off",
              "T7.off", "T8.off", "T9.off", "1.off",  "12.ply", "m3.obj", "b.stl"};
    return;
  }
  text = all.substr(0, pos);
  std::size_t start = all.find('\n', pos);
  while(start != std::string::npos && meshes.size() < 64)
  {
    const std::size_t end = all.find('\n', start + 1);
    std::string name = all.substr(start + 1, end == std::string::npos ? std::string::npos : end - start - 1);
    if(!name.empty() && name.back() == '\r') name.pop_back();
    if(valid_mesh_name(name)) meshes.push_back(name);
    start = end;
  }
}

void check_classification(const CGAL_bof::Classification& c, const std::string& file, bool cla)
{
  check(c.file == file, file + ": the classification does not name its file");
  check(!c.classes.empty(), file + ": a classification without classes was accepted");
  std::set<std::string> names, ids;
  for(const auto& k : c.classes)
  {
    check(!k.name.empty(), file + ": empty class name accepted");
    check(names.insert(k.name).second, file + ": class '" + k.name + "' accepted twice");
    check(!k.models.empty(), file + ": empty class '" + k.name + "' accepted");
    check(k.model_lines.size() == k.models.size(), file + ": model_lines and models differ in size");
    check(k.line > 0, file + ": class without a line number");
    if(cla)
    {
      check(k.parent == "0" || (names.count(k.parent) != 0 && k.parent != k.name),
            file + ": class '" + k.name + "' has an undefined parent");
      check(k.name != "0", file + ": a class named '0' was accepted from a .cla file");
    }
    for(std::size_t i = 0; i < k.models.size(); ++i)
    {
      check(!k.models[i].empty(), file + ": empty model id accepted");
      check(ids.insert(k.models[i]).second, file + ": model id '" + k.models[i] + "' accepted twice");
      check(k.model_lines[i] > k.line || !cla, file + ": a model id before its class line");
    }
  }
}

bool same_classes(const CGAL_bof::Classification& a, const CGAL_bof::Classification& b, bool compare_parents)
{
  if(a.classes.size() != b.classes.size()) return false;
  for(std::size_t i = 0; i < a.classes.size(); ++i)
  {
    if(a.classes[i].name != b.classes[i].name || a.classes[i].models != b.classes[i].models) return false;
    if(compare_parents && a.classes[i].parent != b.classes[i].parent) return false;
  }
  return true;
}

// write_* either refuses with Invalid_input or writes a file that reads back to the same classes.
void check_round_trip(const CGAL_bof::Classification& c, const std::string& file, bool as_cla)
{
  const std::string out = bof_fuzz::scratch_file("roundtrip", as_cla ? "cla" : "csv");
  try
  {
    if(as_cla) CGAL_bof::write_cla(out, c);
    else CGAL_bof::write_classes_csv(out, c);
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    bof_fuzz::check_invalid_input(e, out);
    return;
  }
  CGAL_bof::Classification back;
  try
  {
    back = as_cla ? CGAL_bof::read_cla(out) : CGAL_bof::read_classes_csv(out);
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    fail(std::string("the classification read from ") + file + " was written by write_" + (as_cla ? "cla" : "classes_csv") +
         " but cannot be read back: " + e.what());
  }
  check(same_classes(c, back, as_cla), std::string("round trip through write_") + (as_cla ? "cla" : "classes_csv") +
                                           " changed the classification of " + file);
}

void prepare_dataset(const std::string& folder, const std::vector<std::string>& meshes)
{
  std::error_code ec;
  fs::remove_all(folder, ec);
  fs::create_directories(fs::path(folder) / "meshes", ec);
  if(ec) fail("cannot create the scratch dataset folder " + folder + ": " + ec.message());
  for(const std::string& m : meshes)
  {
    std::ofstream out((fs::path(folder) / "meshes" / m).string(), std::ios::binary | std::ios::trunc);
    if(!out) fail("cannot create the scratch mesh file " + m);
  }
}

void check_dataset(const std::string& folder, const std::string& text, const std::vector<std::string>& meshes, bool cla)
{
  prepare_dataset(folder, meshes);
  const std::string name = fs::path(folder).filename().string();
  const std::string cfile = (fs::path(folder) / (cla ? name + ".cla" : std::string("classes.csv"))).string();
  bof_fuzz::write_file(cfile, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  CGAL_bof::Dataset d;
  try
  {
    d = CGAL_bof::read_dataset(folder);
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    const std::string mesh_dir = (fs::path(folder) / "meshes").string();
    check(e.source() == folder || e.source() == cfile || e.source() == mesh_dir,
          std::string("read_dataset: Invalid_input names neither the folder nor the file: ") + e.what());
    check(!e.reason().empty(), "read_dataset: Invalid_input without a reason");
    return;
  }
  catch(const std::exception& e)
  {
    fail(std::string("read_dataset threw an undocumented exception: ") + e.what());
  }
  check(d.classification_file == cfile, "read_dataset picked " + d.classification_file + " instead of " + cfile);
  check(d.name == name, "read_dataset: wrong dataset name " + d.name);
  check(!d.models.empty() && !d.class_names.empty(), "read_dataset accepted a dataset without models");
  std::set<std::string> files, ids;
  std::size_t previous_class = 0;
  for(std::size_t i = 0; i < d.models.size(); ++i)
  {
    const CGAL_bof::Dataset_model& m = d.models[i];
    check(m.class_index < d.class_names.size(), "read_dataset: class index out of range");
    check(m.class_index >= previous_class, "read_dataset: models are not grouped class by class");
    previous_class = m.class_index;
    check(files.insert(m.mesh_file).second, "read_dataset: two models share the mesh " + m.mesh_file);
    check(ids.insert(m.id).second, "read_dataset: model id " + m.id + " twice");
    check(std::find(meshes.begin(), meshes.end(), fs::path(m.mesh_file).filename().string()) != meshes.end(),
          "read_dataset: mesh file " + m.mesh_file + " is not in meshes/");
    check(d.find_model(m.id) == i, "read_dataset: find_model does not find " + m.id);
  }
  for(std::size_t s : d.class_sizes()) check(s > 0, "read_dataset: an empty class");
}

void run(const std::string& text, const std::vector<std::string>& meshes, bool cla)
{
  const std::string file = bof_fuzz::scratch_file("classes", cla ? "cla" : "csv");
  bof_fuzz::write_file(file, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  CGAL_bof::Classification c;
  try
  {
    c = CGAL_bof::read_classification(file);
  }
  catch(const CGAL_bof::Invalid_input& e)
  {
    bof_fuzz::check_invalid_input(e, file);
    return;
  }
  catch(const std::exception& e)
  {
    fail(std::string("read_classification threw an undocumented exception: ") + e.what());
  }
  check_classification(c, file, cla);
  check_round_trip(c, file, true);
  check_round_trip(c, file, false);
  check_dataset(bof_fuzz::scratch_dir(cla ? "dataset_cla" : "dataset_csv"), text, meshes, cla);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string all(reinterpret_cast<const char*>(data), size);
  std::string text;
  std::vector<std::string> meshes;
  split_input(all, text, meshes);
  run(text, meshes, true);
  run(text, meshes, false);
  return 0;
}
