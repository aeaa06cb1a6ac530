// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_BOF_CURVE_DISTANCE_KARCHER_MEAN_H
#define CGAL_BOF_CURVE_DISTANCE_KARCHER_MEAN_H

/// \file karcher_mean.h
/// Karcher (Fréchet) mean of closed curves in the elastic shape space (algorithms.md §2.7,
/// fdasrsf's `fdacurve.karcher_mean` with the corrected 3-D tangent projection).
///
/// Algorithm: μ ← initial mean (the first curve by default), projected onto C; repeat at most
/// `number_of_iterations` times:
/// - align every input to μ (`align_to(μ, q_i)` of the `curve_distance`) → q_i*, θ_i = d(μ, q_i*);
/// - shooting vectors v_i = `srv_log_map(μ, q_i*)` (sphere log map, projected onto T_μ C);
/// - v̄ = (1/N) Σ v_i, energy E = (1/N) Σ θ_i²;
/// - stop if ‖v̄‖ ≤ `karcher_gradient_tolerance` or |ΔE| ≤ `karcher_energy_tolerance` · E;
/// - if E increased, go back to the previous mean and halve the step (fdasrsf stops instead);
/// - μ ← `srv_exp_map(μ, δ v̄)` (great circle of the pre-shape sphere, then projection onto C),
///   δ = `karcher_step_size`.
///
/// The returned mean is a unit-norm SRV on C (a point of the pre-shape sphere; its curve is
/// `srv_to_curve(mean)`, centred, unit length). Distances are in radians. The energy tolerance is
/// relative to E (fdasrsf uses an absolute 5e-3 on Σθ², which depends on N).
///
/// Threads and determinism: the N alignments of an iteration are independent; with
/// `number_of_threads` > 1 they are spread over threads (one workspace per chunk of curves), and
/// the sums are then taken sequentially in input order, so the result is bitwise
/// identical for any number of threads. The distance functor must be usable from several threads
/// (`Elastic_closed_curve_distance` is).

#include <CGAL_bof/Closed_curve_3.h>
#include <CGAL_bof/Curve_distance/Elastic_closed_curve_distance.h>
#include <CGAL_bof/Curve_distance/Square_root_velocity.h>
#include <CGAL_bof/exceptions.h>
#include <CGAL_bof/internal/check_finite.h>
#include <CGAL_bof/internal/parallel_for.h>
#include <CGAL_bof/parameters.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL_bof {

/// \ingroup PkgCGAL_bofCurveDistance
/// The result of `karcher_mean()`.
struct Karcher_mean_result
{
  /// The mean SRV (3 × T, unit norm, on C).
  Srv_matrix mean;
  /// θ_i: the elastic distance of each input to the returned mean (radians).
  std::vector<double> distances;
  /// The energy (1/N) Σ θ_i² at each iteration (at the mean of that iteration).
  std::vector<double> energies;
  /// Number of iterations (alignment passes, the final one for the outputs excluded).
  int iterations = 0;
  /// Whether a tolerance was reached (otherwise the iteration cap or the step-size floor).
  bool converged = false;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Aligns every q_i to mu: aligned[i], theta[i], tangent[i] (log map). Deterministic.
template <class CurveDistance>
void align_all_to_mean(const std::vector<Srv_matrix>& qs, const Srv_matrix& mu, const CurveDistance& distance,
                       unsigned threads, std::vector<Srv_matrix>& aligned, std::vector<double>& theta,
                       std::vector<Srv_matrix>& tangent)
{
  const std::size_t N = qs.size();
  aligned.resize(N);
  theta.resize(N);
  tangent.resize(N);
  parallel_chunks(N, threads, [&](std::size_t begin, std::size_t end) {
    Elastic_alignment_workspace ws;
    Curve_alignment a;
    for(std::size_t i = begin; i < end; ++i)
    {
      distance.align_to(mu, qs[i], a, ws);
      aligned[i] = a.aligned_srv;
      theta[i] = a.distance;
      tangent[i] = srv_log_map(mu, a.aligned_srv);
      if(!tangent[i].allFinite())
        check_finite(tangent[i], "Karcher mean", "the shooting vector of curve " + std::to_string(i) + " (coordinate, sample)");
    }
  });
}

} // namespace internal
/// \endcond

