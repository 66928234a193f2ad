/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * The tools' one cloud-loading path (apps/cloud_file.h; issue 21 points 1 and 7, issue 25
 * point 1): every common PCD and PLY variant read right, as PCL and Open3D write them, with
 * the same coordinates; organized clouds with NaNs kept organized with the NaNs left out;
 * hostile headers refused before anything is allocated.
 */
#include "../common/test_files.h"
#include "cloud_file.h"
#include "cloud_output.h"

#include <pcl/decomp/pcd_reader.h>
#include <pcl/decomp/point_cloud2_fields.h>
#include <pcl/decomp/read_guard.h>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{

const std::string kFolder = "cloud_variants";

std::string
tempPath (const std::string& name)
{
  return test_files::tempPath (kFolder, name);
}

std::string
writeFile (const std::string& name, const std::string& content)
{
  return test_files::writeFile (kFolder, name, content);
}

using test_files::put;

// 50 points with distinct coordinates exactly representable in every tested type.
pcl::PointCloud<pcl::PointXYZRGBNormal>
referenceCloud ()
{
  pcl::PointCloud<pcl::PointXYZRGBNormal> c;
  for (int i = 0; i < 50; ++i)
  {
    pcl::PointXYZRGBNormal p;
    p.x = static_cast<float> (i % 7);
    p.y = static_cast<float> (i / 7);
    p.z = static_cast<float> (i % 3) - 1.0f;
    p.r = static_cast<std::uint8_t> (i);
    p.g = static_cast<std::uint8_t> (2 * i);
    p.b = static_cast<std::uint8_t> (3 * i);
    p.normal_x = 0.0f;
    p.normal_y = 0.0f;
    p.normal_z = 1.0f;
    c.push_back (p);
  }
  return c;
}

void
expectReference (const std::string& path, bool fields = true)
{
  SCOPED_TRACE (path);
  const auto ref = referenceCloud ();
  CloudFile file;
  std::string error;
  ASSERT_TRUE (readCloudFile (path, file, error)) << error;
  ASSERT_EQ (file.cloud->size (), ref.size ());
  EXPECT_EQ (file.finite->size (), ref.size ());
  for (std::size_t i = 0; i < ref.size (); ++i)
  {
    EXPECT_EQ ((*file.cloud)[i].x, ref[i].x) << i;
    EXPECT_EQ ((*file.cloud)[i].y, ref[i].y) << i;
    EXPECT_EQ ((*file.cloud)[i].z, ref[i].z) << i;
  }
  if (!fields)
    return;
  // Extra fields are kept under PCL's names (in their own type), colours packed as PCL
  // packs them.
  const int nz = pcl::decomp::fieldIndex (file.blob, "normal_z");
  int rgb = pcl::decomp::fieldIndex (file.blob, "rgb");
  if (rgb < 0)
    rgb = pcl::decomp::fieldIndex (file.blob, "rgba");
  ASSERT_GE (nz, 0);
  ASSERT_GE (rgb, 0);
  for (std::size_t i = 0; i < ref.size (); ++i)
  {
    EXPECT_EQ (pcl::decomp::fieldValue (file.blob, file.blob.fields[nz], i), 1.0) << i;
    std::uint32_t packed;
    std::memcpy (&packed, file.blob.data.data () + i * file.blob.point_step + file.blob.fields[rgb].offset, 4);
    EXPECT_EQ ((packed >> 16) & 0xff, ref[i].r) << i;
    EXPECT_EQ ((packed >> 8) & 0xff, ref[i].g) << i;
    EXPECT_EQ (packed & 0xff, ref[i].b) << i;
  }
}

std::string
pcdHeader (const std::string& size, const std::string& type, std::size_t points, const std::string& data)
{
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE " + size + " " + size +
         " " + size + "\nTYPE " + type + " " + type + " " + type + "\nCOUNT 1 1 1\nWIDTH " +
         std::to_string (points) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string (points) +
         "\nDATA " + data + "\n";
}

} // namespace

