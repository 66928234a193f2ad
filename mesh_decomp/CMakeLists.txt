# Triangle-mesh data, I/O, topology and the two mesh decomposition methods.
shape_decomp_library(pcl_mesh_decomp
  SOURCES
    src/triangle_mesh.cpp
    src/mesh_topology.cpp
    src/dual_graph.cpp
    src/off_io.cpp
    src/mesh_io.cpp
    src/ply_mesh_io.cpp src/obj_io.cpp src/stl_io.cpp src/vtk_io.cpp
    src/face_orientation.cpp
    src/dual_graph_distance.cpp src/representatives.cpp src/fuzzy_clustering.cpp
    src/fuzzy_regions.cpp src/min_cut_boundary.cpp src/patch_cleanup.cpp src/hierarchy.cpp
    src/leaf_merging.cpp src/part_count.cpp src/fuzzy_cut_part_count.cpp src/shape_diameter.cpp
    src/fuzzy_cut_parameters.cpp src/fuzzy_cut_decomposition.cpp
    src/mesh_decimation.cpp src/label_projection.cpp src/band_refinement.cpp src/fuzzy_cut_multiresolution.cpp
    src/cut_discrepancy.cpp
    src/mesh_sampling.cpp
    src/edge_subdivision.cpp src/tree_diameter_root.cpp src/critical_vertices.cpp
    src/maximum_persistence.cpp src/backwards_flooding.cpp src/concave_contour.cpp src/part_labels.cpp
    src/mesh_decomposition.cpp
    src/critical_point_parameters.cpp src/seed_flood.cpp src/critical_point_decomposition.cpp
    src/star_shaped.cpp src/control_skeleton.cpp src/skinning.cpp src/posing.cpp src/label_hierarchy.cpp
  DEPENDS pcl_decomp_common pcl_common Boost::boost)
# Multi-resolution fuzzy cuts: VTK's quadric decimation and PCL's kd-tree, kept out of the headers.
target_link_libraries(pcl_mesh_decomp PRIVATE pcl_kdtree VTK::FiltersCore VTK::CommonDataModel VTK::CommonCore)
