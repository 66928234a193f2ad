# Runs one app on bad input: it must exit with a non-zero status (not a signal or a
# sanitizer abort) and print an error matching EXPECT.
# -DAPP=... -DARGS=a,b,c (comma-separated) "-DEXPECT=regex" [-DWORK_DIR=...]
if(WORK_DIR)
  file(REMOVE_RECURSE "${WORK_DIR}")
  file(MAKE_DIRECTORY "${WORK_DIR}")
endif()
string(REPLACE "," ";" ARGS "${ARGS}")
execute_process(COMMAND "${APP}" ${ARGS}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
  WORKING_DIRECTORY "${WORK_DIR}" TIMEOUT 300)
set(text "${out}${err}")
if(NOT rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR "${APP} crashed (${rc}):\n${text}")
endif()
if(rc EQUAL 0)
  message(FATAL_ERROR "${APP} exited 0 on bad input:\n${text}")
endif()
if(rc GREATER 127)
  message(FATAL_ERROR "${APP} died with status ${rc}:\n${text}")
endif()
if(text MATCHES "AddressSanitizer|runtime error:|LeakSanitizer")
  message(FATAL_ERROR "${APP}: sanitizer report:\n${text}")
endif()
if(NOT text MATCHES "${EXPECT}")
  message(FATAL_ERROR "${APP}: output does not match '${EXPECT}':\n${text}")
endif()
message(STATUS "exit ${rc}: ${text}")
