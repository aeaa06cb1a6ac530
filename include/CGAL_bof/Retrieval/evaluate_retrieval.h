// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_RETRIEVAL_EVALUATE_RETRIEVAL_H
#define CGAL_BOF_RETRIEVAL_EVALUATE_RETRIEVAL_H

/// \file evaluate_retrieval.h
/// Stage 9: retrieval scores of a distance matrix and class labels — nearest neighbour (NN),
/// first tier (FT), second tier (ST), E-measure (E), discounted cumulative gain (DCG), a
/// precision–recall curve, per query, per class and averaged — under the two conventions of
/// DESIGN.md §4.
///
/// **Input.** Row q of the matrix is the query q: D(q, j) is the dissimilarity of model j to
/// query q (smaller = more similar; the matrix need not be symmetric). Labels give the class of
/// each model; two models are in the same class when their labels compare equal. Classes are
/// numbered in the order of first appearance, so with the models in `.cla` order (`Dataset`) the
/// per-class table follows the `.cla` file, like psbTable's. NaN entries are rejected.
///
/// **Ranking (both conventions).** For a query q, the other models are sorted by increasing
/// D(q, j), ties broken by increasing model index j (psbTable's stable `compareRanks`). The query
/// is removed from its own ranking: the list has N − 1 entries. psbTable obtains this by setting
/// D(q, q) = FLT_MAX; both agree whenever every entry is below FLT_MAX. Note that psbTable reads a
/// float32 file: to rank exactly as psbTable does on the matrix written by `write_psb_matrix()`,
/// evaluate the float-rounded matrix (`D.cast<float>()`, or the matrix read back), since rounding
/// may create ties.
///
/// **PSB convention (default, `include_query = false`: Princeton Shape Benchmark `psbTable`).**
/// |C| is the size of the query's class, query included; the ranked list L has N − 1 entries of
/// which c = |C| − 1 are relevant; hits(k) is the number of relevant entries among the first k.
/// - NN = 1 if L_1 is in the class, else 0.
/// - FT = hits(c) / c.
/// - ST = hits(min(2c, N − 1)) / c.
/// - E = 2 / (1/P + 1/R) with K = min(`e_measure_cutoff`, N − 1) (32 by default), P = hits(K)/K,
///   R = hits(K)/c; E = 0 when hits(K) = 0. (The F1 score; psbTable's "E-measure".)
/// - DCG = [G_1 + Σ_{r=2}^{N−1} G_r / log2(r)] / [1 + Σ_{r=2}^{c} 1/log2(r)], G_r = 1 if L_r is
///   relevant (the ideal list has its c relevant models first).
/// - A query with c = 0 (a class of one model) gets FT = ST = E = DCG = 0.
/// - Averages: **micro** (the numbers `nn, ft, st, e, dcg` of `Retrieval_scores`): mean over the
///   queries whose class is not a "misc" class and has more than 2 models (psbTable's CUTOFF = 2);
///   per class: mean over the models of the class; **macro** (`Retrieval_scores::macro`): mean of
///   the class means over the same classes. A class is "misc" when its name is `misc` (DESIGN.md
///   §4) or `-1` (the `MISC_CLASS` of PSBClaParse.h); its members still appear, as non-relevant
///   models, in the rankings of the other queries.
///
/// **Paper convention (`include_query = true`, algorithms.md §5.3: the seed paper's Table 1).**
/// The query is put at rank 1 of its own list: L = (q, then the N − 1 others as above), N entries,
/// c = |C| relevant ones (the query counts).
/// - NN = 1 if the first result *other than the query* is in the class (as in the PSB convention).
/// - FT = hits(|C|) / |C|, ST = hits(min(2|C|, N)) / |C|.
/// - E as above with K = min(`e_measure_cutoff`, N), R = hits(K)/|C|; `e_measure_cutoff` defaults
///   to 10 in this convention. On 5 classes of 5 models: E = 2·hits(10)/15 = (2/3)·ST for every
///   query, and every average is a multiple of 1/25.
/// - DCG as above over the N entries of L, normalised by 1 + Σ_{r=2}^{|C|} 1/log2(r).
/// - Same averaging and skipping rules as the PSB convention.
///
/// **Precision–recall (psbPlot, both conventions).** psbPlot.c compiles with `USE_QUERY 1`: the
/// query stays in its ranking. Per query, the full row including D(q, q) is sorted as above (in
/// the paper convention the query is put first instead; with a zero diagonal and positive
/// off-diagonal entries the two coincide), cSize = |C| relevant entries (the query is one), and
/// the k-th relevant entry at rank r_k gives P_k = k / r_k, k = 1..cSize. With S =
/// `number_of_recall_levels` (20), recall level j = 1..S is ρ_j = j/S and the precision there is
/// interpolated linearly between neighbouring P_k: x = ρ_j·cSize − 1, P = (1 − dx)·P_{⌊x⌋+1} +
/// dx·P_{min(⌊x⌋+2, cSize)}, dx = x − ⌊x⌋ (computed exactly in rational arithmetic; psbPlot uses
/// float). A query is skipped at level j when cSize < S/j (ρ_j below 1/cSize: there is no data
/// point to interpolate from), and skipped entirely when cSize < 2 or its class is "misc" —
/// psbPlot's rules; note that, unlike psbTable, psbPlot keeps classes of 2 models in its micro
/// average. `Retrieval_scores::pr_curve` is the micro average at each level over the queries not
/// skipped there; `number_of_queries[j]` says how many; a level where every query is skipped
/// holds precision 0, as psbPlot writes it (plotters should skip it: `write_pr_curves_svg()` and
/// `write_pr_curves_csv()` do). Per class: the mean over the queries of the class (psbPlot's
/// `-class`); macro (`macro_pr_curve`): the mean of the class curves over the non-misc classes of
/// more than 2 models that are defined at that level (psbPlot's `-macro`).
///
/// **Queries that are not in the database** (`evaluate_query_retrieval()`, partial retrieval):
/// the Q × N matrix holds the distances from each query (rows) to the N database models
/// (columns). For a query, an optional excluded index removes one database model (typically the
/// complete original the partial query was cut from) from its ranking. The ranked list L holds the
/// N' database models that are not excluded (N' = N or N − 1), sorted as above; the relevant ones
/// are the database models whose label equals the query's label; c = their number in L. The
/// query counts as a member of its class, as in psbTable: |C| = c + 1. All formulas above then
/// apply with N − 1 replaced by N' (PSB convention) and N by N' + 1 (paper convention, the query
/// being put at rank 1), the query being included at rank 1 for the precision–recall curve
/// (cSize = c + 1). A query is counted in the averages when its class is not "misc" and c + 1 > 2.
/// With the N × N matrix of a database and excluded index q for query q this reproduces
/// `evaluate_retrieval()` exactly (except that the precision–recall curve puts the query first).
/// Per class (database classes in order of first appearance, then the labels seen only among the
/// queries): mean over the counted queries of the class; `Class_retrieval_scores::size` is the
/// number of database models of the class.

