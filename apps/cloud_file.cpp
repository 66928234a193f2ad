/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cloud_file.h"

#include <pcl/decomp/pcd_reader.h>
#include <pcl/decomp/ply_reader.h>
#include <pcl/decomp/point_cloud2_fields.h>
#include <pcl/decomp/read_guard.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace
{
std::string
lowerExtension (const std::string& path)
{
  const std::string file = std::filesystem::path (path).filename ().string ();
  const std::size_t dot = file.find_last_of ('.');
  std::string ext = dot == std::string::npos ? "" : file.substr (dot);
  std::transform (ext.begin (), ext.end (), ext.begin (), [] (unsigned char c) { return std::tolower (c); });
  return ext;
}

std::uint8_t
pclType (pcl::decomp::PlyType t)
{
  switch (t)
  {
  case pcl::decomp::PlyType::INT8: return pcl::PCLPointField::INT8;
  case pcl::decomp::PlyType::UINT8: return pcl::PCLPointField::UINT8;
  case pcl::decomp::PlyType::INT16: return pcl::PCLPointField::INT16;
  case pcl::decomp::PlyType::UINT16: return pcl::PCLPointField::UINT16;
  case pcl::decomp::PlyType::INT32: return pcl::PCLPointField::INT32;
  case pcl::decomp::PlyType::UINT32: return pcl::PCLPointField::UINT32;
  case pcl::decomp::PlyType::FLOAT32: return pcl::PCLPointField::FLOAT32;
  case pcl::decomp::PlyType::FLOAT64: return pcl::PCLPointField::FLOAT64;
  }
  return pcl::PCLPointField::FLOAT32;
}

template <typename T>
void
store (std::uint8_t* p, double v)
{
  const T x = static_cast<T> (v);
  std::memcpy (p, &x, sizeof (T));
}

void
storeAs (std::uint8_t datatype, std::uint8_t* p, double v)
{
  switch (datatype)
  {
  case pcl::PCLPointField::INT8: store<std::int8_t> (p, v); break;
  case pcl::PCLPointField::UINT8: store<std::uint8_t> (p, v); break;
  case pcl::PCLPointField::INT16: store<std::int16_t> (p, v); break;
  case pcl::PCLPointField::UINT16: store<std::uint16_t> (p, v); break;
  case pcl::PCLPointField::INT32: store<std::int32_t> (p, v); break;
  case pcl::PCLPointField::UINT32: store<std::uint32_t> (p, v); break;
  case pcl::PCLPointField::FLOAT64: store<double> (p, v); break;
  default: store<float> (p, v); break;
  }
}

// The vertex element of a PLY file as a blob, with PCL's field names.
bool
plyToBlob (const pcl::decomp::PlyFile& ply, const std::string& name, pcl::PCLPointCloud2& blob,
           std::string& error)
{
  const int ve = ply.element ("vertex");
  if (ve < 0)
  {
    error = name + ": no vertex element";
    return false;
  }
  const pcl::decomp::PlyElement& vertex = ply.elements[ve];
  const auto& data = ply.data[ve];
  const int red = vertex.property ("red"), green = vertex.property ("green"),
            blue = vertex.property ("blue"), alpha = vertex.property ("alpha");
  const bool colour = red >= 0 && green >= 0 && blue >= 0 && !vertex.properties[red].is_list &&
                      !vertex.properties[green].is_list && !vertex.properties[blue].is_list;
  struct Column
  {
    int property; // -1: the packed colour
  };
  std::vector<Column> columns;
  blob = pcl::PCLPointCloud2 ();
  std::uint32_t offset = 0;
  bool colour_done = false;
  for (std::size_t p = 0; p < vertex.properties.size (); ++p)
  {
    const auto& prop = vertex.properties[p];
    if (prop.is_list)
      continue; // per-vertex lists have no field form
    const int ip = static_cast<int> (p);
    const bool is_colour = colour && (ip == red || ip == green || ip == blue || ip == alpha);
    pcl::PCLPointField f;
    if (is_colour)
    {
      if (colour_done)
        continue;
      colour_done = true;
      f.name = alpha >= 0 ? "rgba" : "rgb";
      f.datatype = alpha >= 0 ? pcl::PCLPointField::UINT32 : pcl::PCLPointField::FLOAT32;
      columns.push_back ({-1});
    }
    else
    {
      f.name = prop.name == "nx" ? "normal_x" : prop.name == "ny" ? "normal_y" : prop.name == "nz" ? "normal_z"
                                                                                                : prop.name;
      if (pcl::decomp::fieldIndex (blob, f.name) >= 0)
        continue; // a repeated name: the first one stands
      f.datatype = pclType (prop.type);
      columns.push_back ({ip});
    }
    f.offset = offset;
    f.count = 1;
    offset += f.datatype == pcl::PCLPointField::FLOAT64 ? 8
              : (f.datatype == pcl::PCLPointField::INT8 || f.datatype == pcl::PCLPointField::UINT8) ? 1
              : (f.datatype == pcl::PCLPointField::INT16 || f.datatype == pcl::PCLPointField::UINT16) ? 2
                                                                                                   : 4;
    blob.fields.push_back (f);
  }
  const std::size_t n = vertex.count;
  if (n > 0xffffffffULL)
  {
    error = name + ": more than 2^32 vertices";
    return false;
  }
  blob.width = static_cast<std::uint32_t> (n);
  blob.height = 1;
  blob.point_step = offset;
  blob.row_step = static_cast<std::uint32_t> (std::min<std::uint64_t> (std::uint64_t (offset) * n, 0xffffffffULL));
  blob.is_dense = false;
  blob.data.assign (std::size_t (offset) * n, 0);
  auto channel = [&] (int p, std::size_t i) -> std::uint32_t {
    if (p < 0)
      return 255;
    const double v = data[p].values[i];
    // uchar colours as they are; float colours in [0, 1] (some writers) scaled.
    const bool unit = vertex.properties[p].type == pcl::decomp::PlyType::FLOAT32 ||
                      vertex.properties[p].type == pcl::decomp::PlyType::FLOAT64;
    const double c = unit ? v * 255.0 : v;
    return static_cast<std::uint32_t> (std::clamp (std::isfinite (c) ? std::lround (c) : 0L, 0L, 255L));
  };
  for (std::size_t i = 0; i < n; ++i)
  {
    std::uint8_t* point = blob.data.data () + i * offset;
    for (std::size_t c = 0; c < columns.size (); ++c)
    {
      const pcl::PCLPointField& f = blob.fields[c];
      if (columns[c].property < 0)
      {
        const std::uint32_t packed = (channel (alpha, i) << 24) | (channel (red, i) << 16) |
                                     (channel (green, i) << 8) | channel (blue, i);
        std::memcpy (point + f.offset, &packed, 4); // PCL's rgb: the packed bits in a float
      }
      else
        storeAs (f.datatype, point + f.offset, data[columns[c].property].values[i]);
    }
  }
  return true;
}

bool
readPlyBlob (std::istream& in, const std::string& name, pcl::PCLPointCloud2& blob, std::string& error)
{
  pcl::decomp::PlyFile ply;
  // Only the vertex element is a cloud; faces and other elements are read past.
  const auto keep = [] (const std::string& element, const std::string&) { return element == "vertex"; };
  if (!pcl::decomp::readPly (in, name, ply, error, keep))
    return false;
  return plyToBlob (ply, name, blob, error);
}
} // namespace

