// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_RETRIEVAL_INTERNAL_EVALUATE_RETRIEVAL_IMPL_H
#define CGAL_BOF_RETRIEVAL_INTERNAL_EVALUATE_RETRIEVAL_IMPL_H

// Definitions of the non-template functions declared in <CGAL_bof/Retrieval/evaluate_retrieval.h>: included by it in
// header-only mode, compiled once into CGAL_bof::compiled with CGAL_BOF_SEPARATE_COMPILATION.

#include <CGAL_bof/Retrieval/evaluate_retrieval.h>

namespace CGAL_bof {
namespace internal {

CGAL_BOF_INLINE void rank_candidates(const std::vector<double>& row, std::vector<std::size_t>& candidates,
                                     const std::vector<std::size_t>& class_of, std::size_t query_class, Query_ranking& out)
{
  std::sort(candidates.begin(), candidates.end(), [&row](std::size_t a, std::size_t b) {
    return row[a] < row[b] || (row[a] == row[b] && a < b);
  });
  out.relevant.resize(candidates.size());
  out.c = 0;
  for(std::size_t r = 0; r < candidates.size(); ++r)
  {
    out.relevant[r] = class_of[candidates[r]] == query_class ? 1 : 0;
    out.c += static_cast<std::size_t>(out.relevant[r]);
  }
}

CGAL_BOF_INLINE std::vector<double> inverse_log2_table(std::size_t n)
{
  std::vector<double> t(n + 1, 0.0);
  for(std::size_t r = 2; r <= n; ++r) t[r] = 1.0 / std::log2(static_cast<double>(r));
  return t;
}

CGAL_BOF_INLINE Retrieval_measures list_measures(const Query_ranking& q, bool include_query, std::size_t cutoff,
                                                 const std::vector<double>& inv_log2)
{
  Retrieval_measures m;
  m.nn = !q.relevant.empty() && q.relevant[0] ? 1.0 : 0.0;
  const std::size_t offset = include_query ? 1 : 0; // the query at rank 1
  const std::size_t length = q.relevant.size() + offset;
  const std::size_t c = q.c + offset;
  auto rel = [&](std::size_t r0) -> bool { return include_query ? (r0 == 0 || q.relevant[r0 - 1] != 0) : q.relevant[r0] != 0; };
  auto hits = [&](std::size_t k) {
    std::size_t h = 0;
    for(std::size_t r = 0; r < k && r < length; ++r) h += rel(r) ? std::size_t(1) : std::size_t(0);
    return h;
  };
  if(c == 0) return m;
  const double cd = static_cast<double>(c);
  m.ft = static_cast<double>(hits(c)) / cd;
  m.st = static_cast<double>(hits(std::min(2 * c, length))) / cd;
  const std::size_t K = std::min(cutoff, length);
  const std::size_t hk = hits(K);
  if(hk > 0)
  {
    const double recall = static_cast<double>(hk) / cd;
    const double precision = static_cast<double>(hk) / static_cast<double>(K);
    m.e = 2.0 / (1.0 / recall + 1.0 / precision);
  }
  double total = rel(0) ? 1.0 : 0.0;
  for(std::size_t r = 2; r <= length; ++r)
    if(rel(r - 1)) total += inv_log2[r];
  double ideal = 1.0;
  for(std::size_t r = 2; r <= c; ++r) ideal += inv_log2[r];
  m.dcg = total / ideal;
  return m;
}

CGAL_BOF_INLINE void query_pr_curve(const Query_ranking& q, std::size_t query_position, std::size_t S,
                                    std::vector<double>& value, std::vector<char>& defined)
{
  const std::size_t csize = q.c + 1;
  value.assign(S, 0.0);
  defined.assign(S, 0);
  if(csize < 2) return; // psbPlot: perf._num < CUTOFF
  std::vector<double> P;
  P.reserve(csize);
  std::size_t rank = 0; // 1-based rank of the current entry
  std::size_t k = 0;
  const std::size_t length = q.relevant.size() + 1;
  for(std::size_t r0 = 0; r0 < length; ++r0)
  {
    bool relevant;
    if(r0 == query_position) relevant = true;
    else relevant = q.relevant[r0 < query_position ? r0 : r0 - 1] != 0;
    rank = r0 + 1;
    if(relevant)
    {
      ++k;
      P.push_back(static_cast<double>(k) / static_cast<double>(rank));
    }
  }
  for(std::size_t j = 1; j <= S; ++j)
  {
    if(csize * j < S) continue; // cSize < S/j
    // x = (j/S)·cSize − 1 = (j·cSize − S)/S, exactly.
    const std::size_t num = j * csize - S;
    std::size_t x1 = num / S;
    const double dx = static_cast<double>(num % S) / static_cast<double>(S);
    std::size_t x2 = x1 + 1;
    if(x1 >= csize) x1 = csize - 1;
    if(x2 >= csize) x2 = csize - 1;
    value[j - 1] = P[x1] * (1.0 - dx) + P[x2] * dx;
    defined[j - 1] = 1;
  }
}

CGAL_BOF_INLINE Precision_recall_curve empty_pr_curve(std::size_t S)
{
  Precision_recall_curve c;
  c.recall.resize(S);
  for(std::size_t j = 1; j <= S; ++j) c.recall[j - 1] = static_cast<double>(j) / static_cast<double>(S);
  c.precision.assign(S, 0.0);
  c.number_of_queries.assign(S, 0);
  return c;
}

CGAL_BOF_INLINE void finish_pr_average(Precision_recall_curve& c)
{
  for(std::size_t j = 0; j < c.size(); ++j)
    if(c.number_of_queries[j] > 0) c.precision[j] /= static_cast<double>(c.number_of_queries[j]);
}

CGAL_BOF_INLINE void add_measures(Retrieval_measures& sum, const Retrieval_measures& m)
{
  sum.nn += m.nn;
  sum.ft += m.ft;
  sum.st += m.st;
  sum.e += m.e;
  sum.dcg += m.dcg;
}

CGAL_BOF_INLINE Retrieval_measures divide_measures(Retrieval_measures m, std::size_t n)
{
  if(n == 0) return m;
  const double d = static_cast<double>(n);
  m.nn /= d;
  m.ft /= d;
  m.st /= d;
  m.e /= d;
  m.dcg /= d;
  return m;
}

CGAL_BOF_INLINE Retrieval_scores assemble_scores(const std::vector<Query_ranking>& rankings, const std::vector<std::size_t>& query_class,
                                                 const std::vector<std::size_t>& pr_query_position,
                                                 const std::vector<std::string>& class_names, const std::vector<std::size_t>& class_sizes,
                                                 std::size_t number_of_models, const Evaluation_options& o)
{
  Retrieval_scores s;
  s.include_query = o.include_query;
  s.e_measure_cutoff = o.cutoff;
  s.number_of_recall_levels = o.levels;
  s.number_of_models = number_of_models;
  s.number_of_queries = rankings.size();
  s.number_of_classes = class_names.size();
  s.pr_curve = empty_pr_curve(o.levels);
  s.macro_pr_curve = empty_pr_curve(o.levels);

  std::size_t longest = 0;
  for(const Query_ranking& r : rankings) longest = std::max(longest, r.relevant.size() + 1);
  const std::vector<double> inv_log2 = inverse_log2_table(longest + 1);

  s.per_class.resize(class_names.size());
  for(std::size_t c = 0; c < class_names.size(); ++c)
  {
    s.per_class[c].name = class_names[c];
    s.per_class[c].size = class_sizes[c];
    s.per_class[c].misc = is_misc_class_name(class_names[c]);
    s.per_class[c].pr_curve = empty_pr_curve(o.levels);
  }

  std::vector<Retrieval_measures> class_sum_counted(class_names.size()), class_sum_all(class_names.size());
  std::vector<std::size_t> class_counted(class_names.size(), 0);
  Retrieval_measures micro_sum;
  std::vector<double> pr_value;
  std::vector<char> pr_defined;
  s.per_query.resize(rankings.size());
  for(std::size_t q = 0; q < rankings.size(); ++q)
  {
    const Query_ranking& r = rankings[q];
    const std::size_t c = query_class[q];
    Query_retrieval_scores& qs = s.per_query[q];
    qs.class_index = c;
    qs.class_size = r.c + 1;
    qs.relevant = r.c + (o.include_query ? 1 : 0);
    qs.scores = list_measures(r, o.include_query, o.cutoff, inv_log2);
    const bool misc = s.per_class[c].misc;
    qs.counted = !misc && qs.class_size > 2;
    Class_retrieval_scores& cs = s.per_class[c];
    ++cs.number_of_queries;
    add_measures(class_sum_all[c], qs.scores);
    if(qs.counted)
    {
      add_measures(class_sum_counted[c], qs.scores);
      ++class_counted[c];
      add_measures(micro_sum, qs.scores);
      ++s.number_of_counted_queries;
    }
    if(misc) continue; // psbPlot skips misc queries
    query_pr_curve(r, o.include_query ? 0 : pr_query_position[q], o.levels, pr_value, pr_defined);
    for(std::size_t j = 0; j < o.levels; ++j)
      if(pr_defined[j])
      {
        s.pr_curve.precision[j] += pr_value[j];
        ++s.pr_curve.number_of_queries[j];
        cs.pr_curve.precision[j] += pr_value[j];
        ++cs.pr_curve.number_of_queries[j];
      }
  }
  finish_pr_average(s.pr_curve);

  Retrieval_measures macro_sum;
  for(std::size_t c = 0; c < class_names.size(); ++c)
  {
    Class_retrieval_scores& cs = s.per_class[c];
    finish_pr_average(cs.pr_curve);
    cs.counted = class_counted[c] > 0;
    cs.scores = cs.counted ? divide_measures(class_sum_counted[c], class_counted[c])
                           : divide_measures(class_sum_all[c], cs.number_of_queries);
    if(!cs.counted) continue;
    ++s.number_of_counted_classes;
    add_measures(macro_sum, cs.scores);
    for(std::size_t j = 0; j < o.levels; ++j)
      if(cs.pr_curve.is_defined(j))
      {
        s.macro_pr_curve.precision[j] += cs.pr_curve.precision[j];
        ++s.macro_pr_curve.number_of_queries[j];
      }
  }
  finish_pr_average(s.macro_pr_curve);
  s.macro = divide_measures(macro_sum, s.number_of_counted_classes);

  if(s.number_of_counted_queries == 0)
    throw Invalid_input("class labels", "no query can be scored: every class is a 'misc' class or has at most 2 models "
                                        "(psbTable skips those), so the averages are undefined");
  const Retrieval_measures micro = divide_measures(micro_sum, s.number_of_counted_queries);
  s.nn = micro.nn;
  s.ft = micro.ft;
  s.st = micro.st;
  s.e = micro.e;
  s.dcg = micro.dcg;
  return s;
}

} // namespace internal
} // namespace CGAL_bof

#endif // CGAL_BOF_RETRIEVAL_INTERNAL_EVALUATE_RETRIEVAL_IMPL_H
