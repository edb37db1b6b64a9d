# Certificates end to end (issue 11): dexcube writes them, dexcube-check
# (solver/check/) replays them, and catches every tampering tried here.
find_package(nlohmann_json 3 REQUIRED)
add_executable(certificate_tamper tamper.cpp)
target_link_libraries(certificate_tamper PRIVATE nlohmann_json::nlohmann_json)

set(CERT_DIR ${CMAKE_CURRENT_BINARY_DIR}/certificates)
file(MAKE_DIRECTORY ${CERT_DIR})
set(SCN ${PROJECT_SOURCE_DIR}/scenarios)

# certificate_case(NAME ARGS...): dexcube solve ARGS --certificate, as a
# fixture, then dexcube-check must accept it.
function(certificate_case name)
  add_test(NAME check/write/${name}
    COMMAND $<TARGET_FILE:dexcube> ${ARGN} --certificate ${CERT_DIR}/${name}.json)
  set_tests_properties(check/write/${name} PROPERTIES FIXTURES_SETUP cert_${name} TIMEOUT 300)
  add_test(NAME check/valid/${name}
    COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${CERT_DIR}/${name}.json -DSTATUS=0
            "-DMESSAGE=valid" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
  set_tests_properties(check/valid/${name} PROPERTIES FIXTURES_REQUIRED cert_${name} TIMEOUT 300)
endfunction()

certificate_case(orthoglide solve ${SCN}/orthoglide.toml)
certificate_case(uranesx solve ${SCN}/uranesx.toml)
certificate_case(orthoglide_psi_0.6 solve ${SCN}/orthoglide.toml --set criteria.psi=[0.6,2])
certificate_case(uranesx_psi_0.4_2.5 solve ${SCN}/uranesx.toml --set criteria.psi=[0.4,2.5])
certificate_case(custom_skewed solve ${CMAKE_CURRENT_SOURCE_DIR}/data/custom-skewed.toml)
certificate_case(orthoglide_region solve ${SCN}/orthoglide.toml --set "task.region=[[0,0.2],[0,0.2],[-0.1,0.2]]")

# tamper_case(NAME CERT MUTATION STATUS MESSAGE): the changed certificate is
# refused with that status and a message matching MESSAGE.
function(tamper_case name cert mutation status msg)
  add_test(NAME check/tamper/${name}
    COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DTAMPER=$<TARGET_FILE:certificate_tamper>
            -DCERT=${CERT_DIR}/${cert}.json -DOUT=${CERT_DIR}/${cert}-${mutation}.json -DMUTATION=${mutation}
            -DSTATUS=${status} "-DMESSAGE=${msg}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
  set_tests_properties(check/tamper/${name} PROPERTIES FIXTURES_REQUIRED cert_${cert} TIMEOUT 300)
endfunction()

tamper_case(edge_raised orthoglide edge_raised 1 "evidence.lower.cube: does not contain the claimed cube")
tamper_case(edge_upper_lowered orthoglide edge_upper_lowered 1 "exceeds claims.edge_upper / 2")
tamper_case(centre_leaf_moved orthoglide centre_leaf_moved 1 "evidence.upper.leaves: do not tile the region")
tamper_case(cube_leaf_moved orthoglide cube_leaf_moved 1 "evidence.lower.inside: do not tile the cube")
tamper_case(witness_into_w orthoglide witness_into_w 1 "the witness is not proven outside W")
tamper_case(centre_leaf_removed orthoglide centre_leaf_removed 1 "evidence.upper.leaves: do not tile the region")
tamper_case(cube_leaf_removed orthoglide cube_leaf_removed 1 "evidence.lower.inside: do not tile the cube")
tamper_case(psi_narrowed orthoglide psi_narrowed 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(leg_length_changed orthoglide leg_length_changed 1 "invalid: evidence.upper.region: does not contain the workspace")
tamper_case(leg_length_shortened orthoglide leg_length_shortened 1 "invalid: evidence")
tamper_case(uranesx_edge_upper_lowered uranesx edge_upper_lowered 1 "exceeds claims.edge_upper / 2")
tamper_case(unreadable orthoglide not_json 2 "unreadable")

# Only a certified largest-cube solve writes a certificate; the others are
# refused before they run (exit 2), and write no file.
add_test(NAME check/write/refused_for_sweep
  COMMAND $<TARGET_FILE:dexcube> solve ${SCN}/uranesx-sweep.toml --certificate ${CERT_DIR}/sweep.json)
set_tests_properties(check/write/refused_for_sweep PROPERTIES
  PASS_REGULAR_EXPRESSION "--certificate: only a certified largest_cube solve writes a certificate")

# The checker shares no code with solver/ or models/.
add_test(NAME check/independent
  COMMAND ${CMAKE_COMMAND} "-DLIBS=$<TARGET_PROPERTY:dexcube-check,LINK_LIBRARIES>"
          -DBIN=$<TARGET_FILE:dexcube-check> -P ${CMAKE_CURRENT_SOURCE_DIR}/independent.cmake)
