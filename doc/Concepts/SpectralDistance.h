// Documentation only: this file is read by Doxygen, never compiled.

/*!
\ingroup PkgCGAL_bofConcepts
\brief A distance between vertices given by a weight w(λ) of the eigenpairs: the Euclidean distance in a spectral embedding.

\cgalConcept

The concept `SpectralDistance` describes a distance between the vertices of a mesh that is the
Euclidean distance in a weighted spectral embedding. For an eigenbasis
\f$(\lambda_i, \varphi_i)_{i=1..k}\f$ (M-orthonormal, `CGAL_bof::Laplace_beltrami_eigenbasis`),
the embedding of a vertex \f$x\f$ is
\f[ E(x) = \big(w(\lambda_i)\,\varphi_i(x)\big)_{i=2..k}, \qquad d(x,y) = \lVert E(x) - E(y)\rVert_2 . \f]
The first eigenpair (\f$\lambda_1 = 0\f$, constant \f$\varphi_1\f$) is always skipped by the
library, so `weight()` is only called with positive eigenvalues.

A model is used by `CGAL_bof::Spectral_embedding`, `CGAL_bof::distances_from_sources()` and, through
the named parameter `spectral_distance`, by `CGAL_bof::compute_mapping_function()` (stage 3) and
`CGAL_bof::Closest_feature_point_mapping`. It must be copy constructible; a model used as the
default template argument of `CGAL_bof::Closest_feature_point_mapping` must also be default
constructible.

With a unit-area eigenbasis (the default), diffusion times are in units of area and the three
models below are invariant to the scale of the input mesh.

\cgalHasModelsBegin
\cgalHasModels{CGAL_bof::Commute_time_distance (w(λ) = 1/√λ, the default of stage 3, seed paper eq. 2)}
\cgalHasModels{CGAL_bof::Diffusion_distance (w(λ) = e^{−λt}, stage 2, seed paper eq. 1)}
\cgalHasModels{CGAL_bof::Biharmonic_distance (w(λ) = 1/λ)}
\cgalHasModelsEnd

\sa \ref bof_spectral, \ref bof_mapping_function
*/
class SpectralDistance
{
public:
  /// The weight \f$w(\lambda)\f$ of the eigenpair of eigenvalue `lambda` (> 0) in the embedding.
  double weight(double lambda) const;
};
