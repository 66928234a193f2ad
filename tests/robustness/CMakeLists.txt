# Robustness (issue 10, docs/ROBUSTNESS.md): bad input through every public class and app.
shape_decomp_test(test_bad_mesh_input robustness/test_bad_mesh_input.cpp pcl_mesh_decomp)
shape_decomp_test(test_bad_cloud_input robustness/test_bad_cloud_input.cpp pcl_sdau)
shape_decomp_test(test_bad_files robustness/test_bad_files.cpp pcl_mesh_decomp pcl_decomp_common pcl_io)

# App level: each app on a bad file must exit non-zero (not by a signal) with an error.
set(bad ${CMAKE_CURRENT_BINARY_DIR}/bad_files)
set(pcd_header "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n")
file(WRITE ${bad}/empty.off "")
file(WRITE ${bad}/truncated.off "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n")
file(WRITE ${bad}/nan.off "OFF\n4 4 6\n0 0 0\nnan 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
file(WRITE ${bad}/range.off "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 9\n")
file(WRITE ${bad}/points.off "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
file(WRITE ${bad}/tetra.off "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
file(WRITE ${bad}/truncated.ply "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0\n")
file(WRITE ${bad}/mesh.xyz "0 0 0\n")
file(WRITE ${bad}/empty.pcd "")
file(WRITE ${bad}/garbage.pcd "hello world\n")
file(WRITE ${bad}/truncated.pcd "${pcd_header}WIDTH 100\nHEIGHT 1\nPOINTS 100\nDATA binary\n123")
file(WRITE ${bad}/few.pcd "${pcd_header}WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n0 0 0\n1 0 0\n0 1 0\n")
file(WRITE ${bad}/allnan.pcd "${pcd_header}WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\nnan nan nan\nnan nan nan\nnan nan nan\n")
file(WRITE ${bad}/noxyz.pcd "# .PCD v0.7\nVERSION 0.7\nFIELDS intensity\nSIZE 4\nTYPE F\nCOUNT 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n1\n2\n3\n")
file(WRITE ${bad}/truncated_cloud.ply "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\nproperty float y\nproperty float z\nend_header\n12")
file(WRITE ${bad}/bad.seg "0\nx\n1\n")
file(WRITE ${bad}/short.seg "0\n1\n")
file(MAKE_DIRECTORY ${bad}/eval_off ${bad}/eval_seg/1 ${bad}/eval_pred)
file(WRITE ${bad}/eval_off/1.off "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
file(WRITE ${bad}/eval_seg/1/1_0.seg "0\n0\n1\n1\n")
file(WRITE ${bad}/eval_pred/1.seg "0\n1\n")

# name | app target | arguments (comma-separated) | regular expression the output must match
set(samples ${PROJECT_SOURCE_DIR}/samples)
set(app_cases
  "decompose_missing|mesh_decompose|--method,fuzzy,${bad}/nonexistent.off,-o,out.seg|cannot open"
  "decompose_empty_fuzzy|mesh_decompose|--method,fuzzy,${bad}/empty.off,-o,out.seg|empty.off"
  "decompose_truncated_fuzzy|mesh_decompose|--method,fuzzy,${bad}/truncated.off,-o,out.seg|truncated.off:[0-9]+: truncated"
  "decompose_truncated_critical|mesh_decompose|--method,critical,${bad}/truncated.off,-o,out.seg|truncated.off:[0-9]+: truncated"
  "decompose_nan_critical|mesh_decompose|--method,critical,${bad}/nan.off,-o,out.seg|nan.off.*finite"
  "decompose_range_fuzzy|mesh_decompose|--method,fuzzy,${bad}/range.off,-o,out.seg|range.off:[0-9]+: face 3 refers to vertex 9"
  "decompose_points_fuzzy|mesh_decompose|--method,fuzzy,${bad}/points.off,-o,out.seg|0 faces|no faces"
  "decompose_points_critical|mesh_decompose|--method,critical,${bad}/points.off,-o,out.seg|0 faces|no faces"
  "decompose_truncated_ply|mesh_decompose|--method,fuzzy,${bad}/truncated.ply,-o,out.seg|truncated.ply"
  "decompose_extension|mesh_decompose|--method,fuzzy,${bad}/mesh.xyz,-o,out.seg|mesh.xyz: unsupported mesh format '.xyz'"
  "decompose_method|mesh_decompose|--method,nope,${bad}/tetra.off,-o,out.seg|--method: 'nope' is not one of"
  "decompose_k|mesh_decompose|--method,fuzzy,-k,0,${bad}/tetra.off,-o,out.seg|-k: .*0 is outside"
  "decompose_no_output|mesh_decompose|--method,fuzzy,${bad}/tetra.off|-o OUTPUT is required"
  "decompose_bad_parameter|mesh_decompose|--method,fuzzy,--eta,2,${bad}/tetra.off,-o,out.seg|distances.convex_eta: 2 is outside"
  "decompose_nan_parameter|mesh_decompose|--method,critical,--contour-band,nan,${bad}/tetra.off,-o,out.seg|contour.contour_band"
  "decompose_parameter_file|mesh_decompose|--method,critical,--parameters,${bad}/nonexistent.txt,${bad}/tetra.off,-o,out.seg|cannot read the parameter file"
  "decompose_parameter_file_name|mesh_decompose|--method,fuzzy,--parameters,${bad}/short.seg,${bad}/tetra.off,-o,out.seg|short.seg: line 1: expected 'name = value'"
  "skeleton_bad_parameter|mesh_control_skeleton|${bad}/tetra.off,-o,skel,--leaf-merge,nan|merging.leaf_merge_concavity"
  "decompose_bad_batch|mesh_decompose|--method,fuzzy,--batch,${bad}/eval_seg,-o,outdir|no mesh files"
  "decompose_write|mesh_decompose|--method,fuzzy,${bad}/tetra.off,-o,/nonexistent/dir/out.seg|nonexistent"
  "mesh_info_truncated|mesh_info|${bad}/truncated.off|truncated.off:[0-9]+: truncated"
  "skeleton_truncated|mesh_control_skeleton|${bad}/truncated.off,-o,skel|truncated.off:[0-9]+: truncated"
  "sdau_missing|pcl_sdau_segment|${bad}/nonexistent.pcd,-o,out.pcd|cannot read"
  "sdau_empty|pcl_sdau_segment|${bad}/empty.pcd,-o,out.pcd|cannot read"
  "sdau_garbage|pcl_sdau_segment|${bad}/garbage.pcd,-o,out.pcd|cannot read"
  "sdau_truncated|pcl_sdau_segment|${bad}/truncated.pcd,-o,out.pcd|cannot read"
  "sdau_truncated_ply|pcl_sdau_segment|${bad}/truncated_cloud.ply,-o,out.pcd|cannot read"
  "sdau_few|pcl_sdau_segment|${bad}/few.pcd,-o,out.pcd|fewer than k"
  "sdau_allnan|pcl_sdau_segment|${bad}/allnan.pcd,-o,out.pcd|no points"
  "sdau_noxyz|pcl_sdau_segment|${bad}/noxyz.pcd,-o,out.pcd|no x, y and z fields"
  "sdau_markers|pcl_sdau_segment|${samples}/star_cloud.pcd,-o,out.pcd,--markers,nope|--markers: markers.marker_source: .nope. is not one of"
  "sdau_views|pcl_sdau_segment|${samples}/star_cloud.pcd,-o,out.pcd,--views,0|--views: markers.views: 0 is outside .1, 3."
  "sdau_k|pcl_sdau_segment|${samples}/star_cloud.pcd,-o,out.pcd,-k,3|-k: graph.neighbours: 3 is outside"
  "sdau_skeleton_labels|pcl_sdau_skeleton|${samples}/star_cloud.pcd,--labels,${bad}/short.seg,-o,skel|short.seg"
  "sdau_skeleton_bad_labels|pcl_sdau_skeleton|${samples}/star_cloud.pcd,--labels,${bad}/bad.seg,-o,skel|bad.seg:2: expected one integer"
  "sdau_skeleton_noxyz|pcl_sdau_skeleton|${bad}/noxyz.pcd,--labels,${bad}/short.seg,-o,skel|no x, y and z fields"
  "sdau_skeleton_garbage|pcl_sdau_skeleton|${bad}/garbage.pcd,-o,skel|cannot read"
  "seg_eval_short|mesh_seg_eval|${bad}/eval_off,${bad}/eval_seg,${bad}/eval_pred|1.seg"
  "peer_empty|cloud_peer_segment|--method,one,${bad}/empty.pcd,-o,out.pcd|empty.pcd: empty file"
  "peer_garbage|cloud_peer_segment|--method,one,${bad}/garbage.pcd,-o,out.pcd|not a PCD header keyword"
  "viewer_empty|sdau_viewer|${bad}/empty.pcd,--screenshot,out.png|empty.pcd: empty file"
  "viewer_garbage|sdau_viewer|${bad}/garbage.pcd,--screenshot,out.png|not a PCD header keyword"
  "seg_eval_missing|mesh_seg_eval|${bad}/nonexistent,${bad}/eval_seg,${bad}/eval_pred|nonexistent"
)
foreach(case ${app_cases})
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 app)
  list(GET fields 2 args)
  list(SUBLIST fields 3 -1 expect)
  string(REPLACE ";" "|" expect "${expect}") # alternatives in the regular expression
  if(TARGET ${app})
    add_test(NAME app_bad_${name}
      COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:${app}> "-DARGS=${args}" "-DEXPECT=${expect}"
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/app_bad_${name}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/robustness/run_app_expect_error.cmake)
    set_tests_properties(app_bad_${name} PROPERTIES LABELS robustness)
  endif()
endforeach()

# --print-parameters reads back through --parameters; options given on the command line win.
foreach(app_method "mesh_decompose|--method,fuzzy|--min-area,0.02|cuts.min_patch_area = 0.02"
                   "mesh_decompose|--method,critical|--sigma,0.5|subdivision.subdivision_length = 0.5"
                   "mesh_control_skeleton||--soft-update|clustering.hard_update = false")
  string(REPLACE "|" ";" fields "${app_method}")
  list(GET fields 0 app)
  list(GET fields 1 base)
  list(GET fields 2 option)
  list(GET fields 3 line)
  string(REPLACE "," "_" tag "${app}${base}")
  string(REPLACE "-" "" tag "${tag}")
  if(TARGET ${app})
    add_test(NAME app_print_parameters_${tag}
      COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:${app}> "-DBASE=${base}" "-DOPTION=${option}" "-DLINE=${line}"
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/app_print_parameters_${tag}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/robustness/run_print_parameters_test.cmake)
    set_tests_properties(app_print_parameters_${tag} PROPERTIES LABELS robustness)
  endif()
endforeach()

# --paper selects the whole paper preset; an option after it changes it.
foreach(app_method "mesh_decompose|--method,fuzzy|--paper|clustering.farthest_pair = true"
                   "mesh_decompose|--method,critical|--paper|root.root_flood = false"
                   "mesh_decompose|--method,critical|--paper,--root-flood,true|root.root_flood = true"
                   "mesh_control_skeleton||--paper|distances.component_distances = true"
                   "pcl_sdau_segment||--paper|growing.seed_by_seed = true"
                   "pcl_sdau_segment||--paper,--seed-by-seed,false|growing.seed_by_seed = false")
  string(REPLACE "|" ";" fields "${app_method}")
  list(GET fields 0 app)
  list(GET fields 1 base)
  list(GET fields 2 option)
  list(GET fields 3 line)
  string(REGEX REPLACE "[-,.]+" "_" tag "${app}${base}${option}")
  if(TARGET ${app})
    add_test(NAME app_print_parameters_preset${tag}
      COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:${app}> "-DBASE=${base}" "-DOPTION=${option}" "-DLINE=${line}"
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/app_print_parameters_preset${tag}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/robustness/run_print_parameters_test.cmake)
    set_tests_properties(app_print_parameters_preset${tag} PROPERTIES LABELS robustness)
  endif()
endforeach()

# Polygons split into fans keep one label each in mesh_decompose's .seg (a cube of six quads).
file(WRITE ${bad}/cube_quads.off "OFF\n8 6 12\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
if(TARGET mesh_decompose)
  foreach(method fuzzy critical)
    add_test(NAME app_polygon_labels_${method}
      COMMAND ${CMAKE_COMMAND} -DAPP=$<TARGET_FILE:mesh_decompose> -DMETHOD=${method}
              -DINPUT=${bad}/cube_quads.off -DPOLYGONS=6
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/app_polygon_labels_${method}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/robustness/run_polygon_labels_test.cmake)
    set_tests_properties(app_polygon_labels_${method} PROPERTIES LABELS robustness)
  endforeach()
endif()

# Every PSB mesh through all three methods (skips without ../shared/psb); one CTest test per
# category, label psb.
add_executable(test_psb_all_methods robustness/test_psb_all_methods.cpp)
target_link_libraries(test_psb_all_methods PRIVATE GTest::gtest_main pcl_mesh_decomp pcl_sdau)
target_compile_definitions(test_psb_all_methods PRIVATE
  SHAPE_DECOMP_PSB_DIR="${PROJECT_SOURCE_DIR}/../shared/psb")
gtest_discover_tests(test_psb_all_methods DISCOVERY_TIMEOUT 60 PROPERTIES LABELS psb)
