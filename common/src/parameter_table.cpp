/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/decomp/parameter_table.h>
#include <pcl/decomp/read_guard.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>

namespace pcl
{
namespace decomp
{
namespace parameter_text
{
namespace
{
std::string
trim (const std::string& text)
{
  const auto first = text.find_first_not_of (" \t\r\n");
  if (first == std::string::npos)
    return "";
  const auto last = text.find_last_not_of (" \t\r\n");
  return text.substr (first, last - first + 1);
}
} // namespace

bool
parseInteger (const std::string& text, long long& value)
{
  const std::string t = trim (text);
  if (t.empty ())
    return false;
  const char* begin = t.data () + (t[0] == '+' ? 1 : 0);
  const char* end = t.data () + t.size ();
  const auto r = std::from_chars (begin, end, value);
  return r.ec == std::errc () && r.ptr == end;
}

bool
parseReal (const std::string& text, double& value)
{
  const std::string t = trim (text);
  if (t.empty ())
    return false;
  const char* begin = t.data () + (t[0] == '+' ? 1 : 0);
  const char* end = t.data () + t.size ();
  double v = 0.0;
  const auto r = std::from_chars (begin, end, v);
  if (r.ec != std::errc () || r.ptr != end || !std::isfinite (v))
    return false;
  value = v;
  return true;
}

bool
parseInfinity (const std::string& text, double& value)
{
  std::string t = trim (text);
  for (auto& c : t)
    c = static_cast<char> (std::tolower (static_cast<unsigned char> (c)));
  const bool negative = !t.empty () && t[0] == '-';
  if (!t.empty () && (t[0] == '-' || t[0] == '+'))
    t.erase (0, 1);
  if (t != "inf" && t != "infinity")
    return false;
  value = negative ? -std::numeric_limits<double>::infinity () : std::numeric_limits<double>::infinity ();
  return true;
}

std::string
formatReal (double value)
{
  char buffer[64];
  const auto r = std::to_chars (buffer, buffer + sizeof (buffer), value);
  return std::string (buffer, r.ptr);
}

std::string
formatRange (double min, double max)
{
  auto end = [] (double v) {
    if (std::isinf (v))
      return std::string (v < 0 ? "-inf" : "inf");
    return formatReal (v);
  };
  return "[" + end (min) + ", " + end (max) + "]";
}
} // namespace parameter_text

std::string
ParameterTable::Entry::leaf () const
{
  const auto dot = name.rfind ('.');
  return dot == std::string::npos ? name : name.substr (dot + 1);
}

bool
ParameterTable::Limits::admits (double v) const
{
  if (std::isfinite (v) && (open_min ? v > min : v >= min) && (open_max ? v < max : v <= max))
    return true;
  for (const double x : extra)
    if (v == x)
      return true;
  return false;
}

void
ParameterTable::Limits::describe ()
{
  if (!numeric)
    return;
  range = parameter_text::formatRange (min, max);
  // Infinities lie outside every interval (they are admitted by allow () alone).
  if (open_min || std::isinf (min))
    range.front () = '(';
  if (open_max || std::isinf (max))
    range.back () = ')';
  for (std::size_t i = 0; i < extra.size (); ++i)
    range += " or " + parameter_text::formatReal (extra[i]) +
             (extra_meaning[i].empty () ? "" : " (" + extra_meaning[i] + ")");
}

void
ParameterTable::add (Entry entry, std::shared_ptr<Limits> limits)
{
  entry.range = limits->range;
  entries_.push_back (std::move (entry));
  limits_.push_back (std::move (limits));
}

ParameterTable&
ParameterTable::addBoolean (const std::string& name, bool& value, const std::string& doc)
{
  const auto limits = std::make_shared<Limits> ();
  limits->numeric = false;
  limits->range = "true|false";
  Entry e;
  e.name = name;
  e.kind = Kind::BOOLEAN;
  e.doc = doc;
  e.get = [&value] { return std::string (value ? "true" : "false"); };
  e.set = [&value] (const std::string& raw) -> std::string {
    std::string text = parameter_text::trim (raw);
    for (auto& c : text)
      c = static_cast<char> (std::tolower (static_cast<unsigned char> (c)));
    if (text == "true" || text == "yes" || text == "on" || text == "1")
      value = true;
    else if (text == "false" || text == "no" || text == "off" || text == "0")
      value = false;
    else
      return "'" + raw + "' is not true or false";
    return "";
  };
  e.check = [] { return std::string (); };
  add (std::move (e), limits);
  return *this;
}

ParameterTable&
ParameterTable::allow (double value, const std::string& meaning)
{
  if (entries_.empty ())
    return *this;
  Limits& limits = *limits_.back ();
  limits.extra.push_back (value);
  limits.extra_meaning.push_back (meaning);
  limits.describe ();
  entries_.back ().range = limits.range;
  return *this;
}

ParameterTable&
ParameterTable::exclusive (bool lower, bool upper)
{
  if (entries_.empty () || !limits_.back ()->numeric)
    return *this;
  limits_.back ()->open_min = lower;
  limits_.back ()->open_max = upper;
  limits_.back ()->describe ();
  entries_.back ().range = limits_.back ()->range;
  return *this;
}

const ParameterTable::Entry*
ParameterTable::find (const std::string& name) const
{
  const Entry* by_leaf = nullptr;
  int leaves = 0;
  for (const auto& e : entries_)
  {
    if (e.name == name)
      return &e;
    if (e.leaf () == name)
    {
      by_leaf = &e;
      ++leaves;
    }
  }
  return leaves == 1 ? by_leaf : nullptr;
}

std::string
ParameterTable::set (const std::string& name, const std::string& value) const
{
  const Entry* e = find (name);
  if (!e)
  {
    int leaves = 0;
    for (const auto& x : entries_)
      leaves += x.leaf () == name;
    return leaves > 1 ? "parameter '" + name + "' is ambiguous: give its group"
                      : "unknown parameter '" + name + "'";
  }
  const std::string error = e->set (value);
  return error.empty () ? error : e->name + ": " + error;
}

std::string
ParameterTable::validate () const
{
  for (const auto& e : entries_)
  {
    const std::string error = e.check ();
    if (!error.empty ())
      return e.name + ": " + error;
  }
  return "";
}

std::vector<std::string>
ParameterTable::differences (const ParameterTable& other) const
{
  std::vector<std::string> names;
  for (const auto& e : entries_)
  {
    const Entry* o = other.find (e.name);
    if (!o || o->get () != e.get ())
      names.push_back (e.name);
  }
  return names;
}

void
ParameterTable::print (std::ostream& os, bool docs) const
{
  for (const auto& e : entries_)
  {
    if (docs)
    {
      os << "# " << e.doc;
      if (!e.unit.empty ())
        os << " (" << e.unit << ")";
      os << "; " << e.range << "\n";
    }
    os << e.name << " = " << e.get () << "\n";
  }
}

std::string
ParameterTable::read (std::istream& is) const
{
  std::string line, line_error;
  int number = 0;
  // Bounded lines (a file without line ends is refused after 4 KiB, not read whole) and
  // the file's bytes escaped in every message (the read guard's rules, read_guard.h).
  ReadGuard guard (is, "parameters");
  while (guard.getLine (line, line_error, 4097))
  {
    ++number;
    if (line.size () > 4096)
      return "line " + std::to_string (number) + ": longer than 4096 characters";
    const std::string t = parameter_text::trim (line);
    if (t.empty () || t[0] == '#')
      continue;
    const auto eq = t.find ('=');
    if (eq == std::string::npos)
      return "line " + std::to_string (number) + ": expected 'name = value'";
    const std::string error =
        set (parameter_text::trim (t.substr (0, eq)), parameter_text::trim (t.substr (eq + 1)));
    if (!error.empty ())
      return "line " + std::to_string (number) + ": " + quoteContent (error, 200);
  }
  if (!line_error.empty ())
    return "line " + std::to_string (number + 1) + ": longer than 4096 characters";
  return "";
}

} // namespace decomp
} // namespace pcl
