/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * bench_sdau_noise: SDAUSegmentation with default parameters on the shapes built from parts
 * of the tests (table 5 parts, star 5, humanoid 6), sampled with Gaussian noise of a given
 * fraction of the bounding-box diagonal, over several sampling seeds. Per cloud the part
 * count and 1-RI against the parts; per shape how many clouds have the right count, how
 * many also 1-RI < 0.05 (the tests' bar), and the mean 1-RI. Prints figures; not a test.
 *   bench_sdau_noise [--noise 0.001,0.01] [--seeds 8] [--points 8000] [--limb_window F]
 */
#include "cloud_fixtures.h"

#include <pcl/segmentation/sdau_segmentation.h>

#include <pcl/console/parse.h>
#include <pcl/console/print.h>

#include <algorithm>
#include <cstdio>
#include <vector>

int
main (int argc, char** argv)
{
  if (pcl::console::find_switch (argc, argv, "-h") || pcl::console::find_switch (argc, argv, "--help"))
  {
    std::printf ("usage: %s [--noise F,F,...] [--seeds N] [--points N] [--limb_window F]\n"
                 "  noise: Gaussian sigma as a fraction of the bounding-box diagonal\n"
                 "  (default 0.001,0.01); seeds 1..N (default 8); points per cloud (default\n"
                 "  8000); limb_window: setLimbWindowFactor (default: the class default)\n",
                 argv[0]);
    return 0;
  }
  std::vector<double> levels{0.001, 0.01};
  if (pcl::console::parse_x_arguments (argc, argv, "--noise", levels) < 0)
    levels = {0.001, 0.01};
  int seeds = 8;
  unsigned int points = 8000;
  double limb_window = -1.0; // < 0: the default
  pcl::console::parse_argument (argc, argv, "--seeds", seeds);
  pcl::console::parse_argument (argc, argv, "--points", points);
  pcl::console::parse_argument (argc, argv, "--limb_window", limb_window);
  seeds = std::max (1, seeds);
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  struct Shape
  {
    const char* name;
    std::vector<sdau_test::Part> parts;
    std::size_t expected;
  };
  const std::vector<Shape> shapes{{"table", sdau_test::tableParts (), 5},
                                  {"star", sdau_test::starParts (), 5},
                                  {"humanoid", sdau_test::humanoidParts (), 6}};
  std::printf ("SDAUSegmentation, default parameters, %u points, seeds 1..%d; per cloud "
               "parts/1-RI\n",
               points, seeds);
  for (const double noise : levels)
    for (const Shape& shape : shapes)
    {
      int right = 0, pass = 0;
      double sum = 0.0;
      std::printf ("noise %.3f %% %-8s:", 100.0 * noise, shape.name);
      for (int seed = 1; seed <= seeds; ++seed)
      {
        const auto cloud = sdau_test::sampleUnion (shape.parts, points,
                                                   static_cast<unsigned> (seed), noise);
        pcl::SDAUSegmentation<pcl::PointXYZ> sdau;
        sdau.setInputCloud (cloud.cloud);
        if (limb_window >= 0.0)
          sdau.setLimbWindowFactor (limb_window);
        std::vector<pcl::PointIndices> parts;
        sdau.segment (parts);
        const double error = sdau_test::randIndexError (sdau.getPointLabels (), cloud.labels);
        right += parts.size () == shape.expected;
        pass += parts.size () == shape.expected && error < 0.05;
        sum += error;
        std::printf (" %zu/%.3f", parts.size (), error);
        std::fflush (stdout);
      }
      std::printf ("  | right count %d/%d, and 1-RI < 0.05 %d/%d, mean 1-RI %.3f\n", right,
                   seeds, pass, seeds, sum / seeds);
    }
  return 0;
}
