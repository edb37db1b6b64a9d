# ctest bench/certifier_vs_sampling/performance_table: the times and errors
# docs/performance.md quotes in its certifier-versus-sampling table are the
# committed run's, docs/figures/certifier_vs_sampling.csv, rounded to the
# digits the table prints. A regenerated CSV makes this fail until the table
# is updated from it, so the page cannot quote an older run.
#   cmake -DDOCS=docs -P performance_table_test.cmake
cmake_minimum_required(VERSION 3.20)

# A plain decimal ("0.846376427", "+0.058") rounded half up to `digits`
# decimals, as an integer count of 10^-digits ("85" for 0.846 at 2).
function(scaled value digits out)
  string(REGEX REPLACE "^[+]" "" value "${value}")
  if(NOT value MATCHES "^([0-9]+)(\\.([0-9]*))?$")
    message(FATAL_ERROR "not a plain decimal: '${value}'")
  endif()
  set(int "${CMAKE_MATCH_1}")
  set(frac "${CMAKE_MATCH_3}000000000000")
  string(SUBSTRING "${frac}" 0 ${digits} kept)
  string(SUBSTRING "${frac}" ${digits} 1 next)
  # Leading zeros stripped: math(EXPR) must not read "085" as anything but 85.
  string(REGEX REPLACE "^0+([0-9])" "\\1" n "${int}${kept}")
  math(EXPR n "${n}")
  if(next GREATER_EQUAL 5)
    math(EXPR n "${n} + 1")
  endif()
  set(${out} ${n} PARENT_SCOPE)
endfunction()

# The digits after the point in a table cell ("0.85" -> 2).
function(decimals cell out)
  if(cell MATCHES "\\.([0-9]+)$")
    string(LENGTH "${CMAKE_MATCH_1}" n)
  else()
    set(n 0)
  endif()
  set(${out} ${n} PARENT_SCOPE)
endfunction()

# The lines of a file as a CMake list. ";" separates list elements and a
# "[" keeps the next ";" from doing so, so both leave the text first
# ("&lambda;" -> "&lambda", "[0.5, 2]" -> "(0.5, 2)").
function(read_lines path out)
  file(READ ${path} text)
  string(REPLACE ";" "" text "${text}")
  string(REPLACE "[" "(" text "${text}")
  string(REPLACE "]" ")" text "${text}")
  string(REPLACE "\n" ";" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
read_lines(${DOCS}/figures/certifier_vs_sampling.csv csv)
read_lines(${DOCS}/performance.md page)

# The CSV's seconds and y of (panel, series, label).
function(csv_row panel series label seconds_out y_out)
  foreach(line IN LISTS csv)
    if(line MATCHES "^\"([^\"]*)\",\"([^\"]*)\",([^,]*),([^,]*),\"([^\"]*)\"$")
      if(CMAKE_MATCH_1 STREQUAL panel AND CMAKE_MATCH_2 STREQUAL series AND CMAKE_MATCH_5 STREQUAL label)
        set(${seconds_out} ${CMAKE_MATCH_3} PARENT_SCOPE)
        set(${y_out} ${CMAKE_MATCH_4} PARENT_SCOPE)
        return()
      endif()
    endif()
  endforeach()
  message(FATAL_ERROR "docs/figures/certifier_vs_sampling.csv has no row ${panel} / ${series} / ${label}")
endfunction()

# Each row of the table: its problem (the first cell, carried down while it
# is empty), its method cell, and where the CSV holds its numbers.
set(rows
  "Orthoglide, ψ ∈ (0.5, 2)|certified, α = 1e-3|Orthoglide, psi in (0.5, 2)|certified|10⁻³"
  "Orthoglide, ψ ∈ (0.5, 2)|certified, α = 1e-5|Orthoglide, psi in (0.5, 2)|certified|10⁻⁵"
  "Orthoglide, ψ ∈ (0.5, 2)|sampling, Sobol, 1e5 points|Orthoglide, psi in (0.5, 2)|sampling, Sobol|100,000"
  "Orthoglide, ψ ∈ (0.5, 2)|sampling, grid, 100³ points|Orthoglide, psi in (0.5, 2)|sampling, grid|1,000,000"
  "Orthoglide, ψ ∈ (0.5, 2)|sampling, Sobol, 1e6 points|Orthoglide, psi in (0.5, 2)|sampling, Sobol|1,000,000"
  "UraneSX λ = 0, ψ ∈ (0.5, 2)|certified, α = 1e-5|UraneSX &lambda = 0.00, psi in (0.5, 2)|certified|10⁻⁵"
  "UraneSX λ = 0, ψ ∈ (0.5, 2)|sampling, Sobol, 1e6 points|UraneSX &lambda = 0.00, psi in (0.5, 2)|sampling, Sobol|1,000,000")

set(checked 0)
set(in_table FALSE)
set(problem "")
foreach(line IN LISTS page)
  if(line STREQUAL "| problem | method | time (s) | edge | error | is the cube in W? |")
    set(in_table TRUE)
    continue()
  endif()
  if(NOT in_table)
    continue()
  endif()
  if(NOT line MATCHES "^\\|")
    break()
  endif()
  if(line MATCHES "^\\|---")
    continue()
  endif()
  # | problem | method | time | edge | error | verdict |: the cells, trimmed.
  string(REGEX REPLACE "^\\|(.*)\\|$" "\\1" inner "${line}")
  string(REPLACE "|" ";" cells "${inner}")
  list(LENGTH cells n)
  if(NOT n EQUAL 6)
    message(FATAL_ERROR "docs/performance.md: a table row this test cannot read (${n} cells): ${line}")
  endif()
  list(TRANSFORM cells STRIP)
  list(GET cells 0 first)
  if(NOT first STREQUAL "")
    set(problem "${first}")
  endif()
  list(GET cells 1 method)
  list(GET cells 2 time)
  list(GET cells 4 error)
  set(found FALSE)
  foreach(row IN LISTS rows)
    string(REPLACE "|" ";" f "${row}")
    list(GET f 0 p)
    list(GET f 1 m)
    if(p STREQUAL problem AND m STREQUAL method)
      list(GET f 2 panel)
      list(GET f 3 series)
      list(GET f 4 label)
      set(found TRUE)
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "docs/performance.md: no CSV row is known for '${problem}' / '${method}'; add it to "
                        "bench/performance_table_test.cmake")
  endif()
  csv_row("${panel}" "${series}" "${label}" seconds y)
  decimals("${time}" d)
  scaled("${time}" ${d} quoted)
  scaled("${seconds}" ${d} measured)
  if(NOT quoted EQUAL measured)
    message(FATAL_ERROR "docs/performance.md, ${problem} / ${method}: time ${time} s, but the committed run "
                        "(docs/figures/certifier_vs_sampling.csv) has ${seconds} s")
  endif()
  # A sampling row's error is the CSV's y, |edge - H| (H the certified edge at 1e-5).
  if(series MATCHES "^sampling")
    decimals("${error}" d)
    scaled("${error}" ${d} quoted)
    scaled("${y}" ${d} measured)
    if(NOT quoted EQUAL measured)
      message(FATAL_ERROR "docs/performance.md, ${problem} / ${method}: error ${error}, but the committed run "
                          "(docs/figures/certifier_vs_sampling.csv) has ${y}")
    endif()
  endif()
  math(EXPR checked "${checked} + 1")
endforeach()
list(LENGTH rows expected)
if(NOT checked EQUAL expected)
  message(FATAL_ERROR "docs/performance.md: checked ${checked} rows of the certifier-versus-sampling table, "
                      "expected ${expected}")
endif()
