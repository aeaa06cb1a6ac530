// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_DATASETS_INTERNAL_READ_CLASSIFICATION_IMPL_H
#define CGAL_BOF_DATASETS_INTERNAL_READ_CLASSIFICATION_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Datasets/read_classification.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Datasets/read_classification.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace CGAL_bof {

CGAL_BOF_INLINE std::size_t Classification::number_of_models() const
{
  std::size_t n = 0;
  for(const Class& c : classes) n += c.models.size();
  return n;
}

CGAL_BOF_INLINE Classification::Class& Classification::add_class(const std::string& name, const std::vector<std::string>& models, const std::string& parent)
{
  Class c;
  c.name = name;
  c.parent = parent;
  c.models = models;
  classes.push_back(c);
  return classes.back();
}

namespace internal {

CGAL_BOF_INLINE std::vector<std::string> split_whitespace(const std::string& s)
{
  std::vector<std::string> out;
  std::size_t i = 0;
  while(i < s.size())
  {
    while(i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if(i >= s.size()) break;
    std::size_t j = i;
    while(j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

CGAL_BOF_INLINE std::vector<Text_line> read_text_lines(const std::string& file, const char* what)
{
  std::ifstream in(file, std::ios::binary);
  if(!in) throw Invalid_input(file, std::string("cannot open the ") + what + " (missing or unreadable)");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  std::string all = buffer.str();
  if(all.size() >= 3 && static_cast<unsigned char>(all[0]) == 0xEF && static_cast<unsigned char>(all[1]) == 0xBB &&
     static_cast<unsigned char>(all[2]) == 0xBF)
    all.erase(0, 3);
  std::vector<Text_line> lines;
  std::size_t start = 0, number = 1;
  while(start <= all.size())
  {
    std::size_t end = all.find('\n', start);
    if(end == std::string::npos) end = all.size();
    Text_line l;
    l.number = number++;
    l.text = all.substr(start, end - start);
    if(!l.text.empty() && l.text.back() == '\r') l.text.pop_back();
    l.fields = split_whitespace(l.text);
    lines.push_back(std::move(l));
    if(end == all.size()) break;
    start = end + 1;
  }
  return lines;
}

CGAL_BOF_INLINE bool parse_count(const std::string& s, std::size_t& value)
{
  if(s.empty() || s.size() > 18) return false;
  std::size_t v = 0;
  for(char c : s)
  {
    if(c < '0' || c > '9') return false;
    v = 10 * v + static_cast<std::size_t>(c - '0');
  }
  value = v;
  return true;
}

CGAL_BOF_INLINE std::string at_line(std::size_t line)
{ return "line " + std::to_string(line) + ": "; }

CGAL_BOF_INLINE std::string quote_text(const std::string& s)
{ return "'" + s + "'"; }

CGAL_BOF_INLINE std::string count_of(std::size_t n, const std::string& word)
{
  const bool es = !word.empty() && word.back() == 's';
  return std::to_string(n) + " " + word + (n == 1 ? "" : es ? "es" : "s");
}

CGAL_BOF_INLINE bool split_csv_line(const std::string& line, std::vector<std::string>& fields)
{
  fields.clear();
  std::string cur;
  bool in_quotes = false, was_quoted = false;
  auto flush = [&]() {
    if(!was_quoted)
    {
      const std::size_t b = cur.find_first_not_of(" \t");
      const std::size_t e = cur.find_last_not_of(" \t");
      cur = b == std::string::npos ? std::string() : cur.substr(b, e - b + 1);
    }
    fields.push_back(cur);
    cur.clear();
    was_quoted = false;
  };
  for(std::size_t i = 0; i < line.size(); ++i)
  {
    const char c = line[i];
    if(in_quotes)
    {
      if(c == '"')
      {
        if(i + 1 < line.size() && line[i + 1] == '"') { cur += '"'; ++i; }
        else in_quotes = false;
      }
      else cur += c;
    }
    else if(c == '"')
    {
      const bool blank = cur.find_first_not_of(" \t") == std::string::npos;
      if(!blank) return false; // a quote in the middle of an unquoted field
      cur.clear();
      in_quotes = true;
      was_quoted = true;
    }
    else if(c == ',') flush();
    else if(was_quoted)
    {
      if(c != ' ' && c != '\t') return false; // text after a closing quote
    }
    else cur += c;
  }
  if(in_quotes) return false;
  flush();
  return true;
}

CGAL_BOF_INLINE std::string lowercase(std::string s)
{
  for(char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

CGAL_BOF_INLINE bool has_whitespace(const std::string& s)
{
  for(char c : s)
    if(std::isspace(static_cast<unsigned char>(c))) return true;
  return false;
}

CGAL_BOF_INLINE void check_writable_classification(const std::string& file, const Classification& c, const std::string& forbidden)
{
  if(c.classes.empty()) throw Invalid_input(file, "cannot write a classification without classes");
  std::vector<std::string> names, ids;
  auto check_token = [&](const std::string& s, const std::string& what) {
    if(s.empty()) throw Invalid_input(file, what + " is empty");
    if(has_whitespace(s)) throw Invalid_input(file, what + " " + quote_text(s) + " contains white space");
    if(s.find_first_of(forbidden) != std::string::npos)
      throw Invalid_input(file, what + " " + quote_text(s) + " contains one of the characters " + quote_text(forbidden));
  };
  for(const Classification::Class& k : c.classes)
  {
    check_token(k.name, "a class name");
    check_token(k.parent, "the parent of class " + quote_text(k.name));
    for(const std::string& n : names)
      if(n == k.name) throw Invalid_input(file, "class " + quote_text(k.name) + " appears twice");
    if(k.models.empty()) throw Invalid_input(file, "class " + quote_text(k.name) + " has no model (empty classes are not allowed)");
    names.push_back(k.name);
    for(const std::string& id : k.models) check_token(id, "a model id of class " + quote_text(k.name));
    ids.insert(ids.end(), k.models.begin(), k.models.end());
  }
  std::vector<std::string> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  for(std::size_t i = 1; i < sorted.size(); ++i)
    if(sorted[i] == sorted[i - 1]) throw Invalid_input(file, "model id " + quote_text(sorted[i]) + " appears twice");
}

} // namespace internal

CGAL_BOF_INLINE Classification read_cla(const std::string& file)
{
  using internal::at_line;
  using internal::quote_text;
  const std::vector<internal::Text_line> lines = internal::read_text_lines(file, "classification file");
  std::size_t li = 0;
  auto next_nonblank = [&]() -> const internal::Text_line* {
    while(li < lines.size() && lines[li].fields.empty()) ++li;
    return li < lines.size() ? &lines[li++] : nullptr;
  };
  const std::size_t last_line = lines.empty() ? 1 : lines.back().number;
  const std::string at_end = "end of file (line " + std::to_string(last_line) + "): ";

  const internal::Text_line* header = next_nonblank();
  if(header == nullptr) throw Invalid_input(file, "the file is empty (expected the header 'PSB 1')");
  if(header->fields[0] != "PSB")
    throw Invalid_input(file, at_line(header->number) + "expected the header 'PSB 1', found " + quote_text(header->text) +
                                  " (not a PSB .cla file)");
  if(header->fields.size() != 2)
    throw Invalid_input(file, at_line(header->number) + "expected the header 'PSB 1' alone on its line, found " +
                                  quote_text(header->text));
  if(header->fields[1] != "1")
    throw Invalid_input(file, at_line(header->number) + "unsupported PSB format " + quote_text(header->fields[1]) +
                                  " (only 'PSB 1' is read)");

  const internal::Text_line* counts = next_nonblank();
  if(counts == nullptr)
    throw Invalid_input(file, at_end + "expected 'numClasses numModels' after the header, found nothing");
  std::size_t n_classes = 0, n_models = 0;
  if(counts->fields.size() != 2 || !internal::parse_count(counts->fields[0], n_classes) ||
     !internal::parse_count(counts->fields[1], n_models))
    throw Invalid_input(file, at_line(counts->number) +
                                  "expected 'numClasses numModels' (two non-negative integers), found " + quote_text(counts->text));
  if(n_classes == 0) throw Invalid_input(file, at_line(counts->number) + "the header announces 0 classes");
  if(n_models == 0) throw Invalid_input(file, at_line(counts->number) + "the header announces 0 models");
  const std::string header_counts = "the header (line " + std::to_string(counts->number) + ")";

  Classification result;
  result.file = file;
  struct Seen
  {
    std::string id;
    std::size_t line;
    std::size_t cls;
  };
  std::vector<Seen> seen; // sorted by id, for duplicates
  std::size_t total = 0;
  for(;;)
  {
    const internal::Text_line* l = next_nonblank();
    if(l == nullptr) break;
    const Classification::Class* previous = result.classes.empty() ? nullptr : &result.classes.back();
    const std::string previous_says =
        previous == nullptr ? std::string()
                            : "class " + quote_text(previous->name) + " (line " + std::to_string(previous->line) + ") announces " +
                                  internal::count_of(previous->models.size(), "model");
    if(result.classes.size() == n_classes)
    {
      if(l->fields.size() == 1)
        throw Invalid_input(file, at_line(l->number) + "unexpected " + quote_text(l->text) + " after the last class: " +
                                      previous_says + " but lists more");
      throw Invalid_input(file, at_line(l->number) + header_counts + " announces " + internal::count_of(n_classes, "class") +
                                    ", but more follow (" + quote_text(l->text) + ")");
    }
    if(l->fields.size() == 1 && previous != nullptr)
      throw Invalid_input(file, at_line(l->number) + "expected a class line 'name parent count', found " + quote_text(l->text) +
                                    ": " + previous_says + " but lists more");
    if(l->fields.size() != 3)
      throw Invalid_input(file, at_line(l->number) + "a class line has 3 fields 'name parent count', found " +
                                    std::to_string(l->fields.size()) + ": " + quote_text(l->text));
    Classification::Class k;
    k.name = l->fields[0];
    k.parent = l->fields[1];
    k.line = l->number;
    std::size_t count = 0;
    if(!internal::parse_count(l->fields[2], count))
      throw Invalid_input(file, at_line(l->number) + "the model count " + quote_text(l->fields[2]) + " of class " +
                                    quote_text(k.name) + " is not a non-negative integer");
    if(count == 0)
      throw Invalid_input(file, at_line(l->number) + "class " + quote_text(k.name) +
                                    " is empty (0 models); every class needs at least one model");
    if(k.name == "0") throw Invalid_input(file, at_line(l->number) + "'0' is reserved for 'no parent' and cannot name a class");
    for(const Classification::Class& other : result.classes)
      if(other.name == k.name)
        throw Invalid_input(file, at_line(l->number) + "class " + quote_text(k.name) + " is already defined at line " +
                                      std::to_string(other.line));
    if(k.parent != "0")
    {
      bool defined = false;
      for(const Classification::Class& other : result.classes) defined = defined || other.name == k.parent;
      if(!defined)
        throw Invalid_input(file, at_line(l->number) + "the parent " + quote_text(k.parent) + " of class " + quote_text(k.name) +
                                      " is not a class defined above (0 means no parent)");
    }
    const std::string announces =
        "class " + quote_text(k.name) + " (line " + std::to_string(k.line) + ") announces " + internal::count_of(count, "model");
    for(std::size_t i = 0; i < count; ++i)
    {
      const internal::Text_line* m = next_nonblank();
      if(m == nullptr)
        throw Invalid_input(file, at_end + announces + " but lists only " + std::to_string(i));
      if(m->fields.size() == 3)
        throw Invalid_input(file, at_line(m->number) + announces + " but lists only " + std::to_string(i) +
                                      ": found the class line " + quote_text(m->text) + " where model " + std::to_string(i + 1) +
                                      " was expected");
      if(m->fields.size() != 1)
        throw Invalid_input(file, at_line(m->number) + "expected one model id per line (model " + std::to_string(i + 1) +
                                      " of " + std::to_string(count) + " of class " + quote_text(k.name) + "), found " +
                                      std::to_string(m->fields.size()) + " fields: " + quote_text(m->text));
      const std::string& id = m->fields[0];
      ++total;
      if(total > n_models)
        throw Invalid_input(file, at_line(m->number) + "model " + quote_text(id) + " is model number " + std::to_string(total) +
                                      ", but " + header_counts + " announces " + internal::count_of(n_models, "model"));
      auto pos = std::lower_bound(seen.begin(), seen.end(), id, [](const Seen& s, const std::string& v) { return s.id < v; });
      if(pos != seen.end() && pos->id == id)
        throw Invalid_input(file, at_line(m->number) + "model id " + quote_text(id) + " is already listed at line " +
                                      std::to_string(pos->line) + " (class " + quote_text(result.classes.size() > pos->cls
                                                                                          ? result.classes[pos->cls].name
                                                                                          : k.name) +
                                      ")");
      seen.insert(pos, Seen{id, m->number, result.classes.size()});
      k.models.push_back(id);
      k.model_lines.push_back(m->number);
    }
    result.classes.push_back(std::move(k));
  }
  if(result.classes.size() != n_classes)
    throw Invalid_input(file, at_end + header_counts + " announces " + internal::count_of(n_classes, "class") +
                                  ", the file defines " + std::to_string(result.classes.size()));
  if(total != n_models)
    throw Invalid_input(file, at_end + header_counts + " announces " + std::to_string(n_models) +
                                  " models, the classes list " + std::to_string(total));
  return result;
}

CGAL_BOF_INLINE Classification read_classes_csv(const std::string& file)
{
  using internal::at_line;
  using internal::quote_text;
  const std::vector<internal::Text_line> lines = internal::read_text_lines(file, "classification file");
  std::size_t li = 0;
  while(li < lines.size() && lines[li].fields.empty()) ++li;
  if(li == lines.size()) throw Invalid_input(file, "the file is empty (expected the header 'model,class')");
  const internal::Text_line& header = lines[li++];
  std::vector<std::string> fields;
  if(!internal::split_csv_line(header.text, fields))
    throw Invalid_input(file, at_line(header.number) + "malformed quotes in the header " + quote_text(header.text));
  std::size_t model_col = fields.size(), class_col = fields.size();
  for(std::size_t i = 0; i < fields.size(); ++i)
  {
    const std::string f = internal::lowercase(fields[i]);
    if(f == "model" && model_col == fields.size()) model_col = i;
    if(f == "class" && class_col == fields.size()) class_col = i;
  }
  if(model_col == fields.size() || class_col == fields.size())
    throw Invalid_input(file, at_line(header.number) + "the header must name the columns 'model' and 'class', found " +
                                  quote_text(header.text));
  const std::size_t n_fields = fields.size();

  Classification result;
  result.file = file;
  std::vector<std::pair<std::string, std::size_t>> seen; // (id, line), sorted
  for(; li < lines.size(); ++li)
  {
    const internal::Text_line& l = lines[li];
    if(l.fields.empty()) continue;
    if(!internal::split_csv_line(l.text, fields))
      throw Invalid_input(file, at_line(l.number) + "malformed quotes in " + quote_text(l.text));
    if(fields.size() != n_fields)
      throw Invalid_input(file, at_line(l.number) + std::to_string(fields.size()) + " fields, but the header (line " +
                                    std::to_string(header.number) + ") has " + std::to_string(n_fields) + ": " + quote_text(l.text));
    const std::string& id = fields[model_col];
    const std::string& name = fields[class_col];
    if(id.empty()) throw Invalid_input(file, at_line(l.number) + "the model field is empty");
    if(name.empty()) throw Invalid_input(file, at_line(l.number) + "the class of model " + quote_text(id) + " is empty");
    auto pos = std::lower_bound(seen.begin(), seen.end(), std::make_pair(id, std::size_t(0)));
    if(pos != seen.end() && pos->first == id)
      throw Invalid_input(file, at_line(l.number) + "model " + quote_text(id) + " is already listed at line " +
                                    std::to_string(pos->second));
    seen.insert(pos, std::make_pair(id, l.number));
    Classification::Class* k = nullptr;
    for(Classification::Class& c : result.classes)
      if(c.name == name) k = &c;
    if(k == nullptr)
    {
      Classification::Class c;
      c.name = name;
      c.line = l.number;
      result.classes.push_back(c);
      k = &result.classes.back();
    }
    k->models.push_back(id);
    k->model_lines.push_back(l.number);
  }
  if(result.classes.empty()) throw Invalid_input(file, "the file lists no model (only the header)");
  return result;
}

CGAL_BOF_INLINE Classification read_classification(const std::string& file)
{
  const std::size_t dot = file.find_last_of('.');
  const std::size_t slash = file.find_last_of("/\\");
  const bool csv = dot != std::string::npos && (slash == std::string::npos || dot > slash) &&
                   internal::lowercase(file.substr(dot + 1)) == "csv";
  return csv ? read_classes_csv(file) : read_cla(file);
}

CGAL_BOF_INLINE void write_cla(const std::string& file, const Classification& c)
{
  internal::check_writable_classification(file, c, "");
  // What read_cla() refuses must not be written: a class named 0 (it means "no parent") and a
  // parent that is not a class defined above.
  for(std::size_t i = 0; i < c.classes.size(); ++i)
  {
    const Classification::Class& k = c.classes[i];
    if(k.name == "0")
      throw Invalid_input(file, "a class named '0' cannot be written to a .cla file ('0' means 'no parent' there)");
    if(k.parent == "0") continue;
    bool defined = false;
    for(std::size_t j = 0; j < i && !defined; ++j) defined = c.classes[j].name == k.parent;
    if(!defined)
      throw Invalid_input(file, "the parent " + internal::quote_text(k.parent) + " of class " + internal::quote_text(k.name) +
                                    " is not a class listed before it (a .cla file defines parents first)");
  }
  std::ostringstream out;
  out << "PSB 1\n" << c.number_of_classes() << ' ' << c.number_of_models() << '\n';
  for(const Classification::Class& k : c.classes)
  {
    out << '\n' << k.name << ' ' << k.parent << ' ' << k.models.size() << '\n';
    for(const std::string& id : k.models) out << id << '\n';
  }
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  if(!f) throw Invalid_input(file, "cannot open the file for writing");
  f << out.str();
  f.flush();
  if(!f) throw Invalid_input(file, "writing the classification failed");
}

CGAL_BOF_INLINE void write_classes_csv(const std::string& file, const Classification& c, const std::string& model_prefix)
{
  internal::check_writable_classification(file, c, ",\"");
  if(internal::has_whitespace(model_prefix) || model_prefix.find_first_of(",\"") != std::string::npos)
    throw Invalid_input(file, "the model prefix " + internal::quote_text(model_prefix) + " contains white space, a comma or a quote");
  std::ostringstream out;
  out << "model,class\n";
  for(const Classification::Class& k : c.classes)
    for(const std::string& id : k.models) out << model_prefix << id << ',' << k.name << '\n';
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  if(!f) throw Invalid_input(file, "cannot open the file for writing");
  f << out.str();
  f.flush();
  if(!f) throw Invalid_input(file, "writing the classification failed");
}

} // namespace CGAL_bof

#endif // CGAL_BOF_DATASETS_INTERNAL_READ_CLASSIFICATION_IMPL_H
