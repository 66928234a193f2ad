/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/decomp/pcd_check.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace pcl
{
namespace decomp
{
namespace
{
bool
parseCount (const std::string& s, long long& v)
{
  char* end = nullptr;
  errno = 0;
  v = std::strtoll (s.c_str (), &end, 10);
  return end != s.c_str () && *end == '\0' && errno == 0 && v >= 0;
}
} // namespace

bool
checkPcdFile (const std::string& path, std::string& error)
{
  std::ifstream in (path, std::ios::binary);
  if (!in)
  {
    error = path + ": cannot open";
    return false;
  }
  in.seekg (0, std::ios::end);
  const long long file_size = static_cast<long long> (in.tellg ());
  in.seekg (0, std::ios::beg);
  auto fail = [&] (long line, const std::string& why) {
    error = path + (line > 0 ? ":" + std::to_string (line) : std::string ()) + ": " + why;
    return false;
  };
  if (file_size <= 0)
    return fail (0, "empty file");

  std::size_t fields = 0;
  std::vector<long long> sizes, counts;
  std::size_t types = 0;
  long long width = -1, height = 1, points = -1;
  std::string data;
  std::string line;
  long line_no = 0;
  while (data.empty () && std::getline (in, line))
  {
    ++line_no;
    if (line.size () > 65536)
      return fail (line_no, "header line too long: not a PCD file");
    if (!line.empty () && line.back () == '\r')
      line.pop_back ();
    std::istringstream words (line);
    std::string key;
    if (!(words >> key) || key[0] == '#')
      continue;
    std::vector<std::string> values;
    for (std::string w; words >> w;)
      values.push_back (w);
    auto counts_of = [&] (std::vector<long long>& out) {
      out.clear ();
      for (const auto& w : values)
      {
        long long v = 0;
        if (!parseCount (w, v))
          return false;
        out.push_back (v);
      }
      return true;
    };
    if (key == "VERSION" || key == "VIEWPOINT")
      continue;
    if (key == "FIELDS")
      fields = values.size ();
    else if (key == "SIZE")
    {
      if (!counts_of (sizes))
        return fail (line_no, "bad SIZE");
      for (const auto s : sizes)
        if (s != 1 && s != 2 && s != 4 && s != 8)
          return fail (line_no, "SIZE " + std::to_string (s) + " is not 1, 2, 4 or 8");
    }
    else if (key == "TYPE")
      types = values.size ();
    else if (key == "COUNT")
    {
      if (!counts_of (counts))
        return fail (line_no, "bad COUNT");
    }
    else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS")
    {
      long long v = 0;
      if (values.size () != 1 || !parseCount (values[0], v))
        return fail (line_no, "bad " + key + " (a count >= 0 is needed)");
      (key == "WIDTH" ? width : key == "HEIGHT" ? height : points) = v;
    }
    else if (key == "DATA")
    {
      if (values.size () != 1)
        return fail (line_no, "bad DATA line");
      data = values[0];
    }
    else
      return fail (line_no, "'" + key.substr (0, 40) + "' is not a PCD header keyword");
  }
  if (data.empty ())
    return fail (0, "no DATA line: not a PCD file or a truncated header");
  if (fields == 0 || sizes.size () != fields || types != fields ||
      (!counts.empty () && counts.size () != fields))
    return fail (0, "FIELDS, SIZE, TYPE and COUNT disagree");
  if (width < 0)
    return fail (0, "no WIDTH");
  if (height == 0 || width > (1LL << 40) / height)
    return fail (0, "bad WIDTH x HEIGHT");
  if (points < 0)
    points = width * height;
  if (points != width * height)
    return fail (0, "POINTS " + std::to_string (points) + " is not WIDTH x HEIGHT");
  long long point_step = 0, values_per_point = 0;
  for (std::size_t f = 0; f < fields; ++f)
  {
    const long long c = counts.empty () ? 1 : counts[f];
    point_step += sizes[f] * c;
    values_per_point += c;
  }
  const long long remaining = file_size - static_cast<long long> (in.tellg ());
  if (data == "ascii")
  {
    if (points > 0 && (remaining < 0 || points * values_per_point > remaining / 2 + 1))
      return fail (0, "ascii data shorter than " + std::to_string (points) + " points");
  }
  else if (data == "binary")
  {
    if (remaining < points * point_step)
      return fail (0, "binary data truncated: " + std::to_string (points) + " points need " +
                          std::to_string (points * point_step) + " bytes");
  }
  else if (data == "binary_compressed")
  {
    std::uint32_t compressed = 0;
    if (remaining < 8 || !in.read (reinterpret_cast<char*> (&compressed), 4))
      return fail (0, "compressed data truncated");
    if (static_cast<long long> (compressed) > remaining - 8)
      return fail (0, "compressed data truncated");
  }
  else
    return fail (0, "DATA '" + data.substr (0, 40) + "' is not ascii, binary or binary_compressed");
  return true;
}

} // namespace decomp
} // namespace pcl