TEST (CloudFile, PcdWrittenByPclAllThreeEncodings)
{
  const auto ref = referenceCloud ();
  pcl::PCDWriter w;
  ASSERT_EQ (w.writeASCII (tempPath ("ascii.pcd"), ref), 0);
  ASSERT_EQ (w.writeBinary (tempPath ("binary.pcd"), ref), 0);
  ASSERT_EQ (w.writeBinaryCompressed (tempPath ("compressed.pcd"), ref), 0);
  expectReference (tempPath ("ascii.pcd"));
  expectReference (tempPath ("binary.pcd"));
  expectReference (tempPath ("compressed.pcd"));
  // Upper-case extension.
  std::filesystem::copy_file (tempPath ("binary.pcd"), tempPath ("UPPER.PCD"),
                              std::filesystem::copy_options::overwrite_existing);
  expectReference (tempPath ("UPPER.PCD"));
}

TEST (CloudFile, PcdDoubleAndIntegerCoordinates)
{
  // pcl::fromPCLPointCloud2 leaves these at zero ("all points coincide"): read them.
  const auto ref = referenceCloud ();
  std::ostringstream ascii;
  ascii << pcdHeader ("8", "F", ref.size (), "ascii");
  std::string dbl = pcdHeader ("8", "F", ref.size (), "binary");
  std::string i16 = pcdHeader ("2", "I", ref.size (), "binary");
  std::string u8 = pcdHeader ("1", "U", ref.size (), "binary");
  std::string i32 = pcdHeader ("4", "I", ref.size (), "binary");
  for (const auto& p : ref)
  {
    ascii << double (p.x) << ' ' << double (p.y) << ' ' << double (p.z) << '\n';
    for (const float v : {p.x, p.y, p.z})
    {
      put<double> (dbl, v);
      put<std::int16_t> (i16, static_cast<std::int16_t> (v));
      put<std::int32_t> (i32, static_cast<std::int32_t> (v));
    }
  }
  expectReference (writeFile ("double_ascii.pcd", ascii.str ()), false);
  expectReference (writeFile ("double.pcd", dbl), false);
  expectReference (writeFile ("int16.pcd", i16), false);
  expectReference (writeFile ("int32.pcd", i32), false);
  // uint8 cannot hold z = -1: the values are the bytes' (255), read as such, not zeros.
  for (const auto& p : ref)
    for (const float v : {p.x, p.y, p.z})
      put<std::uint8_t> (u8, static_cast<std::uint8_t> (v < 0 ? 7 : v));
  CloudFile file;
  std::string error;
  ASSERT_TRUE (readCloudFile (writeFile ("uint8.pcd", u8), file, error)) << error;
  EXPECT_EQ ((*file.cloud)[0].z, 7.0f);
  EXPECT_EQ ((*file.cloud)[8].y, 1.0f);
}

TEST (CloudFile, OrganizedCloudWithNaNsStaysOrganized)
{
  const float nan = std::numeric_limits<float>::quiet_NaN ();
  pcl::PointCloud<pcl::PointXYZ> frame (64, 48, pcl::PointXYZ (nan, nan, nan));
  frame.is_dense = false;
  std::size_t valid = 0;
  for (std::size_t i = 0; i < frame.size (); i += 3, ++valid)
    frame[i] = pcl::PointXYZ (float (i % 64), float (i / 64), 1.0f);
  pcl::PCDWriter w;
  for (const std::string mode : {"ascii", "binary", "binary_compressed"})
  {
    const std::string path = tempPath ("organized_" + mode + ".pcd");
    ASSERT_EQ (mode == "ascii" ? w.writeASCII (path, frame)
               : mode == "binary" ? w.writeBinary (path, frame)
                                  : w.writeBinaryCompressed (path, frame),
               0);
    CloudFile file;
    std::string error;
    ASSERT_TRUE (readCloudFile (path, file, error)) << mode << ": " << error;
    EXPECT_EQ (file.cloud->width, 64u) << mode;
    EXPECT_EQ (file.cloud->height, 48u) << mode;
    EXPECT_EQ (file.blob.height, 48u) << mode;
    EXPECT_FALSE (file.cloud->is_dense) << mode;
    ASSERT_EQ (file.finite->size (), valid) << mode;
    for (std::size_t k = 0; k < valid; ++k)
      EXPECT_EQ ((*file.finite)[k], static_cast<pcl::index_t> (3 * k)) << mode;
  }
}

