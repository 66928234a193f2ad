/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/decomp/pcd_reader.h>
#include <pcl/decomp/pcd_check.h>
#include <pcl/decomp/read_guard.h>

#include <pcl/common/io.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace pcl
{
namespace decomp
{
namespace
{
// What the header says, after checkPcdFile has found it consistent.
struct PcdLayout
{
  std::vector<std::string> names, types;
  std::vector<long long> sizes, counts;
  std::uint32_t width = 0, height = 1;
  std::string data;
  std::streamoff data_start = 0;
};

std::vector<std::string>
words (const std::string& line)
{
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size ())
  {
    while (i < line.size () && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      ++i;
    std::size_t j = i;
    while (j < line.size () && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
      ++j;
    if (j > i)
      out.push_back (line.substr (i, j - i));
    i = j;
  }
  return out;
}

std::vector<long long>
numbers (const std::vector<std::string>& w)
{
  std::vector<long long> out;
  for (std::size_t i = 1; i < w.size (); ++i)
    out.push_back (std::strtoll (w[i].c_str (), nullptr, 10));
  return out;
}

// The header lines up to DATA; checkPcdFile has checked every one of them.
void
readLayout (std::istream& in, PcdLayout& layout)
{
  std::string line;
  while (layout.data.empty () && std::getline (in, line))
  {
    const std::vector<std::string> w = words (line);
    if (w.empty () || w[0][0] == '#')
      continue;
    const std::vector<std::string> values (w.begin () + 1, w.end ());
    if (w[0] == "FIELDS")
      layout.names = values;
    else if (w[0] == "SIZE")
      layout.sizes = numbers (w);
    else if (w[0] == "TYPE")
      layout.types = values;
    else if (w[0] == "COUNT")
      layout.counts = numbers (w);
    else if (w[0] == "WIDTH")
      layout.width = static_cast<std::uint32_t> (numbers (w)[0]);
    else if (w[0] == "HEIGHT")
      layout.height = static_cast<std::uint32_t> (numbers (w)[0]);
    else if (w[0] == "DATA")
      layout.data = values[0];
  }
  layout.data_start = in.tellg ();
}

std::uint8_t
datatypeOf (const std::string& type, long long size)
{
  using F = pcl::PCLPointField;
  if (type == "F")
    return size == 4 ? F::FLOAT32 : size == 8 ? F::FLOAT64 : 0;
  if (type == "I")
    return size == 1 ? F::INT8 : size == 2 ? F::INT16 : size == 4 ? F::INT32 : size == 8 ? F::INT64 : 0;
  if (type == "U")
    return size == 1 ? F::UINT8 : size == 2 ? F::UINT16 : size == 4 ? F::UINT32 : size == 8 ? F::UINT64 : 0;
  return 0;
}

template <typename T>
void
store (std::uint8_t* at, T value)
{
  std::memcpy (at, &value, sizeof (T));
}

// One ascii value of a field's type stored at `at`; false when the text is not one.
bool
parseValue (const std::string& text, std::uint8_t datatype, std::uint8_t* at)
{
  using F = pcl::PCLPointField;
  const char* s = text.c_str ();
  char* end = nullptr;
  errno = 0;
  if (datatype == F::FLOAT32 || datatype == F::FLOAT64)
  {
    // Out of range values become +-inf or 0, as a float of the file can be.
    if (datatype == F::FLOAT32)
      store (at, std::strtof (s, &end));
    else
      store (at, std::strtod (s, &end));
    return end != s && *end == '\0';
  }
  const bool is_signed = datatype == F::INT8 || datatype == F::INT16 || datatype == F::INT32 || datatype == F::INT64;
  if (is_signed)
  {
    const long long v = std::strtoll (s, &end, 10);
    if (end == s || *end != '\0' || errno == ERANGE)
      return false;
    switch (datatype)
    {
    case F::INT8:
      return v >= INT8_MIN && v <= INT8_MAX && (store (at, static_cast<std::int8_t> (v)), true);
    case F::INT16:
      return v >= INT16_MIN && v <= INT16_MAX && (store (at, static_cast<std::int16_t> (v)), true);
    case F::INT32:
      return v >= INT32_MIN && v <= INT32_MAX && (store (at, static_cast<std::int32_t> (v)), true);
    default:
      return store (at, static_cast<std::int64_t> (v)), true;
    }
  }
  if (text.empty () || text[0] == '-')
    return false;
  const unsigned long long v = std::strtoull (s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE)
    return false;
  switch (datatype)
  {
  case F::UINT8:
    return v <= UINT8_MAX && (store (at, static_cast<std::uint8_t> (v)), true);
  case F::UINT16:
    return v <= UINT16_MAX && (store (at, static_cast<std::uint16_t> (v)), true);
  case F::UINT32:
    return v <= UINT32_MAX && (store (at, static_cast<std::uint32_t> (v)), true);
  default:
    return store (at, static_cast<std::uint64_t> (v)), true;
  }
}

bool
readAscii (std::istream& in, const std::string& path, pcl::PCLPointCloud2& cloud, std::string& error)
{
  const std::size_t n = static_cast<std::size_t> (cloud.width) * cloud.height;
  std::string line;
  std::size_t point = 0;
  while (point < n && std::getline (in, line))
  {
    const std::vector<std::string> w = words (line);
    if (w.empty ())
      continue;
    std::uint8_t* at = cloud.data.data () + point * cloud.point_step;
    std::size_t column = 0;
    for (const auto& f : cloud.fields)
    {
      const std::size_t size = pcl::getFieldSize (f.datatype);
      for (std::uint32_t c = 0; c < f.count; ++c, ++column)
      {
        if (f.name == "_") // padding: its columns are passed over
          continue;
        if (column >= w.size ())
        {
          error = path + ": ascii point " + std::to_string (point) + " has " + std::to_string (w.size ()) +
                  " values, fewer than the fields need";
          return false;
        }
        if (!parseValue (w[column], f.datatype, at + f.offset + c * size))
        {
          error = path + ": ascii point " + std::to_string (point) + ": '" + quoteContent (w[column]) +
                  "' is not a value of field " + f.name;
          return false;
        }
      }
    }
    ++point;
  }
  if (point < n)
  {
    error = path + ": ascii data hold " + std::to_string (point) + " points, the header " + std::to_string (n);
    return false;
  }
  return true;
}

// binary_compressed: two little-endian sizes, then one LZF block holding the fields one after
// the other (all points' values of the first field, then of the second, ...).
bool
readCompressed (std::istream& in, const std::string& path, pcl::PCLPointCloud2& cloud, std::string& error)
{
  std::uint8_t head[8];
  in.read (reinterpret_cast<char*> (head), 8);
  auto word = [&] (int i) {
    return static_cast<std::uint32_t> (head[4 * i]) | (static_cast<std::uint32_t> (head[4 * i + 1]) << 8) |
           (static_cast<std::uint32_t> (head[4 * i + 2]) << 16) | (static_cast<std::uint32_t> (head[4 * i + 3]) << 24);
  };
  std::vector<std::uint8_t> packed (word (0)), fields (cloud.data.size ());
  if (!in || !in.read (reinterpret_cast<char*> (packed.data ()), static_cast<std::streamsize> (packed.size ())) ||
      !lzfDecompress (packed.data (), packed.size (), fields.data (), fields.size ()))
  {
    error = path + ": compressed data corrupt (the LZF block does not expand to the declared size)";
    return false;
  }
  const std::size_t n = static_cast<std::size_t> (cloud.width) * cloud.height;
  std::size_t start = 0;
  for (const auto& f : cloud.fields)
  {
    const std::size_t bytes = pcl::getFieldSize (f.datatype) * f.count;
    for (std::size_t i = 0; i < n; ++i)
      std::memcpy (cloud.data.data () + i * cloud.point_step + f.offset, fields.data () + start + i * bytes, bytes);
    start += n * bytes;
  }
  return true;
}

bool
allFinite (const pcl::PCLPointCloud2& cloud)
{
  const std::size_t n = static_cast<std::size_t> (cloud.width) * cloud.height;
  for (const auto& f : cloud.fields)
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t c = 0; c < f.count; ++c)
      {
        const std::uint8_t* at = cloud.data.data () + i * cloud.point_step + f.offset;
        if (f.datatype == pcl::PCLPointField::FLOAT32)
        {
          float v;
          std::memcpy (&v, at + 4 * c, 4);
          if (!std::isfinite (v))
            return false;
        }
        else if (f.datatype == pcl::PCLPointField::FLOAT64)
        {
          double v;
          std::memcpy (&v, at + 8 * c, 8);
          if (!std::isfinite (v))
            return false;
        }
      }
  return true;
}
} // namespace

bool
lzfDecompress (const std::uint8_t* in, std::size_t in_size, std::uint8_t* out, std::size_t out_size)
{
  std::size_t ip = 0, op = 0;
  while (ip < in_size)
  {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) // a literal run of ctrl + 1 bytes
    {
      const std::size_t run = ctrl + 1;
      if (run > in_size - ip || run > out_size - op)
        return false;
      std::memcpy (out + op, in + ip, run);
      ip += run;
      op += run;
      continue;
    }
    // A back-reference: length - 2 in the top 3 bits (7: one more length byte), the
    // distance - 1 in the low 5 bits and the next byte.
    std::size_t length = ctrl >> 5;
    if (length == 7)
    {
      if (ip >= in_size)
        return false;
      length += in[ip++];
    }
    if (ip >= in_size)
      return false;
    const std::size_t distance = ((static_cast<std::size_t> (ctrl & 0x1f) << 8) | in[ip++]) + 1;
    length += 2;
    if (distance > op || length > out_size - op)
      return false;
    for (std::size_t k = 0; k < length; ++k, ++op) // overlapping copies repeat bytes
      out[op] = out[op - distance];
  }
  return op == out_size;
}

bool
readPcdFile (const std::string& path, pcl::PCLPointCloud2& cloud, std::string& error)
{
  cloud = pcl::PCLPointCloud2 ();
  if (!checkPcdFile (path, error))
    return false;
  std::ifstream in (path, std::ios::binary);
  PcdLayout layout;
  readLayout (in, layout);
  std::uint32_t offset = 0;
  for (std::size_t f = 0; f < layout.names.size (); ++f)
  {
    pcl::PCLPointField field;
    field.name = layout.names[f];
    field.offset = offset;
    field.datatype = datatypeOf (layout.types[f], layout.sizes[f]);
    field.count = layout.counts.empty () ? 1 : static_cast<std::uint32_t> (layout.counts[f]);
    if (field.datatype == 0)
    {
      error = path + ": field " + field.name + " has TYPE " + quoteContent (layout.types[f]) + " and SIZE " +
              std::to_string (layout.sizes[f]) + ", not one of PCL's types (I or U of 1, 2, 4, 8 bytes, F of 4, 8)";
      return false;
    }
    offset += static_cast<std::uint32_t> (layout.sizes[f]) * field.count;
    cloud.fields.push_back (field);
  }
  cloud.width = layout.width;
  cloud.height = layout.height;
  cloud.point_step = offset;
  cloud.row_step = offset * layout.width;
  cloud.is_bigendian = false;
  cloud.data.assign (static_cast<std::size_t> (offset) * layout.width * layout.height, 0);
  in.clear ();
  in.seekg (layout.data_start);
  bool ok = false;
  if (layout.data == "ascii")
    ok = readAscii (in, path, cloud, error);
  else if (layout.data == "binary")
  {
    ok = static_cast<bool> (in.read (reinterpret_cast<char*> (cloud.data.data ()),
                                     static_cast<std::streamsize> (cloud.data.size ())));
    if (!ok)
      error = path + ": binary data truncated";
  }
  else
    ok = readCompressed (in, path, cloud, error);
  if (!ok)
  {
    cloud = pcl::PCLPointCloud2 ();
    return false;
  }
  cloud.is_dense = allFinite (cloud);
  return true;
}

} // namespace decomp
} // namespace pcl