#include <CGAL_bof/config.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/parameters.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofRetrieval
/// The five scores of psbTable, for one query, one class, or an average.
struct Retrieval_measures
{
  double nn = 0;  ///< nearest neighbour
  double ft = 0;  ///< first tier
  double st = 0;  ///< second tier
  double e = 0;   ///< E-measure (F1 of precision and recall over the first `e_measure_cutoff` results)
  double dcg = 0; ///< discounted cumulative gain, normalised by the ideal list
};

/// \ingroup PkgCGAL_bofRetrieval
/// A precision–recall curve sampled at `S` recall levels j/S, j = 1..S (psbPlot, see the file
/// documentation).
struct Precision_recall_curve
{
  std::vector<double> recall;                  ///< j/S, j = 1..S
  std::vector<double> precision;               ///< interpolated precision; 0 where `number_of_queries` is 0
  std::vector<std::size_t> number_of_queries;  ///< queries (or classes, for a macro average) averaged at each level

  /// Number of recall levels.
  std::size_t size() const { return recall.size(); }
  /// Whether level `i` (0-based) holds an average of at least one query.
  bool is_defined(std::size_t i) const { return i < number_of_queries.size() && number_of_queries[i] > 0; }
};

/// \ingroup PkgCGAL_bofRetrieval
/// The scores of one query.
struct Query_retrieval_scores
{
  std::size_t class_index = 0;    ///< index into `Retrieval_scores::per_class`
  std::size_t class_size = 0;     ///< |C|, the query included
  std::size_t relevant = 0;       ///< relevant entries of the ranked list: |C| − 1 (PSB) or |C| (paper)
  bool counted = false;           ///< used in the averages (class not "misc", |C| > 2)
  Retrieval_measures scores;      ///< this query's scores
};

