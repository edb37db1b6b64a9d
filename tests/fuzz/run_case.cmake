# One row of tests/fuzz/cases.txt: runs the command line and checks its exit
# status and the start of its message (standard error, or standard output
# for status 0 and 3, which print a summary). Usage:
#   cmake -DSTATUS=N -DMESSAGE=text -DWORK=dir -DSCN=dir -DFUZZ=dir
#         -DARGS=words -P run_case.cmake -- DEXCUBE
# WORK is emptied first; @OUT@ in ARGS or MESSAGE is WORK/out, an empty
# directory that a failed run must leave empty (no result, no temporary
# file); @SCN@ the shipped scenarios; @FUZZ@ tests/fuzz/scenarios; @COPY@ a
# copy of scenarios/orthoglide.toml (which must be unchanged afterwards);
# @FIFO@ a named pipe with no writer; @SWEEP10000@ a sweep of 10,000
# values; @DEEPKEY@, @DEEPHEADER@, @DEEPARRAY@, @BIGFILE@, @REGION50001@,
# @VALUES100000@, @OFFSETS10001@ the big inputs below; @EMPTY@ an empty
# argument. A status 2 message must be one line.
cmake_minimum_required(VERSION 3.20)
math(EXPR last "${CMAKE_ARGC} - 1")
set(dexcube "")
foreach(i RANGE 1 ${last})
  if("${CMAKE_ARGV${i}}" STREQUAL "--")
    math(EXPR next "${i} + 1")
    set(dexcube "${CMAKE_ARGV${next}}")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/out")
set(out "${WORK}/out")
set(copy "${WORK}/in.toml")
configure_file("${SCN}/orthoglide.toml" "${copy}" COPYONLY)
if(ARGS MATCHES "@FIFO@")
  execute_process(COMMAND mkfifo "${WORK}/fifo.toml" RESULT_VARIABLE bad)
  if(bad)
    message(FATAL_ERROR "mkfifo failed")
  endif()
endif()
if(ARGS MATCHES "@SWEEP10000@")
  set(values "")
  foreach(i RANGE 1 9999)
    string(APPEND values "${i}e-5, ")
  endforeach()
  file(WRITE "${WORK}/sweep10000.toml"
    "[mechanism]\npreset = \"uranesx\"\nleg_length = 1\nbase_radius = \"7/13\"\nplatform_radius = \"3/26\"\n"
    "[criteria]\npsi = [0.5, 2.0]\n[task]\nkind = \"sweep\"\naccuracy = 0.001\n"
    "[sweep]\nparameter = \"mechanism.base_radius\"\noffsets = [${values}0]\n")
endif()

# Big inputs (issue 18), generated here rather than committed: a key and a
# [table] header 50,000 segments deep, an array 50,000 deep, a 1.6 MB file,
# a region of 50,001 rows, a sweep of 100,000 explicit values and one of
# 10,001 offsets.
set(orthoglide_head "[mechanism]\npreset = \"orthoglide\"\nleg_length = 1\n[criteria]\npsi = [0.5, 2.0]\n")
set(uranesx_head
  "[mechanism]\npreset = \"uranesx\"\nleg_length = 1\nbase_radius = \"7/13\"\nplatform_radius = \"3/26\"\n"
  "[criteria]\npsi = [0.5, 2.0]\n[task]\nkind = \"sweep\"\naccuracy = 0.001\n[sweep]\nparameter = \"mechanism.base_radius\"\n")
if(ARGS MATCHES "@DEEPKEY@")
  string(REPEAT ".a" 50000 segments)
  file(WRITE "${WORK}/deep-key.toml" "a${segments} = 1\n")
endif()
if(ARGS MATCHES "@DEEPHEADER@")
  string(REPEAT "a." 50000 segments)
  file(WRITE "${WORK}/deep-header.toml" "# a header\n[${segments}a]\n")
endif()
if(ARGS MATCHES "@DEEPARRAY@")
  string(REPEAT "[" 50000 open)
  string(REPEAT "]" 50000 close)
  file(WRITE "${WORK}/deep-array.toml" "${orthoglide_head}[task]\nkind = \"pave\"\naccuracy = 0.01\nregion = ${open}${close}\n")
