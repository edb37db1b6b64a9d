# certificate_bench writes its certificate in a directory of its own under
# $TMPDIR and removes it: run once with TMPDIR an empty directory, which
# must be named in the output and empty afterwards. Usage:
#   cmake -DEXE=certificate_bench -DSCENARIO=file -DTMP=dir -P certificate_bench_test.cmake
file(REMOVE_RECURSE "${TMP}")
file(MAKE_DIRECTORY "${TMP}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env "TMPDIR=${TMP}" "${EXE}" "${SCENARIO}" 1 1
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "certificate_bench failed (${status}):\n${out}\n${err}")
endif()
if(NOT out MATCHES "certificate size +[0-9.]+ MB")
  message(FATAL_ERROR "no certificate size in:\n${out}")
endif()
string(REGEX REPLACE "[][.+*?^$()|\\]" "\\\\\\0" tmp_re "${TMP}")
if(NOT out MATCHES "[(]written in ${tmp_re}/dexcube-certificate-bench[.][A-Za-z0-9]+, removed[)]")
  message(FATAL_ERROR "the output does not name a directory of its own under ${TMP}:\n${out}")
endif()
file(GLOB left "${TMP}/*")
if(left)
  message(FATAL_ERROR "certificate_bench left ${left}")
endif()
file(REMOVE_RECURSE "${TMP}")