/// \ingroup PkgCGAL_bofRetrieval
/// The scores of one class: means over its queries.
struct Class_retrieval_scores
{
  std::string name;                   ///< the label, as a string
  std::size_t size = 0;               ///< number of (database) models of the class
  std::size_t number_of_queries = 0;  ///< queries of this class
  bool counted = false;               ///< included in the micro and macro averages
  bool misc = false;                  ///< named `misc` or `-1`: never counted
  Retrieval_measures scores;          ///< means over the counted queries of the class (over all of them when none is counted)
  Precision_recall_curve pr_curve;    ///< mean precision–recall curve of the class's queries
};

/// \ingroup PkgCGAL_bofRetrieval
/// Result of `evaluate_retrieval()` and `evaluate_query_retrieval()` (conventions in the file
/// documentation). `nn, ft, st, e, dcg` are the micro averages (psbTable's default output).
struct Retrieval_scores
{
  bool include_query = false;               ///< false: PSB convention; true: the paper's
  std::size_t e_measure_cutoff = 32;        ///< the K of the E-measure that was asked for
  std::size_t number_of_recall_levels = 20; ///< S

  double nn = 0;  ///< micro average of NN
  double ft = 0;  ///< micro average of FT
  double st = 0;  ///< micro average of ST
  double e = 0;   ///< micro average of E
  double dcg = 0; ///< micro average of DCG

  Retrieval_measures macro;                ///< mean of the class means over the counted classes
  Precision_recall_curve pr_curve;         ///< micro-averaged precision–recall (psbPlot default)
  Precision_recall_curve macro_pr_curve;   ///< macro-averaged precision–recall (psbPlot `-macro`)
  std::vector<Class_retrieval_scores> per_class;  ///< one entry per class, in order of first appearance
  std::vector<Query_retrieval_scores> per_query;  ///< one entry per query (row of the matrix)

  std::size_t number_of_models = 0;          ///< N (columns of the matrix)
  std::size_t number_of_queries = 0;         ///< rows of the matrix (N for `evaluate_retrieval()`)
  std::size_t number_of_classes = 0;         ///< entries of `per_class`
  std::size_t number_of_counted_queries = 0; ///< queries in the micro average
  std::size_t number_of_counted_classes = 0; ///< classes in the macro average

  /// The micro averages as a `Retrieval_measures`.
  Retrieval_measures micro() const
  {
    Retrieval_measures m;
    m.nn = nn;
    m.ft = ft;
    m.st = st;
    m.e = e;
    m.dcg = dcg;
    return m;
  }
  /// `"psb"` or `"paper"`.
  const char* convention_name() const { return include_query ? "paper" : "psb"; }
};

/// \ingroup PkgCGAL_bofRetrieval
/// Value of an excluded index meaning "exclude nothing" (`evaluate_query_retrieval()`).
constexpr std::size_t no_excluded_model = static_cast<std::size_t>(-1);

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class M, class = void>
struct Has_rows_cols : std::false_type
{};
template <class M>
struct Has_rows_cols<M, std::void_t<decltype(std::declval<const M&>().rows()), decltype(std::declval<const M&>().cols()),
                                    decltype(std::declval<const M&>()(0, 0))>> : std::true_type
{};

// Read access to an Eigen-like matrix (rows(), cols(), m(i, j)) or a range of rows (m[i][j]).
template <class Matrix>
class Matrix_reader
{
public:
  explicit Matrix_reader(const Matrix& m) : m_(m)
  {
    if constexpr(Has_rows_cols<Matrix>::value)
    {
      rows_ = static_cast<std::size_t>(m.rows());
      cols_ = static_cast<std::size_t>(m.cols());
    }
    else
    {
      rows_ = static_cast<std::size_t>(std::size(m));
      cols_ = rows_ == 0 ? 0 : static_cast<std::size_t>(std::size(m[0]));
      for(std::size_t i = 0; i < rows_; ++i)
        if(static_cast<std::size_t>(std::size(m[i])) != cols_)
          throw Invalid_input("distance matrix", "row " + std::to_string(i) + " has " + std::to_string(std::size(m[i])) +
                                                     " entries, row 0 has " + std::to_string(cols_));
    }
  }
  std::size_t rows() const { return rows_; }
  std::size_t cols() const { return cols_; }
  double operator()(std::size_t i, std::size_t j) const
  {
    if constexpr(Has_rows_cols<Matrix>::value)
      return static_cast<double>(m_(static_cast<decltype(m_.rows())>(i), static_cast<decltype(m_.cols())>(j)));
    else
      return static_cast<double>(m_[i][j]);
  }

private:
  const Matrix& m_;
  std::size_t rows_ = 0, cols_ = 0;
};

