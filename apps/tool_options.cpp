/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include "tool_options.h"

#include <pcl/console/print.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace tool
{
namespace
{
// The spelling compared: dashes and underscores alike after the leading dashes.
std::string
canonical (const std::string& spelling)
{
  std::string s = spelling;
  const std::size_t start = s.find_first_not_of ('-');
  for (std::size_t i = start == std::string::npos ? s.size () : start; i < s.size (); ++i)
    if (s[i] == '_')
      s[i] = '-';
  return s;
}

bool
isBooleanWord (const std::string& text)
{
  for (const char* w : {"true", "false", "yes", "no", "on", "off", "1", "0"})
    if (text == w)
      return true;
  return false;
}

// Edit distance, for "did you mean" on an unknown option.
std::size_t
distance (const std::string& a, const std::string& b)
{
  std::vector<std::size_t> row (b.size () + 1);
  for (std::size_t j = 0; j <= b.size (); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size (); ++i)
  {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size (); ++j)
    {
      const std::size_t up = row[j];
      row[j] = std::min ({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size ()];
}

const char*
kindName (CommandLine::Kind kind)
{
  switch (kind)
  {
  case CommandLine::Kind::FLAG:
    return "flag";
  case CommandLine::Kind::TEXT:
    return "text";
  case CommandLine::Kind::INTEGER:
    return "integer";
  case CommandLine::Kind::REAL:
    return "real";
  default:
    return "choice";
  }
}

std::string
trim (const std::string& text)
{
  const auto first = text.find_first_not_of (" \t\r\n");
  if (first == std::string::npos)
    return "";
  return text.substr (first, text.find_last_not_of (" \t\r\n") - first + 1);
}

// Printable text of a user's argument: control bytes escaped, long text cut.
std::string
shown (const std::string& text)
{
  std::string out;
  for (const unsigned char c : text.substr (0, 80))
  {
    if (c < 0x20 || c == 0x7f)
    {
      char buffer[8];
      std::snprintf (buffer, sizeof (buffer), "\\x%02x", c);
      out += buffer;
    }
    else
      out += static_cast<char> (c);
  }
  return text.size () > 80 ? out + "..." : out;
}

// One row of -h: the option and its value, then its documentation (continuation lines of a
// multi-line text indented under it).
void
helpRow (const std::string& left, const std::string& doc)
{
  std::printf ("  %-26s", left.c_str ());
  if (left.size () > 26)
    std::printf ("\n  %-26s", "");
  std::string indented;
  for (const char c : doc)
    indented += c == '\n' ? std::string ("\n") + std::string (29, ' ') : std::string (1, c);
  std::printf (" %s\n", indented.c_str ());
}

const char* const kGeneral[][2] = {
    {"-q, --quiet", "print only errors: no progress, no summaries"},
    {"-v, --verbose", "also print the libraries' debug messages"},
    {"-h, --help", "this help"},
    {"--list-options", "every option, one per line: name, kind, admitted values, default (tab-separated)"}};
} // namespace

bool
CommandLine::Limits::admits (double v) const
{
  if (std::isnan (v))
    return false;
  if ((open_min ? v > min : v >= min) && (open_max ? v < max : v <= max))
    return true;
  for (const auto& e : extra)
    if (v == e.first)
      return true;
  return false;
}

std::string
CommandLine::Limits::range () const
{
  std::string r = pcl::decomp::parameter_text::formatRange (min, max);
  if (open_min)
    r[0] = '(';
  if (open_max)
    r.back () = ')';
  for (const auto& e : extra)
    r += " or " + pcl::decomp::parameter_text::formatReal (e.first) + (e.second.empty () ? "" : " (" + e.second + ")");
  return r;
}

std::shared_ptr<CommandLine::Limits>
CommandLine::makeLimits (double min, double max)
{
  auto limits = std::make_shared<Limits> ();
  limits->min = min;
  limits->max = max;
  return limits;
}

std::string
CommandLine::check (const Limits& limits, double value, const std::string& text)
{
  return limits.admits (value) ? std::string () : text + " is outside " + limits.range ();
}

CommandLine::OptionRef&
CommandLine::OptionRef::above (double min)
{
  if (const auto& limits = cli_.limits_[index_])
  {
    limits->min = min;
    limits->open_min = true;
    cli_.options_[index_].range = limits->range ();
  }
  return *this;
}

CommandLine::OptionRef&
CommandLine::OptionRef::below (double max)
{
  if (const auto& limits = cli_.limits_[index_])
  {
    limits->max = max;
    limits->open_max = true;
    cli_.options_[index_].range = limits->range ();
  }
  return *this;
}

CommandLine::OptionRef&
CommandLine::OptionRef::allow (double value, const std::string& meaning)
{
  const auto& limits = cli_.limits_[index_];
  if (limits)
  {
    limits->extra.emplace_back (value, meaning);
    cli_.options_[index_].range = limits->range ();
  }
  return *this;
}

CommandLine::CommandLine (std::string program, std::string syntax, std::string description)
  : program_ (std::move (program)), syntax_ (std::move (syntax)), description_ (std::move (description))
{
  // Piped output arrives line by line, as it is printed, not at exit.
  std::setvbuf (stdout, nullptr, _IOLBF, 0);
}

CommandLine::~CommandLine () = default;

std::string
CommandLine::optionName (const std::string& leaf)
{
  std::string name = "--" + leaf;
  std::replace (name.begin (), name.end (), '_', '-');
  return name;
}

void
CommandLine::section (const std::string& heading)
{
  section_ = heading;
}

CommandLine::OptionRef
CommandLine::add (Option option)
{
  option.section = section_;
  for (const auto& o : options_)
    if (canonical (o.name) == canonical (option.name))
    {
      // Two options of one spelling are a mistake in the tool, not in the command line.
      std::fprintf (stderr, "%s: option %s registered twice\n", program_.c_str (), option.name.c_str ());
      std::abort ();
    }
  options_.push_back (std::move (option));
  limits_.push_back (nullptr);
  return OptionRef (*this, options_.size () - 1);
}

CommandLine::OptionRef
CommandLine::flag (const std::string& name, bool& value, const std::string& doc)
{
  Option o;
  o.name = name;
  o.doc = doc;
  o.kind = Kind::FLAG;
  o.initial = value ? "on" : "off";
  o.set = [&value] (const std::string&) -> std::string {
    value = true;
    return "";
  };
  return add (std::move (o));
}

CommandLine::OptionRef
CommandLine::text (const std::string& name, std::string& value, const std::string& metavar,
                   const std::string& doc)
{
  Option o;
  o.name = name;
  o.metavar = metavar;
  o.doc = doc;
  o.kind = Kind::TEXT;
  o.initial = value;
  o.set = [&value] (const std::string& text) -> std::string {
    if (text.empty ())
      return "an empty value";
    value = text;
    return "";
  };
  return add (std::move (o));
}

CommandLine::OptionRef
CommandLine::choice (const std::string& name, std::string& value, const std::vector<std::string>& choices,
                     const std::string& doc)
{
  Option o;
  o.name = name;
  o.doc = doc;
  o.kind = Kind::CHOICE;
  o.initial = value;
  for (const auto& c : choices)
    o.range += (o.range.empty () ? "" : "|") + c;
  o.metavar = "{" + o.range + "}";
  o.set = [&value, choices, range = o.range] (const std::string& text) -> std::string {
    if (std::find (choices.begin (), choices.end (), text) == choices.end ())
      return "'" + text + "' is not one of " + range;
    value = text;
    return "";
  };
  return add (std::move (o));
}

void
CommandLine::table (const pcl::decomp::ParameterTable& table, const std::string& heading,
                    const std::vector<ParameterAlias>& aliases)
{
  section (heading);
  tables_.push_back (&table);
  const auto describe = [] (const pcl::decomp::ParameterTable::Entry& e, Option& o) {
    o.initial = e.get ();
    o.range = e.range;
    switch (e.kind)
    {
    case pcl::decomp::ParameterTable::Kind::BOOLEAN:
      o.kind = Kind::FLAG;
      o.metavar = "[=BOOL]";
      o.range.clear ();
      break;
    case pcl::decomp::ParameterTable::Kind::INTEGER:
      o.kind = Kind::INTEGER;
      o.metavar = "N";
      break;
    case pcl::decomp::ParameterTable::Kind::REAL:
      o.kind = Kind::REAL;
      o.metavar = "X";
      break;
    default:
      o.kind = Kind::CHOICE;
      o.metavar = "{" + e.range + "}";
      break;
    }
  };
  for (const auto& e : table.entries ())
  {
    Option o;
    o.name = optionName (e.leaf ());
    o.doc = e.doc + (e.unit.empty () ? "" : ", in " + e.unit);
    describe (e, o);
    o.set = [&table, name = e.name] (const std::string& text) { return table.set (name, text); };
    add (std::move (o));
  }
  for (std::size_t i = 0; i < aliases.size (); ++i)
  {
    const ParameterAlias& a = aliases[i];
    // A preset: several switches under one name, one option setting them all in order.
    std::vector<const ParameterAlias*> preset;
    for (const auto& b : aliases)
      if (b.option == a.option)
        preset.push_back (&b);
    if (preset.size () > 1)
    {
      if (preset.front () != &a)
        continue;
      Option o;
      o.name = a.option;
      o.kind = Kind::FLAG;
      o.initial = "off";
      std::vector<std::pair<std::string, std::string>> settings;
      for (const ParameterAlias* b : preset)
      {
        const pcl::decomp::ParameterTable::Entry* e = table.find (b->parameter);
        if (!e || b->value.empty ())
        {
          std::fprintf (stderr, "%s: preset %s: bad setting of %s\n", program_.c_str (), a.option.c_str (),
                        b->parameter.c_str ());
          std::abort ();
        }
        settings.emplace_back (e->name, b->value);
        o.doc += (o.doc.empty () ? "" : ", ") + e->name + " = " + b->value;
      }
      o.doc = "the preset of " + o.doc + " (options after it change it)";
      o.set = [&table, settings] (const std::string&) {
        for (const auto& s : settings)
        {
          const std::string why = table.set (s.first, s.second);
          if (!why.empty ())
            return why;
        }
        return std::string ();
      };
      add (std::move (o));
      continue;
    }
    const pcl::decomp::ParameterTable::Entry* e = table.find (a.parameter);
    if (!e)
    {
      std::fprintf (stderr, "%s: alias %s of an unknown parameter %s\n", program_.c_str (), a.option.c_str (),
                    a.parameter.c_str ());
      std::abort ();
    }
    Option o;
    o.name = a.option;
    describe (*e, o);
    if (a.value.empty ())
      o.doc = "the same as " + optionName (e->leaf ());
    else
    {
      o.kind = Kind::FLAG;
      o.metavar.clear ();
      o.range.clear ();
      o.initial = "off";
      o.doc = "the same as " + optionName (e->leaf ()) + "=" + a.value;
    }
    o.set = [&table, name = e->name, fixed = a.value] (const std::string& text) {
      return table.set (name, fixed.empty () ? text : fixed);
    };
    add (std::move (o));
  }
}

void
CommandLine::positional (const std::string& metavar, std::vector<std::string>& values, std::size_t min,
                         std::size_t max)
{
  positionals_.push_back ({metavar, &values, min, max});
}

CommandLine::Option*
CommandLine::find (const std::string& spelling)
{
  const std::string c = canonical (spelling);
  for (auto& o : options_)
    if (canonical (o.name) == c)
      return &o;
  return nullptr;
}

bool
CommandLine::given (const std::string& name) const
{
  const std::string c = canonical (name);
  for (const auto& o : options_)
    if (canonical (o.name) == c)
      return o.given;
  return false;
}

std::string
CommandLine::peek (int argc, char** argv, const std::string& name)
{
  const std::string c = canonical (name);
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--")
      break;
    const std::size_t eq = arg.rfind ("--", 0) == 0 ? arg.find ('=') : std::string::npos;
    if (canonical (arg.substr (0, eq)) != c)
      continue;
    if (eq != std::string::npos)
      return arg.substr (eq + 1);
    return i + 1 < argc ? argv[i + 1] : "";
  }
  return "";
}

void
CommandLine::error (const std::string& message) const
{
  pcl::console::print_error ("Error: %s (see %s -h)\n", message.c_str (), program_.c_str ());
}

int
CommandLine::parse (int argc, char** argv)
{
  if (!tables_.empty () && !find ("--parameters"))
  {
    // The parameter-file options exist only where there is a table to fill.
    section ("Parameters");
    text ("--parameters", parameters_file_, "FILE",
          "read `name = value` lines (the format of --print-parameters) before the options");
    flag ("--print-parameters", print_parameters_,
          "print the effective parameters (after every option) and exit");
  }
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--")
      break;
    if (arg == "-h" || arg == "--help")
    {
      printHelp ();
      return 0;
    }
  }
  std::vector<std::pair<Option*, std::string>> values;
  std::vector<std::string> loose;
  bool options_ended = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (options_ended || arg.size () < 2 || arg[0] != '-')
    {
      loose.push_back (arg);
      continue;
    }
    if (arg == "--")
    {
      options_ended = true;
      continue;
    }
    const std::size_t eq = arg.rfind ("--", 0) == 0 ? arg.find ('=') : std::string::npos;
    const std::string name = arg.substr (0, eq);
    if (name == "-q" || name == "--quiet" || name == "-v" || name == "--verbose" || name == "--list-options")
    {
      if (eq != std::string::npos)
      {
        error (name + " takes no value");
        return 1;
      }
      if (name == "--list-options")
        list_ = true;
      else if (name == "-q" || name == "--quiet")
        quiet_ = true;
      else
        verbose_ = true;
      continue;
    }
    Option* option = find (name);
    if (!option)
    {
      std::string best;
      std::size_t best_distance = 3;
      for (const auto& o : options_)
      {
        const std::size_t d = distance (canonical (name), canonical (o.name));
        if (d < best_distance)
        {
          best_distance = d;
          best = o.name;
        }
      }
      error ("unknown option '" + shown (name) + "'" + (best.empty () ? "" : "; did you mean " + best + "?"));
      return 1;
    }
    if (option->given)
    {
      error (option->name + " is given more than once");
      return 1;
    }
    option->given = true;
    if (option->kind == Kind::FLAG)
    {
      if (eq != std::string::npos && option->metavar.empty ())
      {
        error (option->name + " takes no value");
        return 1;
      }
      // A table's yes/no switch also takes its value as the next word: "--subdivide false".
      const bool word = option->metavar == "[=BOOL]" && eq == std::string::npos && i + 1 < argc &&
                        isBooleanWord (argv[i + 1]);
      values.emplace_back (option, eq != std::string::npos ? arg.substr (eq + 1) : word ? argv[++i] : "true");
      continue;
    }
    if (eq != std::string::npos)
      values.emplace_back (option, arg.substr (eq + 1));
    else if (i + 1 < argc)
      values.emplace_back (option, argv[++i]);
    else
    {
      error (option->name + " needs a value (" + option->metavar + ")");
      return 1;
    }
  }
  if (list_)
  {
    listOptions ();
    return 0;
  }
  if (quiet_ && verbose_)
  {
    error ("give -q or -v, not both");
    return 1;
  }
  pcl::console::setVerbosityLevel (quiet_     ? pcl::console::L_ERROR
                                   : verbose_ ? pcl::console::L_DEBUG
                                              : pcl::console::L_INFO);

  // A parameter file first, so that the options on the command line win.
  for (const auto& [option, value] : values)
    if (option->name == "--parameters")
      parameters_file_ = value;
  if (!parameters_file_.empty ())
  {
    std::ifstream in (parameters_file_);
    if (!in)
    {
      error ("--parameters: cannot read the parameter file " + parameters_file_);
      return 1;
    }
    std::string line;
    for (std::size_t number = 1; std::getline (in, line); ++number)
    {
      const std::string t = trim (line);
      if (t.empty () || t[0] == '#')
        continue;
      const std::size_t eq = t.find ('=');
      const std::string name = trim (t.substr (0, eq));
      const pcl::decomp::ParameterTable* owner = nullptr;
      for (const auto* table : tables_)
        if (table->find (name))
          owner = table;
      const std::string where = parameters_file_ + ": line " + std::to_string (number) + ": ";
      if (line.size () > 4096 || eq == std::string::npos || !owner)
      {
        error (where + (line.size () > 4096           ? std::string ("longer than 4096 characters")
                        : eq == std::string::npos ? "expected 'name = value'"
                                                  : "unknown parameter '" + shown (name) + "'"));
        return 1;
      }
      const std::string why = owner->set (name, trim (t.substr (eq + 1)));
      if (!why.empty ())
      {
        error (where + why);
        return 1;
      }
    }
  }
  for (const auto& [option, value] : values)
    if (option->name != "--parameters")
    {
      const std::string why = option->set (value);
      if (!why.empty ())
      {
        error (option->name + ": " + shown (why));
        return 1;
      }
    }

  for (const auto* table : tables_)
  {
    const std::string why = table->validate ();
    if (!why.empty ())
    {
      error (why);
      return 1;
    }
  }
  // The effective parameters need no input: printed before the arguments are counted.
  if (print_parameters_)
  {
    for (const auto* table : tables_)
      table->print (std::cout);
    std::cout.flush ();
    return 0;
  }
  std::size_t next = 0;
  for (const auto& p : positionals_)
  {
    p.values->clear ();
    while (next < loose.size () && p.values->size () < p.max)
      p.values->push_back (loose[next++]);
    if (p.values->size () < p.min)
    {
      error ("missing " + p.metavar);
      return 1;
    }
  }
  if (next < loose.size ())
  {
    error ("unexpected argument '" + shown (loose[next]) + "'");
    return 1;
  }
  return -1;
}

