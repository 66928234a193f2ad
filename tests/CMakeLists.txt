find_package(GTest REQUIRED)
include(GoogleTest)

# shape_decomp_test(NAME SOURCE DEPENDS ...): one GoogleTest executable registered with CTest.
function(shape_decomp_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARGN})
  target_compile_definitions(${name} PRIVATE
    SHAPE_DECOMP_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples"
    SHAPE_DECOMP_PSB_DIR="${PROJECT_SOURCE_DIR}/../shared/psb")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

shape_decomp_test(test_csr_graph common/test_csr_graph.cpp pcl_decomp_common)
shape_decomp_test(test_parameter_table common/test_parameter_table.cpp pcl_decomp_common)
shape_decomp_test(test_region_adjacency common/test_region_adjacency.cpp pcl_decomp_common)
shape_decomp_test(test_output_file common/test_output_file.cpp pcl_decomp_common)
if(TARGET tool_support) # the tools' option layer, file checks and progress (apps/)
  shape_decomp_test(test_tool_options apps/test_tool_options.cpp tool_support)
  # Every tool's options, outputs and files through the tools themselves.
  set(tool_definitions)
  set(tool_targets)
  foreach(tool mesh_decompose mesh_info mesh_control_skeleton pcl_sdau_segment pcl_sdau_skeleton
          cloud_peer_segment mesh_seg_eval cloud_seg_eval psb_sample_clouds mesh_decomp_viewer sdau_viewer)
    if(TARGET ${tool})
      string(TOUPPER ${tool} macro)
      list(APPEND tool_definitions ${macro}="$<TARGET_FILE:${tool}>")
      list(APPEND tool_targets ${tool})
    endif()
  endforeach()
  foreach(test test_every_tool_option test_output_safety test_tool_outputs)
    shape_decomp_test(${test} apps/${test}.cpp pcl_mesh_decomp pcl_sdau pcl_decomp_common pcl_io)
    target_compile_definitions(${test} PRIVATE ${tool_definitions})
    add_dependencies(${test} ${tool_targets})
  endforeach()
endif()
shape_decomp_test(test_mesh_topology mesh_decomp/test_mesh_topology.cpp pcl_mesh_decomp)
shape_decomp_test(test_fuzzy_cut_decomposition mesh_decomp/test_fuzzy_cut_decomposition.cpp pcl_mesh_decomp pcl_decomp_common)
shape_decomp_test(test_leaf_merging mesh_decomp/test_leaf_merging.cpp pcl_mesh_decomp pcl_decomp_common)
shape_decomp_test(test_part_count mesh_decomp/test_part_count.cpp pcl_mesh_decomp pcl_decomp_common)
shape_decomp_test(test_fuzzy_multiresolution mesh_decomp/test_fuzzy_multiresolution.cpp pcl_mesh_decomp pcl_decomp_common)
shape_decomp_test(test_samples mesh_decomp/test_samples.cpp pcl_mesh_decomp pcl_decomp_common pcl_io pcl_kdtree)
if(TARGET generate_samples)
  target_compile_definitions(test_samples PRIVATE SHAPE_DECOMP_GENERATE_SAMPLES="$<TARGET_FILE:generate_samples>")
  add_dependencies(test_samples generate_samples)
endif()
shape_decomp_test(test_mesh_io mesh_decomp/test_mesh_io.cpp pcl_mesh_decomp pcl_io)
shape_decomp_test(test_mesh_file_variants mesh_decomp/test_mesh_file_variants.cpp pcl_mesh_decomp pcl_io)
shape_decomp_test(test_face_orientation mesh_decomp/test_face_orientation.cpp pcl_mesh_decomp pcl_decomp_common)
shape_decomp_test(test_mesh_parameters mesh_decomp/test_mesh_parameters.cpp pcl_mesh_decomp pcl_decomp_common)
shape_decomp_test(test_fuzzy_cut_formulas mesh_decomp/test_fuzzy_cut_formulas.cpp pcl_mesh_decomp pcl_decomp_common)
shape_decomp_test(test_critical_point_formulas mesh_decomp/test_critical_point_formulas.cpp pcl_mesh_decomp pcl_decomp_common)
shape_decomp_test(test_paper_presets mesh_decomp/test_paper_presets.cpp pcl_mesh_decomp pcl_decomp_common)

# Install into a scratch prefix and build a downstream project against it.
add_test(NAME downstream_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream_work
          -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_downstream_test.cmake)
# The README's code example, cut out of README.md and built as shown.
add_test(NAME readme_example
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DREADME=${PROJECT_SOURCE_DIR}/README.md
          -DSAMPLES=${PROJECT_SOURCE_DIR}/samples -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/readme_example_work
          -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_readme_example.cmake)
