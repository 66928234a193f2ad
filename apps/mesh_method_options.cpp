/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "mesh_method_options.h"

#include <pcl/segmentation/critical_point_parameters.h>
#include <pcl/segmentation/fuzzy_cut_parameters.h>

const std::vector<tool::ParameterAlias>&
fuzzyCutOptionAliases ()
{
  static const std::vector<tool::ParameterAlias> aliases =
      tool::withPaperPreset<pcl::FuzzyCutParameters> ({
          {"-k", "number_of_parts", ""},
          {"--eta", "convex_eta", ""},
          {"--avg-samples", "average_samples", ""},
          {"--soft-update", "hard_update", "false"},
          {"--min-area", "min_patch_area", ""},
          {"--min-concavity", "min_boundary_concavity", ""},
          {"--min-spread", "min_dihedral_spread", ""},
          {"--min-faces", "min_patch_faces", ""},
          {"--no-split-components", "split_components", "false"},
          {"--paper-k", "given_k_from_tree", "false"},
          {"--leaf-merge", "leaf_merge_concavity", ""},
          {"--simplify", "simplification_target", ""},
          {"--simplify-above", "simplification_threshold", ""},
          {"--band", "refinement_band", ""},
      });
  return aliases;
}

const std::vector<tool::ParameterAlias>&
criticalPointOptionAliases ()
{
  static const std::vector<tool::ParameterAlias> aliases =
      tool::withPaperPreset<pcl::CriticalPointParameters> ({
          {"-k", "number_of_parts", ""},
          {"--root", "root_vertex", ""},
          {"--no-subdivide", "subdivide", "false"},
          {"--sigma-factor", "subdivision_factor", ""},
          {"--sigma", "subdivision_length", ""},
          {"--persistence", "persistence_threshold", ""},
          {"--widening", "widening_ratio", ""},
          {"--cut-ratio", "max_cut_ratio", ""},
          {"--paper-order", "highest_maximum_last", "false"},
          {"--no-contour-cut", "contour_cut", "false"},
          {"--contour-concavity", "min_contour_concavity", ""},
          {"--smooth-cut-ratio", "max_smooth_cut_ratio", ""},
      });
  return aliases;
}