/// \ingroup PkgCGAL_bofCurveDistance
/// The Karcher mean of curves given by their SRVs (3 × T each, same T, any norm; see the file
/// documentation for the algorithm and the conventions).
///
/// \param srvs the input SRVs (for example `srv_of_closed_curve(c)` of each curve)
/// \param np optional named parameters:
/// | name | description | type | default |
/// |---|---|---|---|
/// | `curve_distance` | the aligner: any type with `align_to(target_q, q, Curve_alignment&, Elastic_alignment_workspace&) const` | `Elastic_closed_curve_distance` | `Elastic_closed_curve_distance()` |
/// | `number_of_iterations` (CGAL's) | iteration cap | `int` | `20` |
/// | `karcher_step_size` | step δ along the mean shooting vector | `double` | `0.5` |
/// | `karcher_gradient_tolerance` | stop when ‖v̄‖ is below | `double` | `1e-4` |
/// | `karcher_energy_tolerance` | stop when \|ΔE\| ≤ tolerance · E | `double` | `1e-3` |
/// | `initial_mean` | starting point (an SRV, 3 × T) | `Srv_matrix` | the first input |
/// | `number_of_threads` | threads for the alignments (results do not depend on it) | `unsigned` | `1` |
/// | `use_closure_projection`, `closure_tolerance`, `closure_max_iterations` | projection of μ onto C after each step | see `srv_exp_map()` | `true`, `1e-8`, `300` |
/// | `aligned_srv_output` | receives the inputs aligned to the returned mean | `std::vector<Srv_matrix>*` | `nullptr` |
/// | `tangent_vector_output` | receives their shooting vectors `srv_log_map(mean, aligned_i)` in T_mean C | `std::vector<Srv_matrix>*` | `nullptr` |
/// \throws Invalid_input if `srvs` is empty, or an SRV is bad (fewer than 4 columns, different
///         sizes, zero, non-finite)
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Karcher_mean_result karcher_mean(const std::vector<Srv_matrix>& srvs,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  if(srvs.empty()) throw Invalid_input("karcher_mean", "no curves");
  const auto distance = choose_parameter(get_parameter(np, internal_np::curve_distance), Elastic_closed_curve_distance());
  const int max_iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 20);
  double step = choose_parameter(get_parameter(np, internal_np::karcher_step_size), 0.5);
  const double tol_v = choose_parameter(get_parameter(np, internal_np::karcher_gradient_tolerance), 1e-4);
  const double tol_e = choose_parameter(get_parameter(np, internal_np::karcher_energy_tolerance), 1e-3);
  const unsigned threads = unsigned(choose_parameter(get_parameter(np, internal_np::number_of_threads), 1u));
  Srv_matrix mu = choose_parameter(get_parameter(np, internal_np::initial_mean), Srv_matrix());
  std::vector<Srv_matrix>* aligned_out =
      choose_parameter(get_parameter(np, internal_np::aligned_srv_output), static_cast<std::vector<Srv_matrix>*>(nullptr));
  std::vector<Srv_matrix>* tangent_out = choose_parameter(get_parameter(np, internal_np::tangent_vector_output),
                                                          static_cast<std::vector<Srv_matrix>*>(nullptr));
  if(mu.cols() == 0) mu = srvs.front();
  if(mu.cols() != srvs.front().cols())
    throw Invalid_input("karcher_mean", "the initial mean does not have the number of samples of the curves");
  if(!mu.allFinite() || mu.squaredNorm() == 0) throw Invalid_input("karcher_mean", "the initial mean is zero or not finite");
  const bool project = choose_parameter(get_parameter(np, internal_np::use_closure_projection), true);
  if(project)
    project_to_closed_srv(mu, np);
  else
    normalize_srv(mu);

  const double N = double(srvs.size());
  Karcher_mean_result result;
  std::vector<Srv_matrix> aligned, tangent;
  std::vector<double> theta;
  Srv_matrix previous_mu, previous_vbar, vbar;
  double previous_energy = -1;
  bool current = false; // aligned/tangent/theta computed at mu
  for(int it = 0; it < max_iterations; ++it)
  {
    internal::align_all_to_mean(srvs, mu, distance, threads, aligned, theta, tangent);
    current = true;
    ++result.iterations;
    double energy = 0;
    vbar = Srv_matrix::Zero(3, mu.cols());
    for(std::size_t i = 0; i < srvs.size(); ++i) // sequential, in input order
    {
      energy += theta[i] * theta[i];
      vbar += tangent[i];
    }
    energy /= N;
    vbar /= N;
    result.energies.push_back(energy);
    if(previous_energy >= 0 && energy > previous_energy)
    {
      // Went too far: back to the previous mean, half the step along its shooting vector.
      step *= 0.5;
      if(step < 1e-3)
      {
        mu = previous_mu;
        current = false;
        break;
      }
      mu = srv_exp_map(previous_mu, Srv_matrix(step * previous_vbar), np);
      current = false;
      continue;
    }
    const double nv = srv_norm(vbar);
    if(nv <= tol_v || (previous_energy >= 0 && std::abs(previous_energy - energy) <= tol_e * energy))
    {
      result.converged = true;
      break;
    }
    previous_energy = energy;
    previous_mu = mu;
    previous_vbar = vbar;
    mu = srv_exp_map(mu, Srv_matrix(step * vbar), np);
    current = false;
  }
  if(!current) internal::align_all_to_mean(srvs, mu, distance, threads, aligned, theta, tangent);
  internal::check_finite(mu, "Karcher mean", "an entry of the mean (coordinate, sample)");
  internal::check_finite(theta.begin(), theta.end(), "Karcher mean", "the distance of a curve to the mean");
  result.mean = mu;
  result.distances = theta;
  if(aligned_out != nullptr) *aligned_out = std::move(aligned);
  if(tangent_out != nullptr) *tangent_out = std::move(tangent);
  return result;
}

/// \ingroup PkgCGAL_bofCurveDistance
/// The Karcher mean of closed curves (their unit-norm SRVs, `srv_of_closed_curve()`); same
/// parameters and result as the SRV overload.
/// \throws Invalid_input for an empty range or a bad curve (fewer than 4 samples, non-finite,
///         zero length, repeated consecutive samples, different numbers of samples)
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Karcher_mean_result karcher_mean(const std::vector<Closed_curve_3>& curves,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  std::vector<Srv_matrix> q;
  q.reserve(curves.size());
  for(std::size_t i = 0; i < curves.size(); ++i) q.push_back(srv_of_closed_curve(curves[i], "curve " + std::to_string(i)));
  return karcher_mean(q, np);
}

} // namespace CGAL_bof

#endif // CGAL_BOF_CURVE_DISTANCE_KARCHER_MEAN_H
