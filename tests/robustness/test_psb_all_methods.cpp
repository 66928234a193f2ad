/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * Every mesh of the PSB dev split through the fuzzy-cut and critical-point decompositions,
 * and a 5000-point cloud sampled from it through SDAU: no error, every face and every point
 * in exactly one part. One test per category (four models each) so that CTest can run them
 * in parallel; all skip when ../shared/psb is absent. CTest label `psb`.
 */
#include <pcl/mesh_decomp/mesh_io.h>
#include <pcl/mesh_decomp/mesh_sampling.h>
#include <pcl/segmentation/critical_point_decomposition.h>
#include <pcl/segmentation/fuzzy_cut_decomposition.h>
#include <pcl/segmentation/sdau_segmentation.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace
{

using pcl::mesh_decomp::TriangleMesh;

struct Category
{
  const char* name;
  int first_id; ///< the models are first_id .. first_id + 3
};

const Category categories[] = {
    {"Human", 1},      {"Cup", 21},     {"Glasses", 41},   {"Airplane", 61},   {"Ant", 81},
    {"Chair", 101},    {"Octopus", 121}, {"Table", 141},   {"Teddy", 161},     {"Hand", 181},
    {"Plier", 201},    {"Fish", 221},   {"Bird", 241},     {"Armadillo", 281}, {"Bust", 301},
    {"Mech", 321},     {"Bearing", 341}, {"Vase", 361},    {"Fourleg", 381}};

/** Names the category in test listings instead of its bytes. */
void
PrintTo (const Category& c, std::ostream* os)
{
  *os << c.name;
}

/** Every element in exactly one part, and labels[i] the index of that part. */
::testing::AssertionResult
isPartition (const std::vector<pcl::PointIndices>& parts, const std::vector<int>& labels,
             std::size_t count)
{
  if (parts.empty ())
    return ::testing::AssertionFailure () << "no parts";
  if (labels.size () != count)
    return ::testing::AssertionFailure () << labels.size () << " labels for " << count;
  std::vector<int> seen (count, 0);
  for (std::size_t p = 0; p < parts.size (); ++p)
  {
    if (parts[p].indices.empty ())
      return ::testing::AssertionFailure () << "part " << p << " is empty";
    for (const auto i : parts[p].indices)
    {
      if (i < 0 || static_cast<std::size_t> (i) >= count)
        return ::testing::AssertionFailure () << "index " << i << " out of range";
      if (seen[i]++)
        return ::testing::AssertionFailure () << "element " << i << " in two parts";
      if (labels[i] != static_cast<int> (p))
        return ::testing::AssertionFailure () << "element " << i << " label " << labels[i]
                                              << " but in part " << p;
    }
  }
  for (std::size_t i = 0; i < count; ++i)
    if (seen[i] != 1)
      return ::testing::AssertionFailure () << "element " << i << " in no part";
  return ::testing::AssertionSuccess ();
}

class PsbAllMethods : public ::testing::TestWithParam<Category>
{};

} // namespace

TEST_P (PsbAllMethods, EveryModelFullyLabelledByEveryMethod)
{
  const std::string dir = std::string (SHAPE_DECOMP_PSB_DIR) + "/off/";
  if (!std::filesystem::is_directory (dir))
    GTEST_SKIP () << "PSB dev split not available at " << dir;
  const Category& category = GetParam ();
  int models = 0;
  for (int id = category.first_id; id < category.first_id + 4; ++id)
  {
    const std::string path = dir + std::to_string (id) + ".off";
    if (!std::filesystem::exists (path))
      continue;
    SCOPED_TRACE (path);
    ++models;
    auto mesh = std::make_shared<TriangleMesh> ();
    std::string error;
    ASSERT_TRUE (pcl::mesh_decomp::loadMesh (path, *mesh, error)) << error;
    const std::shared_ptr<const TriangleMesh> input (mesh);

    std::vector<pcl::PointIndices> parts;
    pcl::FuzzyCutDecomposition fuzzy;
    fuzzy.setInputMesh (input);
    ASSERT_TRUE (fuzzy.segment (parts)) << "fuzzy";
    EXPECT_TRUE (isPartition (parts, fuzzy.getFaceLabels (), mesh->numFaces ())) << "fuzzy";

    pcl::CriticalPointDecomposition critical;
    critical.setInputMesh (input);
    ASSERT_TRUE (critical.segment (parts)) << "critical";
    EXPECT_TRUE (isPartition (parts, critical.getFaceLabels (), mesh->numFaces ())) << "critical";
    // Deterministic: a fresh object gives the same labels.
    pcl::CriticalPointDecomposition again;
    again.setInputMesh (input);
    std::vector<pcl::PointIndices> parts_again;
    ASSERT_TRUE (again.segment (parts_again));
    EXPECT_EQ (critical.getFaceLabels (), again.getFaceLabels ()) << "critical, second run";

    pcl::mesh_decomp::SurfaceSamples samples;
    ASSERT_TRUE (pcl::mesh_decomp::sampleSurface (*mesh, 5000, 1, samples));
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud (new pcl::PointCloud<pcl::PointXYZ>);
    for (const auto& p : samples.points)
      cloud->push_back (pcl::PointXYZ (static_cast<float> (p.x ()), static_cast<float> (p.y ()),
                                       static_cast<float> (p.z ())));
    pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
    sdau.setInputCloud (cloud);
    sdau.segment (parts);
    EXPECT_TRUE (isPartition (parts, sdau.getPointLabels (), cloud->size ())) << "SDAU";
  }
  EXPECT_EQ (models, 4) << category.name << ": models missing from the split";
}

INSTANTIATE_TEST_SUITE_P (Psb, PsbAllMethods, ::testing::ValuesIn (categories),
                          [] (const ::testing::TestParamInfo<Category>& info) {
                            return std::string (info.param.name);
                          });
