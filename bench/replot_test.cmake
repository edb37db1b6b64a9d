# ctest bench/certifier_vs_sampling/replot: the figure in docs/ is what
# its CSV draws, and a file that is not such a CSV is refused with status 2.
execute_process(COMMAND ${EXE} --replot ${DOCS}/figures/certifier_vs_sampling.csv --out ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "certifier_vs_sampling --replot failed with ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/figures/certifier_vs_sampling.svg
                        ${DOCS}/figures/certifier_vs_sampling.svg RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "docs/figures/certifier_vs_sampling.svg is not what docs/figures/certifier_vs_sampling.csv "
                      "draws: run build/bench/certifier_vs_sampling --replot docs/figures/certifier_vs_sampling.csv")
endif()
# The PNG beside it, which the page shows (its bytes are librsvg's and
# cairo's, so only its PNG signature is checked).
file(READ ${OUT}/figures/certifier_vs_sampling.png signature LIMIT 8 HEX)
if(NOT signature STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "certifier_vs_sampling --replot wrote no PNG beside the SVG (signature '${signature}')")
endif()
execute_process(COMMAND ${EXE} --replot ${DOCS}/certifier_vs_sampling.md --out ${OUT}/bad RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "not a CSV this bench wrote")
  message(FATAL_ERROR "a markdown file given to --replot: status ${rc}, message '${err}' (expected 2, 'not a CSV')")
endif()
if(EXISTS ${OUT}/bad/figures/certifier_vs_sampling.svg)
  message(FATAL_ERROR "a refused --replot wrote a figure")
endif()