template <class Label>
std::string label_to_string(const Label& l, std::size_t index)
{
  if constexpr(std::is_convertible<const Label&, std::string>::value)
    return std::string(l);
  else if constexpr(std::is_arithmetic<Label>::value)
    return std::to_string(l);
  else
    return "class " + std::to_string(index);
}

inline bool is_misc_class_name(const std::string& name) { return name == "misc" || name == "-1"; }

template <class Range>
std::vector<typename std::iterator_traits<decltype(std::begin(std::declval<const Range&>()))>::value_type>
copy_range(const Range& r)
{
  return {std::begin(r), std::end(r)};
}

// The classes of a label list, numbered in order of first appearance.
template <class Label>
struct Label_classes
{
  std::vector<Label> labels;
  std::vector<std::string> names;

  std::size_t find(const Label& l) const
  {
    for(std::size_t c = 0; c < labels.size(); ++c)
      if(labels[c] == l) return c;
    return labels.size();
  }
  template <class L>
  std::size_t find_or_add(const L& l)
  {
    for(std::size_t c = 0; c < labels.size(); ++c)
      if(labels[c] == l) return c;
    labels.push_back(Label(l));
    names.push_back(label_to_string(labels.back(), labels.size() - 1));
    return labels.size() - 1;
  }
};

// The ranked list of one query, the query removed.
struct Query_ranking
{
  std::vector<char> relevant;        // relevance of each entry of the list, in rank order
  std::size_t c = 0;                 // relevant entries in the list (|C| - 1)
  std::size_t query_position = 0;    // rank (0-based) of the query in psbPlot's list (query included)
};

// Sorts `candidates` by (value, index) and fills `out`.
CGAL_BOF_INLINE void rank_candidates(const std::vector<double>& row, std::vector<std::size_t>& candidates,
                                     const std::vector<std::size_t>& class_of, std::size_t query_class, Query_ranking& out);

// 1/log2(r) for r = 0..n (entries 0 and 1 unused).
CGAL_BOF_INLINE std::vector<double> inverse_log2_table(std::size_t n);

// psbTable's measures of one ranked list (see the file documentation).
CGAL_BOF_INLINE Retrieval_measures list_measures(const Query_ranking& q, bool include_query, std::size_t cutoff,
                                                 const std::vector<double>& inv_log2);

// psbPlot's interpolated precision of one query at levels j = 1..S; `defined[j-1]` is false where
// psbPlot skips the query (cSize < S/j). The list is the ranking with the query inserted at
// `query_position` as a relevant entry.
CGAL_BOF_INLINE void query_pr_curve(const Query_ranking& q, std::size_t query_position, std::size_t S,
                                    std::vector<double>& value, std::vector<char>& defined);

CGAL_BOF_INLINE Precision_recall_curve empty_pr_curve(std::size_t S);

CGAL_BOF_INLINE void finish_pr_average(Precision_recall_curve& c);

CGAL_BOF_INLINE void add_measures(Retrieval_measures& sum, const Retrieval_measures& m);

CGAL_BOF_INLINE Retrieval_measures divide_measures(Retrieval_measures m, std::size_t n);

struct Evaluation_options
{
  bool include_query = false;
  std::size_t cutoff = 32;
  std::size_t levels = 20;
};

template <class NamedParameters>
Evaluation_options read_evaluation_options(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Evaluation_options o;
  o.include_query = choose_parameter(get_parameter(np, internal_np::include_query), false);
  const long long cutoff =
      static_cast<long long>(choose_parameter(get_parameter(np, internal_np::e_measure_cutoff), o.include_query ? 10 : 32));
  const long long levels = static_cast<long long>(choose_parameter(get_parameter(np, internal_np::number_of_recall_levels), 20));
  if(cutoff < 1) throw Invalid_input("evaluate_retrieval", "e_measure_cutoff must be at least 1 (got " + std::to_string(cutoff) + ")");
  if(levels < 1)
    throw Invalid_input("evaluate_retrieval", "number_of_recall_levels must be at least 1 (got " + std::to_string(levels) + ")");
  o.cutoff = static_cast<std::size_t>(cutoff);
  o.levels = static_cast<std::size_t>(levels);
  return o;
}

