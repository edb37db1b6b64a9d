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
# Coarse certificates for the mutation suite below (hundreds of replays each).
certificate_case(custom_skewed_coarse solve ${CMAKE_CURRENT_SOURCE_DIR}/data/custom-skewed.toml --set task.accuracy=0.08)
certificate_case(pave_uranesx_coarse pave ${SCN}/uranesx.toml --set task.accuracy=0.08)
certificate_case(orthoglide_region solve ${SCN}/orthoglide.toml --set "task.region=[[0,0.2],[0,0.2],[-0.1,0.2]]")
# The checker's summary prints its bounds the safe way: the certified edge
# 0.64382555... rounded down, edge_upper 0.64482555... rounded up (it
# printed the edge 0.643826 before).
add_test(NAME check/summary/bounds_printed_outward
  COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${CERT_DIR}/orthoglide.json -DSTATUS=0
          "-DMESSAGE=valid: largest cube: edge 0[.]643825 proven inside W by [0-9]+ pieces; edge_upper 0[.]644826 for every centre by"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
set_tests_properties(check/summary/bounds_printed_outward PROPERTIES FIXTURES_REQUIRED cert_orthoglide TIMEOUT 300)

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
# The legs lengthened to 1.01: the cylinders reach beyond the region, but the
# checker proves the slabs between them outside W (issue 21: its own box of
# the workspace, and what the region leaves out of it proven empty of W), so
# the tampering is caught further on, by a witness that is now in W.
tamper_case(leg_length_changed orthoglide leg_length_changed 1 "invalid: evidence.upper.leaves\\[[0-9]+\\] \\(proof [0-9]+\\): the witness is not proven outside W")
# A region that leaves out part of W: the slab is not proven outside W.
tamper_case(region_shrunk orthoglide region_shrunk 1 "invalid: evidence.upper.region: does not contain the workspace")
tamper_case(leg_length_shortened orthoglide leg_length_shortened 1 "invalid: evidence")
tamper_case(uranesx_edge_upper_lowered uranesx edge_upper_lowered 1 "exceeds claims.edge_upper / 2")
tamper_case(unreadable orthoglide not_json 2 "unreadable")
# Moved by one ulp (issue 21): the tiling has a gap and an overlap.
tamper_case(centre_leaf_moved_ulp orthoglide centre_leaf_moved_ulp 1 "evidence.upper.leaves: do not tile the region")
tamper_case(cube_leaf_moved_ulp orthoglide cube_leaf_moved_ulp 1 "evidence.lower.inside: do not tile the cube")
tamper_case(witness_coordinate_changed orthoglide witness_coordinate_changed 1 "the witness is not proven outside W")

# Rails given as azimuth and elevation (issue 19), tilted 10 degrees: the
# checker encloses (cos e cos a, cos e sin a, sin e) with MPFI and
# normalises; a moving box there needs more than 6 bisections of the
# checker's outside test.
certificate_case(custom_angles solve ${PROJECT_SOURCE_DIR}/tests/scenarios/data/custom-angles.toml)
tamper_case(custom_angles_elevation_changed custom_angles elevation_changed 1 "invalid: evidence")

# ---- forgeries and hostile input (issue 18) ------------------------------------
# A moving box with a negative step lies far outside W, and its unsigned
# bound h |s| was negative: "no dextrous cube", or the real cube claimed
# optimal (edge_upper = edge). The pair proof had the same formula.
tamper_case(forged_no_cube orthoglide forged_no_cube 1 "evidence.upper.proofs\\[0\\].h: expected a number >= 0")
tamper_case(forged_optimal orthoglide forged_optimal 1 "evidence.upper.proofs\\[0\\].h: expected a number >= 0")
tamper_case(forged_optimal_uranesx uranesx forged_optimal 1 "evidence.upper.proofs\\[0\\].h: expected a number >= 0")
tamper_case(forged_no_cube_uranesx uranesx forged_no_cube 1 "evidence.upper.proofs\\[0\\].h: expected a number >= 0")
tamper_case(forged_pair orthoglide forged_pair 1 "evidence.upper.proofs\\[0\\].h: expected a number >= 0")
tamper_case(forged_pair_uranesx uranesx forged_pair 1 "evidence.upper.proofs\\[0\\].h: expected a number >= 0")
tamper_case(edge_upper_nan orthoglide edge_upper_nan 2 "claims.edge_upper: expected a number")
tamper_case(edge_upper_negative orthoglide edge_upper_negative 1 "claims.edge_upper: expected a number >= 0")
# Strict reading: types, arity, unknown and repeated keys.
tamper_case(duplicate_psi orthoglide duplicate_psi 2 "problem.criteria: the key \"psi\" appears twice")
tamper_case(version_float orthoglide version_float 2 "format.version: expected an integer")
tamper_case(dimension_float uranesx dimension_float 2 "claims.dimension: expected an integer")
tamper_case(proof_index_fraction orthoglide proof_index_fraction 2 "evidence.upper.leaves\\[0\\]: the proof index: expected an integer")
tamper_case(psi_three_values orthoglide psi_three_values 2 "problem.criteria.psi: expected an array of 2 elements")
tamper_case(piece_extra_number uranesx piece_extra_number 2 "evidence.lower.inside\\[0\\]: expected 4 numbers")
tamper_case(criteria_unknown_key orthoglide criteria_unknown_key 2 "problem.criteria.isotropy: not a key this checker replays")
tamper_case(criteria_kappa orthoglide criteria_kappa 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(mechanism_unknown_key orthoglide mechanism_unknown_key 2 "problem.mechanism.base_radius: not a key this checker replays")
tamper_case(leg_unknown_key custom_skewed leg_unknown_key 2 "problem.mechanism.leg\\[0\\].stiffness: not a key this checker replays")
tamper_case(claim_unknown_key orthoglide claim_unknown_key 2 "claims.optimal: not a key this checker replays")
tamper_case(deep_cbor orthoglide deep_cbor 2 "unreadable: CBOR: .*nested more than 32 deep")
# The same forgeries in CBOR, which also holds h = -inf and NaN.
foreach(m forged_optimal forged_optimal_inf edge_upper_nan)
  if(m STREQUAL "forged_optimal_inf")
    set(msg "evidence.upper.proofs\\[0\\].h: not a finite number")
  elseif(m STREQUAL "edge_upper_nan")
    set(msg "claims.edge_upper: expected a number >= 0")
  else()
    set(msg "evidence.upper.proofs\\[0\\].h: expected a number >= 0")
  endif()
  add_test(NAME check/tamper/cbor_${m}
    COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DTAMPER=$<TARGET_FILE:certificate_tamper>
            -DCERT=${CERT_DIR}/orthoglide.json -DOUT=${CERT_DIR}/orthoglide-${m}.cbor -DMUTATION=${m}
            -DSTATUS=1 "-DMESSAGE=${msg}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
  set_tests_properties(check/tamper/cbor_${m} PROPERTIES FIXTURES_REQUIRED cert_orthoglide)
endforeach()
# Files that are no certificate: a directory, an endless device, a file
# the kernel refuses to read, a FIFO (open would wait for a writer).
foreach(f ${CERT_DIR} /dev/zero /proc/self/mem)
  string(MAKE_C_IDENTIFIER "${f}" id)
  add_test(NAME check/unreadable/file${id}
    COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${f} -DSTATUS=2
            "-DMESSAGE=unreadable: (not a regular file|cannot read the file)" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
endforeach()
add_test(NAME check/unreadable/fifo
  COMMAND sh -c "rm -f '${CERT_DIR}/fifo' && mkfifo '${CERT_DIR}/fifo' && '$<TARGET_FILE:dexcube-check>' '${CERT_DIR}/fifo'; rc=$?; rm -f '${CERT_DIR}/fifo'; exit $rc")
set_tests_properties(check/unreadable/fifo PROPERTIES TIMEOUT 20
  PASS_REGULAR_EXPRESSION "unreadable: not a regular file")
# A lost standard output is a failed check, not a silent valid one.
add_test(NAME check/lost_stdout
  COMMAND sh -c "'$<TARGET_FILE:dexcube-check>' '${CERT_DIR}/uranesx.json' > /dev/full; test $? -eq 1")
set_tests_properties(check/lost_stdout PROPERTIES FIXTURES_REQUIRED cert_uranesx)
add_test(NAME check/closed_stdout
  COMMAND sh -c "'$<TARGET_FILE:dexcube-check>' '${CERT_DIR}/uranesx.json' >&-; test $? -eq 1")
set_tests_properties(check/closed_stdout PROPERTIES FIXTURES_REQUIRED cert_uranesx)
# A reader that goes away: exit 1 with a message, not SIGPIPE (141).
add_test(NAME check/broken_pipe
  COMMAND bash -c "'$<TARGET_FILE:dexcube-check>' '${CERT_DIR}/uranesx.json' | true; rc=\${PIPESTATUS[0]}; test $rc -eq 0 -o $rc -eq 1")
set_tests_properties(check/broken_pipe PROPERTIES FIXTURES_REQUIRED cert_uranesx)

# The mutation suite: every numeric field of genuine certificates negated,
# zeroed, halved, doubled, set to +-inf and NaN (CBOR); no mutant may claim
# more than the genuine certificate and be accepted (tests/check/mutations.cpp).
# uranesx_tolerance: a tolerance certificate (its literals are strings, not
# mutated; its boxes and proofs are, about 400 mutants).
add_executable(certificate_mutations mutations.cpp)
target_link_libraries(certificate_mutations PRIVATE nlohmann_json::nlohmann_json)
foreach(cert uranesx verify_uranesx pave_uranesx_coarse custom_skewed_coarse uranesx_tolerance)
  file(MAKE_DIRECTORY ${CERT_DIR}/mutations-${cert})
  add_test(NAME check/mutations/${cert}
    COMMAND certificate_mutations $<TARGET_FILE:dexcube-check> ${CERT_DIR}/${cert}.json ${CERT_DIR}/mutations-${cert})
  set_tests_properties(check/mutations/${cert} PROPERTIES FIXTURES_REQUIRED cert_${cert} TIMEOUT 600
    PASS_REGULAR_EXPRESSION "[1-9][0-9]* mutants replayed, [0-9]+ accepted \\(none claiming more\\), 0 failures")
endforeach()

# ---- verify certificates: the bisection's leaves, or the witness ------------
set(PAPER_CUBE --center 0.086,0.086,0.086 --edge 0.64)
certificate_case(verify_inside verify ${SCN}/orthoglide.toml ${PAPER_CUBE})
certificate_case(verify_not_inside verify ${SCN}/orthoglide.toml --set "criteria.psi=[0.5,1.5]"
                 --center 0.06965,0.06965,0.06965 --edge 0.4645)
certificate_case(verify_outside verify ${SCN}/orthoglide.toml --center 3,3,3 --edge 0.5)
certificate_case(verify_single verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 0.1 --single)
certificate_case(verify_uranesx verify ${SCN}/uranesx.toml --center -0.0178,-0.0045 --edge 0.4)
# A spent budget: verdict unknown, a certificate that claims nothing, and
# exit status 3 (a limit struck, what was proven written).
add_test(NAME check/write/verify_unknown
  COMMAND ${CMAKE_COMMAND} -DEXPECT_STATUS=3 -P ${PROJECT_SOURCE_DIR}/tests/scenarios/run_cli.cmake
          -- $<TARGET_FILE:dexcube> verify ${SCN}/orthoglide.toml ${PAPER_CUBE} --set task.max_boxes=3
          --certificate ${CERT_DIR}/verify_unknown.json)
set_tests_properties(check/write/verify_unknown PROPERTIES FIXTURES_SETUP cert_verify_unknown)
add_test(NAME check/valid/verify_unknown
  COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${CERT_DIR}/verify_unknown.json -DSTATUS=0
          "-DMESSAGE=valid: verify: the verdict is unknown; the certificate claims nothing"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
set_tests_properties(check/valid/verify_unknown PROPERTIES FIXTURES_REQUIRED cert_verify_unknown)

tamper_case(verify_leaf_moved verify_inside verify_leaf_moved 1 "evidence.inside: do not tile the cube")
tamper_case(verify_leaf_removed verify_inside verify_leaf_removed 1 "evidence.inside: do not tile the cube")
tamper_case(verify_edge_raised verify_inside edge_literal_raised 1 "evidence.cube: does not contain the claimed cube")
tamper_case(verify_psi_narrowed verify_inside psi_narrowed 1 "evidence.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(verify_leg_length_shortened verify_inside leg_length_0.95 1 "evidence.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(verify_witness_to_centre verify_not_inside witness_to_centre 1 "the witness is not proven outside W")
tamper_case(verify_leaf_moved_ulp verify_inside verify_leaf_moved_ulp 1 "evidence.inside: do not tile the cube")
tamper_case(verify_witness_coordinate_changed verify_not_inside witness_coordinate_changed 1 "the witness is not proven outside W")

# ---- pave certificates: the bisection tree and each leaf's verdict --------------------------------
certificate_case(pave_uranesx pave ${SCN}/uranesx.toml)
certificate_case(pave_orthoglide_coarse pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.05)
# The CBOR twin of the same paving.
add_test(NAME check/write/pave_uranesx_cbor
  COMMAND $<TARGET_FILE:dexcube> pave ${SCN}/uranesx.toml --certificate ${CERT_DIR}/pave_uranesx.cbor)
set_tests_properties(check/write/pave_uranesx_cbor PROPERTIES FIXTURES_SETUP cert_pave_uranesx_cbor)
add_test(NAME check/valid/pave_uranesx_cbor
  COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${CERT_DIR}/pave_uranesx.cbor -DSTATUS=0
          "-DMESSAGE=valid: pave: inner volume" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
set_tests_properties(check/valid/pave_uranesx_cbor PROPERTIES FIXTURES_REQUIRED cert_pave_uranesx_cbor)

# The bisection tree (issue 21): a leaf dropped, a split read as a leaf,
# two leaves' verdicts swapped, an outer leaf called inner.
tamper_case(pave_tree_leaf_dropped pave_orthoglide_coarse tree_leaf_dropped 1
            "evidence.tree: the tree is not complete after its [0-9]+ nodes")
tamper_case(pave_tree_split_flipped pave_orthoglide_coarse tree_split_flipped 1
            "evidence.tree: the tree is complete after [0-9]+ of its [0-9]+ nodes")
tamper_case(pave_tree_leaves_swapped pave_orthoglide_coarse tree_leaves_swapped 1
            "evidence.inner\\[[0-9]+\\]: not proven inside W")
tamper_case(pave_tree_verdict_changed pave_orthoglide_coarse tree_verdict_changed 1
            "evidence.inner\\[[0-9]+\\]: not proven inside W")
tamper_case(pave_tree_leaf_dropped_uranesx pave_uranesx tree_leaf_dropped 1
            "evidence.tree: the tree is not complete after its [0-9]+ nodes")
tamper_case(pave_outer_box_in_w pave_orthoglide_coarse inner_box_called_outer 1 "evidence.outer\\[[0-9]+\\]: not proven outside W")
tamper_case(pave_inner_volume_raised pave_orthoglide_coarse inner_volume_raised 1 "claims.inner_volume: .* does not enclose")
tamper_case(pave_outer_volume_raised pave_uranesx outer_volume_raised 1 "claims.outer_volume: .* does not enclose")
tamper_case(pave_psi_narrowed pave_orthoglide_coarse psi_narrowed 1 "evidence.inner\\[[0-9]+\\]: not proven inside W")
tamper_case(pave_leg_length_shortened pave_uranesx leg_length_0.95 1 "evidence.inner\\[[0-9]+\\]: not proven inside W")
tamper_case(pave_unreadable pave_uranesx not_json 2 "unreadable")

# The same tamperings in CBOR (tamper_case's OUT keeps the .json suffix).
foreach(m inner_volume_raised not_json)
  if(m STREQUAL "not_json")
    set(status 2)
    set(msg "unreadable")
  else()
    set(status 1)
    set(msg "claims.inner_volume")
  endif()
  add_test(NAME check/tamper/pave_cbor_${m}
    COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DTAMPER=$<TARGET_FILE:certificate_tamper>
            -DCERT=${CERT_DIR}/pave_uranesx.cbor -DOUT=${CERT_DIR}/pave_uranesx-${m}.cbor -DMUTATION=${m}
            -DSTATUS=${status} "-DMESSAGE=${msg}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
  set_tests_properties(check/tamper/pave_cbor_${m} PROPERTIES FIXTURES_REQUIRED cert_pave_uranesx_cbor)
endforeach()

# ---- the linear Delta printer: the UraneSX's model under the printer's keys ----
certificate_case(linear_delta solve ${SCN}/linear-delta.toml)
tamper_case(linear_delta_edge_upper_lowered linear_delta edge_upper_lowered 1 "exceeds claims.edge_upper / 2")
tamper_case(linear_delta_rod_shortened linear_delta rod_length_shortened 1 "invalid: evidence")

# ---- the Delta robot: the checker's own model of revolute actuators ----------
certificate_case(delta solve ${SCN}/delta.toml)
certificate_case(delta_verify_inside verify ${SCN}/delta.toml --center 0,0,-0.7 --edge 0.3)
certificate_case(delta_verify_not_inside verify ${SCN}/delta.toml --center 0,0,-0.7 --edge 0.4)
certificate_case(delta_pave pave ${SCN}/delta.toml --set task.kind=pave --set task.accuracy=0.04)
tamper_case(delta_edge_raised delta edge_raised 1 "evidence.lower.cube: does not contain the claimed cube")
tamper_case(delta_edge_upper_lowered delta edge_upper_lowered 1 "exceeds claims.edge_upper / 2")
tamper_case(delta_cube_leaf_moved delta cube_leaf_moved 1 "evidence.lower.inside: do not tile the cube")
tamper_case(delta_arm_shortened delta arm_length_shortened 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(delta_psi_min_raised delta psi_min_raised 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(delta_verify_leaf_moved delta_verify_inside verify_leaf_moved 1 "evidence.inside: do not tile the cube")
tamper_case(delta_verify_arm_shortened delta_verify_inside arm_length_shortened 1 "evidence.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(delta_witness_to_centre delta_verify_not_inside witness_to_centre 1 "the witness is not proven outside W")
tamper_case(delta_pave_split_flipped delta_pave tree_split_flipped 1 "evidence.tree: the tree is complete after")
tamper_case(delta_pave_outer_box_in_w delta_pave inner_box_called_outer 1 "evidence.outer\\[[0-9]+\\]: not proven outside W")
tamper_case(delta_pave_psi_max_lowered delta_pave psi_max_lowered 1 "evidence.inner\\[[0-9]+\\]: not proven inside W")
tamper_case(delta_pave_inner_volume_raised delta_pave inner_volume_raised 1 "claims.inner_volume: .* does not enclose")

# ---- Tsai's 3-UPU: legs of variable length, the checker's own model (tsai.hpp) ----
certificate_case(tsai solve ${SCN}/tsai-3upu.toml)
certificate_case(tsai_verify_inside verify ${SCN}/tsai-3upu.toml --center 0,0,-0.225 --edge 0.08)
certificate_case(tsai_pave pave ${SCN}/tsai-3upu.toml --set task.kind=pave --set task.accuracy=0.02)
# A comparison (issue 24): one bundle, each machine's largest-cube
# certificate a row, replayed as a certificate of its own.
certificate_case(compare_paper solve ${SCN}/paper-comparison.toml)
tamper_case(compare_row_edge_raised compare_paper compare_row_edge_raised 1
            "evidence.rows\\[1\\]: evidence.lower.cube: does not contain the claimed cube")
tamper_case(compare_row_removed compare_paper compare_row_removed 2 "evidence.rows: expected an array of 2 elements")
# A comparison over a sweep (issue 24): every point's machines, point by
# point; a row's problem is its point's machine, so a row moved back to
# R = 7/13 no longer proves its edge_upper (a box its proof calls
# outside W is not, for that machine).
certificate_case(compare_sweep_paper solve ${SCN}/paper-comparison-sweep.toml)
add_test(NAME check/summary/compare_sweep_rows
  COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${CERT_DIR}/compare_sweep_paper.json -DSTATUS=0
          "-DMESSAGE=valid: compare over a sweep: 10 of 10 machines at their points, each one's largest cube valid:.*row 9: largest cube: edge 0[.]3239"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
set_tests_properties(check/summary/compare_sweep_rows PROPERTIES FIXTURES_REQUIRED cert_compare_sweep_paper TIMEOUT 300)
tamper_case(compare_sweep_row_edge_raised compare_sweep_paper compare_row_edge_raised 1
            "evidence.rows\\[9\\]: evidence.lower.cube: does not contain the claimed cube")
tamper_case(compare_sweep_row_radius_reset compare_sweep_paper compare_row_radius_reset 1
            "evidence.rows\\[9\\]: evidence.upper.leaves\\[[0-9]+\\] \\(proof [0-9]+\\): the box is not proven outside W")
tamper_case(compare_sweep_row_removed compare_sweep_paper compare_row_removed 2
            "evidence.rows: expected an array of 10 elements")
certificate_case(tsai_azimuths solve ${SCN}/tsai-3upu.toml "--set" "mechanism.azimuths=[10, 130, 250]"
                 --set mechanism.angle_units=deg)
tamper_case(tsai_edge_raised tsai edge_raised 1 "evidence.lower.cube: does not contain the claimed cube")
tamper_case(tsai_edge_upper_lowered tsai edge_upper_lowered 1 "exceeds claims.edge_upper / 2")
tamper_case(tsai_witness_into_w tsai witness_into_w 1 "the witness is not proven outside W")
tamper_case(tsai_base_radius_raised tsai tsai_base_radius_raised 1 "invalid: evidence")
tamper_case(tsai_psi_min_raised tsai tsai_psi_min=0.851 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(tsai_stroke_shortened tsai tsai_rho_max=0.449 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(tsai_strokes_removed tsai tsai_strokes_removed 1 "problem.limits.rho: missing")
tamper_case(tsai_verify_psi_min_raised tsai_verify_inside tsai_psi_min=0.9 1 "evidence.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(tsai_pave_outer_box_in_w tsai_pave inner_box_called_outer 1 "evidence.outer\\[[0-9]+\\]: not proven outside W")
tamper_case(tsai_pave_stroke_shortened tsai_pave tsai_rho_max=0.4 1 "evidence.inner\\[[0-9]+\\]: not proven inside W")

# ---- rho limits (format version 2): problem.limits.rho replayed by the checker ----
set(LIMITS ${PROJECT_SOURCE_DIR}/tests/scenarios/data/orthoglide-limits.toml)  # rho in [-1.1, -0.45]
certificate_case(rho_limits solve ${LIMITS})
certificate_case(rho_limits_verify_not_inside verify ${LIMITS} ${PAPER_CUBE})
certificate_case(rho_limits_pave pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.05
                 "--set" "limits.rho=[-1.1,-0.45]")
# A reversed, offset actuator with branch -1, one row a leg: the solver's and
# the checker's rho_i agree on the model's conventions (edge 0.6312, 0.6461
# without the limits); and a planar machine, whose rho_i are taken at z = 0.
certificate_case(rho_limits_custom solve ${CMAKE_CURRENT_SOURCE_DIR}/data/custom-skewed.toml
                 "--set" "limits.rho=[[0.5,1.3],[-1.3,-0.45],[-1.3,-0.4]]")
certificate_case(rho_limits_uranesx solve ${SCN}/uranesx.toml "--set" "limits.rho=[-0.97,-0.65]")
# Wider limits: the upper bound's boxes, outside W only by rho, are no longer.
tamper_case(rho_widened rho_limits rho_widened 1 "not proven outside W")
# Narrower limits: a piece of the cube is no longer within them.
tamper_case(rho_narrowed rho_limits rho_narrowed 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(rho_pave_narrowed rho_limits_pave rho_narrowed 1 "evidence.inner\\[[0-9]+\\]: not proven inside W")
# The paper's cube, inside W without limits, has pieces beyond rho = -0.45.
tamper_case(rho_limits_added verify_inside rho_limits_added 1 "evidence.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(rho_version_1 rho_limits version_1_with_limits 2 "a version 1 certificate has no limits")
tamper_case(rho_passive_added rho_limits passive_limit_added 2 "problem.limits.angle_units: expected")

# ---- theta limits of the Delta (format version 2): t_i = tan(theta_i / 2) ----
set(THETA "--set" "limits.theta=[-40,70]" --set limits.angle_units=deg)  # the cube 0.3438 instead of 0.3538
certificate_case(theta_limits solve ${SCN}/delta.toml ${THETA})
certificate_case(theta_limits_rad solve ${SCN}/delta.toml "--set" "limits.theta=[-0.7,1.2]")
certificate_case(theta_limits_verify verify ${SCN}/delta.toml --center 0,0,-0.7 --edge 0.3 ${THETA})
certificate_case(theta_limits_verify_not_inside verify ${SCN}/delta.toml --center 0,0,-0.7 --edge 0.3
                 "--set" "limits.theta=[-30,70]" --set limits.angle_units=deg)
certificate_case(theta_limits_pave pave ${SCN}/delta.toml --set task.kind=pave --set task.accuracy=0.04 ${THETA})
# Wider limits: witnesses outside W only by theta (at either end) are no longer.
tamper_case(theta_widened theta_limits theta_widened 1 "the witness is not proven outside W")
# A narrower minimum: a piece of the cube reaches theta = -39 degrees.
tamper_case(theta_narrowed theta_limits theta_narrowed 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(theta_in_radians theta_limits theta_in_radians 1 "problem.limits.theta\\[0\\]: expected an angle within a half turn")
tamper_case(theta_limits_added delta theta_limits_added 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(theta_verify_widened theta_limits_verify_not_inside theta_widened 1 "the witness is not proven outside W")
tamper_case(theta_pave_widened theta_limits_pave theta_widened 1 "evidence.outer\\[[0-9]+\\]: not proven outside W")
tamper_case(theta_rho_added theta_limits rho_limits_added 2 "the Delta's actuators are revolute")

# ---- passive limits (format version 2): cos(passive angle) >= cos(max) --------
set(PASSIVE --set limits.angle_units=deg --set limits.passive)
certificate_case(passive_orthoglide solve ${SCN}/orthoglide.toml ${PASSIVE}=30)  # edge 0.5891
certificate_case(passive_delta solve ${SCN}/delta.toml ${PASSIVE}=60)            # edge 0.3430
certificate_case(passive_uranesx solve ${SCN}/uranesx.toml ${PASSIVE}=40)
certificate_case(passive_pave pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.05 ${PASSIVE}=30)
# The conditioning criterion kappa (issue 20): the checker's own test
# (solver/check/src/machine.cpp, kappa_within and kappa_beyond).
certificate_case(kappa_orthoglide solve ${SCN}/orthoglide-kappa.toml)
certificate_case(kappa_verify_not_inside verify ${SCN}/orthoglide-kappa.toml ${PAPER_CUBE})
certificate_case(kappa_pave pave ${SCN}/orthoglide-kappa.toml --set task.accuracy=0.05)
certificate_case(kappa_tsai solve ${SCN}/tsai-3upu.toml --set criteria.kappa=1.3)
certificate_case(kappa_delta_verify verify ${SCN}/delta.toml --set criteria.kappa=2 --center 0,0,-0.65 --edge 0.1)
tamper_case(kappa_loosened kappa_orthoglide kappa_loosened 1 "invalid: evidence.upper")
tamper_case(kappa_dropped kappa_orthoglide kappa_dropped 1 "invalid: evidence.upper")
certificate_case(passive_verify_not_inside verify ${SCN}/orthoglide.toml ${PAPER_CUBE} ${PASSIVE}=30)
# A narrower limit: a piece of the cube is beyond it; a wider one: boxes
# outside W only by the limit are no longer.
tamper_case(passive_narrowed passive_orthoglide passive=29 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(passive_widened passive_orthoglide passive=31 1 "not proven outside W")
tamper_case(passive_delta_narrowed passive_delta passive=59 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(passive_delta_widened passive_delta passive=61 1 "the witness is not proven outside W")
tamper_case(passive_verify_widened passive_verify_not_inside passive=60 1 "the witness is not proven outside W")
tamper_case(passive_pave_narrowed passive_pave passive=25 1 "evidence.inner\\[[0-9]+\\]: not proven inside W")
tamper_case(passive_pave_widened passive_pave passive=35 1 "evidence.outer\\[[0-9]+\\]: not proven outside W")
tamper_case(passive_limit_added orthoglide passive_limit_added_deg 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(passive_right_angle passive_orthoglide passive=90 1 "problem.limits.passive: expected an angle above 0 and below a right angle")

# ---- sweeps and design maps: one bundle, a largest-cube certificate a row ----
certificate_case(sweep solve ${SCN}/uranesx-sweep.toml)
certificate_case(map solve ${SCN}/uranesx-map.toml --set task.accuracy=0.02)
add_test(NAME check/summary/sweep_rows
  COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${CERT_DIR}/sweep.json -DSTATUS=0
          "-DMESSAGE=valid: sweep: 5 of 5 rows, each valid:.*row 4: largest cube: edge 0[.]32"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
set_tests_properties(check/summary/sweep_rows PROPERTIES FIXTURES_REQUIRED cert_sweep)
tamper_case(sweep_row_edge_raised sweep sweep_row_edge_raised 1 "evidence.rows\\[2\\]: evidence.lower.cube: does not contain the claimed cube")
tamper_case(sweep_row_edge_upper_lowered sweep sweep_row_edge_upper_lowered 1 "evidence.rows\\[4\\]: evidence.upper.leaves.*exceeds claims.edge_upper / 2")
tamper_case(sweep_row_radius_changed sweep sweep_row_radius_changed 1 "evidence.rows\\[0\\]: evidence")
tamper_case(sweep_rows_claimed sweep sweep_rows_claimed 1 "claims.rows: more rows than points")
tamper_case(sweep_row_removed sweep sweep_row_removed 2 "evidence.rows: expected an array of 5 elements")
tamper_case(sweep_row_not_a_cube sweep sweep_row_not_a_cube 2 "evidence.rows\\[1\\].claims.task: a sweep's rows are largest-cube certificates")

# verify, pave, a certified largest-cube solve and a sweep write
# certificates; optimize is refused before it runs (exit 2), and writes no
# file.
# optimize (issue 21): the best design's cube and the bound over the whole
# interval, every piece of it with its family's proof.
certificate_case(optimize_uranesx solve ${SCN}/uranesx-optimize.toml)
add_test(NAME check/summary/optimize
  COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${CERT_DIR}/optimize_uranesx.json -DSTATUS=0
          "-DMESSAGE=valid: optimize: edge 0[.]519[0-9]+ proven inside W by [0-9]+ pieces for the machine base_radius = 0[.]538[0-9.]+; edge_upper 0[.]519[0-9]+ for every machine with base_radius in [[]7/13, 48/65[]] by [0-9]+ pieces"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
set_tests_properties(check/summary/optimize PROPERTIES FIXTURES_REQUIRED cert_optimize_uranesx TIMEOUT 300)
tamper_case(optimize_piece_dropped optimize_uranesx optimize_piece_dropped 1
            "invalid: evidence.pieces: do not cover the range's lower end 7/13")
tamper_case(optimize_range_widened optimize_uranesx optimize_range_widened 1
            "invalid: evidence.pieces: do not cover the range's upper end")
tamper_case(optimize_design_outside optimize_uranesx optimize_design_outside 1 "invalid: claims.design: not within claims.range")
tamper_case(optimize_edge_upper_lowered optimize_uranesx optimize_edge_upper_lowered 1
            "invalid: evidence.pieces\\[[0-9]+\\]: evidence.upper.leaves\\[[0-9]+\\] .*exceeds claims.edge_upper / 2")
tamper_case(optimize_edge_raised optimize_uranesx optimize_edge_raised 1
            "invalid: evidence.lower.cube: does not contain the claimed cube")
tamper_case(optimize_leaf_moved_ulp optimize_uranesx optimize_leaf_moved_ulp 1
            "invalid: evidence.pieces\\[[0-9]+\\]: evidence.upper.leaves: do not tile the region")

# The checker shares no code with solver/ or models/.
add_test(NAME check/independent
  COMMAND ${CMAKE_COMMAND} "-DLIBS=$<TARGET_PROPERTY:dexcube-check,LINK_LIBRARIES>"
          -DBIN=$<TARGET_FILE:dexcube-check> -P ${CMAKE_CURRENT_SOURCE_DIR}/independent.cmake)

# The checker's own rho enclosure against MPFR at 256 bits (it is built from
# the checker's source, like dexcube-check, and links no dexcube library).
pkg_check_modules(CHECK_TESTS_GMP REQUIRED IMPORTED_TARGET gmp)
add_executable(check_machine_tests ${PROJECT_SOURCE_DIR}/tests/main.cpp rho_enclosure_test.cpp delta_enclosure_test.cpp
               interval_test.cpp tsai_enclosure_test.cpp tolerance_test.cpp
               ${PROJECT_SOURCE_DIR}/solver/check/src/machine.cpp
               ${PROJECT_SOURCE_DIR}/solver/check/src/interval_mpfi.cpp
               ${PROJECT_SOURCE_DIR}/solver/check/src/tolerance.cpp)
target_include_directories(check_machine_tests PRIVATE ${PROJECT_SOURCE_DIR}/solver/check/src ${MPFI_INCLUDE_DIR})
target_link_libraries(check_machine_tests PRIVATE ${MPFI_LIBRARY} PkgConfig::MPFR PkgConfig::CHECK_TESTS_GMP
                      nlohmann_json::nlohmann_json Catch2::Catch2)
target_compile_options(check_machine_tests PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math
                       -fno-finite-math-only -fno-math-errno $<$<BOOL:${DEXCUBE_FMA}>:-mfma -mavx2>)
catch_discover_tests(check_machine_tests TEST_PREFIX "check/")

# ---- the rule of issue 21: every certified result replayable ------------------
# The same command with --certificate writes a certificate that dexcube-check
# accepts, over a corpus: the robustness benchmark's problems, random tilted
# custom machines, Deltas and joint limits, for solve, verify and pave
# (tests/check/certificate_corpus.cpp). Label "corpus": ctest -L corpus.
add_executable(certificate_corpus certificate_corpus.cpp)
target_include_directories(certificate_corpus PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(certificate_corpus PRIVATE dexcube::models dexcube::solver nlohmann_json::nlohmann_json)
foreach(family robustness tilted delta limits tolerances optimize)
  file(MAKE_DIRECTORY ${CERT_DIR}/corpus-${family})
  add_test(NAME check/corpus/${family}
    COMMAND certificate_corpus $<TARGET_FILE:dexcube> $<TARGET_FILE:dexcube-check> ${CERT_DIR}/corpus-${family} ${family})
  set_tests_properties(check/corpus/${family} PROPERTIES LABELS corpus TIMEOUT 600
    PASS_REGULAR_EXPRESSION "[1-9][0-9]* certificates replayed, 0 invalid, 0 refused")
endforeach()

# ---- tolerances (issue 21): the robust cube over the parameter box -------------
# A solve with tolerances writes the robust search's pieces (replayed for
# every machine of the box), the box in claims.tolerances and the machine
# whose bound is edge_upper in evidence.upper.machine (docs/certificate.md).
certificate_case(orthoglide_tolerance solve ${SCN}/orthoglide.toml "--set" "mechanism.leg_length=1 ± 0.001")
certificate_case(uranesx_tolerance solve ${SCN}/uranesx.toml "--set" "mechanism.base_radius=7/13 ± 0.0001"
                 "--set" "mechanism.platform_radius=3/26+-0.0001" "--set" "mechanism.leg_length=1 +- 0.0001")
certificate_case(custom_angles_tolerance solve ${PROJECT_SOURCE_DIR}/tests/scenarios/data/custom-angles.toml
                 "--set" "mechanism.leg[0].elevation=10 ± 0.5")
add_test(NAME check/summary/tolerance_box
  COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${CERT_DIR}/orthoglide_tolerance.json -DSTATUS=0
          "-DMESSAGE=valid: largest cube: edge 0[.]64[0-9]+ proven inside W for every machine of the box leg_length = 1 ± 0[.]001 by [0-9]+ pieces; edge_upper 0[.]64[0-9]+ for every centre [(]the bound of the machine leg_length = 0[.]999 of the box[)]"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
set_tests_properties(check/summary/tolerance_box PROPERTIES FIXTURES_REQUIRED cert_orthoglide_tolerance TIMEOUT 300)
tamper_case(tolerance_claim_widened orthoglide_tolerance tolerance_claim_widened 1
            "invalid: claims.tolerances\\[0\\].upper: 1.002 is not the upper end of problem.mechanism.leg_length")
tamper_case(tolerance_member_outside orthoglide_tolerance member_outside_box 1
            "invalid: evidence.upper.machine.parameters\\[0\\].value: 0.998 lies outside problem.mechanism.leg_length = 1 ± 0.001")
tamper_case(tolerance_narrowed orthoglide_tolerance tolerance_narrowed 1
            "invalid: evidence.upper.machine.parameters\\[0\\].value: 0.999 lies outside problem.mechanism.leg_length = 1 ± 0.0005")
tamper_case(tolerance_widened orthoglide_tolerance tolerance_widened 1
            "invalid: evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(tolerance_dropped orthoglide_tolerance tolerance_dropped 2
            "unreadable: claims.tolerances: not a key this checker replays")
tamper_case(tolerance_cube_leaf_removed orthoglide_tolerance cube_leaf_removed 1
            "invalid: evidence.lower.inside: do not tile the cube")
tamper_case(tolerance_edge_raised_ulp orthoglide_tolerance edge_raised_ulp 1
            "invalid: evidence.lower.cube: does not contain the claimed cube")
tamper_case(tolerance_edge_upper_lowered uranesx_tolerance edge_upper_lowered 1 "exceeds claims.edge_upper / 2")
tamper_case(tolerance_uranesx_edge_raised uranesx_tolerance edge_raised 1
            "invalid: evidence.lower.cube: does not contain the claimed cube")
tamper_case(tolerance_psi_narrowed orthoglide_tolerance psi_narrowed 1 "evidence.lower.inside\\[[0-9]+\\]: not proven inside W")
# The bound's machine replaced by every machine of the box: the corner's
# proofs do not hold for the longer legs.
tamper_case(tolerance_upper_every orthoglide_tolerance upper_machine_every 1 "invalid: evidence.upper")

# ---- verify and pave with tolerances: every machine of the parameter box ------
# A verify's verdict and a pave's inner and outer boxes hold for every
# machine within tolerance (the interval model's); the certificate carries
# the box in claims.tolerances and the checker replays the pieces over its
# family (docs/certificate.md, "Verify and pave with tolerances").
set(TOL_L "--set" "mechanism.leg_length=1 ± 0.001")
# The paper cube (edge 0.64; the robust solve certifies 0.6422): inside for
# every machine of 1 ± 0.001, not for every one of 1 ± 0.05.
certificate_case(verify_tolerance_inside verify ${SCN}/orthoglide.toml ${PAPER_CUBE} ${TOL_L})
certificate_case(verify_tolerance_outside verify ${SCN}/orthoglide.toml --center 3,3,3 --edge 0.5 ${TOL_L})
certificate_case(verify_tolerance_not_inside verify ${SCN}/orthoglide.toml --set "criteria.psi=[0.5,1.5]"
                 ${PAPER_CUBE} ${TOL_L})
certificate_case(pave_tolerance pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.05 ${TOL_L})
add_test(NAME check/summary/verify_tolerance_box
  COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${CERT_DIR}/verify_tolerance_inside.json -DSTATUS=0
          "-DMESSAGE=valid: verify: inside, [0-9]+ pieces proven inside W, for every machine of the box leg_length = 1 ± 0[.]001"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
set_tests_properties(check/summary/verify_tolerance_box PROPERTIES FIXTURES_REQUIRED cert_verify_tolerance_inside TIMEOUT 300)
add_test(NAME check/summary/verify_tolerance_not_inside
  COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${CERT_DIR}/verify_tolerance_not_inside.json -DSTATUS=0
          "-DMESSAGE=valid: verify: not_inside, the witness is proven outside W, for every machine of the box"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
set_tests_properties(check/summary/verify_tolerance_not_inside PROPERTIES FIXTURES_REQUIRED cert_verify_tolerance_not_inside TIMEOUT 300)
add_test(NAME check/summary/pave_tolerance_box
  COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:dexcube-check> -DCERT=${CERT_DIR}/pave_tolerance.json -DSTATUS=0
          "-DMESSAGE=valid: pave: inner volume >= [0-9.]+ [(][1-9][0-9]* boxes inside W[)], outer volume >= [0-9.]+ [(][1-9][0-9]* boxes outside W[)].*, for every machine of the box leg_length = 1 ± 0[.]001"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check.cmake)
set_tests_properties(check/summary/pave_tolerance_box PROPERTIES FIXTURES_REQUIRED cert_pave_tolerance TIMEOUT 300)
# The box widened in the claim alone, or in the problem and the claim alike.
tamper_case(verify_tolerance_claim_widened verify_tolerance_inside tolerance_claim_widened 1
            "invalid: claims.tolerances\\[0\\].upper: 1.002 is not the upper end of problem.mechanism.leg_length")
tamper_case(verify_tolerance_widened verify_tolerance_inside tolerance_widened_alike 1
            "invalid: evidence.inside\\[[0-9]+\\]: not proven inside W")
tamper_case(verify_tolerance_outside_widened verify_tolerance_outside tolerance_claim_widened 1
            "invalid: claims.tolerances\\[0\\].upper: 1.002 is not the upper end")
tamper_case(verify_tolerance_dropped verify_tolerance_inside tolerance_dropped 2
            "unreadable: claims.tolerances: not a key this checker replays")
tamper_case(verify_tolerance_leaf_removed verify_tolerance_inside verify_leaf_removed 1
            "evidence.inside: do not tile the cube")
tamper_case(verify_tolerance_leaf_moved_ulp verify_tolerance_inside verify_leaf_moved_ulp 1
            "evidence.inside: do not tile the cube")
tamper_case(verify_tolerance_verdict_flipped verify_tolerance_inside verify_verdict_flipped 1
            "evidence.outside\\[[0-9]+\\]: not proven outside W")
tamper_case(verify_tolerance_witness_to_centre verify_tolerance_not_inside witness_to_centre 1
            "the witness is not proven outside W")
tamper_case(pave_tolerance_claim_widened pave_tolerance tolerance_claim_widened 1
            "invalid: claims.tolerances\\[0\\].upper: 1.002 is not the upper end of problem.mechanism.leg_length")
tamper_case(pave_tolerance_widened pave_tolerance tolerance_widened_alike 1
            "invalid: evidence.(inner|outer)\\[[0-9]+\\]: not proven (inside|outside) W")
tamper_case(pave_tolerance_dropped pave_tolerance tolerance_dropped 2
            "unreadable: claims.tolerances: not a key this checker replays")
tamper_case(pave_tolerance_leaf_dropped pave_tolerance tree_leaf_dropped 1
            "evidence.tree: the tree is (not complete|complete after)")
tamper_case(pave_tolerance_verdict_changed pave_tolerance tree_verdict_changed 1
            "evidence.inner\\[[0-9]+\\]: not proven inside W")
tamper_case(pave_tolerance_inner_called_outer pave_tolerance inner_box_called_outer 1
            "evidence.outer\\[[0-9]+\\]: not proven outside W")
tamper_case(pave_tolerance_region_moved_ulp pave_tolerance pave_region_moved_ulp 1
            "evidence.region: does not contain problem.task.region")