void
CommandLine::printHelp () const
{
  std::string syntax = syntax_;
  std::printf ("Syntax: ");
  std::istringstream lines (syntax);
  std::string line;
  for (bool first = true; std::getline (lines, line); first = false)
    std::printf ("%s%s %s\n", first ? "" : "        ", program_.c_str (), line.c_str ());
  if (!description_.empty ())
    std::printf ("\n%s\n", description_.c_str ());
  printOptions ();
  std::printf ("\nGeneral:\n");
  for (const auto& g : kGeneral)
    helpRow (g[0], g[1]);
}

void
CommandLine::printOptions () const
{
  std::string current = "\x01";
  for (const auto& o : options_)
  {
    if (o.section != current)
    {
      current = o.section;
      std::printf ("\n%s:\n", current.empty () ? "Options" : current.c_str ());
    }
    std::string doc = o.doc;
    std::string facts;
    if (!o.range.empty () && o.kind != Kind::CHOICE)
      facts = "in " + o.range;
    if (o.kind != Kind::FLAG && !o.initial.empty ())
      facts += (facts.empty () ? "" : "; ") + std::string ("default ") + o.initial;
    else if (o.kind == Kind::FLAG && o.initial != "off" && o.initial != "false")
      facts += (facts.empty () ? "" : "; ") + std::string ("default ") + o.initial;
    if (!facts.empty ())
      doc += " (" + facts + ")";
    const bool attached = o.metavar.rfind ("[=", 0) == 0;
    helpRow (o.name + (o.metavar.empty () ? "" : (attached ? "" : " ") + o.metavar), doc);
  }
}