// Everything after the rankings: per-query measures, PR, per-class and averages.
// `rankings[q]`, `query_class[q]`, `pr_query_position[q]` per query; `class_sizes`/`class_names` per class.
CGAL_BOF_INLINE Retrieval_scores assemble_scores(const std::vector<Query_ranking>& rankings, const std::vector<std::size_t>& query_class,
                                                 const std::vector<std::size_t>& pr_query_position,
                                                 const std::vector<std::string>& class_names, const std::vector<std::size_t>& class_sizes,
                                                 std::size_t number_of_models, const Evaluation_options& o);

template <class Reader>
void check_no_nan(const Reader& D)
{
  for(std::size_t i = 0; i < D.rows(); ++i)
    for(std::size_t j = 0; j < D.cols(); ++j)
      if(std::isnan(D(i, j)))
        throw Invalid_input("distance matrix", "entry (" + std::to_string(i) + ", " + std::to_string(j) +
                                                   ") is NaN; a ranking needs ordered dissimilarities");
}

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofRetrieval
/// Scores the retrieval of every model of a database by every other one (conventions in the file
/// documentation).
///
/// \tparam DistanceMatrix an N × N matrix with `rows()`, `cols()` and `D(i, j)` (any Eigen dense
///         matrix or expression, e.g. `Eigen::MatrixXd`, `Eigen::MatrixXf`), or a range of N rows
///         of N numbers (`std::vector<std::vector<double>>`); row = query
/// \tparam LabelRange a range of N labels (`std::string`, integers, ...) comparable with `==`,
///         e.g. `Dataset::class_labels()`
/// \param distance_matrix the N × N dissimilarities, row = query
/// \param class_labels the class label of each model, in the order of the rows
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `include_query` | `false`: PSB psbTable convention; `true`: the seed paper's convention (query at rank 1 for FT, ST, E, DCG; NN skips it) | `bool` | `false` |
/// | `e_measure_cutoff` | K, the number of first results over which E is computed (capped by the list length) | `std::size_t` | `32`, or `10` when `include_query` is `true` |
/// | `number_of_recall_levels` | S, the recall levels j/S of the precision–recall curve | `std::size_t` | `20` |
/// \throws Invalid_input when the matrix is not square, does not match the labels, has fewer than
///         2 models or a NaN entry, when a parameter is out of range, or when no class can be
///         scored (all are "misc" or have at most 2 models)
template <class DistanceMatrix, class LabelRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Retrieval_scores evaluate_retrieval(const DistanceMatrix& distance_matrix, const LabelRange& class_labels,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Evaluation_options o = internal::read_evaluation_options(np);
  const internal::Matrix_reader<DistanceMatrix> D(distance_matrix);
  const auto labels = internal::copy_range(class_labels);
  typedef typename decltype(labels)::value_type Label;
  const std::size_t n = D.rows();
  if(D.cols() != n)
    throw Invalid_input("distance matrix", "is " + std::to_string(n) + " x " + std::to_string(D.cols()) +
                                               ", a square matrix is needed (use evaluate_query_retrieval() for queries "
                                               "that are not in the database)");
  if(labels.size() != n)
    throw Invalid_input("class labels", std::to_string(labels.size()) + " labels for a " + std::to_string(n) + " x " +
                                            std::to_string(n) + " distance matrix");
  if(n < 2) throw Invalid_input("distance matrix", "at least 2 models are needed to rank anything");
  internal::check_no_nan(D);

  internal::Label_classes<Label> classes;
  std::vector<std::size_t> class_of(n);
  for(std::size_t i = 0; i < n; ++i) class_of[i] = classes.find_or_add(labels[i]);
  std::vector<std::size_t> sizes(classes.labels.size(), 0);
  for(std::size_t i = 0; i < n; ++i) ++sizes[class_of[i]];

  std::vector<internal::Query_ranking> rankings(n);
  std::vector<std::size_t> pr_position(n, 0);
  std::vector<double> row(n);
  std::vector<std::size_t> candidates;
  for(std::size_t q = 0; q < n; ++q)
  {
    for(std::size_t j = 0; j < n; ++j) row[j] = D(q, j);
    candidates.clear();
    std::size_t before = 0; // entries ranked before the query in psbPlot's full row
    for(std::size_t j = 0; j < n; ++j)
    {
      if(j == q) continue;
      candidates.push_back(j);
      if(row[j] < row[q] || (row[j] == row[q] && j < q)) ++before;
    }
    internal::rank_candidates(row, candidates, class_of, class_of[q], rankings[q]);
    pr_position[q] = before;
  }
  return internal::assemble_scores(rankings, class_of, pr_position, classes.names, sizes, n, o);
}

