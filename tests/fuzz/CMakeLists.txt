# The fuzzing table (issue 14): every row of cases.txt is one CTest case,
# cli/fuzz/NAME, run by run_case.cmake. Add a row for each new key,
# option or failure mode.
set(DEXCUBE_FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt rows ENCODING UTF-8)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt)
set(names "")
foreach(row IN LISTS rows)
  if(row MATCHES "^[ \t]*(#|$)")
    continue()
  endif()
  if(row MATCHES ";")
    message(FATAL_ERROR "tests/fuzz/cases.txt: a row may not hold ';' or unbalanced brackets: ${row}")
  endif()
  if(NOT row MATCHES "^([a-z0-9_]+) +[|] +([0-9]+) +[|] (.*) [|] (.+)$")
    message(FATAL_ERROR "tests/fuzz/cases.txt: malformed row: ${row}")
  endif()
  set(name "${CMAKE_MATCH_1}")
  set(status "${CMAKE_MATCH_2}")
  string(STRIP "${CMAKE_MATCH_3}" message)
  set(args "${CMAKE_MATCH_4}")
  if(name IN_LIST names)
    message(FATAL_ERROR "tests/fuzz/cases.txt: two rows named ${name}")
  endif()
  list(APPEND names ${name})
  add_test(NAME cli/fuzz/${name}
    COMMAND ${CMAKE_COMMAND} -DSTATUS=${status} "-DMESSAGE=${message}" "-DARGS=${args}"
            -DWORK=${DEXCUBE_FUZZ_WORK}/${name} -DSCN=${PROJECT_SOURCE_DIR}/scenarios
            -DFUZZ=${CMAKE_CURRENT_SOURCE_DIR}/scenarios
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake -- $<TARGET_FILE:dexcube>)
  set_tests_properties(cli/fuzz/${name} PROPERTIES LABELS "cli;fuzz" TIMEOUT 20)
endforeach()