TEST (CloudFile, PlyCloudsOpen3dAndPcl)
{
  const auto ref = referenceCloud ();
  // Open3D's write_point_cloud: double x y z and normals, uchar colours; ascii and binary,
  // little- and big-endian.
  const std::string header_props = "property double x\nproperty double y\nproperty double z\n"
                                   "property double nx\nproperty double ny\nproperty double nz\n"
                                   "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                                   "end_header\n";
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"})
  {
    const bool big = format == "binary_big_endian";
    std::string s = "ply\nformat " + format + " 1.0\ncomment Created by Open3D\nelement vertex " +
                    std::to_string (ref.size ()) + "\n" + header_props;
    std::ostringstream text;
    for (const auto& p : ref)
    {
      if (format == "ascii")
      {
        text << p.x << ' ' << p.y << ' ' << p.z << " 0 0 1 " << int (p.r) << ' ' << int (p.g) << ' ' << int (p.b) << '\n';
        continue;
      }
      for (const double v : {double (p.x), double (p.y), double (p.z), 0.0, 0.0, 1.0})
        put<double> (s, v, big);
      for (const std::uint8_t c : {p.r, p.g, p.b})
        put<std::uint8_t> (s, c);
    }
    expectReference (writeFile ("open3d_" + format + ".ply", s + text.str ()));
  }
  // As PCL writes it (float, packed rgb, normal_x ... and curvature).
  const std::string ascii = tempPath ("pcl_ascii.ply"), binary = tempPath ("pcl_binary.ply");
  ASSERT_EQ (pcl::io::savePLYFileASCII (ascii, ref), 0);
  ASSERT_EQ (pcl::io::savePLYFileBinary (binary, ref), 0);
  expectReference (ascii);
  expectReference (binary);
  // A mesh PLY (with faces) is also a cloud: its vertices.
  const std::string mesh = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                           "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  CloudFile file;
  std::string error;
  ASSERT_TRUE (readCloudFile (writeFile ("mesh.ply", mesh), file, error)) << error;
  EXPECT_EQ (file.cloud->size (), 3u);
}

