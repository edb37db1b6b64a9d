# cmake -DCHECK=dexcube-check -DCERT=file [-DTAMPER=exe -DMUTATION=m -DOUT=file]
#       -DSTATUS=n [-DMESSAGE=regex] -P expect_check.cmake
# Runs dexcube-check on CERT (or on CERT changed by MUTATION) and requires
# its exit status and, when given, a message on standard output or error.
if(DEFINED MUTATION)
  execute_process(COMMAND ${TAMPER} ${CERT} ${OUT} ${MUTATION} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "certificate_tamper ${MUTATION} failed: ${err}")
  endif()
  set(CERT ${OUT})
endif()
execute_process(COMMAND ${CHECK} ${CERT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "dexcube-check: ${out}${err}")
if(NOT rc EQUAL ${STATUS})
  message(FATAL_ERROR "dexcube-check exited with ${rc}, expected ${STATUS}")
endif()
if(DEFINED MESSAGE AND NOT "${out}${err}" MATCHES "${MESSAGE}")
  message(FATAL_ERROR "dexcube-check's message does not match '${MESSAGE}'")
endif()
