// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// X-macro list of the named parameters of CGAL_bof (no include guard on purpose: it is included
// several times with different definitions of CGAL_BOF_add_named_parameter, like CGAL's own
// CGAL/STL_Extension/internal/parameters_interface.h).
// Columns: tag type, tag value, creator / member function name.
// Named parameters that CGAL already has (vertex_point_map, vertex_index_map, geom_traits,
// random_seed, verbose, number_of_iterations, ...) are reused, never redefined here.

// ---- stage 0: preparation
CGAL_BOF_add_named_parameter(normalize_area_t, normalize_area, normalize_area)
CGAL_BOF_add_named_parameter(center_mesh_t, center_mesh, center_mesh)
CGAL_BOF_add_named_parameter(preparation_report_t, preparation_report, preparation_report)
CGAL_BOF_add_named_parameter(keep_largest_component_t, keep_largest_component, keep_largest_component)
CGAL_BOF_add_named_parameter(target_vertices_t, target_vertices, target_vertices)
CGAL_BOF_add_named_parameter(fair_holes_t, fair_holes, fair_holes)
CGAL_BOF_add_named_parameter(maximum_hole_edges_t, maximum_hole_edges, maximum_hole_edges)

// ---- stage 1: spectral
CGAL_BOF_add_named_parameter(number_of_eigenpairs_t, number_of_eigenpairs, number_of_eigenpairs)
CGAL_BOF_add_named_parameter(mass_matrix_type_t, mass_matrix_type, mass_matrix_type)
CGAL_BOF_add_named_parameter(spectral_traits_t, spectral_traits, spectral_traits)
CGAL_BOF_add_named_parameter(eigen_shift_t, eigen_shift, eigen_shift)
CGAL_BOF_add_named_parameter(eigenpair_margin_t, eigenpair_margin, eigenpair_margin)
CGAL_BOF_add_named_parameter(cotangent_epsilon_t, cotangent_epsilon, cotangent_epsilon)
CGAL_BOF_add_named_parameter(eigenbasis_cache_t, eigenbasis_cache, eigenbasis_cache)

// ---- stage 2: feature points
CGAL_BOF_add_named_parameter(feature_detector_t, feature_detector, feature_detector)
CGAL_BOF_add_named_parameter(large_diffusion_time_t, large_diffusion_time, large_diffusion_time)
CGAL_BOF_add_named_parameter(small_diffusion_time_t, small_diffusion_time, small_diffusion_time)
CGAL_BOF_add_named_parameter(extremum_rule_t, extremum_rule, extremum_rule)
CGAL_BOF_add_named_parameter(merge_radius_t, merge_radius, merge_radius)
CGAL_BOF_add_named_parameter(intersection_radius_t, intersection_radius, intersection_radius)
CGAL_BOF_add_named_parameter(feature_points_output_t, feature_points_output, feature_points_output)

// ---- stage 3: mapping function
CGAL_BOF_add_named_parameter(spectral_distance_t, spectral_distance, spectral_distance)
CGAL_BOF_add_named_parameter(mapping_aggregation_t, mapping_aggregation, mapping_aggregation)
CGAL_BOF_add_named_parameter(vertex_mapping_map_t, vertex_mapping_map, vertex_mapping_map)
CGAL_BOF_add_named_parameter(source_vertex_output_t, source_vertex_output, source_vertex_output)
CGAL_BOF_add_named_parameter(boundary_extremity_min_edges_t, boundary_extremity_min_edges, boundary_extremity_min_edges)

// ---- stage 4: level curves
CGAL_BOF_add_named_parameter(curve_extractor_t, curve_extractor, curve_extractor)
CGAL_BOF_add_named_parameter(number_of_levels_t, number_of_levels, number_of_levels)
CGAL_BOF_add_named_parameter(number_of_samples_per_curve_t, number_of_samples_per_curve, number_of_samples_per_curve)
CGAL_BOF_add_named_parameter(minimum_loop_size_t, minimum_loop_size, minimum_loop_size)
CGAL_BOF_add_named_parameter(minimum_loop_length_t, minimum_loop_length, minimum_loop_length)
CGAL_BOF_add_named_parameter(keep_surface_locations_t, keep_surface_locations, keep_surface_locations)
CGAL_BOF_add_named_parameter(curve_statistics_t, curve_statistics, curve_statistics)
CGAL_BOF_add_named_parameter(eigenbasis_output_t, eigenbasis_output, eigenbasis_output)

