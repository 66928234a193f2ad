/*
 * SPDX-License-Identifier: BSD-3-Clause
 */
#pragma once

namespace pcl
{
/** \brief Time spent in each stage of the last segment () call, in milliseconds (the stages
  * of the paper's Table 1 plus the ones this implementation adds). */
struct SDAUStageTimings
{
  double noise = 0.0;      ///< noise estimate and, when on, the projection of the points
  double knn = 0.0;        ///< kNN search and graph
  double normals = 0.0;    ///< normal estimation and orientation
  double curvature = 0.0;  ///< cubic-fit curvature and normal variation
  double contour = 0.0;    ///< projection and contour points
  double hull = 0.0;       ///< convex hull of the contour points
  double clustering = 0.0; ///< clustering of hull points into markers
  double markers = 0.0;    ///< geodesic extremity markers (beyond the paper)
  double growing = 0.0;    ///< region growing
  double merging = 0.0;    ///< boundary and small-region merging (beyond the paper)
  double total = 0.0;
};

/** \brief Time spent in each stage of SDAUSkeletonExtraction::compute, in milliseconds (wall
  * clock, or processor time of the process for SDAUSkeletonExtraction::getCpuTimings ()). */
struct SDAUSkeletonTimings
{
  double knn = 0.0;          ///< kNN search and graph (0 when a graph was given)
  double normals = 0.0;      ///< normal estimation and orientation (0 when given)
  double markers = 0.0;      ///< geodesic extremities (0 when markers were given)
  double centrality = 0.0;   ///< sampled centrality and the core point
  double paths = 0.0;        ///< Dijkstra from O and the path tree
  double contraction = 0.0;  ///< repulsive-force contraction (with its k-d tree)
  double smoothing = 0.0;
  double simplification = 0.0;
  double loops = 0.0;        ///< Reeb-graph loops
  double graph = 0.0;        ///< semantic graph
  double total = 0.0;
};
} // namespace pcl
