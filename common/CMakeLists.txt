# Graph primitives and exports shared by the mesh and point-cloud libraries.
shape_decomp_library(pcl_decomp_common
  SOURCES
    src/csr_graph.cpp
    src/dijkstra.cpp
    src/label_io.cpp
    src/label_compaction.cpp
    src/region_adjacency.cpp
    src/parameter_table.cpp
    src/pcd_check.cpp
    src/pcd_reader.cpp
    src/read_guard.cpp
    src/ply_reader.cpp
    src/point_cloud2_fields.cpp
    src/line_set.cpp
    src/number_text.cpp
    src/output_file.cpp
    src/part_colors.cpp
    src/segmentation_metrics.cpp
  DEPENDS pcl_common Eigen3::Eigen)