// ---- stage 5: curve distance
CGAL_BOF_add_named_parameter(curve_distance_t, curve_distance, curve_distance)
CGAL_BOF_add_named_parameter(allow_reflection_t, allow_reflection, allow_reflection)
CGAL_BOF_add_named_parameter(seed_search_t, seed_search, seed_search)
CGAL_BOF_add_named_parameter(number_of_seed_candidates_t, number_of_seed_candidates, number_of_seed_candidates)
CGAL_BOF_add_named_parameter(use_reparametrization_t, use_reparametrization, use_reparametrization)
CGAL_BOF_add_named_parameter(dp_neighborhood_t, dp_neighborhood, dp_neighborhood)
CGAL_BOF_add_named_parameter(dp_band_width_t, dp_band_width, dp_band_width)
CGAL_BOF_add_named_parameter(use_closure_projection_t, use_closure_projection, use_closure_projection)
CGAL_BOF_add_named_parameter(closure_tolerance_t, closure_tolerance, closure_tolerance)
CGAL_BOF_add_named_parameter(closure_max_iterations_t, closure_max_iterations, closure_max_iterations)
CGAL_BOF_add_named_parameter(alignment_refinements_t, alignment_refinements, alignment_refinements)
CGAL_BOF_add_named_parameter(warp_refinement_iterations_t, warp_refinement_iterations, warp_refinement_iterations)
CGAL_BOF_add_named_parameter(warp_interpolation_t, warp_interpolation, warp_interpolation)
CGAL_BOF_add_named_parameter(curve_distance_symmetrization_t, curve_distance_symmetrization, curve_distance_symmetrization)
CGAL_BOF_add_named_parameter(karcher_step_size_t, karcher_step_size, karcher_step_size)
CGAL_BOF_add_named_parameter(karcher_gradient_tolerance_t, karcher_gradient_tolerance, karcher_gradient_tolerance)
CGAL_BOF_add_named_parameter(karcher_energy_tolerance_t, karcher_energy_tolerance, karcher_energy_tolerance)
CGAL_BOF_add_named_parameter(initial_mean_t, initial_mean, initial_mean)
CGAL_BOF_add_named_parameter(aligned_srv_output_t, aligned_srv_output, aligned_srv_output)
CGAL_BOF_add_named_parameter(tangent_vector_output_t, tangent_vector_output, tangent_vector_output)

// ---- stages 6-9: vocabulary, bag of features, retrieval, evaluation
CGAL_BOF_add_named_parameter(number_of_keyshapes_t, number_of_keyshapes, number_of_keyshapes)
CGAL_BOF_add_named_parameter(clustering_method_t, clustering_method, clustering_method)
CGAL_BOF_add_named_parameter(number_of_restarts_t, number_of_restarts, number_of_restarts)
CGAL_BOF_add_named_parameter(pca_dimension_t, pca_dimension, pca_dimension)
CGAL_BOF_add_named_parameter(karcher_sample_size_t, karcher_sample_size, karcher_sample_size)
CGAL_BOF_add_named_parameter(number_of_threads_t, number_of_threads, number_of_threads)
CGAL_BOF_add_named_parameter(soft_assignment_t, soft_assignment, soft_assignment)
CGAL_BOF_add_named_parameter(histogram_normalization_t, histogram_normalization, histogram_normalization)
CGAL_BOF_add_named_parameter(histogram_distance_t, histogram_distance, histogram_distance)
CGAL_BOF_add_named_parameter(number_of_level_bands_t, number_of_level_bands, number_of_level_bands)
CGAL_BOF_add_named_parameter(size_weight_t, size_weight, size_weight)
CGAL_BOF_add_named_parameter(level_weight_t, level_weight, level_weight)
CGAL_BOF_add_named_parameter(tf_idf_weighting_t, tf_idf_weighting, tf_idf_weighting)
CGAL_BOF_add_named_parameter(include_query_t, include_query, include_query)
CGAL_BOF_add_named_parameter(e_measure_cutoff_t, e_measure_cutoff, e_measure_cutoff)
CGAL_BOF_add_named_parameter(number_of_recall_levels_t, number_of_recall_levels, number_of_recall_levels)
CGAL_BOF_add_named_parameter(progress_callback_t, progress_callback, progress_callback)