endif()
if(ARGS MATCHES "@BIGFILE@")
  string(REPEAT "[0, 1], " 200000 rows)
  file(WRITE "${WORK}/big.toml" "${orthoglide_head}[task]\nkind = \"pave\"\naccuracy = 0.01\nregion = [${rows}[0, 1]]\n")
endif()
if(ARGS MATCHES "@REGION50001@")
  string(REPEAT "[0, 1], " 50000 rows)
  file(WRITE "${WORK}/region50001.toml" "${orthoglide_head}[task]\nkind = \"pave\"\naccuracy = 0.01\nregion = [${rows}[0, 1]]\n")
endif()
if(ARGS MATCHES "@VALUES100000@")
  string(REPEAT "0.5, " 99999 values)
  file(WRITE "${WORK}/values100000.toml" ${uranesx_head} "values = [${values}0.5]\n")
endif()
if(ARGS MATCHES "@OFFSETS10001@")
  string(REPEAT "0, " 10000 values)
  file(WRITE "${WORK}/offsets10001.toml" ${uranesx_head} "offsets = [${values}0]\n")
endif()

foreach(var ARGS MESSAGE)
  string(REPLACE "@OUT@" "${out}" ${var} "${${var}}")
  string(REPLACE "@SCN@" "${SCN}" ${var} "${${var}}")
  string(REPLACE "@FUZZ@" "${FUZZ}" ${var} "${${var}}")
  string(REPLACE "@COPY@" "${copy}" ${var} "${${var}}")
  string(REPLACE "@FIFO@" "${WORK}/fifo.toml" ${var} "${${var}}")
  string(REPLACE "@SWEEP10000@" "${WORK}/sweep10000.toml" ${var} "${${var}}")
  foreach(big DEEPKEY deep-key DEEPHEADER deep-header DEEPARRAY deep-array BIGFILE big REGION50001 region50001
          VALUES100000 values100000 OFFSETS10001 offsets10001)
    if(big MATCHES "^[A-Z]")
      set(token "${big}")
    else()
      string(REPLACE "@${token}@" "${WORK}/${big}.toml" ${var} "${${var}}")
    endif()
  endforeach()
endforeach()
separate_arguments(words UNIX_COMMAND "${ARGS}")
# @EMPTY@: an empty argument (a CMake list cannot hold one).
list(FIND words "@EMPTY@" empty_at)
if(empty_at LESS 0)
  execute_process(COMMAND "${dexcube}" ${words} WORKING_DIRECTORY "${WORK}"
    RESULT_VARIABLE status OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
else()
  list(SUBLIST words 0 ${empty_at} before)
  math(EXPR after_at "${empty_at} + 1")
  list(LENGTH words count)
  set(after "")
  if(after_at LESS count)
    list(SUBLIST words ${after_at} -1 after)
  endif()
  execute_process(COMMAND "${dexcube}" ${before} "" ${after} WORKING_DIRECTORY "${WORK}"
    RESULT_VARIABLE status OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
endif()

set(failures "")
if(NOT status STREQUAL "${STATUS}")
  string(APPEND failures "\nexpected status ${STATUS}, got ${status}")
endif()
if(STATUS EQUAL 0 OR STATUS EQUAL 3)
  set(message "${stdout}")
else()
  set(message "${stderr}")
endif()
string(FIND "${message}" "${MESSAGE}" at)
if(NOT at EQUAL 0)
  string(APPEND failures "\nthe message does not start with: ${MESSAGE}")
endif()
if(STATUS EQUAL 2 AND NOT stderr MATCHES "^dexcube: error: [^\n]+\n$")
  string(APPEND failures "\nstderr is not one line 'dexcube: error: ...'")
endif()
if(NOT status EQUAL 0)
  file(GLOB left LIST_DIRECTORIES true "${out}/*" "${out}/.*")
  list(FILTER left EXCLUDE REGEX "/[.][.]?$")
  list(REMOVE_DUPLICATES left)
  if(left)
    string(APPEND failures "\na failed run left: ${left}")
  endif()
endif()
file(READ "${SCN}/orthoglide.toml" original)
file(READ "${copy}" now)
if(NOT original STREQUAL now)
  string(APPEND failures "\nthe input file @COPY@ was changed")
endif()
if(failures)
  message(FATAL_ERROR "${failures}\ncommand: ${dexcube} ${words}\nstatus: ${status}\nstdout:\n${stdout}\nstderr:\n${stderr}")
endif()
file(REMOVE_RECURSE "${WORK}")