TEST (CloudFile, HostileHeadersAreRefusedCheaply)
{
  CloudFile file;
  std::string error;
  // 200 bytes declaring 2e9 and 4e9 vertices (pcl::PLYReader aborts with std::bad_alloc).
  for (const std::string count : {"2000000000", "4000000000"})
  {
    const std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex " + count +
                            "\nproperty float x\nproperty float y\nproperty float z\nend_header\n" +
                            std::string (64, '\x01');
    EXPECT_FALSE (readCloudFile (writeFile ("huge.ply", ply), file, error)) << count;
    EXPECT_NE (error.find ("truncated or corrupt"), std::string::npos) << error;
  }
  // binary_compressed whose uncompressed-size word says 4 GB (PCL grows to 4.25 GB).
  std::string pcd = pcdHeader ("4", "F", 3, "binary_compressed");
  put<std::uint32_t> (pcd, 16);
  put<std::uint32_t> (pcd, 0xfffffff0u);
  pcd += std::string (16, '\0');
  EXPECT_FALSE (readCloudFile (writeFile ("bomb.pcd", pcd), file, error));
  EXPECT_NE (error.find ("uncompressed size"), std::string::npos) << error;
  // Points whose compressed block could not expand to the declared size (LZF bound).
  std::string big = pcdHeader ("4", "F", 10000000, "binary_compressed");
  put<std::uint32_t> (big, 16);
  put<std::uint32_t> (big, 120000000u);
  big += std::string (16, '\0');
  EXPECT_FALSE (readCloudFile (writeFile ("lzf.pcd", big), file, error));
  EXPECT_NE (error.find ("cannot expand"), std::string::npos) << error;
  // A line without an end (NUL bytes) is refused after the line bound, not read whole.
  const pcl::decomp::ReadLimits saved = pcl::decomp::readLimits ();
  pcl::decomp::ReadLimits small = saved;
  small.max_line_bytes = 4096;
  small.max_header_line_bytes = 4096;
  pcl::decomp::setReadLimits (small);
  const std::string nul (1 << 20, '\0');
  EXPECT_FALSE (readCloudFile (writeFile ("nul.pcd", nul), file, error));
  EXPECT_NE (error.find ("line longer than"), std::string::npos) << error;
  EXPECT_FALSE (readCloudFile (writeFile ("nul.ply", nul), file, error));
  EXPECT_NE (error.find ("line longer than"), std::string::npos) << error;
  // An ascii PCD whose data line has no end: refused before PCL reads it whole.
  EXPECT_FALSE (readCloudFile (writeFile ("long_line.pcd", pcdHeader ("4", "F", 1, "ascii") + nul), file, error));
  EXPECT_NE (error.find ("line longer than"), std::string::npos) << error;
  pcl::decomp::setReadLimits (saved);
  // The memory budget: a true file may still declare more than the budget allows.
  small = saved;
  small.memory_budget = 1 << 20;
  pcl::decomp::setReadLimits (small);
  std::string many = pcdHeader ("4", "F", 100000, "binary") + std::string (1200000, '\0');
  EXPECT_FALSE (readCloudFile (writeFile ("budget.pcd", many), file, error));
  EXPECT_NE (error.find ("memory budget"), std::string::npos) << error;
  pcl::decomp::setReadLimits (saved);
  EXPECT_TRUE (readCloudFile (writeFile ("budget.pcd", many), file, error)) << error;
  // Unsupported formats are named.
  EXPECT_FALSE (readCloudFile (writeFile ("cloud.xyz", "0 0 0\n"), file, error));
  EXPECT_NE (error.find ("unsupported cloud format"), std::string::npos) << error;
  // Echoed content is escaped and cut.
  EXPECT_FALSE (readCloudFile (writeFile ("escape.pcd", "\x1b[31mRED" + std::string (500, 'x') + "\n"), file, error));
  EXPECT_EQ (error.find ('\x1b'), std::string::npos) << error;
  EXPECT_LT (error.size (), 300u) << error;
}

TEST (CloudFile, LabelFieldsOfAnyIntegerType)
{
  pcl::PCLPointCloud2 blob;
  pcl::PointCloud<pcl::PointXYZL> labelled;
  for (std::uint32_t l : {0u, 7u, std::numeric_limits<std::uint32_t>::max (), 2147483647u})
  {
    pcl::PointXYZL p;
    p.label = l;
    labelled.push_back (p);
  }
  pcl::toPCLPointCloud2 (labelled, blob);
  std::vector<int> labels;
  std::string error;
  ASSERT_TRUE (readLabelField (blob, "l.pcd", labels, error)) << error;
  EXPECT_EQ (labels, (std::vector<int>{0, 7, -1, 2147483647}));
  labelled[3].label = 2147483648u; // above INT_MAX and not PCL's unlabelled
  pcl::toPCLPointCloud2 (labelled, blob);
  EXPECT_FALSE (readLabelField (blob, "l.pcd", labels, error));
  EXPECT_NE (error.find ("point 3"), std::string::npos) << error;
  // A float label field (some writers) holding integers.
  std::ostringstream pcd;
  pcd << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
         "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n0 0 0 3\n1 0 0 -1\n";
  pcl::PCLPointCloud2 b2;
  ASSERT_TRUE (readCloudBlob (writeFile ("float_label.pcd", pcd.str ()), b2, error)) << error;
  ASSERT_TRUE (readLabelField (b2, "float_label.pcd", labels, error)) << error;
  EXPECT_EQ (labels, (std::vector<int>{3, -1}));
}