// ---- datasets: the synthetic default (Datasets/make_synthetic_dataset.h)
CGAL_BOF_add_named_parameter(pose_index_t, pose_index, pose_index)
CGAL_BOF_add_named_parameter(target_number_of_vertices_t, target_number_of_vertices, target_number_of_vertices)

// ---- baselines: ShapeDNA, HKS bag of features, ICC
CGAL_BOF_add_named_parameter(number_of_eigenvalues_t, number_of_eigenvalues, number_of_eigenvalues)
CGAL_BOF_add_named_parameter(eigenvalue_normalization_t, eigenvalue_normalization, eigenvalue_normalization)
CGAL_BOF_add_named_parameter(eigenvalue_reweighting_t, eigenvalue_reweighting, eigenvalue_reweighting)
CGAL_BOF_add_named_parameter(number_of_hks_times_t, number_of_hks_times, number_of_hks_times)
CGAL_BOF_add_named_parameter(number_of_words_t, number_of_words, number_of_words)
CGAL_BOF_add_named_parameter(samples_per_model_t, samples_per_model, samples_per_model)
CGAL_BOF_add_named_parameter(time_scale_range_t, time_scale_range, time_scale_range)
CGAL_BOF_add_named_parameter(partial_tolerance_t, partial_tolerance, partial_tolerance)
CGAL_BOF_add_named_parameter(empty_level_penalty_t, empty_level_penalty, empty_level_penalty)
CGAL_BOF_add_named_parameter(curve_matching_t, curve_matching, curve_matching)

// ---- partial models: partial and combined queries (Datasets/make_partial_model.h, make_combined_model.h)
CGAL_BOF_add_named_parameter(ball_distance_t, ball_distance, ball_distance)
CGAL_BOF_add_named_parameter(ball_center_t, ball_center, ball_center)
CGAL_BOF_add_named_parameter(ball_center_candidates_t, ball_center_candidates, ball_center_candidates)
CGAL_BOF_add_named_parameter(ball_diffusion_time_t, ball_diffusion_time, ball_diffusion_time)
CGAL_BOF_add_named_parameter(eigenbasis_t, eigenbasis, eigenbasis)
CGAL_BOF_add_named_parameter(area_tolerance_t, area_tolerance, area_tolerance)
CGAL_BOF_add_named_parameter(number_of_attempts_t, number_of_attempts, number_of_attempts)
CGAL_BOF_add_named_parameter(minimum_remaining_vertices_t, minimum_remaining_vertices, minimum_remaining_vertices)
CGAL_BOF_add_named_parameter(minimum_remaining_area_t, minimum_remaining_area, minimum_remaining_area)
CGAL_BOF_add_named_parameter(vertex_origin_output_t, vertex_origin_output, vertex_origin_output)
CGAL_BOF_add_named_parameter(combination_axis_t, combination_axis, combination_axis)
CGAL_BOF_add_named_parameter(bridge_length_t, bridge_length, bridge_length)
CGAL_BOF_add_named_parameter(bridge_hole_area_t, bridge_hole_area, bridge_hole_area)
CGAL_BOF_add_named_parameter(bridge_neck_t, bridge_neck, bridge_neck)

// ---- ICC baseline: the all-pairs mode and a precomputed tangent embedding (Baselines/icc_distance.h)
CGAL_BOF_add_named_parameter(icc_distance_mode_t, icc_distance_mode, icc_distance_mode)
CGAL_BOF_add_named_parameter(tangent_embedding_t, tangent_embedding, tangent_embedding)
