/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

#include <functional>
#include <iosfwd>
#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace pcl
{
namespace decomp
{

/** \brief A named, typed, range-checked view of a parameter struct.
  *
  * Each parameter struct of the library (pcl::SDAUParameters, pcl::FuzzyCutParameters, ...)
  * describes its fields once, in a function that fills a table bound to one instance. The
  * table is then the one place that checks values (NaN and out-of-range are refused with a
  * message naming the parameter), prints them (`name = value` lines that the same table reads
  * back, so a run is reproducible from its printout) and finds them by name: the full name
  * `group.field` or, when unique, the leaf `field`. Tools map `--field-name` and Python
  * keyword arguments `field_name=` to the leaf.
  *
  * \code
  * pcl::FuzzyCutParameters p;                       // the defaults
  * pcl::decomp::ParameterTable table = p.table ();  // bound to p
  * std::string error = table.set ("delta", "0.5");  // "" on success, else the message
  * table.print (std::cout);
  * \endcode
  *
  * The table refers to the struct it was made from: it must not outlive it, and a copy of
  * the struct needs a table of its own (copying the table itself is safe).
  */
class ParameterTable
{
public:
  enum class Kind
  {
    BOOLEAN,
    INTEGER,
    REAL,
    CHOICE
  };

  struct Entry
  {
    std::string name;  ///< "group.field"
    Kind kind = Kind::REAL;
    std::string unit;  ///< "" for plain numbers, else e.g. "spacings", "degrees"
    std::string doc;   ///< meaning, one sentence
    std::string range; ///< the admissible values, as printed ("[0, 1]", "contour|geodesic")
    /// The current value as text that set () reads back exactly.
    std::function<std::string ()> get;
    /// Parse and store a value; returns "" or why the text was refused (nothing stored then).
    std::function<std::string (const std::string&)> set;
    /// "" when the current value is admissible, else why not.
    std::function<std::string ()> check;

    /** \brief The field name without its group: "field" for "group.field". */
    std::string
    leaf () const;
  };

  /** \brief A yes/no parameter; reads true/false, yes/no, on/off, 1/0. */
  ParameterTable&
  addBoolean (const std::string& name, bool& value, const std::string& doc);

  /** \brief An integer parameter admissible in [min, max] (and at the values of allow ()). */
  template <typename T>
  ParameterTable&
  addInteger (const std::string& name, T& value, long long min, long long max,
              const std::string& unit, const std::string& doc);

  /** \brief A real parameter admissible in [min, max] (and at the values of allow ()); NaN is
    * never admissible, an infinity only through allow () (e.g. "inf: no bound"). */
  template <typename T>
  ParameterTable&
  addReal (const std::string& name, T& value, double min, double max, const std::string& unit,
           const std::string& doc);

  /** \brief One of named choices (an enum): `choices` pairs each name with its value. */
  template <typename E>
  ParameterTable&
  addChoice (const std::string& name, E& value,
             const std::vector<std::pair<std::string, E>>& choices, const std::string& doc);

  /** \brief Also admit one value outside the range of the entry added last (e.g. 0 for
    * "automatic" beside [6, 1000]); `meaning` is printed with the range. */
  ParameterTable&
  allow (double value, const std::string& meaning);

  /** \brief Leave out the lower and/or the upper end of the range of the (numeric) entry
    * added last: "(0, 1]" for exclusive (true), "[0, 0.5)" for exclusive (false, true). */
  ParameterTable&
  exclusive (bool lower, bool upper = false);

  /** \brief The entry of this full or (unique) leaf name, or nullptr. */
  const Entry*
  find (const std::string& name) const;

  /** \brief Set a parameter from text. \return "" or the error (unknown or ambiguous name,
    * unparsable or inadmissible value), which names the parameter. */
  std::string
  set (const std::string& name, const std::string& value) const;

  /** \brief "" when every current value is admissible, else the first error. */
  std::string
  validate () const;

  /** \brief The names of the entries whose printed value differs in other (a table of the
    * same parameter struct; an entry other lacks differs too), in this table's order. */
  std::vector<std::string>
  differences (const ParameterTable& other) const;

  /** \brief Every parameter as `name = value`, each preceded by a comment line with its
    * meaning, unit and range when docs is true. */
  void
  print (std::ostream& os, bool docs = true) const;

  /** \brief Read `name = value` lines (blank lines and lines starting with '#' skipped),
    * setting each. \return "" or the first error with its line number; the lines before it
    * are applied. */
  std::string
  read (std::istream& is) const;

  const std::vector<Entry>&
  entries () const { return entries_; }

private:
  /// What a numeric entry admits; shared by its closures so that tables copy safely.
  struct Limits
  {
    double min = 0.0, max = 0.0;
    bool open_min = false, open_max = false; ///< ends excluded
    std::vector<double> extra; ///< values admitted beside [min, max]
    std::vector<std::string> extra_meaning;
    bool numeric = true;       ///< false for booleans and choices (range is then the names)
    std::string range;         ///< as printed
    bool
    admits (double v) const;   ///< false for NaN; infinities only as extra values
    void
    describe ();               ///< sets range from the fields
  };

  void
  add (Entry entry, std::shared_ptr<Limits> limits);

  std::vector<Entry> entries_;
  std::vector<std::shared_ptr<Limits>> limits_; ///< per entry
};

namespace parameter_text
{
/** \brief Whole-text integer parse (no fraction, no trailing characters). */
bool
parseInteger (const std::string& text, long long& value);
/** \brief Whole-text real parse; refuses NaN and infinities. */
bool
parseReal (const std::string& text, double& value);
/** \brief "inf", "infinity" (any case, optional sign): true and +-infinity in value. */
bool
parseInfinity (const std::string& text, double& value);
/** \brief Shortest text that reads back to exactly this value. */
std::string
formatReal (double value);
/** \brief "[min, max]" with "inf" for unbounded ends. */
std::string
formatRange (double min, double max);
} // namespace parameter_text

/** \brief Change one field of a parameter struct only if the result is admissible.
  *
  * A copy of params is changed by assign and checked through its table () entry `name`; on
  * success it replaces params. This is how a class's setters forward to its parameter struct
  * and refuse NaN and out-of-range values while leaving the value unchanged.
  * \return "" or the error, naming the parameter */
template <typename Parameters, typename Assign>
std::string
assignChecked (Parameters& params, const std::string& name, Assign assign)
{
  Parameters candidate = params;
  assign (candidate);
  const ParameterTable table = candidate.table ();
  const ParameterTable::Entry* entry = table.find (name);
  if (!entry)
    return "unknown parameter '" + name + "'";
  const std::string error = entry->check ();
  if (!error.empty ())
    return entry->name + ": " + error;
  params = candidate;
  return "";
}

template <typename T>
ParameterTable&
ParameterTable::addInteger (const std::string& name, T& value, long long min, long long max,
                            const std::string& unit, const std::string& doc)
{
  const auto limits = std::make_shared<Limits> ();
  limits->min = std::max (static_cast<double> (min),
                          static_cast<double> (std::numeric_limits<T>::lowest ()));
  limits->max = std::min (static_cast<double> (max),
                          static_cast<double> (std::numeric_limits<T>::max ()));
  limits->describe ();
  Entry e;
  e.name = name;
  e.kind = Kind::INTEGER;
  e.unit = unit;
  e.doc = doc;
  e.get = [&value] { return std::to_string (static_cast<long long> (value)); };
  e.set = [&value, limits] (const std::string& text) -> std::string {
    long long v = 0;
    if (!parameter_text::parseInteger (text, v))
      return "'" + text + "' is not an integer";
    if (!limits->admits (static_cast<double> (v)))
      return text + " is outside " + limits->range;
    value = static_cast<T> (v);
    return "";
  };
  e.check = [&value, limits] () -> std::string {
    if (limits->admits (static_cast<double> (value)))
      return "";
    return std::to_string (static_cast<long long> (value)) + " is outside " + limits->range;
  };
  add (std::move (e), limits);
  return *this;
}

template <typename T>
ParameterTable&
ParameterTable::addReal (const std::string& name, T& value, double min, double max,
                         const std::string& unit, const std::string& doc)
{
  const auto limits = std::make_shared<Limits> ();
  limits->min = min;
  limits->max = max;
  limits->describe ();
  Entry e;
  e.name = name;
  e.kind = Kind::REAL;
  e.unit = unit;
  e.doc = doc;
  e.get = [&value] { return parameter_text::formatReal (static_cast<double> (value)); };
  e.set = [&value, limits] (const std::string& text) -> std::string {
    double v = 0.0;
    if (!parameter_text::parseReal (text, v) &&
        !(parameter_text::parseInfinity (text, v) && limits->admits (v)))
      return "'" + text + "' is not a finite number";
    if (!limits->admits (v))
      return text + " is outside " + limits->range;
    value = static_cast<T> (v);
    return "";
  };
  e.check = [&value, limits] () -> std::string {
    if (limits->admits (static_cast<double> (value)))
      return "";
    return parameter_text::formatReal (static_cast<double> (value)) + " is outside " +
           limits->range;
  };
  add (std::move (e), limits);
  return *this;
}

template <typename E>
ParameterTable&
ParameterTable::addChoice (const std::string& name, E& value,
                           const std::vector<std::pair<std::string, E>>& choices,
                           const std::string& doc)
{
  const auto limits = std::make_shared<Limits> ();
  limits->numeric = false;
  for (const auto& c : choices)
    limits->range += (limits->range.empty () ? "" : "|") + c.first;
  Entry e;
  e.name = name;
  e.kind = Kind::CHOICE;
  e.doc = doc;
  e.get = [&value, choices] {
    for (const auto& c : choices)
      if (c.second == value)
        return c.first;
    return std::string ("?");
  };
  e.set = [&value, choices, limits] (const std::string& text) -> std::string {
    for (const auto& c : choices)
      if (c.first == text)
      {
        value = c.second;
        return "";
      }
    return "'" + text + "' is not one of " + limits->range;
  };
  e.check = [&value, choices] () -> std::string {
    for (const auto& c : choices)
      if (c.second == value)
        return "";
    return "not one of the named choices";
  };
  add (std::move (e), limits);
  return *this;
}

} // namespace decomp
} // namespace pcl