#ifdef PCL_SDAU_SEGMENT
TEST (CloudFile, SdauSegmentTakesAnOrganizedFrameWithNaNs)
{
  // The tool's output keeps the frame: 640 x 480, NaN pixels unlabelled.
  const std::string in = tempPath ("frame.pcd"), out = tempPath ("frame_labels.pcd");
  const std::string make = std::string (WRITE_ORGANIZED_CLOUD) + " " + SHAPE_DECOMP_SAMPLES_DIR +
                           "/star_cloud.pcd " + in;
  ASSERT_EQ (std::system (make.c_str ()), 0);
  const std::string run = std::string (PCL_SDAU_SEGMENT) + " " + in + " -o " + out + " > " +
                          tempPath ("frame.log") + " 2>&1";
  ASSERT_EQ (std::system (run.c_str ()), 0);
  CloudFile file;
  std::string error;
  ASSERT_TRUE (readCloudFile (out, file, error)) << error;
  EXPECT_EQ (file.blob.width, 640u);
  EXPECT_EQ (file.blob.height, 480u);
  std::vector<int> labels;
  ASSERT_TRUE (readLabelField (file.blob, out, labels, error)) << error;
  std::size_t labelled = 0;
  for (std::size_t i = 0; i < labels.size (); ++i)
  {
    const bool finite = std::isfinite ((*file.cloud)[i].x);
    if (!finite)
      EXPECT_EQ (labels[i], -1) << i;
    else
    {
      EXPECT_GE (labels[i], 0) << i;
      ++labelled;
    }
  }
  EXPECT_EQ (labelled, 10000u); // every point of the star, once
}
#endif

