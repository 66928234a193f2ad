/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * Test helpers shared by the mesh-method tests: a bundled sample with its ground truth, and
 * the Rand index against it.
 */
#pragma once

#include <pcl/decomp/label_io.h>
#include <pcl/decomp/segmentation_metrics.h>
#include <pcl/mesh_decomp/mesh_io.h>

#include <string>
#include <vector>

namespace test_meshes
{
/** samples/<name>.off and its per-face ground truth samples/<name>.seg. */
inline bool
loadSample (const std::string& name, pcl::mesh_decomp::TriangleMesh& mesh, std::vector<int>& truth)
{
  const std::string dir = SHAPE_DECOMP_SAMPLES_DIR;
  std::string error;
  return pcl::mesh_decomp::loadMesh (dir + "/" + name + ".off", mesh, error) &&
         pcl::decomp::readLabels (dir + "/" + name + ".seg", truth, error) && truth.size () == mesh.numFaces ();
}

/** Rand index (1 = identical partitions) of two labellings of the same faces. */
inline double
randIndex (const std::vector<int>& a, const std::vector<int>& b)
{
  return 1.0 - pcl::decomp::randIndexError (a, b);
}
} // namespace test_meshes