/// \ingroup PkgCGAL_bofRetrieval
/// Scores the retrieval of Q queries that are not in the database (for example partial models) against a
/// database of N models (conventions in the file documentation, last paragraph).
///
/// \param query_to_database the Q × N matrix of distances (row = query), as
///        `compute_cross_distance_matrix()` returns it (same matrix types as `evaluate_retrieval()`)
/// \param query_labels the Q labels of the queries
/// \param database_labels the N labels of the database models (same label type, or comparable with `==`)
/// \param excluded_database_index empty (exclude nothing), or Q indices: entry q is the database
///        model removed from the ranking of query q (its complete original), or `no_excluded_model`
/// \param np the named parameters of `evaluate_retrieval()`
/// \throws Invalid_input on inconsistent sizes, an excluded index out of range, a NaN entry, or
///         when no query can be scored
template <class DistanceMatrix, class QueryLabelRange, class DatabaseLabelRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Retrieval_scores evaluate_query_retrieval(const DistanceMatrix& query_to_database, const QueryLabelRange& query_labels,
                                          const DatabaseLabelRange& database_labels,
                                          const std::vector<std::size_t>& excluded_database_index,
                                          const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Evaluation_options o = internal::read_evaluation_options(np);
  const internal::Matrix_reader<DistanceMatrix> D(query_to_database);
  const auto qlabels = internal::copy_range(query_labels);
  const auto dlabels = internal::copy_range(database_labels);
  typedef typename decltype(dlabels)::value_type Label;
  const std::size_t nq = D.rows(), n = D.cols();
  if(qlabels.size() != nq)
    throw Invalid_input("query labels", std::to_string(qlabels.size()) + " labels for the " + std::to_string(nq) +
                                            " rows (queries) of the distance matrix");
  if(dlabels.size() != n)
    throw Invalid_input("database labels", std::to_string(dlabels.size()) + " labels for the " + std::to_string(n) +
                                               " columns (database models) of the distance matrix");
  if(!excluded_database_index.empty() && excluded_database_index.size() != nq)
    throw Invalid_input("excluded indices", std::to_string(excluded_database_index.size()) + " excluded indices for " +
                                                std::to_string(nq) + " queries (give one per query, or none)");
  if(nq == 0) throw Invalid_input("distance matrix", "has no query (no row)");
  if(n == 0) throw Invalid_input("distance matrix", "has no database model (no column)");
  for(std::size_t q = 0; q < excluded_database_index.size(); ++q)
    if(excluded_database_index[q] != no_excluded_model && excluded_database_index[q] >= n)
      throw Invalid_input("excluded indices", "query " + std::to_string(q) + " excludes database model " +
                                                  std::to_string(excluded_database_index[q]) + " but the database has " +
                                                  std::to_string(n) + " models");
  internal::check_no_nan(D);

  internal::Label_classes<Label> classes;
  std::vector<std::size_t> class_of(n);
  for(std::size_t j = 0; j < n; ++j) class_of[j] = classes.find_or_add(dlabels[j]);
  std::vector<std::size_t> query_class(nq);
  for(std::size_t q = 0; q < nq; ++q) query_class[q] = classes.find_or_add(qlabels[q]);
  std::vector<std::size_t> sizes(classes.labels.size(), 0);
  for(std::size_t j = 0; j < n; ++j) ++sizes[class_of[j]];

  std::vector<internal::Query_ranking> rankings(nq);
  std::vector<std::size_t> pr_position(nq, 0);
  std::vector<double> row(n);
  std::vector<std::size_t> candidates;
  for(std::size_t q = 0; q < nq; ++q)
  {
    const std::size_t excluded = excluded_database_index.empty() ? no_excluded_model : excluded_database_index[q];
    for(std::size_t j = 0; j < n; ++j) row[j] = D(q, j);
    candidates.clear();
    for(std::size_t j = 0; j < n; ++j)
      if(j != excluded) candidates.push_back(j);
    internal::rank_candidates(row, candidates, class_of, query_class[q], rankings[q]);
  }
  return internal::assemble_scores(rankings, query_class, pr_position, classes.names, sizes, n, o);
}

} // namespace CGAL_bof

#if CGAL_BOF_HEADER_ONLY
#include <CGAL_bof/Retrieval/internal/evaluate_retrieval_impl.h>
#endif

#endif // CGAL_BOF_RETRIEVAL_EVALUATE_RETRIEVAL_H
