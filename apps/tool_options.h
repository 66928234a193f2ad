/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * The one command-line layer of every tool: strict parsing (unknown options, stray arguments,
 * values that do not parse or fall outside their range are errors, before any work), one
 * option style (kebab-case, the underscore spelling accepted as an alias), -h in PCL's style
 * (usage, then every option with its default), -q and -v everywhere, and a parameter table's
 * entries taken as options.
 */
#pragma once

#include <pcl/decomp/parameter_table.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace tool
{

/** \brief Another spelling of a table parameter that keeps working: `--eta X` for
  * distances.convex_eta, or a switch such as `--no-subdivide` that sets subdivision.subdivide
  * to false. Several switches under one option name make a preset (`--paper`): one option
  * that sets them all, in order, where it stands on the command line.
  */
struct ParameterAlias
{
  std::string option;    ///< "--eta", "--no-subdivide", "-k", "--paper"
  std::string parameter; ///< full or leaf name in the table
  std::string value;     ///< "" when the option takes a value; else the value the switch sets
};

/** \brief Appends to aliases, as switches of the one option (a preset), the entries whose
  * value in preset differs from defaults (two tables of the same parameter struct). */
void
addPreset (const std::string& option, const pcl::decomp::ParameterTable& defaults,
           const pcl::decomp::ParameterTable& preset, std::vector<ParameterAlias>& aliases);

/** \brief aliases and `--paper`, the preset Parameters::paper () of a parameter struct with
  * table () (pcl::FuzzyCutParameters, pcl::CriticalPointParameters, pcl::SDAUParameters). */
template <typename Parameters>
std::vector<ParameterAlias>
withPaperPreset (std::vector<ParameterAlias> aliases)
{
  Parameters defaults, paper = Parameters::paper ();
  addPreset ("--paper", defaults.table (), paper.table (), aliases);
  return aliases;
}

/** \brief Options and positional arguments of one tool.
  *
  * Register every option with the variable it sets (its current value is the default that -h
  * prints), then call parse (). Names are "-x" or "--kebab-case"; "--kebab_case" is accepted
  * too. Values follow the option ("--delta 0.5") or an equals sign ("--delta=0.5"); a value
  * may start with '-' ("--root -1"). Every tool also has -h/--help, -q/--quiet (errors only),
  * -v/--verbose (PCL's debug messages too) and --list-options (one line per option: name,
  * kind, range and default, tab-separated; what the table-driven test reads). stdout is made
  * line-buffered, so piped output arrives as it is printed.
  *
  * \code
  * tool::CommandLine cli ("mesh_info", "INPUT_MESH [options]", "Reports a mesh's defects.");
  * std::string output;
  * int k = -1;
  * cli.text ("-o", output, "FILE", "output mesh (.off or .ply)");
  * cli.integer ("-k", k, 1, 1000, "N", "number of parts").allow (-1, "automatic");
  * std::vector<std::string> inputs;
  * cli.positional ("INPUT_MESH", inputs, 1, 1);
  * if (const int status = cli.parse (argc, argv); status >= 0)
  *   return status; // -h (0) or an error (1), already printed
  * \endcode
  */
class CommandLine
{
public:
  /** \brief What an option takes. */
  enum class Kind
  {
    FLAG,    ///< no value
    TEXT,    ///< any text (a file name, a list)
    INTEGER, ///< whole number in a range
    REAL,    ///< finite number in a range
    CHOICE   ///< one of named words
  };

  /** \brief One registered option (for -h, --list-options and the tests). */
  struct Option
  {
    std::string name;     ///< as registered: "-k", "--max-k"
    std::string metavar;  ///< "N", "FILE"; empty for flags
    std::string doc;
    std::string section;  ///< heading it is printed under
    Kind kind = Kind::FLAG;
    std::string range;    ///< "[0, 1]", "[1, inf] or -1 (automatic)", "a|b|c"
    std::string initial;  ///< the default as printed
    /// Parse, check and store a value; returns "" or why it was refused.
    std::function<std::string (const std::string&)> set;
    bool given = false;
  };

  /** \brief Handle to the option just registered, to refine it. */
  class OptionRef
  {
  public:
    /** \brief Admit one value outside the range (e.g. -1 "automatic"). */
    OptionRef&
    allow (double value, const std::string& meaning);

    /** \brief The lower end is min, excluded: "(min, ...". */
    OptionRef&
    above (double min);

    /** \brief The upper end is max, excluded: "..., max)". */
    OptionRef&
    below (double max);

  private:
    friend class CommandLine;
    OptionRef (CommandLine& cli, std::size_t index) : cli_ (cli), index_ (index) {}
    CommandLine& cli_;
    std::size_t index_;
  };

  /** \param[in] program the tool's name, for -h and messages
    * \param[in] syntax the usage after the name ("INPUT -o OUTPUT [options]"); several lines
    * may be separated by '\n'
    * \param[in] description what the tool does, printed under the usage */
  CommandLine (std::string program, std::string syntax, std::string description);
  ~CommandLine ();

  /** \brief Start a group of options under a heading in -h. */
  void
  section (const std::string& heading);

  /** \brief A switch: value becomes true when given. */
  OptionRef
  flag (const std::string& name, bool& value, const std::string& doc);

  /** \brief An option taking any text. */
  OptionRef
  text (const std::string& name, std::string& value, const std::string& metavar, const std::string& doc);

  /** \brief A whole number in [min, max] (and the values of allow ()); "12.7", "abc", "1e3"
    * are refused. */
  template <typename T>
  OptionRef
  integer (const std::string& name, T& value, long long min, long long max, const std::string& metavar,
           const std::string& doc);

  /** \brief A finite number in [min, max] (and the values of allow ()); NaN and infinities
    * are refused. */
  template <typename T>
  OptionRef
  real (const std::string& name, T& value, double min, double max, const std::string& metavar,
        const std::string& doc);

  /** \brief One of choices. */
  OptionRef
  choice (const std::string& name, std::string& value, const std::vector<std::string>& choices,
          const std::string& doc);

  /** \brief Every entry of a parameter table as an option `--leaf-name` (leaf name in
    * kebab-case; `--leaf_name` as alias), checked by the table. Boolean entries are switches
    * ("--name" sets true; "--name=false" and "--name false" set the value). The first table
    * added also brings --print-parameters (print the effective parameters in the table's
    * format and exit 0) and --parameters FILE (read such a file first; options on the command
    * line win). Errors read "--option: group.field: reason".
    * \param[in] table bound to the parameter struct the tool then uses; must outlive parse ()
    * \param[in] heading the -h heading of these options
    * \param[in] aliases other spellings of entries (older option names, switches) */
  void
  table (const pcl::decomp::ParameterTable& table, const std::string& heading,
         const std::vector<ParameterAlias>& aliases = {});

  /** \brief Positional arguments, between min and max of them (stray ones are errors). */
  void
  positional (const std::string& metavar, std::vector<std::string>& values, std::size_t min,
              std::size_t max);

  /** \brief Parse argv: -1 to go on, else the exit status (0 after -h, --list-options or
    * --print-parameters; 1 after an error, which is printed). */
  int
  parse (int argc, char** argv);

  /** \brief Whether the option (any spelling) was on the command line. */
  bool
  given (const std::string& name) const;

  bool
  quiet () const { return quiet_; }

  bool
  verbose () const { return verbose_; }

  const std::string&
  program () const { return program_; }

  /** \brief The registered options, in order. */
  const std::vector<Option>&
  options () const { return options_; }

  /** \brief The value of an option read before the others are registered (e.g. --method,
    * which decides the method's options), or "" when absent. Any spelling; "--name=value" too. */
  static std::string
  peek (int argc, char** argv, const std::string& name);

  /** \brief Print the option rows of -h (each option, its range and default), as -h does
    * under the usage. */
  void
  printOptions () const;

  /** \brief Print "Error: <message> (see -h)" the tools' way. */
  void
  error (const std::string& message) const;

  /** \brief The kebab-case option name of a snake_case leaf: "max_k" -> "--max-k". */
  static std::string
  optionName (const std::string& leaf);

private:
  OptionRef
  add (Option option);
  Option*
  find (const std::string& spelling);
  void
  printHelp () const;
  void
  listOptions () const;

  struct Limits;
  std::string program_, syntax_, description_, section_;
  std::vector<Option> options_;
  std::vector<std::shared_ptr<Limits>> limits_; ///< per numeric option, else nullptr
  std::vector<const pcl::decomp::ParameterTable*> tables_;
  std::string parameters_file_;
  bool print_parameters_ = false;
  bool help_ = false, list_ = false, quiet_ = false, verbose_ = false;
  struct Positional
  {
    std::string metavar;
    std::vector<std::string>* values;
    std::size_t min, max;
  };
  std::vector<Positional> positionals_;

  std::shared_ptr<Limits>
  makeLimits (double min, double max);
  static std::string
  check (const Limits& limits, double value, const std::string& text);
};

/** \brief The extensions of the files the mesh readers and the cloud loading path take. */
extern const std::vector<std::string> kMeshExtensions;
extern const std::vector<std::string> kCloudExtensions;

/** \brief "" when path's extension (any case) is one of extensions (".off", ...), else
  * "PATH: unsupported WHAT format '.ext' (use .a, .b or .c)". */
std::string
checkExtension (const std::string& path, const std::vector<std::string>& extensions, const std::string& what);

// ---------------------------------------------------------------------------------------------

struct CommandLine::Limits
{
  double min = 0.0, max = 0.0;
  bool open_min = false, open_max = false;
  std::vector<std::pair<double, std::string>> extra;
  bool
  admits (double v) const;
  std::string
  range () const;
};

template <typename T>
CommandLine::OptionRef
CommandLine::integer (const std::string& name, T& value, long long min, long long max,
                      const std::string& metavar, const std::string& doc)
{
  static_assert (std::is_integral<T>::value, "integer options bind integers");
  const double lo = std::max (static_cast<double> (min), static_cast<double> (std::numeric_limits<T>::lowest ()));
  const double hi = std::min (static_cast<double> (max), static_cast<double> (std::numeric_limits<T>::max ()));
  const auto limits = makeLimits (lo, hi);
  Option o;
  o.name = name;
  o.metavar = metavar;
  o.doc = doc;
  o.kind = Kind::INTEGER;
  o.initial = std::to_string (static_cast<long long> (value));
  o.set = [&value, limits] (const std::string& text) -> std::string {
    long long v = 0;
    if (!pcl::decomp::parameter_text::parseInteger (text, v))
      return "'" + text + "' is not a whole number";
    const std::string why = check (*limits, static_cast<double> (v), text);
    if (!why.empty ())
      return why;
    value = static_cast<T> (v);
    return "";
  };
  const OptionRef ref = add (std::move (o));
  limits_.back () = limits;
  options_.back ().range = limits->range ();
  return ref;
}

template <typename T>
CommandLine::OptionRef
CommandLine::real (const std::string& name, T& value, double min, double max, const std::string& metavar,
                   const std::string& doc)
{
  static_assert (std::is_floating_point<T>::value, "real options bind floating-point numbers");
  const auto limits = makeLimits (min, max);
  Option o;
  o.name = name;
  o.metavar = metavar;
  o.doc = doc;
  o.kind = Kind::REAL;
  o.initial = pcl::decomp::parameter_text::formatReal (static_cast<double> (value));
  o.set = [&value, limits] (const std::string& text) -> std::string {
    double v = 0.0;
    if (!pcl::decomp::parameter_text::parseReal (text, v))
      return "'" + text + "' is not a finite number";
    // A float cannot hold every double: 1e300 would become infinity.
    if (std::abs (v) > static_cast<double> (std::numeric_limits<T>::max ()))
      return text + " is too large";
    const std::string why = check (*limits, v, text);
    if (!why.empty ())
      return why;
    value = static_cast<T> (v);
    return "";
  };
  const OptionRef ref = add (std::move (o));
  limits_.back () = limits;
  options_.back ().range = limits->range ();
  return ref;
}

} // namespace tool
