/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * Test helper shared by the SDAU tests: a bundled sample cloud with its ground truth.
 */
#pragma once

#include "cloud_fixtures.h"

#include <pcl/decomp/label_io.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace sdau_test
{
/** samples/<name>_cloud<variant>.pcd with its labels samples/<name>_cloud.labels, or an empty
  * cloud when the sample is absent or unreadable (labels that do not fit are a failure). */
inline LabelledCloud
loadSample (const std::string& name, const std::string& variant = "")
{
  LabelledCloud out;
  const std::string base = std::string (SHAPE_DECOMP_SAMPLES_DIR) + "/" + name + "_cloud";
  std::ifstream probe (base + variant + ".pcd");
  if (!probe)
    return out;
  if (pcl::io::loadPCDFile (base + variant + ".pcd", *out.cloud) != 0)
  {
    out.cloud->clear ();
    return out;
  }
  std::string error;
  if (!pcl::decomp::readLabels (base + ".labels", out.labels, error,
                                static_cast<long> (out.cloud->size ())))
  {
    ADD_FAILURE () << error;
    out.cloud->clear ();
  }
  return out;
}
} // namespace sdau_test
