# Two runs of one sweep or design map give the same result: runs command A
# and command B (each writing its JSON to standard output, `--json -`) and
# requires the same JSON once what may differ between runs is removed: the
# sweep's "stats" (processes, wall clock), the "scenario" echo (its
# overrides, e.g. --threads) and each row's stats.seconds and
# stats.threads. Every other number, text and the row order must agree to
# the last digit. With -DPROCESSES=N, command A's stats.processes must be N.
# Usage:
#   cmake [-DPROCESSES=N] -P sweep_runs_agree.cmake -- A... --then B...
cmake_minimum_required(VERSION 3.20)

set(a "")
set(b "")
set(where "")
math(EXPR last "${CMAKE_ARGC} - 1")
foreach(i RANGE 1 ${last})
  set(arg "${CMAKE_ARGV${i}}")
  if(arg STREQUAL "--" AND where STREQUAL "")
    set(where a)
  elseif(arg STREQUAL "--then")
    set(where b)
  elseif(where STREQUAL "a")
    list(APPEND a "${arg}")
  elseif(where STREQUAL "b")
    list(APPEND b "${arg}")
  endif()
endforeach()

function(run_json out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 AND NOT status EQUAL 3)
    list(JOIN ARGN " " shown)
    message(FATAL_ERROR "${shown}: status ${status}\n${err}")
  endif()
  string(JSON task ERROR_VARIABLE bad GET "${out}" task)
  if(bad OR NOT task STREQUAL "sweep")
    list(JOIN ARGN " " shown)
    message(FATAL_ERROR "${shown}: not a sweep result:\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(comparable json out_var)
  string(JSON json REMOVE "${json}" stats)
  string(JSON json REMOVE "${json}" scenario)
  string(JSON n LENGTH "${json}" rows)
  if(n GREATER 0)
    math(EXPR last_row "${n} - 1")
    foreach(i RANGE ${last_row})
      string(JSON json REMOVE "${json}" rows ${i} stats seconds)
      string(JSON json REMOVE "${json}" rows ${i} stats threads)
    endforeach()
  endif()
  set(${out_var} "${json}" PARENT_SCOPE)
endfunction()

run_json(ja ${a})
run_json(jb ${b})
if(DEFINED PROCESSES)
  string(JSON processes GET "${ja}" stats processes)
  if(NOT processes EQUAL PROCESSES)
    message(FATAL_ERROR "stats.processes is ${processes}, expected ${PROCESSES}")
  endif()
endif()
string(JSON rows LENGTH "${ja}" rows)
comparable("${ja}" ca)
comparable("${jb}" cb)
if(NOT ca STREQUAL cb)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sweep_runs_agree_a.json "${ca}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sweep_runs_agree_b.json "${cb}")
  message(FATAL_ERROR "the two runs differ (written to sweep_runs_agree_a.json and _b.json in "
                      "${CMAKE_CURRENT_BINARY_DIR})")
endif()
message(STATUS "${rows} rows agree")
