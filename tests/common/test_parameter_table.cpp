/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#include <pcl/decomp/parameter_table.h>

#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
enum class Source
{
  CONTOUR,
  GEODESIC
};

struct Example
{
  struct Graph
  {
    int neighbours = 0;
    double max_distance = 2.5;
  } graph;
  struct Growing
  {
    bool hard = false;
    Source source = Source::GEODESIC;
    unsigned int threads = 1;
    float angle = 40.0f;
    double max_distance = 1.0; // same leaf as graph.max_distance
  } growing;

  pcl::decomp::ParameterTable
  table ()
  {
    pcl::decomp::ParameterTable t;
    t.addInteger ("graph.neighbours", graph.neighbours, 6, 100, "", "neighbours per point")
        .allow (0, "automatic");
    t.addReal ("graph.max_distance", graph.max_distance, 0.0, 10.0, "spacings", "longest arc");
    t.addBoolean ("growing.hard", growing.hard, "hard stop at concave points");
    t.addChoice<Source> ("growing.source", growing.source,
                         {{"contour", Source::CONTOUR}, {"geodesic", Source::GEODESIC}},
                         "where markers come from");
    t.addInteger ("growing.threads", growing.threads, 0, 64, "", "threads, 0 = automatic");
    t.addReal ("growing.angle", growing.angle, 0.0, 180.0, "degrees", "fold angle");
    t.addReal ("growing.max_distance", growing.max_distance, 0.0,
               std::numeric_limits<double>::infinity (), "spacings", "growth radius");
    return t;
  }
};
} // namespace

TEST (ParameterTable, SetsByFullAndUniqueLeafName)
{
  Example p;
  const auto t = p.table ();
  EXPECT_EQ (t.set ("graph.neighbours", "12"), "");
  EXPECT_EQ (p.graph.neighbours, 12);
  EXPECT_EQ (t.set ("neighbours", "0"), ""); // the allowed extra value
  EXPECT_EQ (p.graph.neighbours, 0);
  EXPECT_EQ (t.set ("hard", "yes"), "");
  EXPECT_TRUE (p.growing.hard);
  EXPECT_EQ (t.set ("source", "contour"), "");
  EXPECT_EQ (p.growing.source, Source::CONTOUR);
  EXPECT_EQ (t.set ("growing.max_distance", "3.5"), "");
  EXPECT_DOUBLE_EQ (p.growing.max_distance, 3.5);
  EXPECT_DOUBLE_EQ (p.graph.max_distance, 2.5);
}

TEST (ParameterTable, RefusesBadNamesAndValuesNamingTheParameter)
{
  Example p;
  const Example before = p;
  const auto t = p.table ();
  EXPECT_NE (t.set ("max_distance", "1").find ("ambiguous"), std::string::npos);
  EXPECT_NE (t.set ("no_such", "1").find ("unknown parameter 'no_such'"), std::string::npos);
  for (const char* bad : {"abc", "12.7", "3", "101", "", "1e400", "12x"})
    EXPECT_NE (t.set ("neighbours", bad).find ("graph.neighbours"), std::string::npos) << bad;
  for (const char* bad : {"nan", "NaN", "inf", "-1", "10.5", "1e400", "0x"})
    EXPECT_NE (t.set ("graph.max_distance", bad), "") << bad;
  EXPECT_NE (t.set ("growing.max_distance", "inf"), ""); // infinite bound, finite values only
  EXPECT_NE (t.set ("threads", "-1"), "");
  EXPECT_NE (t.set ("hard", "maybe"), "");
  EXPECT_NE (t.set ("source", "both"), "");
  EXPECT_EQ (p.graph.neighbours, before.graph.neighbours); // nothing stored on refusal
  EXPECT_EQ (p.graph.max_distance, before.graph.max_distance);
  EXPECT_EQ (p.growing.hard, before.growing.hard);
}

TEST (ParameterTable, ValidatesValuesSetInCode)
{
  Example p;
  const auto t = p.table ();
  EXPECT_EQ (t.validate (), "");
  p.growing.angle = std::numeric_limits<float>::quiet_NaN ();
  EXPECT_NE (t.validate ().find ("growing.angle"), std::string::npos);
  p.growing.angle = 10.0f;
  p.graph.neighbours = 3;
  EXPECT_NE (t.validate ().find ("graph.neighbours"), std::string::npos);
}

TEST (ParameterTable, PrintoutReadsBackExactly)
{
  Example a;
  a.graph.max_distance = 0.1 + 0.2; // needs 17 digits
  a.growing.angle = 33.3f;
  a.growing.source = Source::CONTOUR;
  a.growing.hard = true;
  std::stringstream text;
  a.table ().print (text);
  EXPECT_NE (text.str ().find ("# longest arc (spacings); [0, 10]"), std::string::npos);
  Example b;
  EXPECT_EQ (b.table ().read (text), "");
  EXPECT_EQ (b.graph.max_distance, a.graph.max_distance);
  EXPECT_EQ (b.growing.angle, a.growing.angle);
  EXPECT_EQ (b.growing.source, a.growing.source);
  EXPECT_EQ (b.growing.hard, a.growing.hard);
}