void
CommandLine::listOptions () const
{
  for (const Option& o : options_)
    std::printf ("%s\t%s\t%s\t%s\n", o.name.c_str (), kindName (o.kind), o.range.c_str (), o.initial.c_str ());
}

const std::vector<std::string> kMeshExtensions = {".off", ".obj", ".ply", ".stl", ".vtk"};
const std::vector<std::string> kCloudExtensions = {".pcd", ".ply"};

std::string
checkExtension (const std::string& path, const std::vector<std::string>& extensions, const std::string& what)
{
  const std::size_t slash = path.find_last_of ('/');
  const std::size_t dot = path.find_last_of ('.');
  std::string ext;
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash))
    ext = path.substr (dot);
  std::transform (ext.begin (), ext.end (), ext.begin (),
                  [] (unsigned char c) { return static_cast<char> (std::tolower (c)); });
  if (std::find (extensions.begin (), extensions.end (), ext) != extensions.end ())
    return "";
  std::string list;
  for (std::size_t i = 0; i < extensions.size (); ++i)
    list += (i == 0 ? "" : i + 1 == extensions.size () ? " or " : ", ") + extensions[i];
  return shown (path) + ": unsupported " + what + " format" +
         (ext.empty () ? " (no extension)" : " '" + shown (ext) + "'") + " (use " + list + ")";
}

void
addPreset (const std::string& option, const pcl::decomp::ParameterTable& defaults,
           const pcl::decomp::ParameterTable& preset, std::vector<ParameterAlias>& aliases)
{
  for (const std::string& name : preset.differences (defaults))
    aliases.push_back ({option, name, preset.find (name)->get ()});
}

} // namespace tool