bool
readCloudBlob (const std::string& path, pcl::PCLPointCloud2& blob, std::string& error)
{
  const std::string ext = lowerExtension (path);
  std::string why;
  bool ok = false;
  std::error_code ec;
  if (ext != ".pcd" && ext != ".ply")
    why = path + ": unsupported cloud format '" + pcl::decomp::quoteContent (ext) + "' (use .pcd or .ply)";
  else if (std::filesystem::is_directory (path, ec))
    why = path + ": is a folder, not a cloud file";
  else if (ext == ".pcd")
    ok = pcl::decomp::readPcdFile (path, blob, why);
  else
  {
    std::ifstream in (path, std::ios::binary);
    if (!in)
      why = path + ": cannot open";
    else
      ok = readPlyBlob (in, path, blob, why);
  }
  if (ok && !pcl::decomp::checkPointCloud2 (blob, why))
  {
    why = path + ": " + why;
    ok = false;
  }
  if (!ok)
  {
    blob = pcl::PCLPointCloud2 ();
    error = "cannot read " + why;
  }
  return ok;
}

bool
readCloudBlob (std::istream& in, const std::string& name, const std::string& extension,
               pcl::PCLPointCloud2& blob, std::string& error)
{
  if (extension == ".ply")
  {
    std::string why;
    if (readPlyBlob (in, name, blob, why) && pcl::decomp::checkPointCloud2 (blob, why))
      return true;
    blob = pcl::PCLPointCloud2 ();
    error = "cannot read " + why;
    return false;
  }
  // readPcdFile takes a path (it checks the file's size first): the stream goes to a private
  // temporary file.
  char path[] = "/tmp/cloud_file_XXXXXX.pcd";
  const int fd = mkstemps (path, 4);
  if (fd < 0)
  {
    error = "cannot read " + name + ": no temporary file";
    return false;
  }
  {
    std::ofstream out (path, std::ios::binary);
    out << in.rdbuf ();
  }
  close (fd);
  const bool ok = readCloudBlob (std::string (path), blob, error);
  std::remove (path);
  if (!ok)
  {
    // Name the stream, not the temporary file.
    for (std::size_t at; (at = error.find (path)) != std::string::npos;)
      error.replace (at, std::strlen (path), name);
  }
  return ok;
}