TEST (ParameterTable, ReadReportsTheLine)
{
  Example p;
  std::stringstream text ("# comment\n\ngraph.neighbours = 20\ngraph.neighbours 7\n");
  EXPECT_EQ (p.table ().read (text).rfind ("line 4:", 0), 0u);
  EXPECT_EQ (p.graph.neighbours, 20); // lines before the error are applied
  std::stringstream bad ("growing.threads = 65\n");
  EXPECT_NE (p.table ().read (bad).find ("line 1: growing.threads"), std::string::npos);
}

TEST (ParameterTable, HostileParameterFilesAreBoundedAndEscaped)
{
  // A file without line ends is refused after one bounded line; bytes of the file come back
  // escaped, never raw to the terminal.
  Example p;
  std::stringstream endless (std::string (1 << 20, '\0'));
  EXPECT_EQ (p.table ().read (endless), "line 1: longer than 4096 characters");
  std::stringstream exact ("graph.neighbours = 20\n" + std::string (4097, 'x'));
  EXPECT_EQ (p.table ().read (exact), "line 2: longer than 4096 characters");
  std::stringstream escape ("\x1b[2J\x07 = 3\ngrowing.hard = \x1b[31myes\n");
  const std::string error = p.table ().read (escape);
  EXPECT_EQ (error.find ('\x1b'), std::string::npos) << error;
  EXPECT_NE (error.find ("\\x1b"), std::string::npos) << error;
  std::stringstream value ("growing.hard = \x1b[31myes\n");
  const std::string e2 = p.table ().read (value);
  EXPECT_EQ (e2.find ('\x1b'), std::string::npos) << e2;
  EXPECT_NE (e2.find ("growing.hard"), std::string::npos) << e2;
}

TEST (ParameterTable, CopiedTableStillChecks)
{
  Example p;
  pcl::decomp::ParameterTable copy;
  {
    const auto t = p.table ();
    copy = t;
  }
  EXPECT_NE (copy.set ("neighbours", "3"), "");
  EXPECT_EQ (copy.set ("neighbours", "0"), "");
  EXPECT_NE (copy.find ("neighbours")->range.find ("0 (automatic)"), std::string::npos);
}

TEST (ParameterTable, OpenEndsAndAnAllowedInfinity)
{
  double eta = 0.1, epsilon = 0.2, ratio = 7.0, radius = 1.0;
  pcl::decomp::ParameterTable t;
  t.addReal ("cuts.eta", eta, 0.0, 1.0, "", "convex factor").exclusive (true);
  t.addReal ("cuts.epsilon", epsilon, 0.0, 0.5, "", "half width").exclusive (false, true);
  t.addReal ("cuts.ratio", ratio, 0.0, std::numeric_limits<double>::infinity (), "", "bound")
      .exclusive (true)
      .allow (std::numeric_limits<double>::infinity (), "off");
  t.addReal ("cuts.radius", radius, 0.0, std::numeric_limits<double>::infinity (), "", "radius");
  EXPECT_EQ (t.find ("eta")->range, "(0, 1]");
  EXPECT_EQ (t.find ("epsilon")->range, "[0, 0.5)");
  EXPECT_EQ (t.find ("ratio")->range, "(0, inf) or inf (off)");
  EXPECT_NE (t.set ("eta", "0"), "");
  EXPECT_EQ (t.set ("eta", "1"), "");
  EXPECT_NE (t.set ("epsilon", "0.5"), "");
  EXPECT_EQ (t.set ("epsilon", "0"), "");
  EXPECT_NE (t.set ("ratio", "0"), "");
  EXPECT_EQ (t.set ("ratio", "inf"), "");
  EXPECT_EQ (ratio, std::numeric_limits<double>::infinity ());
  EXPECT_NE (t.set ("ratio", "-inf"), "");
  EXPECT_NE (t.set ("ratio", "nan"), "");
  EXPECT_NE (t.set ("radius", "inf"), ""); // an unbounded range admits finite values only
  EXPECT_EQ (t.validate (), "");
  radius = std::numeric_limits<double>::infinity ();
  EXPECT_NE (t.validate ().find ("cuts.radius"), std::string::npos);
  radius = 1.0;
  eta = 0.0;
  EXPECT_NE (t.validate ().find ("cuts.eta"), std::string::npos);
  eta = 0.5;
  // The printout of an infinite value reads back.
  std::stringstream text;
  t.print (text, false);
  double ratio_before = ratio;
  ratio = 3.0;
  EXPECT_EQ (t.read (text), "");
  EXPECT_EQ (ratio, ratio_before);
}

// Two tables of the same struct: the entries whose printed values differ, in table order; an
// entry the other table lacks counts as different.
TEST (ParameterTable, DifferencesAreTheChangedEntries)
{
  Example a, b;
  EXPECT_TRUE (a.table ().differences (b.table ()).empty ());
  b.growing.hard = true;
  b.graph.max_distance = 3.0;
  const std::vector<std::string> expected = {"graph.max_distance", "growing.hard"};
  EXPECT_EQ (a.table ().differences (b.table ()), expected);
  EXPECT_EQ (b.table ().differences (a.table ()), expected);
  pcl::decomp::ParameterTable smaller;
  smaller.addBoolean ("growing.hard", a.growing.hard, "hard stop");
  EXPECT_EQ (a.table ().differences (smaller).size (), a.table ().entries ().size () - 1);
}