set_tests_properties(readme_example PROPERTIES TIMEOUT 900)
# The installed headers are the public API only: one expected list per library.
add_test(NAME installed_headers
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed_headers_work
          -DLIST_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_installed_headers.cmake)
shape_decomp_test(test_segmentation_metrics common/test_segmentation_metrics.cpp pcl_decomp_common)
shape_decomp_test(test_cut_discrepancy mesh_decomp/test_cut_discrepancy.cpp pcl_mesh_decomp)
shape_decomp_test(test_mesh_sampling mesh_decomp/test_mesh_sampling.cpp pcl_mesh_decomp)
shape_decomp_test(test_colored_mesh mesh_decomp/test_colored_mesh.cpp pcl_mesh_decomp)
shape_decomp_test(test_mesh_decomposition mesh_decomp/test_mesh_decomposition.cpp pcl_mesh_decomp)
shape_decomp_test(test_cubic_curvature pcl_sdau/test_cubic_curvature.cpp pcl_sdau)
shape_decomp_test(test_sdau_steps pcl_sdau/test_sdau_steps.cpp pcl_sdau pcl_features pcl_io)
shape_decomp_test(test_sdau_formulas pcl_sdau/test_sdau_formulas.cpp pcl_sdau pcl_io)
shape_decomp_test(test_sdau_segmentation pcl_sdau/test_sdau_segmentation.cpp pcl_sdau pcl_io)
shape_decomp_test(test_sdau_noise pcl_sdau/test_sdau_noise.cpp pcl_sdau)
shape_decomp_test(test_sdau_parameters pcl_sdau/test_sdau_parameters.cpp pcl_sdau)
if(TARGET cloud_peers) # the benchmark's PCL peers live with the apps
  shape_decomp_test(test_cloud_peers pcl_sdau/test_cloud_peers.cpp cloud_peers)
endif()
if(TARGET mesh_seg_eval AND TARGET psb_sample_clouds AND TARGET cloud_seg_eval)
  shape_decomp_test(test_seg_eval_apps apps/test_seg_eval_apps.cpp pcl_mesh_decomp pcl_decomp_common)
  target_compile_definitions(test_seg_eval_apps PRIVATE
    MESH_SEG_EVAL="$<TARGET_FILE:mesh_seg_eval>"
    PSB_SAMPLE_CLOUDS="$<TARGET_FILE:psb_sample_clouds>"
    CLOUD_SEG_EVAL="$<TARGET_FILE:cloud_seg_eval>")
  add_dependencies(test_seg_eval_apps mesh_seg_eval psb_sample_clouds cloud_seg_eval)
endif()
# The tools' shared cloud-loading path (apps/cloud_file.cpp) and its file variants.
add_executable(write_organized_cloud apps/write_organized_cloud.cpp)
target_link_libraries(write_organized_cloud PRIVATE pcl_io pcl_common)
shape_decomp_test(test_cloud_file apps/test_cloud_file.cpp pcl_decomp_common pcl_io)
target_sources(test_cloud_file PRIVATE ${PROJECT_SOURCE_DIR}/apps/cloud_file.cpp ${PROJECT_SOURCE_DIR}/apps/cloud_output.cpp)
target_include_directories(test_cloud_file PRIVATE ${PROJECT_SOURCE_DIR}/apps)
if(TARGET pcl_sdau_segment)
  target_compile_definitions(test_cloud_file PRIVATE PCL_SDAU_SEGMENT="$<TARGET_FILE:pcl_sdau_segment>"
    WRITE_ORGANIZED_CLOUD="$<TARGET_FILE:write_organized_cloud>")
  add_dependencies(test_cloud_file pcl_sdau_segment write_organized_cloud)
  if(TARGET pcl_sdau_skeleton AND TARGET cloud_peer_segment)
    target_compile_definitions(test_cloud_file PRIVATE PCL_SDAU_SKELETON="$<TARGET_FILE:pcl_sdau_skeleton>"
      CLOUD_PEER_SEGMENT="$<TARGET_FILE:cloud_peer_segment>")
    add_dependencies(test_cloud_file pcl_sdau_skeleton cloud_peer_segment)
  endif()