bool
cloudFromBlob (const std::string& name, CloudFile& file, std::string& error)
{
  std::vector<Eigen::Vector3d> xyz;
  std::string why;
  if (!pcl::decomp::readXYZ (file.blob, xyz, why))
  {
    error = why == "no x, y and z fields" ? name + " has no x, y and z fields" : "cannot read " + name + ": " + why;
    return false;
  }
  file.cloud.reset (new pcl::PointCloud<pcl::PointXYZ>);
  file.finite.reset (new pcl::Indices);
  auto& cloud = *file.cloud;
  cloud.resize (xyz.size ());
  cloud.width = file.blob.width;
  cloud.height = file.blob.height;
  cloud.is_dense = true;
  for (std::size_t i = 0; i < xyz.size (); ++i)
  {
    auto& p = cloud[i];
    p.x = static_cast<float> (xyz[i].x ());
    p.y = static_cast<float> (xyz[i].y ());
    p.z = static_cast<float> (xyz[i].z ());
    if (std::isfinite (p.x) && std::isfinite (p.y) && std::isfinite (p.z))
      file.finite->push_back (static_cast<pcl::index_t> (i));
    else
      cloud.is_dense = false;
  }
  return true;
}

bool
readCloudFile (const std::string& path, CloudFile& file, std::string& error)
{
  file = CloudFile ();
  if (!readCloudBlob (path, file.blob, error))
    return false;
  if (!cloudFromBlob (path, file, error))
  {
    file = CloudFile ();
    return false;
  }
  return true;
}

bool
readLabelField (const pcl::PCLPointCloud2& blob, const std::string& name, std::vector<int>& labels,
                std::string& error)
{
  labels.clear ();
  const int li = pcl::decomp::fieldIndex (blob, "label");
  if (li < 0)
  {
    error = name + " has no `label` field";
    return false;
  }
  std::string why;
  if (!pcl::decomp::checkPointCloud2 (blob, why))
  {
    error = name + ": " + why;
    return false;
  }
  const pcl::PCLPointField& f = blob.fields[li];
  const std::size_t n = std::size_t (blob.width) * blob.height;
  labels.resize (n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double v = pcl::decomp::fieldValue (blob, f, i);
    const bool unlabelled = v < 0.0 || (f.datatype == pcl::PCLPointField::UINT32 && v == 4294967295.0);
    if (!std::isfinite (v) || v != std::floor (v) || (!unlabelled && v > double (INT_MAX)))
    {
      error = name + ": point " + std::to_string (i) + " has the label " + std::to_string (v) +
              ", not an integer in [0, " + std::to_string (INT_MAX) + "] or unlabelled";
      labels.clear ();
      return false;
    }
    labels[i] = unlabelled ? -1 : static_cast<int> (v);
  }
  return true;
}
