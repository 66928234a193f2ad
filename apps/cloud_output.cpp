/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "cloud_output.h"

#include <pcl/decomp/part_colors.h>

#include <pcl/common/io.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>

namespace
{
const pcl::PCLPointField*
field (const pcl::PCLPointCloud2& cloud, const std::string& name)
{
  for (const auto& f : cloud.fields)
    if (f.name == name)
      return &f;
  return nullptr;
}

std::size_t
bytesOf (const pcl::PCLPointField& f)
{
  return static_cast<std::size_t> (pcl::getFieldSize (f.datatype)) * std::max<std::uint32_t> (f.count, 1);
}
} // namespace

bool
labelledCloud (const pcl::PCLPointCloud2& input, const std::vector<int>& labels, pcl::PCLPointCloud2& output,
               std::string& error)
{
  const std::size_t n = static_cast<std::size_t> (input.width) * input.height;
  if (labels.size () != n || input.data.size () < n * input.point_step)
  {
    error = std::to_string (labels.size ()) + " labels for a cloud of " + std::to_string (n) + " points";
    return false;
  }
  std::vector<const pcl::PCLPointField*> kept;
  for (const char* name : {"x", "y", "z"})
  {
    const pcl::PCLPointField* f = field (input, name);
    if (!f)
    {
      error = std::string ("the cloud has no ") + name + " field";
      return false;
    }
    kept.push_back (f);
  }
  kept.push_back (nullptr); // the label's place
  for (const auto& f : input.fields)
    if (f.name != "x" && f.name != "y" && f.name != "z" && f.name != "label" && f.name != "_")
      kept.push_back (&f);

  output = pcl::PCLPointCloud2 ();
  output.header = input.header;
  output.width = input.width;
  output.height = input.height;
  output.is_bigendian = input.is_bigendian;
  output.is_dense = input.is_dense;
  std::uint32_t offset = 0;
  for (const pcl::PCLPointField* f : kept)
  {
    pcl::PCLPointField g;
    if (f)
      g = *f;
    else
    {
      g.name = "label";
      g.datatype = pcl::PCLPointField::UINT32;
      g.count = 1;
    }
    g.offset = offset;
    offset += static_cast<std::uint32_t> (bytesOf (g));
    output.fields.push_back (g);
  }
  output.point_step = offset;
  output.row_step = output.point_step * output.width;
  output.data.resize (n * output.point_step);
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::uint8_t* src = &input.data[i * input.point_step];
    std::uint8_t* dst = &output.data[i * output.point_step];
    for (std::size_t k = 0; k < kept.size (); ++k)
    {
      const pcl::PCLPointField& g = output.fields[k];
      if (kept[k])
        std::memcpy (dst + g.offset, src + kept[k]->offset, bytesOf (g));
      else
      {
        const std::uint32_t l = labels[i] < 0 ? std::numeric_limits<std::uint32_t>::max ()
                                              : static_cast<std::uint32_t> (labels[i]);
        std::memcpy (dst + g.offset, &l, sizeof (l));
      }
    }
  }
  return true;
}

void
writePcdBinary (std::ostream& out, const pcl::PCLPointCloud2& cloud)
{
  // PCL's header (pcl::PCDWriter::generateHeaderBinary): fields by offset, a gap written as a
  // padding field "_" of unsigned bytes.
  std::vector<pcl::PCLPointField> fields = cloud.fields;
  std::sort (fields.begin (), fields.end (), [] (const auto& a, const auto& b) { return a.offset < b.offset; });
  std::string names, sizes, types, counts;
  auto add = [&] (const std::string& name, std::size_t size, char type, std::size_t count) {
    names += " " + name;
    sizes += " " + std::to_string (size);
    types += std::string (" ") + type;
    counts += " " + std::to_string (count);
  };
  std::size_t end = 0;
  for (const auto& f : fields)
  {
    if (f.offset > end)
      add ("_", 1, 'U', f.offset - end);
    add (f.name, pcl::getFieldSize (f.datatype), pcl::getFieldType (f.datatype), std::max<std::uint32_t> (f.count, 1));
    end = f.offset + bytesOf (f);
  }
  if (end < cloud.point_step)
    add ("_", 1, 'U', cloud.point_step - end);
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS" << names << "\nSIZE" << sizes
      << "\nTYPE" << types << "\nCOUNT" << counts << "\nWIDTH " << cloud.width << "\nHEIGHT " << cloud.height
      << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << static_cast<std::uint64_t> (cloud.width) * cloud.height
      << "\nDATA binary\n";
  out.write (reinterpret_cast<const char*> (cloud.data.data ()), static_cast<std::streamsize> (cloud.data.size ()));
}

void
writeLabelledPointsPly (std::ostream& out, const std::vector<float>& xyz, const std::vector<int>& labels)
{
  const std::size_t n = labels.size ();
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << n
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
         "property uchar blue\nproperty uint label\nend_header\n";
  std::vector<char> record (3 * sizeof (float) + 3 + sizeof (std::int32_t));
  for (std::size_t i = 0; i < n; ++i)
  {
    std::memcpy (record.data (), &xyz[3 * i], 3 * sizeof (float));
    const auto c = pcl::decomp::partColor (labels[i]);
    std::memcpy (record.data () + 12, c.data (), 3);
    // Unsigned, as PCL's point label: -1 (unlabelled) is 4294967295, as in the labelled PCD.
    const std::uint32_t label = static_cast<std::uint32_t> (labels[i]);
    std::memcpy (record.data () + 15, &label, sizeof (label));
    out.write (record.data (), static_cast<std::streamsize> (record.size ()));
  }
}

bool
cloudCoordinates (const pcl::PCLPointCloud2& cloud, std::vector<float>& xyz, std::string& error)
{
  const std::size_t n = static_cast<std::size_t> (cloud.width) * cloud.height;
  const pcl::PCLPointField* axes[3] = {field (cloud, "x"), field (cloud, "y"), field (cloud, "z")};
  for (const auto* f : axes)
    if (!f || (f->datatype != pcl::PCLPointField::FLOAT32 && f->datatype != pcl::PCLPointField::FLOAT64) ||
        cloud.data.size () < n * cloud.point_step)
    {
      error = "the cloud has no float x, y and z fields";
      return false;
    }
  xyz.resize (3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
    {
      const std::uint8_t* p = &cloud.data[i * cloud.point_step + axes[a]->offset];
      if (axes[a]->datatype == pcl::PCLPointField::FLOAT32)
        std::memcpy (&xyz[3 * i + a], p, sizeof (float));
      else
      {
        double d;
        std::memcpy (&d, p, sizeof (d));
        xyz[3 * i + a] = static_cast<float> (d);
      }
    }
  return true;
}