endif()
shape_decomp_test(test_sdau_skeleton pcl_sdau/test_sdau_skeleton.cpp pcl_sdau pcl_io)
shape_decomp_test(test_critical_point_decomposition mesh_decomp/test_critical_point_decomposition.cpp pcl_mesh_decomp)
shape_decomp_test(test_control_skeleton mesh_decomp/test_control_skeleton.cpp pcl_mesh_decomp pcl_decomp_common)
if(TARGET mesh_control_skeleton)
  shape_decomp_test(test_control_skeleton_app apps/test_control_skeleton_app.cpp pcl_mesh_decomp)
  target_compile_definitions(test_control_skeleton_app PRIVATE MESH_CONTROL_SKELETON="$<TARGET_FILE:mesh_control_skeleton>")
  add_dependencies(test_control_skeleton_app mesh_control_skeleton)
endif()

# Batches (issue 22): the shared machinery, then the tools' --batch end to end.
if(TARGET shape_decomp_batch)
  shape_decomp_test(test_batch_library apps/test_batch_library.cpp shape_decomp_batch)
endif()
if(TARGET mesh_decompose AND TARGET pcl_sdau_segment)
  shape_decomp_test(test_batch_tools apps/test_batch_tools.cpp)
  target_compile_definitions(test_batch_tools PRIVATE
    MESH_DECOMPOSE="$<TARGET_FILE:mesh_decompose>" PCL_SDAU_SEGMENT="$<TARGET_FILE:pcl_sdau_segment>")
  add_dependencies(test_batch_tools mesh_decompose pcl_sdau_segment)
endif()

# GUI: each viewer renders a sample headless; the picture must show every part's colour.
if(TARGET mesh_decomp_viewer AND TARGET sdau_viewer AND TARGET pcl_sdau_segment)
  add_executable(check_screenshot gui/check_screenshot.cpp)
  target_link_libraries(check_screenshot PRIVATE pcl_decomp_common ${VTK_LIBRARIES})
  add_executable(label_by_quadrant gui/label_by_quadrant.cpp)
  target_link_libraries(label_by_quadrant PRIVATE pcl_io pcl_common)
  set(samples ${PROJECT_SOURCE_DIR}/samples)
  # name | viewer | arguments | parts (empty: the viewer's count) | key list | preparation
  set(labelled ${CMAKE_CURRENT_BINARY_DIR}/gui_star_labelled.pcd)
  set(quadrants ${CMAKE_CURRENT_BINARY_DIR}/gui_star_quadrants.pcd)
  set(organized ${CMAKE_CURRENT_BINARY_DIR}/organized_star.pcd)
  foreach(view
      "mesh_seg_humanoid|mesh_decomp_viewer|${samples}/humanoid.off\;--seg\;${samples}/humanoid.seg|6|no-keys|"
      "mesh_seg_star|mesh_decomp_viewer|${samples}/star.off\;--seg\;${samples}/star.seg|5|no-keys|"
      "mesh_seg_star_keys|mesh_decomp_viewer|${samples}/star.off\;--seg\;${samples}/star.seg\;--screenshot-keys|5|keys|"
      "mesh_seg_table|mesh_decomp_viewer|${samples}/table.off\;--seg\;${samples}/table.seg|5||"
      "mesh_seg_cup|mesh_decomp_viewer|${samples}/cup.off\;--seg\;${samples}/cup.seg|2||"
      "mesh_seg_torus|mesh_decomp_viewer|${samples}/torus.off\;--seg\;${samples}/torus.seg|1||"
      "mesh_seg_dumbbell|mesh_decomp_viewer|${samples}/dumbbell.off\;--seg\;${samples}/dumbbell.seg|3||"
      "cloud_sdau_star|sdau_viewer|${samples}/star_cloud.pcd||no-keys|"
      "cloud_sdau_star_keys|sdau_viewer|${samples}/star_cloud.pcd\;--screenshot-keys||keys|"
      "cloud_sdau_dumbbell|sdau_viewer|${samples}/dumbbell_cloud.pcd|||"
      "cloud_sdau_table|sdau_viewer|${samples}/table_cloud.pcd|||"
      "cloud_sdau_cup|sdau_viewer|${samples}/cup_cloud.pcd|||"
      "cloud_sdau_torus|sdau_viewer|${samples}/torus_cloud.pcd|||"
      "cloud_sdau_humanoid|sdau_viewer|${samples}/humanoid_cloud.pcd|||"
      "cloud_labels_star|sdau_viewer|${labelled}\;--labels||no-keys|$<TARGET_FILE:pcl_sdau_segment>\;${samples}/star_cloud.pcd\;-o\;${labelled}\;-q"
      "cloud_labels_quadrants|sdau_viewer|${quadrants}\;--labels|4|no-keys|$<TARGET_FILE:label_by_quadrant>\;${samples}/star_cloud.pcd\;${quadrants}"
      # A depth-sensor frame: organized 640 x 480 with NaN pixels (issue 21, point 7).
      "cloud_sdau_organized_nan|sdau_viewer|${organized}|||$<TARGET_FILE:write_organized_cloud>\;${samples}/star_cloud.pcd\;${organized}")
    string(REPLACE "|" ";" fields "${view}")
    list(GET fields 0 name)
    list(GET fields 1 viewer)
    list(GET fields 2 args)
    list(GET fields 3 parts)
    list(GET fields 4 keys)
    list(GET fields 5 prepare)
    add_test(NAME gui_${name}
      COMMAND ${CMAKE_COMMAND} -DVIEWER=$<TARGET_FILE:${viewer}> -DCHECKER=$<TARGET_FILE:check_screenshot>
              "-DARGS=${args}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gui_${name}.png -DPARTS=${parts} -DKEYS=${keys}
              "-DPREPARE=${prepare}" -P ${CMAKE_CURRENT_SOURCE_DIR}/gui/run_viewer_test.cmake)
    set_tests_properties(gui_${name} PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 900)
  endforeach()