#if defined(PCL_SDAU_SEGMENT) && defined(PCL_SDAU_SKELETON) && defined(CLOUD_PEER_SEGMENT)
namespace
{

int
runTool (const std::string& command, const std::string& log)
{
  return std::system ((command + " > " + tempPath (log) + " 2>&1").c_str ());
}

std::vector<int>
labelsOf (const std::string& path, CloudFile& file)
{
  std::string error;
  std::vector<int> labels;
  EXPECT_TRUE (readCloudFile (path, file, error)) << error;
  EXPECT_TRUE (readLabelField (file.blob, path, labels, error)) << error;
  return labels;
}

std::string
contentOf (const std::string& path)
{
  std::ifstream in (path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf ();
  return s.str ();
}

} // namespace

TEST (CloudFile, EveryCloudToolTakesTheOrganizedFrame)
{
  // One loading path (issue 21 point 7): the segmenter, the skeleton tool and the peer
  // segmenter give on a 640 x 480 frame with NaN pixels what they give on its points alone,
  // the frame kept and its NaN pixels unlabelled.
  const std::string plain = std::string (SHAPE_DECOMP_SAMPLES_DIR) + "/star_cloud.pcd";
  const std::string frame = tempPath ("tools_frame.pcd");
  ASSERT_EQ (std::system ((std::string (WRITE_ORGANIZED_CLOUD) + " " + plain + " " + frame).c_str ()), 0);
  struct Tool
  {
    std::string name, command;
  };
  const std::vector<Tool> segmenters = {
      {"sdau", std::string (PCL_SDAU_SEGMENT) + " -q"},
      {"peer", std::string (CLOUD_PEER_SEGMENT) + " --method regiongrowing"}};
  for (const auto& tool : segmenters)
  {
    SCOPED_TRACE (tool.name);
    const std::string out_plain = tempPath (tool.name + "_plain.pcd"), out_frame = tempPath (tool.name + "_frame.pcd");
    ASSERT_EQ (runTool (tool.command + " " + plain + " -o " + out_plain, tool.name + "_plain.log"), 0);
    ASSERT_EQ (runTool (tool.command + " " + frame + " -o " + out_frame, tool.name + "_frame.log"), 0);
    CloudFile a, b;
    const auto la = labelsOf (out_plain, a), lb = labelsOf (out_frame, b);
    ASSERT_EQ (la.size (), 10000u);
    ASSERT_EQ (lb.size (), 640u * 480u);
    EXPECT_EQ (b.blob.width, 640u);
    EXPECT_EQ (b.blob.height, 480u);
    std::size_t mismatched = 0, nan_labelled = 0;
    for (std::size_t i = 0; i < lb.size (); ++i)
      if (i % 3 == 1 && i / 3 < la.size ())
        mismatched += lb[i] != la[i / 3];
      else
        nan_labelled += lb[i] != -1;
    EXPECT_EQ (mismatched, 0u);
    EXPECT_EQ (nan_labelled, 0u);
    if (tool.name != "sdau")
      continue;
    // The skeleton tool reads the labelled frame: the same skeleton and graph as from the
    // points alone.
    ASSERT_EQ (runTool (std::string (PCL_SDAU_SKELETON) + " -q " + out_plain + " -o " + tempPath ("skel_plain"),
                        "skel_plain.log"), 0);
    ASSERT_EQ (runTool (std::string (PCL_SDAU_SKELETON) + " -q " + out_frame + " -o " + tempPath ("skel_frame"),
                        "skel_frame.log"), 0);
    for (const std::string suffix : {"_skeleton.json", "_graph.dot", "_skeleton_full.ply"})
    {
      const std::string x = contentOf (tempPath ("skel_plain") + suffix), y = contentOf (tempPath ("skel_frame") + suffix);
      EXPECT_FALSE (x.empty ()) << suffix;
      EXPECT_EQ (x, y) << suffix;
    }
  }
}
#endif

namespace
{
void
expectSameBlob (const pcl::PCLPointCloud2& a, const pcl::PCLPointCloud2& b)
{
  ASSERT_EQ (a.fields.size (), b.fields.size ());
  for (std::size_t f = 0; f < a.fields.size (); ++f)
  {
    EXPECT_EQ (a.fields[f].name, b.fields[f].name) << f;
    EXPECT_EQ (a.fields[f].offset, b.fields[f].offset) << f;
    EXPECT_EQ (a.fields[f].datatype, b.fields[f].datatype) << f;
    EXPECT_EQ (a.fields[f].count, b.fields[f].count) << f;
  }
  EXPECT_EQ (a.width, b.width);
  EXPECT_EQ (a.height, b.height);
  EXPECT_EQ (a.point_step, b.point_step);
  EXPECT_EQ (a.row_step, b.row_step);
  EXPECT_TRUE (a.data == b.data);
}
} // namespace

TEST (CloudFile, OwnPcdReaderGivesPclsBlob)
{
  // Every PCL datatype but 64-bit integers (PCL 1.13 writes no such field), counts above 1,
  // NaNs, an organized layout: the blob pcl::io::loadPCDFile makes, byte for byte.
  pcl::PointCloud<pcl::PointXYZRGBNormal> cloud = referenceCloud ();
  cloud.width = 10;
  cloud.height = 5;
  cloud[3].x = cloud[17].normal_y = std::numeric_limits<float>::quiet_NaN ();
  pcl::PCDWriter w;
  std::string error;
  for (const std::string encoding : {"ascii", "binary", "binary_compressed"})
  {
    SCOPED_TRACE (encoding);
    const std::string path = tempPath ("reader_" + encoding + ".pcd");
    if (encoding == "ascii")
      ASSERT_EQ (w.writeASCII (path, cloud), 0);
    else
      ASSERT_EQ (encoding == "binary" ? w.writeBinary (path, cloud) : w.writeBinaryCompressed (path, cloud), 0);
    pcl::PCLPointCloud2 ours, pcls;
    ASSERT_TRUE (pcl::decomp::readPcdFile (path, ours, error)) << error;
    ASSERT_EQ (pcl::io::loadPCDFile (path, pcls), 0);
    expectSameBlob (ours, pcls);
    EXPECT_FALSE (ours.is_dense);
  }
  // Integer fields of each width and a field of 3 values, in ascii and binary.
  const std::string header = "VERSION 0.7\nFIELDS a b c d e f g\nSIZE 1 1 2 2 4 4 8\nTYPE I U I U I U F\n"
                             "COUNT 1 1 1 1 1 3 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ";
  const std::string ascii = writeFile ("reader_ints.pcd", header + "ascii\n-128 255 -32768 65535 -2147483648 "
                                                                   "4294967295 0 7 -0.5\n\n1 2 3 4 5 6 7 8 1e300\n");
  pcl::PCLPointCloud2 ours, pcls;
  ASSERT_TRUE (pcl::decomp::readPcdFile (ascii, ours, error)) << error;
  ASSERT_EQ (pcl::io::loadPCDFile (ascii, pcls), 0);
  expectSameBlob (ours, pcls);
  EXPECT_TRUE (ours.is_dense);
}

TEST (CloudFile, OwnPcdReaderRefusesBadData)
{
  std::string error;
  pcl::PCLPointCloud2 blob;
  const std::string header = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA ascii\n";
  for (const std::string data : {"1 2 3\n4 5\n", "1 2 3\n4 5 six\n", "1 2 3\n"})
  {
    EXPECT_FALSE (pcl::decomp::readPcdFile (writeFile ("bad_ascii.pcd", header + data), blob, error)) << data;
    EXPECT_NE (error.find ("bad_ascii.pcd"), std::string::npos) << error;
    EXPECT_TRUE (blob.data.empty ());
  }
  EXPECT_FALSE (pcl::decomp::readPcdFile (
      writeFile ("bad_ints.pcd", "FIELDS x y z\nSIZE 1 4 4\nTYPE U F F\nWIDTH 1\nDATA ascii\n256 0 0\n"), blob, error));
  EXPECT_FALSE (pcl::decomp::readPcdFile (
      writeFile ("bad_type.pcd", "FIELDS x y z\nSIZE 2 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 0 0\n"), blob, error));
  EXPECT_NE (error.find ("TYPE"), std::string::npos) << error;
  // A compressed block whose back-references point before its start, or that expands to
  // too few bytes, is refused (PCL's own files are read by the test above).
  auto compressed = [] (const std::vector<std::uint8_t>& block) {
    std::string s = "FIELDS x\nSIZE 4\nTYPE F\nWIDTH 2\nDATA binary_compressed\n";
    put<std::uint32_t> (s, static_cast<std::uint32_t> (block.size ()));
    put<std::uint32_t> (s, 8);
    s.append (block.begin (), block.end ());
    return s;
  };
  // Literal run of 4 bytes, then "repeat 4 bytes from 4 back": 8 bytes, valid.
  EXPECT_TRUE (pcl::decomp::readPcdFile (writeFile ("lzf_ok.pcd", compressed ({3, 0, 0, 128, 63, 64, 3})), blob,
                                         error)) << error;
  ASSERT_EQ (blob.data.size (), 8u);
  float second;
  std::memcpy (&second, blob.data.data () + 4, 4);
  EXPECT_EQ (second, 1.0f);
  EXPECT_FALSE (pcl::decomp::readPcdFile (writeFile ("lzf_far.pcd", compressed ({3, 0, 0, 128, 63, 64, 9})), blob,
                                          error));
  EXPECT_FALSE (pcl::decomp::readPcdFile (writeFile ("lzf_short.pcd", compressed ({3, 0, 0, 128, 63, 0, 1})),
                                          blob, error));
}

TEST (CloudFile, LabelledPcdHeaderIsPclsBinaryHeader)
{
  // The tools write PCL's header themselves: the same bytes as PCDWriter::generateHeaderBinary,
  // for packed fields and for a gap at the end (a padding field).
  pcl::PCLPointCloud2 packed, gaps;
  pcl::PointCloud<pcl::PointXYZRGB> coloured (3, 1);
  pcl::toPCLPointCloud2 (coloured, packed);
  ASSERT_EQ (packed.fields.size (), 4u);
  ASSERT_EQ (packed.fields[3].name, "rgb");
  packed.fields[3].offset = 12; // x y z rgb without padding
  packed.point_step = 16;
  packed.row_step = 48;
  packed.data.resize (48);
  pcl::toPCLPointCloud2 (pcl::PointCloud<pcl::PointXYZ> (2, 1), gaps); // 4 bytes after z
  for (const pcl::PCLPointCloud2* c : {&packed, &gaps})
  {
    std::ostringstream ours;
    writePcdBinary (ours, *c);
    pcl::PCDWriter w;
    const std::string pcls =
        w.generateHeaderBinary (*c, Eigen::Vector4f::Zero (), Eigen::Quaternionf::Identity ()) + "DATA binary\n";
    EXPECT_EQ (ours.str ().substr (0, pcls.size ()), pcls);
    EXPECT_EQ (ours.str ().size (), pcls.size () + c->data.size ());
  }
}
