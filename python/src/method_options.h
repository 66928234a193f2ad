/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * The parameters of SDAU as a pcl::decomp::ParameterTable, so that keyword arguments map
 * onto them by leaf name.
 *
 * Interim: SDAU's parameters are moving into pcl::SDAUParameters with its own table (issue
 * 24), as the mesh methods' already have (the bindings use FuzzyCutParameters and
 * CriticalPointParameters directly). Until it lands, the struct below mirrors the class's
 * setters under the names the tool spells as options, takes its defaults from a
 * default-constructed class (so there is still one place for each default) and copies the
 * values back with the setters.
 */
#pragma once

#include <pcl/decomp/parameter_table.h>
#include <pcl/segmentation/sdau_segmentation.h>

namespace pcl_shape_decomp
{

struct SdauOptions
{
  using Sdau = pcl::SDAUSegmentation<pcl::PointXYZ>;
  int k;
  double max_dist;
  Sdau::MarkerSource markers;
  int views;
  double contour_radius, hull_tolerance, marker_distance;
  int min_marker_cluster, geodesic_sources;
  double persistence, concavity, concave_penalty, noise_factor;
  bool core;
  double variation, merge_concave, fold_angle, limb_window, min_part;
  bool orient;
  int noise_neighbours;
  bool adaptive_scale;
  int threads;

  explicit SdauOptions (const Sdau& d);
  pcl::decomp::ParameterTable
  table ();
  void
  applyTo (Sdau& d) const;
};

} // namespace pcl_shape_decomp