endif()

# Bad input through every class and app (issue 10).
include(robustness/CMakeLists.txt)

# The cross-validation command (scripts/cross_validate.py): its logic always, a tiny grid on
# the PSB split when ../shared/psb (or $PSB_DIR) is there.
if(EXISTS /usr/bin/python3 AND TARGET mesh_decompose AND TARGET mesh_seg_eval AND TARGET pcl_sdau_segment
   AND TARGET cloud_seg_eval AND TARGET psb_sample_clouds)
  set(cross_validate_args ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_cross_validate.py
      ${PROJECT_SOURCE_DIR}/scripts ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/../shared/psb)
  add_test(NAME cross_validate_logic COMMAND /usr/bin/python3 ${cross_validate_args} Folds Grid Choice)
  add_test(NAME cross_validate_psb COMMAND /usr/bin/python3 ${cross_validate_args} EndToEnd)
  set_tests_properties(cross_validate_psb PROPERTIES SKIP_RETURN_CODE 77 LABELS psb TIMEOUT 900)
endif()

# Python bindings and batch runner (pytest through the interpreter they were built for).
if(TARGET _core AND TARGET mesh_decompose AND TARGET pcl_sdau_segment)
  execute_process(COMMAND ${SHAPE_DECOMP_PYTHON_EXECUTABLE} -c "import numpy, pytest"
                  RESULT_VARIABLE _python_test_modules OUTPUT_QUIET ERROR_QUIET)
  if(_python_test_modules EQUAL 0)
    set(python_test_environment
      "PYTHONPATH=${SHAPE_DECOMP_PYTHON_PACKAGE_PARENT}"
      "PYTHONDONTWRITEBYTECODE=1"
      "SHAPE_DECOMP_SAMPLES_DIR=${PROJECT_SOURCE_DIR}/samples"
      "SHAPE_DECOMP_TOOLS_DIR=$<TARGET_FILE_DIR:mesh_decompose>")
    add_test(NAME python_bindings
      COMMAND ${SHAPE_DECOMP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/python/test_bindings.py)
    set_tests_properties(python_bindings PROPERTIES ENVIRONMENT "${python_test_environment}")
    add_test(NAME python_installed
      COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/python_installed
              -DPYTHON=${SHAPE_DECOMP_PYTHON_EXECUTABLE} -DPACKAGE_DIR=${SHAPE_DECOMP_PYTHON_INSTALL_DIR}
              -DSAMPLE=${PROJECT_SOURCE_DIR}/samples/star.off
              -P ${CMAKE_CURRENT_SOURCE_DIR}/python/run_installed_test.cmake)
    execute_process(COMMAND ${SHAPE_DECOMP_PYTHON_EXECUTABLE} -c "import dask, distributed"
                    RESULT_VARIABLE _python_dask OUTPUT_QUIET ERROR_QUIET)
    if(_python_dask EQUAL 0)
      add_test(NAME python_dask_batch
        COMMAND ${SHAPE_DECOMP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                ${CMAKE_CURRENT_SOURCE_DIR}/python/test_batch.py)
      set_tests_properties(python_dask_batch PROPERTIES ENVIRONMENT "${python_test_environment}" TIMEOUT 900)
    else()
      message(STATUS "Dask batch test: off (${SHAPE_DECOMP_PYTHON_EXECUTABLE} lacks dask or distributed)")
    endif()
  else()
    message(STATUS "Python tests: off (${SHAPE_DECOMP_PYTHON_EXECUTABLE} lacks numpy or pytest)")
  endif()
endif()
