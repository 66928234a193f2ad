# Command-line tools. Each mesh method adds its own file to mesh_decompose below.
# What every tool shares: the option layer, the input/output checks, progress on stderr.
find_package(Threads REQUIRED)
add_library(tool_support STATIC tool_options.cpp tool_files.cpp progress.cpp)
target_include_directories(tool_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tool_support PUBLIC pcl_decomp_common pcl_common Threads::Threads)
target_compile_options(tool_support PRIVATE -Wall -Wextra)
# Batches (--batch, --jobs, --shard) of the tools and of the Python package.
add_subdirectory(batch)
shape_decomp_app(mesh_info SOURCES mesh_info.cpp DEPENDS tool_support pcl_mesh_decomp pcl_decomp_common pcl_common)
# The mesh methods' parameters as options, with their older spellings (three tools).
add_library(mesh_method_options STATIC mesh_method_options.cpp)
target_link_libraries(mesh_method_options PUBLIC tool_support pcl_mesh_decomp)
shape_decomp_app(mesh_decompose SOURCES mesh_decompose.cpp
  DEPENDS shape_decomp_batch tool_support mesh_method_options pcl_mesh_decomp pcl_decomp_common pcl_common)
target_sources (mesh_decompose PRIVATE mesh_decompose_critical.cpp)
target_sources (mesh_decompose PRIVATE mesh_decompose_fuzzy.cpp)

# PCL's own cloud segmentations as benchmark peers (issue 3); the library is shared with the test.
add_library(cloud_peers STATIC cloud_peer_normals.cpp cloud_peer_region_growing.cpp cloud_peer_supervoxels.cpp)
target_include_directories(cloud_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cloud_peers PUBLIC pcl_decomp_common pcl_segmentation pcl_features pcl_search pcl_kdtree pcl_octree pcl_common)
target_compile_options(cloud_peers PRIVATE -Wall -Wextra)
shape_decomp_app(cloud_peer_segment SOURCES cloud_peer_segment.cpp cloud_file.cpp cloud_output.cpp
  DEPENDS tool_support cloud_peers pcl_decomp_common pcl_common)

# Benchmark evaluation (issue 3): PSB measures per category and overall.
shape_decomp_app(mesh_seg_eval SOURCES mesh_seg_eval.cpp seg_eval_report.cpp
  DEPENDS tool_support pcl_mesh_decomp pcl_decomp_common pcl_common)
shape_decomp_app(psb_sample_clouds SOURCES psb_sample_clouds.cpp seg_eval_report.cpp
  DEPENDS tool_support pcl_mesh_decomp pcl_decomp_common pcl_io pcl_common)
shape_decomp_app(cloud_seg_eval SOURCES cloud_seg_eval.cpp seg_eval_report.cpp cloud_file.cpp
  DEPENDS tool_support pcl_mesh_decomp pcl_decomp_common pcl_io pcl_common)

# Viewers: the only place that links PCL's visualization.
if(SHAPE_DECOMP_BUILD_VIEWERS)
  add_library(viewer_support STATIC viewer_support.cpp)
  target_link_libraries(viewer_support PUBLIC tool_support pcl_mesh_decomp pcl_decomp_common pcl_visualization)
  shape_decomp_app(mesh_decomp_viewer SOURCES mesh_decomp_viewer.cpp DEPENDS viewer_support mesh_method_options pcl_mesh_decomp)
  shape_decomp_app(sdau_viewer SOURCES sdau_viewer.cpp cloud_file.cpp DEPENDS viewer_support pcl_sdau pcl_io)
endif()

# SDAU point-cloud decomposition (issue 7).
shape_decomp_app(pcl_sdau_segment SOURCES pcl_sdau_segment.cpp cloud_file.cpp cloud_output.cpp
  DEPENDS shape_decomp_batch tool_support pcl_sdau pcl_decomp_common pcl_common)

# Control skeletons from the fuzzy-cut hierarchy, skinning and posing (issue 6).
shape_decomp_app(mesh_control_skeleton SOURCES mesh_control_skeleton.cpp
  DEPENDS tool_support mesh_method_options pcl_mesh_decomp pcl_decomp_common pcl_common)

# Skeleton and semantic graph of a labelled cloud (issue 8).
shape_decomp_app(pcl_sdau_skeleton SOURCES pcl_sdau_skeleton.cpp skeleton_outputs.cpp cloud_file.cpp
  DEPENDS tool_support pcl_sdau pcl_decomp_common pcl_common)
if(TARGET pcl_sdau_segment) # --skeleton PREFIX (issue 8)
  target_sources(pcl_sdau_segment PRIVATE sdau_segment_skeleton.cpp skeleton_outputs.cpp)
endif()
