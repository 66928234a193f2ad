# Point-cloud decomposition (SDAU) and its features.
shape_decomp_library(pcl_sdau
  SOURCES
    src/cubic_curvature_estimation.cpp
    src/knn_graph.cpp
    src/normal_orientation.cpp
    src/normal_variation.cpp
    src/contour_points.cpp
    src/critical_markers.cpp
    src/convex_hull.cpp
    src/geodesic_extremities.cpp
    src/minima_rule_growing.cpp
    src/region_merging.cpp
    src/crease_folds.cpp
    src/surface_fits.cpp
    src/marker_selection.cpp
    src/limb_boundaries.cpp
    src/heavy_noise.cpp
    src/local_surface_fit.cpp
    src/noise_estimation.cpp
    src/surface_projection.cpp
    src/noise_step.cpp
    src/noise_scale.cpp
    src/sdau_pipeline.cpp
    src/sdau_parameters.cpp
    src/sdau_segmentation.cpp
  DEPENDS pcl_decomp_common pcl_search pcl_kdtree pcl_common)

# Skeletons and semantic graphs of labelled clouds (issue 8).
target_sources(pcl_sdau PRIVATE
  src/centrality.cpp src/skeleton.cpp src/skeleton_paths.cpp src/skeleton_contraction.cpp
  src/skeleton_smoothing.cpp src/skeleton_simplification.cpp src/reeb_loops.cpp
  src/semantic_graph.cpp src/semantic_graph_io.cpp src/skeleton_pipeline.cpp
  src/sdau_skeleton.cpp)

# Optional threads for the per-point steps of SDAUSegmentation (setNumberOfThreads).
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(pcl_sdau PRIVATE OpenMP::OpenMP_CXX)
endif()

# The default kNN search (sdau::detail::nearestNeighbours): nanoflann, header-only, used in one
# source and not by any installed header (Debian: libnanoflann-dev).
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
target_include_directories(pcl_sdau PRIVATE ${NANOFLANN_INCLUDE_DIR})

# Convex hulls (markers, orientation anchors): Qhull itself, not libpcl_surface, which loads
# VTK (Debian: libqhull-dev, a dependency of libpcl-dev).
find_path(QHULL_R_INCLUDE_DIR libqhull_r/qhull_ra.h REQUIRED)
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
target_include_directories(pcl_sdau PRIVATE ${QHULL_R_INCLUDE_DIR})
target_link_libraries(pcl_sdau PRIVATE ${QHULL_R_LIBRARY})
