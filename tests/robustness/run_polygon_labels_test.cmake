# Runs mesh_decompose on an OFF of quads and checks that the .seg file has one line per input
# polygon (not per fan triangle). -DAPP, -DMETHOD, -DINPUT, -DPOLYGONS, -DWORK_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${APP} --method ${METHOD} ${INPUT} -o ${WORK_DIR}/out.seg
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mesh_decompose failed (${rc}):\n${out}${err}")
endif()
file(STRINGS ${WORK_DIR}/out.seg lines)
list(LENGTH lines count)
if(NOT count EQUAL POLYGONS)
  message(FATAL_ERROR "${count} labels for ${POLYGONS} input polygons")
endif()
