# Scenario loader unit tests, and the dexcube command end to end.

add_executable(scenarios_tests
  ${PROJECT_SOURCE_DIR}/tests/main.cpp
  scenario_test.cpp
  tolerance_test.cpp
  units_test.cpp
  robust_cube_test.cpp
  result_codec_test.cpp
  optimize_test.cpp
  literal_agreement_test.cpp
  output_format_test.cpp
)
target_link_libraries(scenarios_tests PRIVATE dexcube::scenarios dexcube::exact dexcube::rational Catch2::Catch2 PkgConfig::MPFR dexcube_warnings)
target_include_directories(scenarios_tests PRIVATE ${PROJECT_SOURCE_DIR}/scenarios/src)
target_compile_definitions(scenarios_tests PRIVATE
  DEXCUBE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  DEXCUBE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DEXCUBE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
catch_discover_tests(scenarios_tests TEST_PREFIX "scenarios/")

# One CTest case per command line (as nlopt does), checked by run_cli.cmake.
#   dexcube_cli_test(NAME [STATUS n] [STDERR regex] [STDOUT regex] [NOT_STDOUT regex]
#                    [JSON] [STDOUT_JSON] [NO_OUTPUT] [CHECKS check...]
#                    [MAX_SECONDS s] ARGS arg...)
# JSON adds --json FILE and reads FILE back; STDOUT_JSON reads the JSON
# from standard output (the ARGS say --json -); NO_OUTPUT adds --json FILE
# and requires that FILE is not created.
set(DEXCUBE_CLI_DIR ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${DEXCUBE_CLI_DIR})
set(SCN ${PROJECT_SOURCE_DIR}/scenarios)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(dexcube_cli_test name)
  cmake_parse_arguments(T "JSON;STDOUT_JSON;NO_OUTPUT" "STATUS;STDERR;STDOUT;NOT_STDOUT;TIMEOUT;MAX_SECONDS" "CHECKS;ARGS"
                        ${ARGN})
  set(defs "")
  set(args ${T_ARGS})
  set(out ${DEXCUBE_CLI_DIR}/${name}.json)
  if(DEFINED T_STATUS)
    list(APPEND defs "-DEXPECT_STATUS=${T_STATUS}")
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${T_STDERR}")
  endif()
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DEXPECT_STDOUT=${T_STDOUT}")
  endif()
  if(DEFINED T_NOT_STDOUT)
    list(APPEND defs "-DREJECT_STDOUT=${T_NOT_STDOUT}")
  endif()
  if(DEFINED T_MAX_SECONDS)
    list(APPEND defs "-DMAX_SECONDS=${T_MAX_SECONDS}")
  endif()
  if(T_JSON)
    list(APPEND defs "-DJSON=${out}")
    list(APPEND args --json ${out})
  elseif(T_STDOUT_JSON)
    list(APPEND defs "-DJSON=-")
  endif()
  if(T_NO_OUTPUT)
    list(APPEND defs "-DNO_OUTPUT=${out}")
    list(APPEND args --json ${out})
  endif()
  if(T_CHECKS)
    list(JOIN T_CHECKS "&&" checks)
    list(APPEND defs "-DCHECKS=${checks}")
  endif()
  add_test(NAME cli/${name}
    COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake
            -- $<TARGET_FILE:dexcube> ${args})
  if(NOT DEFINED T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(cli/${name} PROPERTIES LABELS cli TIMEOUT ${T_TIMEOUT})
endfunction()

# ---- shipped scenarios load ---------------------------------------------------
foreach(s orthoglide uranesx orthoglide-pave uranesx-sweep)
  dexcube_cli_test(check_${s} JSON
    ARGS check ${SCN}/${s}.toml
    CHECKS task==check "dexcube_version=~^[0-9]+[.][0-9]+" scenario.file=~${s}[.]toml$)
endforeach()

# check echoes the scenario as parsed: every key with its literal.
dexcube_cli_test(check_echo
  STDOUT "uranesx-sweep[.]toml: uranesx [(]2D, units: normalized[)], task sweep: ok\n.*  mechanism[.]base_radius = 7/13\n.*  sweep[.]points = [[]7/13, 153/260, 83/130, 179/260, 48/65[]]\n.*  task[.]accuracy = 1e-4\n"
  ARGS check ${SCN}/uranesx-sweep.toml --set task.accuracy=1e-4)

# ---- verify -------------------------------------------------------------------
# The paper's Orthoglide cube (edge 0.644 at 0.086, 0.086, 0.086, §4.4),
# slightly shrunk: proven inside by bisecting it (the default; --bisect is
# its explicit name).
dexcube_cli_test(verify_orthoglide_paper_cube JSON
  ARGS verify ${SCN}/orthoglide.toml --center 0.086,0.086,0.086 --edge 0.64 --bisect
  CHECKS task==verify verdict==inside method==prove_cube mechanism.name==orthoglide
         mechanism.dimension==3 center_literal.0==0.086 edge_literal==0.64 edge==0.64
         scenario.reference.edge==0.644 criteria.psi.0==0.5 "stats.verifications>0"
         "stats.inside_pieces>0" stats.outside_pieces==0 termination==converged)
dexcube_cli_test(verify_default_bisects JSON
  ARGS verify ${SCN}/orthoglide.toml --center 0.086,0.086,0.086 --edge 0.64
  CHECKS verdict==inside method==prove_cube "stats.verifications>1")
# One verification of the same cube may fail to decide, never say outside.
dexcube_cli_test(verify_orthoglide_paper_cube_single JSON
  ARGS verify ${SCN}/orthoglide.toml --center 0.086,0.086,0.086 --edge 0.64 --single
  CHECKS method==verify "verdict=~^(inside|unknown)$" stats.verifications==1)
dexcube_cli_test(error_single_and_bisect NO_OUTPUT STATUS 2 STDERR "--single"
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 0.1 --single --bisect)
# The same cube through preset = "custom" and `solve` (task.kind = verify).
dexcube_cli_test(solve_custom_orthoglide_cube JSON
  ARGS solve ${DATA}/custom-orthoglide.toml
  CHECKS task==verify mechanism.preset==custom verdict==inside)
# Edge 1.2 at the origin holds the dextrous origin and corners that are not
# dextrous: not inside, and not outside either (issue 10: the bisection used
# to call this outside).
dexcube_cli_test(verify_orthoglide_big_cube JSON
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 1.2 --single
  CHECKS "verdict=~^(not_inside|unknown)$")
dexcube_cli_test(verify_orthoglide_big_cube_bisect JSON
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 1.2 --bisect
  CHECKS verdict==not_inside "witness.point.0=~^-?[0-9]" termination==converged "stats.verifications<1000")
# The issue's example: psi in [0.5, 1.5], a cube around the isotropic origin
# that reaches past psi_max. The witness is a point of the cube whose thin
# box is proven outside, and its psi are shown.
dexcube_cli_test(verify_not_inside_witness JSON
  STDOUT "verdict: not_inside [(]proven: a point of the cube is not dextrous[)].*witness [(][-0-9.]+, [-0-9.]+, [-0-9.]+[)]: ψ₃ = 1[.][0-9]+ > ψmax = 1[.]5 [(]ψ = "
  ARGS verify ${SCN}/orthoglide.toml --set "criteria.psi=[0.5,1.5]" --center 0.06965,0.06965,0.06965
       --edge 0.4645
  CHECKS verdict==not_inside witness.thin_box_verdict==outside witness.in_cylinders==ON
         "witness.point.0>-0.163" "witness.point.0<0.303" "witness.point.2>-0.163"
         "witness.point.2<0.303" "witness.psi.2>1.5" stats.center_dextrous==ON "stats.outside_pieces>0")
# A cube wholly outside the workspace.
dexcube_cli_test(verify_orthoglide_far_cube JSON
  ARGS verify ${SCN}/orthoglide.toml --center 3,3,3 --edge 0.5
  CHECKS verdict==outside)
# The UraneSX is planar: a square, two coordinates.
dexcube_cli_test(verify_uranesx_square JSON
  ARGS verify ${SCN}/uranesx.toml --center -0.0178,-0.0045 --edge 0.4 --bisect
  CHECKS verdict==inside mechanism.dimension==2 mechanism.base_radius==7/13
         mechanism.platform_radius==3/26)
dexcube_cli_test(verify_json_stdout STDOUT_JSON STDERR "verdict: "
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 0.1 --json -
  CHECKS task==verify verdict==inside)

# ---- eval: one point (issue 10) ----------------------------------------------------
# The Orthoglide's isotropic point: A = B = L I, psi = (1, 1, 1), rho = -L.
dexcube_cli_test(eval_orthoglide_origin JSON
  STDOUT "thin box at the point: inside [(]proven.*ψ₁ ≤ ψ₂ ≤ ψ₃: 1[.]000000 ≤ 1[.]000000 ≤ 1[.]000000\n.*condition number ψ₃/ψ₁: 1[.]000000"
  ARGS eval ${SCN}/orthoglide.toml --at 0,0,0
  CHECKS task==eval verdict==inside in_cylinders==ON psi.0>0.999999 psi.2<1.000001 condition_number<1.000001
         det_a>0.999999 det_a<1.000001 det_b>0.999999 det_b<1.000001 rho.0<-0.999999 rho.0>-1.000001
         margin_psi_min>0.499999 margin_psi_max>0.999999 point_literal.0==0)
# The corner of the paper's cube that refutes it (docs/results.md): psi_3 > 2.
dexcube_cli_test(eval_paper_corner JSON
  ARGS eval ${SCN}/orthoglide.toml --at -0.236,-0.236,-0.236
  CHECKS verdict==outside in_cylinders==ON psi.2>2.0028 psi.2<2.0029 margin_psi_max<0 margin_psi_min>0.29
         condition_number>2.5)
# psi and det_a are null (CMake reads null as empty).
dexcube_cli_test(eval_outside_cylinders JSON STDOUT "in every leg cylinder: no"
  ARGS eval ${SCN}/orthoglide.toml --at 3,3,3
  CHECKS verdict==outside in_cylinders==OFF psi== det_a==)
dexcube_cli_test(eval_uranesx JSON
  ARGS eval ${SCN}/uranesx.toml --at 0.1,1/5
  CHECKS verdict==inside point_literal.1==1/5 psi.0>0.5508 psi.0<0.5509 "det_a>0" "det_b>0")
dexcube_cli_test(error_eval_planar_point NO_OUTPUT STATUS 2
  STDERR "uranesx[.]toml: --at: expected 2 coordinates X,Y for the planar uranesx, got 3"
  ARGS eval ${SCN}/uranesx.toml --at 0.1,0.2,0)
dexcube_cli_test(error_eval_bad_literal NO_OUTPUT STATUS 2
  STDERR "--at: expected a decimal or rational literal"
  ARGS eval ${SCN}/orthoglide.toml --at 0.1,x,0)
dexcube_cli_test(error_eval_no_point NO_OUTPUT STATUS 2 STDERR "--at.*(see 'dexcube help eval')"
  ARGS eval ${SCN}/orthoglide.toml)

# ---- pave ---------------------------------------------------------------------
dexcube_cli_test(pave_orthoglide JSON STDOUT "inner volume"
  ARGS pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.05 --threads 2
  CHECKS task==pave dimension==3 termination==converged "inner_volume>0.5"
         "boundary_volume>0" "inner_volume_enclosure.0>0" "boxes.inner>0" "boxes.boundary>0"
         "boxes.outer>0" "accuracy<0.05" "accuracy>0.049" stats.threads==2 "stats.verifications>0"
         "stats.seconds>0" scenario.task.accuracy==0.05 scenario.overrides.0==task.accuracy=0.05)
# The paver's settings reach it (peel 0: plain bisection, no forecast).
dexcube_cli_test(pave_settings JSON
  ARGS pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.05 --set task.peel=0 --set task.forecast=false
  CHECKS termination==converged settings.peel==0 settings.forecast==OFF settings.refresh_final==ON
         "stats.centre_evaluations>0" "stats.gradient_evaluations>0")
dexcube_cli_test(pave_uranesx JSON
  ARGS pave ${SCN}/uranesx.toml --set task.accuracy=0.05
  CHECKS task==pave dimension==2 "inner_area>0" "boundary_area>0" "inner_volume>0")
# A limit that strikes is exit status 3, with the valid bounds written
# (issue 10, item 4). At accuracy 0.0005 the paving takes far more than
# 0.5 s.
dexcube_cli_test(pave_time_limit JSON STATUS 3
  ARGS pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.0005 --time-limit 0.5
  STDOUT "unfinished volume +[0-9.e-]+ +[(]enclosure"
  CHECKS termination==time_limit scenario.task.time_limit==0.5 "inner_volume>0"
         "boxes.unfinished>0" "unfinished_volume>0" "unfinished_max_width>0.0005"
         "unfinished_volume_enclosure.1>0")
# Converged: nothing unfinished.
dexcube_cli_test(pave_converged_nothing_unfinished JSON
  ARGS pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.1
  CHECKS termination==converged boxes.unfinished==0 unfinished_volume==0)
dexcube_cli_test(pave_box_limit_status JSON STATUS 3 STDOUT "box_limit: .*[(]the budget task[.]max_boxes = 100 is spent[)]"
  ARGS pave ${SCN}/orthoglide-pave.toml --set task.max_boxes=100
  CHECKS termination==box_limit)
dexcube_cli_test(solve_box_limit_status JSON STATUS 3 STDOUT "box_limit: .*[(]the budget task[.]max_boxes = 100 is spent[)]"
  ARGS solve ${SCN}/orthoglide.toml --set task.max_boxes=100
  CHECKS termination==box_limit "edge>0.5" "edge_upper>0.64395")
dexcube_cli_test(sweep_box_limit_status JSON STATUS 3
  STDOUT "0[.]20 +0[.]738462 .* box_limit\n.*5 of 5 rows did not converge"
  ARGS solve ${SCN}/uranesx-sweep.toml --set task.max_boxes=50
  CHECKS rows.4.termination==box_limit)
dexcube_cli_test(sweep_converged_status JSON STATUS 0
  STDOUT "0[.]20 +0[.]738462 .* converged\n.*every row converged or is empty"
  ARGS solve ${SCN}/uranesx-sweep.toml
  CHECKS rows.4.termination==converged)
dexcube_cli_test(solve_pave JSON
  ARGS solve ${SCN}/orthoglide-pave.toml --set task.accuracy=0.1
  CHECKS task==pave termination==converged)
# The largest cube end to end (CMake reads JSON true/false as ON/OFF). The bounds are checked against the bracket
# [0.64395, 0.64396] proven at accuracy 1e-5 (docs/results.md): any correct
# run at accuracy 1e-3 has edge >= 0.64295 and edge_upper <= 0.64496.
dexcube_cli_test(solve_orthoglide JSON
  ARGS solve ${SCN}/orthoglide.toml
  CHECKS task==largest_cube method==certified certified==ON dimension==3 termination==converged
         edge>0.64295 edge<0.64396 edge_upper>0.64395 edge_upper<0.64496
         center.0>0.08 center.0<0.093 exact_cylinder_check.inside==ON
         reference.verdict=~bracket|above reference.applicable==ON)
# The exact check is a step of the solve, after the search: the summary and
# the JSON report the one result (the smallest clearance L² - d², 0.666769
# for the Orthoglide's cube, is in both).
dexcube_cli_test(solve_exact_step_orthoglide JSON
  ARGS solve ${SCN}/orthoglide.toml
  STDOUT "exact cylinder check [(]CGAL[)]: all 8 corners inside every leg cylinder, smallest clearance L² - d² = 0[.]66676[0-9]"
  CHECKS exact_cylinder_check.corners_checked==8 exact_cylinder_check.min_clearance>0.666765
         exact_cylinder_check.min_clearance<0.666775 exact_cylinder_check.machine==this)
dexcube_cli_test(solve_exact_step_uranesx_tolerance JSON
  ARGS solve ${SCN}/uranesx.toml "--set" "mechanism.base_radius=7/13 ± 0.0001"
  STDOUT "exact cylinder check [(]CGAL, at the nominal machine[)]: all 4 corners.*nominal.*exact cylinder check [(]CGAL[)]: all 4 corners"
  CHECKS exact_cylinder_check.corners_checked==4 exact_cylinder_check.machine==nominal
         nominal.exact_cylinder_check.machine==this)
dexcube_cli_test(solve_exact_step_units JSON
  ARGS solve ${SCN}/linear-delta.toml
  STDOUT "exact cylinder check [(]CGAL[)]: all 4 corners inside every leg cylinder, smallest clearance L² - d² = [0-9.]+ mm²\n"
  CHECKS exact_cylinder_check.corners_checked==4 mechanism.units==mm)
# A literal -0 is the real 0: the JSON echoes the literal as written and
# reports the number as 0, never -0.0.
dexcube_cli_test(eval_negative_zero_is_zero
  STDOUT "\"point\": .\n +0[.]0,\n +0[.]0\n +.,\n +\"point_literal\": .\n +\"-0\",\n +\"-0[.]0\""
  ARGS eval ${SCN}/uranesx.toml --at -0,-0.0 --json -)
dexcube_cli_test(solve_orthoglide_1e4 JSON
  ARGS solve ${SCN}/orthoglide.toml --set task.accuracy=1e-4 --threads 1
  CHECKS termination==converged edge>0.64385 edge_upper<0.64406 gap<0.0001)
dexcube_cli_test(solve_uranesx JSON
  ARGS solve ${SCN}/uranesx.toml
  CHECKS dimension==2 termination==converged edge>0.51848 edge<0.51950 edge_upper>0.51948
         edge_upper<0.52050 center.1>-0.002 center.1<0.002 joint_ranges.0.0<0)
dexcube_cli_test(solve_uranesx_sweep JSON
  ARGS solve ${SCN}/uranesx-sweep.toml
  CHECKS task==sweep rows.0.edge>0.51848 rows.0.edge_upper<0.52050 rows.0.paper_edge==0.51
         rows.0.paper_applicable==ON
         rows.4.edge>0.32306 rows.4.edge_upper<0.32507 rows.4.value_literal==48/65)
# A reference belongs to the problem it was given for (the file's own
# mechanism, criteria and region); when an override changes that problem it
# is reported as not applicable, with what differs (issue 10, item 2).
dexcube_cli_test(solve_reference_other_machine JSON
  STDOUT "paper: not applicable [(]mechanism[.]leg_length differs: 400 vs 1[)]"
  ARGS solve ${SCN}/orthoglide.toml --set mechanism.leg_length=400
  CHECKS reference.applicable==OFF "reference.verdict==not applicable (mechanism.leg_length differs: 400 vs 1)"
         "reference.differs.0==mechanism.leg_length differs: 400 vs 1")
# The same values written differently are the same problem (2 vs 2.0).
dexcube_cli_test(solve_reference_same_problem JSON
  STDOUT "paper: edge 0[.]644 [(]within the certified bracket[)]"
  ARGS solve ${SCN}/orthoglide.toml --set criteria.psi=[0.5,2] --set mechanism.units=mm
  CHECKS reference.applicable==ON reference.verdict=~bracket)
dexcube_cli_test(sweep_reference_other_region JSON
  STDOUT "paper: not applicable [(]task[.]region differs: .*vs unset[)]"
  ARGS solve ${SCN}/uranesx-sweep.toml "--set" "task.region=[[-0.3,0.3],[-0.3,0.3]]" --set "sweep.offsets=[0,0.05]"
       --set "sweep.paper=[0.51,0.47]" "--set" "sweep.paper_centers=[[-0.0178,-0.0045],[-0.0179,-0.0022]]"
  CHECKS rows.0.paper_applicable==OFF rows.1.paper_applicable==OFF rows.0.paper_edge==0.51
         "rows.1.paper_differs.0=~^task[.]region differs")
dexcube_cli_test(solve_empty_region JSON
  ARGS solve ${SCN}/orthoglide.toml --set "task.region=[[0.95,1],[0.95,1],[-0.05,0.05]]"
  CHECKS termination==empty edge==0)
dexcube_cli_test(solve_sampling JSON
  ARGS solve ${SCN}/orthoglide.toml --method sampling --samples 20000
  CHECKS method==sampling certified==OFF edge>0.5)
dexcube_cli_test(solve_bad_method NO_OUTPUT STATUS 2 STDERR "--method"
  ARGS solve ${SCN}/orthoglide.toml --method guess)

# ---- what the summaries say (issue 10, output details) ----------------------------
# A planar machine: "square" throughout ("[^x]cube": not in "dexcube"), psi ranges labelled, the planar
# strokes explained, the region the upper bound covers named, no -0.000000
# (the UraneSX's centre has y = -1e-17 or so).
dexcube_cli_test(summary_planar JSON
  STDOUT "certified square: centre [(]-0[.]013[0-9]+, 0[.]000000[)].*no square centred in [[]-0[.]576923, 0[.]788462[]] x [[]-0[.]633605, 0[.]633605[]] [(]the workspace bounds[)] has an edge above.*a planar stroke is the edge plus.*ψ over the square: ψ₁ ∈ [[]0[.]5000, [0-9.]+[]], ψ₂ ∈ [[][0-9.]+, [0-9.]+[]], ψ₃ ∈ "
  NOT_STDOUT "[^x]cube|-0[.]000000"
  ARGS solve ${SCN}/uranesx.toml
  CHECKS accuracy==0.001 accuracy_literal==0.001)
dexcube_cli_test(summary_sweep_no_negative_zero NOT_STDOUT "-0[.]000000"
  STDOUT "0[.]05 +0[.]588462 +[(]-0[.]016009, 0[.]000000[)]"
  ARGS solve ${SCN}/uranesx-sweep.toml)
dexcube_cli_test(summary_region NOT_STDOUT "workspace bounds"
  STDOUT "no cube centred in [[]0, 0[.]2[]] x [[]0, 0[.]2[]] x [[]0, 0[.]2[]] [(]task[.]region[)] has an edge above"
  ARGS solve ${SCN}/orthoglide.toml "--set" "task.region=[[0,0.2],[0,0.2],[0,0.2]]")
dexcube_cli_test(verify_planar_says_square STDOUT "every point of the square is dextrous" NOT_STDOUT "[^x]cube"
  ARGS verify ${SCN}/uranesx.toml --center 0,0 --edge 0.1)
# mechanism.name names a machine (a label: the reference still applies),
# mechanism.units follows every length.
dexcube_cli_test(summary_name_and_units JSON
  STDOUT "largest cube of Orthoglide v2 [(]3D, units: mm, psi dimensionless[)].*edge 0[.]6[0-9]+ mm\n.*has an edge above 0[.]6[0-9]+ mm .*paper: edge 0[.]644"
  ARGS solve ${SCN}/orthoglide.toml --set "mechanism.name='Orthoglide v2'" --set mechanism.units=mm
  CHECKS "mechanism.name==Orthoglide v2" "scenario.mechanism.name==Orthoglide v2" reference.applicable==ON)
dexcube_cli_test(custom_name JSON STDOUT "dexcube verify: my-machine [(]3D[)]"
  ARGS solve ${DATA}/custom-orthoglide.toml --set mechanism.name=my-machine
  CHECKS mechanism.name==my-machine mechanism.preset==custom)
dexcube_cli_test(error_name_empty NO_OUTPUT STATUS 2
  STDERR "custom-orthoglide[.]toml: --set mechanism[.]name: expected 1 to 40 printable characters"
  ARGS check ${DATA}/custom-orthoglide.toml "--set" "mechanism.name=''")
dexcube_cli_test(error_name_not_string NO_OUTPUT STATUS 2
  STDERR "--set mechanism[.]name: expected a string, got an integer"
  ARGS check ${DATA}/custom-orthoglide.toml --set mechanism.name=3)

# ---- bad input: status 2, one line naming file and key, no result file ------------
dexcube_cli_test(error_missing_file NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: [^:]*no-such[.]toml: cannot read the scenario: no such file"
  ARGS pave ${DATA}/no-such.toml)
dexcube_cli_test(error_bad_toml NO_OUTPUT STATUS 2
  STDERR "bad-syntax[.]toml: line 4, column [0-9]+: invalid TOML"
  ARGS pave ${DATA}/bad-syntax.toml)
dexcube_cli_test(error_misspelled_key NO_OUTPUT STATUS 2
  STDERR "misspelled[.]toml: mechanism[.]leg_lenght: unknown key; did you mean 'mechanism[.]leg_length'[?]"
  ARGS pave ${DATA}/misspelled.toml)
dexcube_cli_test(error_set_unknown_key NO_OUTPUT STATUS 2
  STDERR "orthoglide[.]toml: --set task[.]acuracy: unknown key; did you mean 'task[.]accuracy'"
  ARGS pave ${SCN}/orthoglide.toml --set task.acuracy=0.1)
dexcube_cli_test(error_set_psi_order NO_OUTPUT STATUS 2
  STDERR "--set criteria[.]psi: expected psi_min < psi_max, got .1[.]5, 0[.]5."
  ARGS pave ${SCN}/orthoglide.toml --set criteria.psi=[1.5,0.5])
dexcube_cli_test(error_set_accuracy NO_OUTPUT STATUS 2
  STDERR "--set task[.]accuracy: expected a number > 0, got 0"
  ARGS pave ${SCN}/orthoglide.toml --set task.accuracy=0)
dexcube_cli_test(error_set_preset NO_OUTPUT STATUS 2
  STDERR "--set mechanism[.]preset: unknown value \"hexapod\""
  ARGS pave ${SCN}/orthoglide.toml --set mechanism.preset=hexapod)
dexcube_cli_test(error_set_syntax NO_OUTPUT STATUS 2
  STDERR "--set criteria[.]psi: cannot read"
  ARGS pave ${SCN}/orthoglide.toml --set criteria.psi=[0.5,)
dexcube_cli_test(error_set_peel NO_OUTPUT STATUS 2
  STDERR "--set task[.]peel: expected an integer from 0 to 8, got 9"
  ARGS pave ${SCN}/orthoglide-pave.toml --set task.peel=9)
dexcube_cli_test(error_set_forecast NO_OUTPUT STATUS 2
  STDERR "--set task[.]forecast: expected true or false, got an integer"
  ARGS pave ${SCN}/orthoglide-pave.toml --set task.forecast=1)
dexcube_cli_test(error_set_no_equals NO_OUTPUT STATUS 2
  STDERR "--set task[.]accuracy: expected KEY=VALUE"
  ARGS pave ${SCN}/orthoglide.toml --set task.accuracy)
dexcube_cli_test(error_planar_center NO_OUTPUT STATUS 2
  STDERR "uranesx[.]toml: --center: expected 2 coordinates [(]x, y[)] for the planar uranesx, got 3"
  ARGS verify ${SCN}/uranesx.toml --center 0,0,0 --edge 0.1)
dexcube_cli_test(error_bad_edge NO_OUTPUT STATUS 2
  STDERR "--edge: expected a decimal or rational literal"
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 1/0)
dexcube_cli_test(error_missing_edge NO_OUTPUT STATUS 2
  STDERR "orthoglide[.]toml: task[.]edge: missing"
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0)
dexcube_cli_test(error_threads NO_OUTPUT STATUS 2
  STDERR "--threads: expected 0 [(]all cores[)] to [0-9]+, got -3"
  ARGS pave ${SCN}/orthoglide.toml --threads -3)
dexcube_cli_test(error_unknown_command STATUS 2 STDERR "unknown command 'pavee'"
  ARGS pavee ${SCN}/orthoglide.toml)
dexcube_cli_test(error_unknown_option STATUS 2 STDERR "^dexcube: error: .*--frobnicate"
  ARGS pave ${SCN}/orthoglide.toml --frobnicate)
dexcube_cli_test(error_unwritable_output STATUS 2 STDERR "cannot create the result file"
  ARGS pave ${SCN}/orthoglide.toml --json ${DEXCUBE_CLI_DIR}/no-such-dir/out.json)

# ---- the command line: help, version, suggestions (issue 10) ----------------------
dexcube_cli_test(cli_version STDOUT "^dexcube [0-9]+[.][0-9]+[.][0-9]+\n$" ARGS --version)
# Per-command help: usage, one line per option, exit statuses, and no
# validator artefacts such as "nlopt|ipopt:{nlopt,ipopt}".
dexcube_cli_test(cli_help_solve
  STDOUT "^usage: dexcube solve SCENARIO [[]OPTIONS[]]\n[^{]*\n  --local nlopt[|]ipopt +Local solver[^{]*\n  --samples N +[^{]*Exit status: 0 [^{]*3 stopped by[^{]*$"
  ARGS help solve)
dexcube_cli_test(cli_solve_dash_help STDOUT "^usage: dexcube solve SCENARIO.*--csv FILE +Sweep"
  ARGS solve --help)
dexcube_cli_test(cli_help_pave_has_no_figure_accuracy STDOUT "^usage: dexcube pave ([^-]|-[^-]|--[^f])*--boxes([^-]|-[^-]|--[^f])*$"
  ARGS help pave)
# Exit status 3 names every limit that stops a run, task.max_memory too
# (pave, and the figure paving of solve, stop at it with memory_limit).
foreach(cmd pave solve)
  dexcube_cli_test(cli_help_${cmd}_exit_3_names_max_memory
    STDOUT "3 stopped by task[.]time_limit, task[.]max_boxes,[ \n]+task[.]max_memory"
    ARGS help ${cmd})
endforeach()
dexcube_cli_test(cli_help_top_exit_3_names_max_memory
  STDOUT "3 stopped by task[.]time_limit, task[.]max_boxes,[ \n]+task[.]max_memory" ARGS --help)
dexcube_cli_test(pave_memory_limit_exit_3 STATUS 3 STDOUT "memory_limit: .*task[.]max_memory = 3000000 bytes is spent"
  ARGS pave ${SCN}/orthoglide-pave.toml --quiet --set task.max_memory=3000000)
# eval and check exit with 1 when their JSON or standard output cannot be
# written, and say so.
foreach(cmd eval check)
  dexcube_cli_test(cli_help_${cmd}_exit_1 STDOUT "Exit status: 0 [^\n]*, 1 a failure [(]writing the JSON or\n?[ ]?standard output[)]"
    ARGS help ${cmd})
endforeach()
dexcube_cli_test(eval_unwritable_json_exit_1 STATUS 1 STDERR "cannot write"
  ARGS eval ${SCN}/uranesx.toml --at 0,0 --json /dev/full)
dexcube_cli_test(check_unwritable_json_exit_1 STATUS 1 STDERR "cannot write"
  ARGS check ${SCN}/uranesx.toml --json /dev/full)
dexcube_cli_test(cli_help_top STDOUT "^usage: dexcube [[]--quiet[]] [^\n]*COMMAND.*\n  solve +Run the scenario's task.*help COMMAND"
  ARGS --help)
dexcube_cli_test(error_no_command STATUS 2 STDERR "^dexcube: error: no command; expected verify.*see 'dexcube help'" ARGS)
dexcube_cli_test(error_command_did_you_mean STATUS 2
  STDERR "unknown command 'solv'; did you mean 'solve'[?] .*see 'dexcube help'"
  ARGS solv ${SCN}/orthoglide.toml)
dexcube_cli_test(error_help_unknown_command STATUS 2 STDERR "help: no command 'sovle'; did you mean 'solve'"
  ARGS help sovle)
dexcube_cli_test(error_option_did_you_mean NO_OUTPUT STATUS 2
  STDERR "unknown option '--thread' for solve; did you mean '--threads'[?] [(]see 'dexcube help solve'[)]"
  ARGS solve ${SCN}/orthoglide.toml --thread 2)
dexcube_cli_test(error_value_did_you_mean NO_OUTPUT STATUS 2
  STDERR "--method: unknown value 'sampl'; expected certified or sampling [(]did you mean 'sampling'[?][)] [(]see 'dexcube help solve'"
  ARGS solve ${SCN}/orthoglide.toml --method sampl)
dexcube_cli_test(error_cli11_names_help NO_OUTPUT STATUS 2 STDERR "--single.*[(]see 'dexcube help verify'[)]"
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 0.1 --single --bisect)
dexcube_cli_test(error_extra_argument NO_OUTPUT STATUS 2 STDERR "unexpected argument 'again[.]toml'"
  ARGS solve ${SCN}/orthoglide.toml again.toml)
# Options that would do nothing are errors naming the option.
dexcube_cli_test(error_samples_without_sampling NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: --samples: only --method sampling"
  ARGS solve ${SCN}/orthoglide.toml --samples 1000)
dexcube_cli_test(error_pattern_without_sampling NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: --pattern: only --method sampling"
  ARGS solve ${SCN}/orthoglide.toml --pattern grid)
dexcube_cli_test(error_samples_not_positive NO_OUTPUT STATUS 2
  STDERR "--samples: expected an integer > 0, got -3 [(]"
  ARGS solve ${SCN}/orthoglide.toml --method sampling --samples -3)
dexcube_cli_test(error_figure_accuracy_on_pave NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: --figure-accuracy: pave draws the boxes it proves"
  ARGS pave ${SCN}/orthoglide.toml --figure-accuracy 0.1)
dexcube_cli_test(error_figure_accuracy_without_figure NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: --figure-accuracy: no figure asked for"
  ARGS solve ${SCN}/orthoglide.toml --figure-accuracy 0.1)
dexcube_cli_test(error_csv_not_sweep NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: --csv: only a sweep .*task[.]kind is \"largest_cube\""
  ARGS solve ${SCN}/orthoglide.toml --csv ${DEXCUBE_CLI_DIR}/not-a-sweep.csv)
dexcube_cli_test(error_local_with_sampling NO_OUTPUT STATUS 2 STDERR "^dexcube: error: --local: "
  ARGS solve ${SCN}/orthoglide.toml --method sampling --local ipopt)
dexcube_cli_test(error_empty_json STATUS 2 STDERR "^dexcube: error: --json: empty value"
  ARGS solve ${SCN}/orthoglide.toml --json @EMPTY@)
dexcube_cli_test(error_empty_time_limit NO_OUTPUT STATUS 2 STDERR "^dexcube: error: --time-limit: empty value"
  ARGS solve ${SCN}/orthoglide.toml --time-limit @EMPTY@)

# ---- every limit holds everywhere (issue 14) ------------------------------------
# The figure paving after a solve obeys the time limit (at 0.001 it takes
# minutes; the solve itself about a second): exit 3, said in the JSON.
dexcube_cli_test(solve_figure_paving_time_limit JSON STATUS 3 TIMEOUT 40
  STDOUT "figures: the paving stopped [(]time_limit[)]"
  ARGS solve ${SCN}/orthoglide.toml --svg ${DEXCUBE_CLI_DIR}/figure_time_limit.svg --figure-accuracy 0.001
       --time-limit 4
  CHECKS figure_paving.termination==time_limit "stats.seconds<4.5")
# The refinement around the cube obeys task.max_memory too: 21 MB lets the
# figure's paving at 0.02 finish (about 20 MB of boxes) but not the boxes
# near the cube at 0.005, each refinement given an equal share of the rest.
dexcube_cli_test(solve_figure_refinement_memory_limit JSON STATUS 3
  STDOUT "figures: that refinement stopped [(]memory_limit[)]: [0-9]+ boxes near the cube are left unfinished"
  ARGS solve ${SCN}/orthoglide.toml --svg ${DEXCUBE_CLI_DIR}/figure_refinement_memory.svg --set task.max_memory=21000000
  CHECKS termination==converged figure_paving.termination==memory_limit figure_paving.accuracy_near_cube==0.005)
# The robust solve's figure paving is reported the same way: a limit that
# stops it is exit status 3 and figure_paving says so (it was dropped).
dexcube_cli_test(solve_robust_figure_memory_limit JSON STATUS 3
  STDOUT "figures: the paving stopped [(]memory_limit[)]"
  ARGS solve ${SCN}/orthoglide.toml --set "mechanism.leg_length=1 ± 0.001" --svg ${DEXCUBE_CLI_DIR}/robust_figure_memory.svg
       --set task.max_memory=21000000
  CHECKS termination==converged figure_paving.termination==memory_limit figure_paving.accuracy==0.02)
# Sampling checks the clock between chunks (20 million samples take far
# longer than 2 s here).
# (1e-12 s is under the clock's tick: the limit has passed after the first
# chunk of 65536 samples, whatever the machine's speed; a limit of seconds
# tested the speed of the evaluation, which now does 20 million in under 2 s.)
dexcube_cli_test(solve_sampling_time_limit JSON STATUS 3 TIMEOUT 40
  STDOUT "time_limit: stopped by task[.]time_limit = 1e-12 s after 65536 of 20000000 samples"
  ARGS solve ${SCN}/orthoglide.toml --method sampling --samples 20000000 --time-limit 1e-12
  CHECKS termination==time_limit samples.evaluated==65536 samples.requested==20000000)
# Memory has its own limit, a termination of its own.
dexcube_cli_test(pave_memory_limit JSON STATUS 3 TIMEOUT 60
  STDOUT "memory_limit: .*[(]the budget task[.]max_memory = 2097152 bytes is spent"
  ARGS pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.002 --set task.max_memory=2097152
  CHECKS termination==memory_limit "boxes.unfinished>0" scenario.task.max_memory==2097152)

# No upper bound proven yet (stopped at once): edge_upper is the string
# "inf", never null (issue 14). 1e-12 s is under the clock's tick, so the
# limit has passed at the search's first check, whatever the machine.
dexcube_cli_test(solve_edge_upper_infinite JSON STATUS 3
  ARGS solve ${SCN}/uranesx.toml --time-limit 1e-12
  CHECKS termination==time_limit edge_upper==inf gap==inf)

# ---- Ctrl-C: the first signal stops like a limit, the second kills (issue 10) --
function(dexcube_interrupt_test name signal count)
  add_test(NAME cli/${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh ${signal} ${count} 1.5 ${DEXCUBE_CLI_DIR}/${name}.json
            -- $<TARGET_FILE:dexcube> ${ARGN})
  set_tests_properties(cli/${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()
# Each run takes far longer than 1.5 s without the signal (pave: minutes at
# accuracy 0.0005; solve: accuracy 1e-8 is not reached in 3 s).
dexcube_interrupt_test(interrupt_pave INT 1 pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.0005)
dexcube_interrupt_test(interrupt_solve TERM 1 solve ${SCN}/orthoglide.toml --set task.accuracy=1e-8)
dexcube_interrupt_test(interrupt_sweep HUP 1 solve ${SCN}/orthoglide.toml --set task.accuracy=1e-8
  --set task.kind=sweep "--set" "sweep={parameter = 'mechanism.leg_length', values = [1, 1.1]}")
# verify's bisection under a tolerance never decides (time_limits.cmake).
dexcube_interrupt_test(interrupt_verify INT 1 verify ${SCN}/orthoglide.toml
  --center 0.086273015,0.086273015,0.086273015 --edge 0.6439 "--set" "mechanism.leg_length=1+-0.001"
  "--set" "task.max_boxes=1000000000")
# --boxes makes writing the result take seconds: the second signal comes
# while the first is being honoured.
dexcube_interrupt_test(interrupt_twice_pave INT 2 pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.0005 --boxes)

# Outputs never destroy what a path names, and are checked before the run
# (issue 14): links, devices, one file named twice, the input, directories.
add_test(NAME cli/outputs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/outputs.sh ${DEXCUBE_CLI_DIR}/outputs ${SCN} -- $<TARGET_FILE:dexcube>)
set_tests_properties(cli/outputs PROPERTIES LABELS cli TIMEOUT 120)
# Outputs that cannot be written fail plainly (issue 18): FIFOs without a
# reader, pipes whose reader exited, lost standard output, read-only and
# other users' files, names up to NAME_MAX, out of memory.
add_test(NAME cli/output_streams
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_streams.sh ${DEXCUBE_CLI_DIR}/output_streams ${SCN} -- $<TARGET_FILE:dexcube>)
set_tests_properties(cli/output_streams PROPERTIES LABELS cli TIMEOUT 180)

# On a terminal the progress line is drawn and cleared; --quiet silences it.
foreach(mode loud quiet)
  set(quiet_flag "")
  if(mode STREQUAL quiet)
    set(quiet_flag --quiet)
  endif()
  add_test(NAME cli/progress_${mode}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/progress.sh ${mode} -- $<TARGET_FILE:dexcube>
            pave ${SCN}/orthoglide-pave.toml --set task.accuracy=0.008 --threads 1 ${quiet_flag})
  set_tests_properties(cli/progress_${mode} PROPERTIES LABELS cli TIMEOUT 120 SKIP_RETURN_CODE 77)
endforeach()

# ---- a sweep row is the solve with the corresponding --set (issue 10) ---------
# One case per parameter a sweep accepts (sweep.parameter), each with rows
# that must differ from each other; one thread, so both runs take the same
# path.
function(dexcube_sweep_equality_test name scenario)
  add_test(NAME cli/${name}
    COMMAND ${CMAKE_COMMAND} -DDISTINCT=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_equals_set.cmake
            -- $<TARGET_FILE:dexcube> ${scenario} --threads 1 ${ARGN})
  set_tests_properties(cli/${name} PROPERTIES LABELS cli TIMEOUT 300)
endfunction()
# The custom machine's default leg length, which its legs take (the bug:
# every row was the unswept solve, 0.643826).
dexcube_sweep_equality_test(sweep_equals_set_custom_leg_length ${DATA}/custom-sweep.toml)
dexcube_sweep_equality_test(sweep_equals_set_orthoglide_leg_length ${SCN}/orthoglide.toml
  --set task.kind=sweep "--set" "sweep={parameter = 'mechanism.leg_length', values = [0.9, 1.1]}")
dexcube_sweep_equality_test(sweep_equals_set_uranesx_base_radius ${SCN}/uranesx-sweep.toml
  "--set" "sweep.offsets=[0,0.1]" "--set" "sweep.paper=[0.51,0.42]"
  "--set" "sweep.paper_centers=[[-0.0178,-0.0045],[-0.0225,-0.0031]]")
dexcube_sweep_equality_test(sweep_equals_set_uranesx_platform_radius ${SCN}/uranesx.toml
  --set task.kind=sweep "--set" "sweep={parameter = 'mechanism.platform_radius', values = ['3/26', '1/10']}")
# Rows with tolerances: each is the robust solve with the same --set, and
# the sweep by offsets keeps the swept parameter's tolerance.
dexcube_sweep_equality_test(sweep_equals_set_robust ${SCN}/uranesx.toml
  "--set" "mechanism.platform_radius=3/26+-0.002" --set task.kind=sweep
  "--set" "sweep={parameter = 'mechanism.base_radius', offsets = [0, 0.1]}")
dexcube_sweep_equality_test(sweep_equals_set_robust_swept ${SCN}/uranesx.toml
  "--set" "mechanism.base_radius=7/13+-0.001" --set task.kind=sweep
  "--set" "sweep={parameter = 'mechanism.base_radius', offsets = [0, 0.1]}")
# ---- design maps: sweeps over several parameters (issue 13) -------------------
# Each grid point is the solve with one --set per parameter (the shipped map
# shrunk to 3 x 2 through --set on its axes; the Delta's arm and forearm).
set(SMALL_MAP ${SCN}/uranesx-map.toml "--set" "sweep.axes[0].offsets={from = 0, to = 0.2, steps = 3}"
    "--set" "sweep.axes[1].values=[0.9, 1.1]")
dexcube_sweep_equality_test(map_equals_set_uranesx ${SMALL_MAP})
dexcube_sweep_equality_test(map_equals_set_robust ${SMALL_MAP} "--set" "mechanism.platform_radius=3/26+-0.002")
dexcube_sweep_equality_test(map_equals_set_delta ${SCN}/delta.toml --set task.kind=sweep
  "--set" "sweep={axes = [{parameter = 'mechanism.arm_length', values = [0.33, 0.37]}, {parameter = 'mechanism.forearm_length', values = [0.75, 0.85]}]}")
# ---- the parameter table (issue 19): any parameter by its --set key path -----
# A criterion's bound (criteria.psi_min is criteria.psi[0] for --set), one
# leg of a custom machine, and a map over two legs' offsets: each point the
# solve with the same --set.
set(SKEWED ${PROJECT_SOURCE_DIR}/tests/check/data/custom-skewed.toml --set task.accuracy=0.01)
dexcube_sweep_equality_test(sweep_equals_set_psi_min ${SCN}/uranesx.toml
  --set task.kind=sweep "--set" "sweep={parameter = 'criteria.psi_min', values = [0.5, 0.55]}")
dexcube_sweep_equality_test(sweep_equals_set_custom_leg ${SKEWED}
  --set task.kind=sweep "--set" "sweep={parameter = 'mechanism.leg[0].length', values = [0.9, 1.0]}")
dexcube_sweep_equality_test(map_equals_set_custom_offsets ${SKEWED} --set task.kind=sweep
  "--set" "sweep={axes = [{parameter = 'mechanism.leg[0].offset[1]', values = [0, 0.05]}, {parameter = 'mechanism.leg[1].offset[0]', offsets = [0, 0.05]}]}")
# Rails given as angles: a map over two of them, each point the --set
# solve; a tolerance on one (every machine within it; the robust edge at
# most the nominal's, the corner machines' bound a theorem above it).
set(ANGLES ${DATA}/custom-angles.toml)
dexcube_sweep_equality_test(map_equals_set_rail_angles ${ANGLES} --set task.kind=sweep
  "--set" "sweep={axes = [{parameter = 'mechanism.leg[0].elevation', values = [5, 10]}, {parameter = 'mechanism.leg[1].azimuth', values = [85, 90]}]}")
dexcube_cli_test(rail_angle_tolerance JSON
  ARGS solve ${ANGLES} "--set" "mechanism.leg[0].elevation=10 ± 0.5"
  CHECKS robust.edge>0.5 robust.edge<0.708070 edge_upper>0.707)
dexcube_cli_test(error_direction_and_angles STATUS 2
  ARGS check ${ANGLES} "--set" "mechanism.leg[0].direction=[1, 0, 0]"
  STDERR "mechanism.leg.0..direction: give the direction or its azimuth and elevation, not both")
dexcube_cli_test(error_azimuth_alone STATUS 2
  ARGS check ${DATA}/custom-orthoglide.toml "--set" "mechanism.leg[0].azimuth=3"
  STDERR "mechanism.leg.0..direction: give the direction or its azimuth and elevation, not both")
# One actuator's stroke limit: the file's one row becomes three for the
# --set of limits.rho[0][1] (tightened to -0.5, the cube shrinks).
dexcube_sweep_equality_test(sweep_equals_set_rho_limit ${DATA}/orthoglide-limits.toml
  --set task.kind=sweep "--set" "sweep={parameter = 'limits.rho[0][1]', values = [-0.45, -0.5]}")
dexcube_cli_test(error_sweep_limit_rows STATUS 2
  ARGS check ${DATA}/orthoglide-limits.toml --set task.kind=sweep --set sweep.parameter=limits.rho "--set" "sweep.values=[1]"
  STDERR "vary one bound of one actuator, limits.rho.i..0. .its min. or limits.rho.i..1. .its max.")
# A psi range that leaves no dextrous point (a length in mm where m was
# meant, say) says which psi_i were seen: the search proves it empty.
dexcube_cli_test(empty_says_psi_seen JSON
  ARGS solve ${SCN}/uranesx.toml "--set" "criteria.psi=[500,2000]"
  STDOUT "sampled points inside the leg cylinders .double precision, not proven.: ψ₁ in .0[.][0-9]+, 0[.][0-9]+., .*against psi in .500, 2000."
  CHECKS termination==empty psi_seen.points>50 psi_seen.psi.0.0>0.1 psi_seen.psi.2.1<2)
dexcube_cli_test(check_lists_parameters JSON
  ARGS check ${SKEWED}
  STDOUT "parameters = .mechanism.leg_length, mechanism.leg.0..offset.0., mechanism.leg.0..offset.1., mechanism.leg.0..offset.2., mechanism.leg.0..length,"
  CHECKS parameters.4.symbol==L1 parameters.1.values==any parameters.13.name==criteria.psi_min
         parameters.13.key==criteria.psi[0] parameters.13.machine==OFF parameters.14.quantity==psi)
dexcube_cli_test(sweep_psi_max_rows JSON
  ARGS solve ${SCN}/uranesx.toml --set task.kind=sweep --set sweep.parameter=criteria.psi_max "--set" "sweep.values=[1.5, 2]"
  CHECKS parameter==criteria.psi_max rows.0.termination==empty rows.1.edge>0.519 rows.1.edge<0.52)
dexcube_cli_test(set_psi_max_alias JSON
  ARGS solve ${SCN}/uranesx.toml --set criteria.psi_max=3
  CHECKS scenario.criteria.psi.1==3 edge>0.519 edge<0.52)
dexcube_cli_test(error_set_psi_max_alias STATUS 2
  ARGS check ${SCN}/uranesx.toml --set criteria.psi_max=0.4
  STDERR "--set criteria.psi_max: expected psi_min < psi_max, got .0.5, 0.4.")
dexcube_cli_test(error_sweep_unknown_parameter STATUS 2
  ARGS check ${SCN}/uranesx.toml --set task.kind=sweep --set sweep.parameter=mechanism.lge_length "--set" "sweep.values=[1]"
  STDERR "unknown parameter .mechanism.lge_length.; expected .mechanism.leg_length., .mechanism.base_radius., .mechanism.platform_radius., .criteria.psi_min. or .criteria.psi_max. [(]did you mean .mechanism.leg_length.[?][)]")
dexcube_cli_test(error_sweep_direction STATUS 2
  ARGS check ${SKEWED} --set task.kind=sweep "--set" "sweep.parameter=mechanism.leg[0].direction[0]" "--set" "sweep.values=[1]"
  STDERR "a leg's direction is a unit vector, not a number")
dexcube_cli_test(error_sweep_psi_tolerance STATUS 2
  ARGS check ${SCN}/uranesx.toml --set task.kind=sweep --set sweep.parameter=criteria.psi_max "--set" "sweep.values=['2 ± 0.1']"
  STDERR "sweep.values")
# optimize varies the machine: a Delta's forearm (with a region below the
# base), not a criterion, not a custom machine's shared leg_length. The
# bracket's upper end is a theorem (f = 0.8 has a cube of 0.3538).
dexcube_cli_test(optimize_delta_forearm JSON TIMEOUT 300
  ARGS solve ${SCN}/delta.toml --set task.kind=optimize --set optimize.parameter=mechanism.forearm_length
       "--set" "optimize.values=[0.79, 0.81]" "--set" "task.region=[[-0.5,0.5],[-0.5,0.5],[-1.1,-0.3]]"
       --set task.accuracy=0.02
  CHECKS termination==converged edge_upper>0.3538 edge>0.33)
dexcube_cli_test(error_optimize_delta_no_region STATUS 2
  ARGS check ${SCN}/delta.toml --set task.kind=optimize --set optimize.parameter=mechanism.arm_length "--set" "optimize.values=[0.34, 0.36]"
  STDERR "task.region: missing; optimizing a Delta needs a region below the base plane")
dexcube_cli_test(error_optimize_criterion STATUS 2
  ARGS check ${SCN}/uranesx-optimize.toml --set optimize.parameter=criteria.psi_max
  STDERR "optimize.parameter: criteria.psi_max is not a parameter of the machine")
dexcube_cli_test(error_optimize_custom_shared_length STATUS 2
  ARGS check ${SKEWED} --set task.kind=optimize "--set" "optimize={parameter = 'mechanism.leg_length', values = [0.9, 1.1]}"
  STDERR "a custom machine's legs copy mechanism.leg_length when read")
# The table, JSON and exact range points: R = 7/13 + {0, 0.1, 0.2}, grid
# order with the last axis fastest, the grid's optimum proven.
dexcube_cli_test(map_uranesx JSON
  ARGS solve ${SMALL_MAP}
  STDOUT "base_radius leg_length.*every point converged or is empty"
  CHECKS shape.0==3 shape.1==2 parameters.1==mechanism.leg_length stats.points==6 stats.points_run==6
         rows.3.value_literals.0==83/130 rows.3.given_literals.0==0.1 rows.3.value_literals.1==1.1
         rows.3.index.0==1 rows.3.index.1==1 rows.0.termination==converged not_converged==0
         best.point==3 best.proven_optimum==ON best.edge>0.52 best.edge<0.522)
# Paper values for a map, one per point in grid order: each point's own.
dexcube_cli_test(map_paper JSON
  ARGS solve ${SMALL_MAP} "--set" "sweep.paper=[0.4, 0.3, 0.3, 0.5, 0.2, 0.4]"
  CHECKS rows.3.paper_edge==0.5 rows.3.paper_applicable==ON rows.4.paper_edge==0.2 termination==complete)
# A budget that stops every point: exit status 3, each point's termination
# shown and counted.
dexcube_cli_test(map_box_limit JSON STATUS 3
  ARGS solve ${SMALL_MAP} --set task.max_boxes=3
  STDOUT "6 of 6 points did not converge"
  CHECKS not_converged==6 rows.5.termination==box_limit)
# The heat map: refused before the run for a map of three parameters.
dexcube_cli_test(error_map_heat_map_three_axes STATUS 2
  ARGS solve ${SMALL_MAP} --svg ${DEXCUBE_CLI_DIR}/map3.svg
       "--set" "sweep.axes=[{parameter = 'mechanism.base_radius', values = [0.5, 0.6]}, {parameter = 'mechanism.leg_length', values = [0.9, 1]}, {parameter = 'mechanism.platform_radius', values = [0.1, 0.12]}]"
  STDERR "--svg: a heat map shows a map of two parameters; this one has 3")
dexcube_cli_test(error_map_one_axis STATUS 2
  ARGS check ${SMALL_MAP} "--set" "sweep.axes=[{parameter = 'mechanism.leg_length', values = [0.9, 1]}]"
  STDERR "sweep.axes: expected two or more axes, got 1")
dexcube_cli_test(error_map_repeated_parameter STATUS 2
  ARGS check ${SMALL_MAP} "--set" "sweep.axes[1].parameter=mechanism.base_radius"
  STDERR "sweep.axes.1.[.]parameter: mechanism.base_radius is already swept by sweep.axes.0.")
dexcube_cli_test(error_map_and_parameter STATUS 2
  ARGS check ${SMALL_MAP} "--set" "sweep.parameter=mechanism.leg_length"
  STDERR "sweep.parameter: a design map gives its parameters in ..sweep.axes..; drop sweep.parameter or sweep.axes")
dexcube_cli_test(error_sweep_range_steps STATUS 2
  ARGS check ${SMALL_MAP} "--set" "sweep.axes[1].values={from = 0.9, to = 1.1, steps = 1}"
  STDERR "[(]sweep.axes.1.[.]values[.]steps[)]: expected an integer from 2 to 10000")
dexcube_cli_test(error_sweep_range_order STATUS 2
  ARGS check ${SMALL_MAP} "--set" "sweep.axes[1].values={from = 1.1, to = 0.9, steps = 3}"
  STDERR "[(]sweep.axes.1.[.]values[.]to[)]: expected to > from, got from = 1.1, to = 0.9")
dexcube_cli_test(error_sweep_range_key STATUS 2
  ARGS check ${SMALL_MAP} "--set" "sweep.axes[1].values={from = 0.9, to = 1.1, step = 3}"
  STDERR "[(]sweep.axes.1.[.]values[.]step[)]: unknown key; did you mean 'sweep.axes.1.[.]values[.]steps'")
# A one-parameter sweep takes a range too: exact points 7/13 + {0, 0.05, 0.1}.
dexcube_cli_test(sweep_offsets_range JSON
  ARGS solve ${SCN}/uranesx-sweep.toml "--set" "sweep.offsets={from = 0, to = 0.1, steps = 3}"
       "--set" "sweep.paper=[0.51, 0.47, 0.42]" "--set" "sweep.paper_centers=[[-0.0178, -0.0045], [-0.0179, -0.0022], [-0.0225, -0.0031]]"
  CHECKS rows.1.value_literal==153/260 rows.2.value_literal==83/130 stats.points==3)

# Points solved across cores give the serial run's result, row for row
# (--threads 2: two points at a time; --threads 1: one after the other).
function(dexcube_sweep_agreement_test name)
  cmake_parse_arguments(T "" "PROCESSES" "A;B" ${ARGN})
  set(defs "")
  if(DEFINED T_PROCESSES)
    set(defs "-DPROCESSES=${T_PROCESSES}")
  endif()
  add_test(NAME cli/${name}
    COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_runs_agree.cmake -- ${T_A} --then ${T_B})
  set_tests_properties(cli/${name} PROPERTIES LABELS cli TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endfunction()
dexcube_sweep_agreement_test(map_parallel_equals_serial
  A $<TARGET_FILE:dexcube> solve ${SMALL_MAP} --threads 2 --json -
  B $<TARGET_FILE:dexcube> solve ${SMALL_MAP} --threads 1 --json -)
dexcube_sweep_agreement_test(sweep_parallel_equals_serial
  A $<TARGET_FILE:dexcube> solve ${SCN}/uranesx-sweep.toml --threads 2 --json -
  B $<TARGET_FILE:dexcube> solve ${SCN}/uranesx-sweep.toml --threads 1 --json -)
# Ctrl-C stops a map handed out across cores: exit status 3, the rows run
# written (the first ones), "termination": "interrupted" (1600 designs take
# about 17 s of CPU time, far beyond the signal at 1.5 s).
dexcube_interrupt_test(interrupt_map INT 1 solve ${SCN}/uranesx-map.toml --threads 2
  "--set" "sweep.axes[0].offsets={from = 0, to = 0.2, steps = 40}"
  "--set" "sweep.axes[1].values={from = 0.8, to = 1.2, steps = 40}")
# With MPI (DEXCUBE_MPI): two processes under mpirun write the serial result.
if(DEXCUBE_WITH_MPI AND MPIEXEC_EXECUTABLE)
  dexcube_sweep_agreement_test(map_mpi_equals_serial PROCESSES 2
    A ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:dexcube> solve ${SMALL_MAP} --json -
    B $<TARGET_FILE:dexcube> solve ${SMALL_MAP} --json -)
endif()

dexcube_cli_test(sweep_custom_leg_length JSON
  ARGS solve ${DATA}/custom-sweep.toml
  CHECKS rows.0.value_literal==0.8 rows.0.edge>0.5145 rows.0.edge<0.5160
         rows.1.value_literal==1.2 rows.1.edge>0.7721 rows.1.edge<0.7735)

# Tsai's 3-UPU (preset "tsai_3upu", models/tsai_3upu.hpp): legs of variable
# length, psi dimensionless. The cube 0.08866 m below the base touches
# psi_min and both ends of the strokes [0.3, 0.45].
set(TSAI ${SCN}/tsai-3upu.toml)
dexcube_cli_test(solve_tsai JSON
  ARGS solve ${TSAI}
  CHECKS task==largest_cube dimension==3 termination==converged edge>0.0885 edge<0.0888
         edge_upper>0.0886 edge_upper<0.0898 center.2<-0.22 center.2>-0.23 mechanism.preset==tsai_3upu
         binding.constraint==psi_min criteria.rho_limits.2.1==0.45 joint_ranges.1.0>0.2999 joint_ranges.1.1<0.4501)
dexcube_cli_test(verify_tsai_inside JSON
  ARGS verify ${TSAI} --center 0,0,-0.225 --edge 0.08
  CHECKS verdict==inside)
dexcube_cli_test(verify_tsai_not_inside JSON
  ARGS verify ${TSAI} --center 0,0,-0.225 --edge 0.1
  CHECKS verdict==not_inside)
# Inner volume 0.002051 since the paver peels both undecided halves
# (peel_both, issue 21; under 0.00202 before); dexcube-check accepts its
# certificate.
dexcube_cli_test(pave_tsai JSON
  ARGS pave ${TSAI} --set task.kind=pave --set task.accuracy=0.01
  CHECKS termination==converged inner_volume>0.0019 inner_volume<0.00207)
# psi = 1 at the isotropic point (0, 0, -(R - r) / sqrt(2)).
dexcube_cli_test(eval_tsai_isotropic
  ARGS eval ${TSAI} --at 0,0,-0.21213203435596
  STDOUT "inside [(]proven.*1[.]000000 ≤ 1[.]000000 ≤ 1[.]000000.*ρ = [(]0[.]367423, 0[.]367423, 0[.]367423[)]")
dexcube_cli_test(error_tsai_no_strokes
  ARGS check ${DATA}/tsai-no-strokes.toml
  STATUS 2 STDERR "tsai-no-strokes[.]toml: limits[.]rho: missing; preset .tsai_3upu. needs the legs' strokes")
dexcube_cli_test(error_tsai_stroke_min_zero
  ARGS check ${TSAI} "--set" "limits.rho=[0, 0.45]"
  STATUS 2 STDERR "tsai-3upu[.]toml: --set limits[.]rho [(]limits[.]rho[[]0[]][[]0[]][)]: expected a stroke min > 0 for preset .tsai_3upu.")
dexcube_cli_test(error_tsai_theta_limits
  ARGS check ${TSAI} "--set" "limits.theta=[-1, 1]"
  STATUS 2 STDERR "limits[.]theta: only for revolute actuators")
dexcube_cli_test(error_tsai_leg_length
  ARGS check ${TSAI} --set mechanism.leg_length=1
  STATUS 2 STDERR "mechanism.leg_length: only used by presets .*; preset .tsai_3upu. reads base_radius, platform_radius")
dexcube_sweep_equality_test(sweep_equals_set_tsai_base_radius ${TSAI}
  --set task.kind=sweep "--set" "sweep={parameter = 'mechanism.base_radius', values = [0.38, 0.42]}")
dexcube_sweep_equality_test(sweep_equals_set_tsai_stroke ${TSAI}
  --set task.kind=sweep "--set" "sweep={parameter = 'limits.rho[1][1]', values = [0.44, 0.46]}")
dexcube_sweep_equality_test(map_equals_set_tsai ${TSAI} --set task.kind=sweep
  "--set" "sweep={axes = [{parameter = 'mechanism.base_radius', values = [0.39, 0.41]}, {parameter = 'mechanism.platform_radius', values = [0.09, 0.12]}]}")
# The bracket's upper end is a theorem: r = 0.1 has a cube of 0.08866.
dexcube_cli_test(optimize_tsai_platform_radius JSON
  ARGS solve ${TSAI} --set task.kind=optimize --set optimize.parameter=mechanism.platform_radius
       "--set" "optimize.values=[0.095, 0.105]" --set task.accuracy=0.01
  CHECKS termination==converged edge_upper>0.08866 edge>0.08)
# A tolerance on R, through the model's parameter slopes in r - R: the
# robust cube below the nominal one (0.08866).
dexcube_cli_test(solve_tsai_tolerance JSON
  ARGS solve ${TSAI} "--set" "mechanism.base_radius=0.4 ± 0.001"
  CHECKS termination==converged nominal_edge>0.0885 nominal_edge<0.0888 edge>0.085 edge<0.08866
         tolerances.0.key==mechanism.base_radius)

# The legs' azimuths, overridable: the default ones written out give the
# same cube (exact cosines against enclosed ones: the same to the digits
# checked). Turned by 10 degrees, the machine turns but the cube stays
# axis-aligned: it is smaller (0.0869), limited by a stroke.
dexcube_cli_test(solve_tsai_azimuths_default JSON
  ARGS solve ${TSAI} "--set" "mechanism.azimuths=[0, 120, 240]" --set mechanism.angle_units=deg
  CHECKS termination==converged edge>0.0885 edge<0.0888 mechanism.azimuths.1==120 mechanism.angle_units==deg)
dexcube_cli_test(solve_tsai_azimuths_turned JSON
  ARGS solve ${TSAI} "--set" "mechanism.azimuths=[10, 130, 250]" --set mechanism.angle_units=deg
  CHECKS termination==converged edge>0.0865 edge<0.0875 binding.constraint==rho_limit)
dexcube_sweep_equality_test(sweep_equals_set_tsai_azimuth ${TSAI} "--set" "mechanism.azimuths=[0, 120, 240]"
  --set mechanism.angle_units=deg --set task.kind=sweep
  "--set" "sweep={parameter = 'mechanism.azimuths[1]', values = [110, 125]}")
dexcube_cli_test(error_tsai_azimuths_units
  ARGS check ${TSAI} "--set" "mechanism.azimuths=[0, 120, 240]"
  STATUS 2 STDERR "mechanism[.]angle_units: missing; mechanism[.]azimuths needs .deg. or .rad.")
dexcube_cli_test(error_azimuths_not_tsai
  ARGS check ${SCN}/orthoglide.toml "--set" "mechanism.azimuths=[0, 120, 240]" --set mechanism.angle_units=deg
  STATUS 2 STDERR "mechanism[.]azimuths: only preset .tsai_3upu. takes the legs' azimuths")

# The Delta robot (preset "delta", models/delta.hpp): revolute actuators, psi
# in m/rad. The cube is 0.3539 m centred on the axis at z = -0.713 m.
dexcube_cli_test(solve_delta JSON
  ARGS solve ${SCN}/delta.toml
  CHECKS task==largest_cube dimension==3 termination==converged edge>0.3529 edge<0.3540
         edge_upper>0.3539 edge_upper<0.3549 center.2<-0.70 center.2>-0.72 mechanism.preset==delta)
dexcube_cli_test(verify_delta_inside JSON
  ARGS verify ${SCN}/delta.toml --center 0,0,-0.7 --edge 0.3
  CHECKS verdict==inside)
dexcube_cli_test(verify_delta_not_inside JSON
  ARGS verify ${SCN}/delta.toml --center 0,0,-0.7 --edge 0.4
  CHECKS verdict==not_inside)
dexcube_cli_test(pave_delta JSON
  ARGS pave ${SCN}/delta.toml --set task.kind=pave --set task.accuracy=0.04
  CHECKS termination==converged)
dexcube_cli_test(eval_delta
  ARGS eval ${SCN}/delta.toml --at 0,0,-0.7
  STDOUT "reachable by every leg: yes")
dexcube_cli_test(error_delta_leg_length
  ARGS check ${SCN}/delta.toml --set mechanism.leg_length=1
  STATUS 2 STDERR "mechanism.leg_length: only used by presets .orthoglide., .uranesx. or .custom.; preset .delta. reads base_radius, platform_radius, arm_length, forearm_length")
dexcube_cli_test(error_delta_missing_arm
  ARGS check ${SCN}/delta.toml --set mechanism.preset=orthoglide --set mechanism.leg_length=1
  STATUS 2 STDERR "mechanism.base_radius: only used by presets")
dexcube_sweep_equality_test(sweep_equals_set_delta_arm_length ${SCN}/delta.toml
  --set task.kind=sweep "--set" "sweep={parameter = 'mechanism.arm_length', values = [0.33, 0.37]}")
dexcube_sweep_equality_test(sweep_equals_set_delta_forearm_length ${SCN}/delta.toml
  --set task.kind=sweep "--set" "sweep={parameter = 'mechanism.forearm_length', values = [0.75, 0.85]}")
dexcube_sweep_equality_test(sweep_equals_set_delta_base_radius ${SCN}/delta.toml
  --set task.kind=sweep "--set" "sweep={parameter = 'mechanism.base_radius', values = [0.18, 0.22]}")

# What limits the cube: the nearest witness to the centre and the bound it
# violates (Orthoglide: psi_3 > psi_max near the (+, +, +) corner; UraneSX:
# psi_1 < psi_min; psi in [0.6, 2]: psi_min at the same diagonal).
dexcube_cli_test(solve_binding_orthoglide JSON
  ARGS solve ${SCN}/orthoglide.toml
  CHECKS binding.constraint==psi_max binding.distance>0.3219 binding.distance<0.3229 binding.point.0>0.4)
dexcube_cli_test(solve_binding_uranesx JSON
  ARGS solve ${SCN}/uranesx.toml
  CHECKS binding.constraint==psi_min binding.distance>0.2596 binding.distance<0.2630)
dexcube_cli_test(solve_binding_summary
  ARGS solve ${SCN}/orthoglide.toml --set "criteria.psi=[0.6,2]"
  STDOUT "limited by: ψ₁ = ")

# [limits]: actuator ranges (a stroke of 0.65 instead of the 0.827 the
# unlimited cube needs): the cube shrinks and a limit binds.
dexcube_cli_test(solve_limits JSON
  ARGS solve ${DATA}/orthoglide-limits.toml
  CHECKS termination==converged edge>0.48 edge<0.49 binding.constraint==rho_limit
         joint_ranges.0.0>-1.1 joint_ranges.0.1<-0.45 criteria.rho_limits.0.1==-0.45)
dexcube_cli_test(verify_limits_not_inside JSON
  ARGS verify ${DATA}/orthoglide-limits.toml --center 0.086273,0.086273,0.086273 --edge 0.64
  CHECKS verdict==not_inside)
dexcube_cli_test(error_limits_row
  ARGS check ${DATA}/orthoglide-limits.toml "--set" "limits.rho=[-0.4,-1.1]"
  STATUS 2 STDERR "limits.rho: expected min < max")
dexcube_cli_test(error_limits_delta
  ARGS check ${SCN}/delta.toml "--set" "limits.rho=[-1,1]"
  STATUS 2 STDERR "limits.rho: only for linear actuators")
# The Delta's arm angles in degrees (the unlimited cube's arms sweep about
# [-62.6, 93.2] degrees): the cube shrinks to 0.2869 m, theta_3 binds, and
# the proven ranges are within the limits. A passive limit (legs within 30
# degrees of their axes) shrinks the Orthoglide's cube to 0.5891.
dexcube_cli_test(solve_delta_theta_limits JSON
  ARGS solve ${SCN}/delta.toml "--set" "limits.theta=[-20,60]" --set limits.angle_units=deg
  CHECKS termination==converged edge>0.286 edge<0.288 binding.constraint==theta_limit
         joint_ranges.1.0>-0.17633 joint_ranges.1.1<0.57736 criteria.angle_units==deg)
dexcube_cli_test(verify_delta_theta_limits_not_inside JSON
  ARGS verify ${SCN}/delta.toml --center 0,0,-0.7 --edge 0.3 "--set" "limits.theta=[-0.35,1.05]"
  CHECKS verdict==not_inside)
dexcube_cli_test(eval_delta_theta_limits JSON
  ARGS eval ${SCN}/delta.toml --at 0.1,0.05,-0.7 "--set" "limits.theta=[-20,10]" --set limits.angle_units=deg
  CHECKS verdict==outside margin_psi_min>0 margin_joint_limits<0)
dexcube_cli_test(solve_orthoglide_passive_limit JSON
  ARGS solve ${SCN}/orthoglide.toml --set limits.passive=30 --set limits.angle_units=deg
  CHECKS termination==converged edge>0.588 edge<0.590 binding.constraint==passive_limit)
# A verify of a machine with tolerances writes its certificate (its
# verdict for every machine of the box), which tests/check replays; the
# CLI says the verdict holds for all of them.
dexcube_cli_test(tolerance_verify_certificate JSON
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 0.2 "--set" "mechanism.leg_length=1 ± 0.001"
       --certificate ${DEXCUBE_CLI_DIR}/tolerance.cert.json
  CHECKS verdict==inside)

# The linear Delta printer is the UraneSX in a printer's terms: the same
# square as preset "uranesx" with R = rail_radius, r = effector_offset,
# L = rod_length.
dexcube_cli_test(solve_linear_delta JSON
  ARGS solve ${SCN}/linear-delta.toml
  CHECKS dimension==2 termination==converged edge>98.70 edge<98.73 mechanism.preset==linear_delta
         exact_cylinder_check.inside==ON)
dexcube_cli_test(solve_linear_delta_as_uranesx JSON
  ARGS solve ${SCN}/uranesx.toml --set mechanism.leg_length=215 --set mechanism.base_radius=125.5
       --set mechanism.platform_radius=19.9 --set task.accuracy=0.01
  CHECKS edge>98.70 edge<98.73)
dexcube_cli_test(error_linear_delta_leg_length
  ARGS check ${SCN}/linear-delta.toml --set mechanism.leg_length=200
  STATUS 2 STDERR "mechanism.leg_length: only used by presets .*; preset \"linear_delta\" reads rod_length, rail_radius, effector_offset")
dexcube_cli_test(error_rod_length_elsewhere
  ARGS check ${SCN}/orthoglide.toml --set mechanism.rod_length=200
  STATUS 2 STDERR "mechanism.rod_length: only used by preset \"linear_delta\"")
dexcube_sweep_equality_test(sweep_equals_set_linear_delta_rod_length ${SCN}/linear-delta.toml
  --set task.kind=sweep "--set" "sweep={parameter = 'mechanism.rod_length', values = [205, 225]}")
dexcube_sweep_equality_test(sweep_equals_set_linear_delta_rail_radius ${SCN}/linear-delta.toml
  --set task.kind=sweep "--set" "sweep={parameter = 'mechanism.rail_radius', values = [120, 130]}")
dexcube_sweep_equality_test(sweep_equals_set_linear_delta_effector_offset ${SCN}/linear-delta.toml
  --set task.kind=sweep "--set" "sweep={parameter = 'mechanism.effector_offset', values = [15, 25]}")

# ---- tolerances (issue 13) ------------------------------------------------------
# The echo keeps each literal as written, both spellings of the sign.
dexcube_cli_test(check_tolerance_echo
  STDOUT "  mechanism[.]base_radius = 7/13 ± 0[.]001\n  mechanism[.]leg_length = 1 [+]- 0[.]001\n"
  ARGS check ${SCN}/uranesx.toml "--set" "mechanism.base_radius=7/13 ± 0.001"
       "--set" "mechanism.leg_length=1 +- 0.001")
# The robust square of the UraneSX with 1e-4 on R, r and L: below the
# nominal one (0.51848 < nominal edge < 0.51950), bounded by the nominal
# machine's edge_upper, with the exact check run at the nominal machine.
dexcube_cli_test(solve_uranesx_tolerance JSON
  STDOUT "robust square: edge 0[.]5[0-9]+ certified for every machine within tolerance.*the tolerance costs 0[.]00"
  ARGS solve ${SCN}/uranesx.toml "--set" "mechanism.base_radius=7/13 ± 0.0001"
       "--set" "mechanism.platform_radius=3/26+-0.0001" "--set" "mechanism.leg_length=1 +- 0.0001"
  CHECKS termination==converged "scenario.mechanism.base_radius==7/13 ± 0.0001"
         tolerances.0.key==mechanism.leg_length tolerances.1.nominal==7/13 tolerances.2.tolerance==0.0001
         nominal_edge>0.51848 nominal_edge<0.51950 nominal_edge_upper<0.52050
         edge>0.5175 edge<0.5194 edge_upper<0.52050 tolerance_cost>0.0001 tolerance_cost_upper>0.0010
         exact_cylinder_check.machine==nominal exact_cylinder_check.inside==ON nominal.termination==converged
         robust.search_accuracy>0.001 robust.searched==ON)
# 1e-3 on all three is too wide for the interval enclosures: no robust
# square is claimed, and the summary says why.
dexcube_cli_test(solve_uranesx_tolerance_too_wide JSON
  STDOUT "robust: no square proven for every machine.*too wide for the interval enclosures"
  ARGS solve ${SCN}/uranesx.toml --set mechanism.base_radius=7/13+-0.01
       --set mechanism.platform_radius=3/26+-0.01 --set mechanism.leg_length=1+-0.01
  CHECKS edge==0 robust.searched==OFF robust.termination==not_run nominal_edge>0.51848)
# 1e-3 on every length: decided by the mean-value form in the parameters.
dexcube_cli_test(solve_uranesx_tolerance_1e-3 JSON
  ARGS solve ${SCN}/uranesx.toml --set mechanism.base_radius=7/13+-0.001
       --set mechanism.platform_radius=3/26+-0.001 --set mechanism.leg_length=1+-0.001
  CHECKS robust.searched==ON edge>0.51 nominal_edge>0.51848)
# The bound from the machines within tolerance: the shorter legs' corner
# (0.999 W) bounds the robust cube below the nominal machine's 0.644826.
dexcube_cli_test(solve_orthoglide_tolerance_corner_bound JSON
  STDOUT "the bound of the machine mechanism[.]leg_length = 0[.]999. gap [0-9.]+: wider than task[.]accuracy = 0[.]001, within the robust search.s widened accuracy 0[.][0-9]+[)].*searched for the bound: 2 of 2 corners [(]at most 8[)]"
  ARGS solve ${SCN}/orthoglide.toml --set mechanism.leg_length=1+-0.001
  CHECKS robust.upper_machine.parameters.0.key==mechanism.leg_length robust.upper_machine.parameters.0.value==0.999
         robust.corners==2 robust.machine_cap==8 robust.machines.1.parameters.0.value==1.001
         edge_upper<0.6445 nominal_edge_upper>0.6448 robust.upper_machine.edge_upper<0.6445
         robust.machines.0.termination==converged)
# The Delta with 1e-3 on its arm: its forms in (r - R, a, f) certify a
# cube within 0.007 m of the shorter arm's bound (0.2655 m before them).
dexcube_cli_test(solve_delta_tolerance_arm JSON
  ARGS solve ${SCN}/delta.toml "--set" "mechanism.arm_length=0.35 ± 0.001"
  CHECKS edge>0.345 edge_upper<0.3548 robust.upper_machine.parameters.0.value==0.349 robust.searched==ON)
# A verify cube proven for every machine within tolerance.
dexcube_cli_test(verify_tolerance_inside JSON
  ARGS verify ${SCN}/uranesx.toml --center 0,0 --edge 0.3 "--set" "mechanism.leg_length=1+-0.0001"
  CHECKS verdict==inside)
# Where a tolerance means nothing, and bad forms: one line, exit 2, no result.
dexcube_cli_test(tolerance_on_psi STATUS 2 NO_OUTPUT
  STDERR "--set criteria[.]psi [(]criteria[.]psi[[]0[]][)]: expected a number without a tolerance"
  ARGS solve ${SCN}/uranesx.toml "--set" "criteria.psi=['0.5 +- 0.01', 2]")
dexcube_cli_test(tolerance_on_accuracy STATUS 2 NO_OUTPUT
  STDERR "--set task[.]accuracy: expected a number without a tolerance"
  ARGS solve ${SCN}/uranesx.toml "--set" "task.accuracy=1e-3+-1e-4")
dexcube_cli_test(tolerance_negative STATUS 2 NO_OUTPUT
  STDERR "--set mechanism[.]leg_length: expected VALUE ± TOLERANCE.*expected a tolerance >= 0, got -0[.]001"
  ARGS solve ${SCN}/uranesx.toml "--set" "mechanism.leg_length=1 +- -0.001")
dexcube_cli_test(tolerance_missing STATUS 2 NO_OUTPUT
  STDERR "mechanism[.]base_radius: expected VALUE ± TOLERANCE.*missing the tolerance"
  ARGS solve ${SCN}/uranesx.toml "--set" "mechanism.base_radius=7/13 ±")
dexcube_cli_test(tolerance_two_signs STATUS 2 NO_OUTPUT
  STDERR "mechanism[.]base_radius: expected VALUE ± TOLERANCE.*one tolerance sign"
  ARGS solve ${SCN}/uranesx.toml "--set" "mechanism.base_radius=7/13 ± +- 0.001")
# A solve with tolerances writes a certificate (issue 21; tests/check
# replays it and its tamperings).
dexcube_cli_test(tolerance_certificate JSON
  ARGS solve ${SCN}/orthoglide.toml --set mechanism.leg_length=1+-0.001 --set task.accuracy=0.01
       --certificate ${DEXCUBE_CLI_DIR}/tolerance.cert.json
  CHECKS termination==converged tolerances.0.key==mechanism.leg_length)
# A sweep's and a map's points take tolerances: each row is the robust
# cube, for every machine within them (sweep_equals_set below: the row is
# the robust solve with the same --set), and says so.
dexcube_cli_test(tolerance_sweep JSON
  STDOUT "each cube certified for every machine within tolerance [(]mechanism[.]platform_radius ± 0[.]002[)]"
  ARGS solve ${SCN}/uranesx.toml --set mechanism.platform_radius=3/26+-0.002 --set task.kind=sweep
       "--set" "sweep={parameter = 'mechanism.base_radius', offsets = [0, 0.1]}"
  CHECKS task==sweep rows.0.robust==ON rows.0.tolerances.0.key==mechanism.platform_radius
         "rows.0.edge>0.5" "rows.0.edge<0.519" "rows.1.edge>0.41" "rows.1.edge<0.428" "rows.0.edge_upper<0.5206")
dexcube_cli_test(tolerance_sweep_certificate STATUS 2 NO_OUTPUT
  STDERR "mechanism[.]base_radius: --certificate: a tolerance has no certificate yet"
  ARGS solve ${SCN}/uranesx-sweep.toml --set mechanism.base_radius=7/13+-0.001
       --certificate ${DEXCUBE_CLI_DIR}/tolerance_sweep.cert.json)

# optimize with a tolerance on another parameter: each value's lower bound
# is its robust cube, each piece bounded by the corner machines' families.
# The robust sweep's row at lambda = 0 certifies 0.518556 (tolerance_sweep's
# problem with +-0.001), so a valid bound lies above it.
dexcube_cli_test(optimize_robust JSON
  STDOUT "for every machine within tolerance [(]mechanism[.]platform_radius = 3/26 ± 0[.]001[)].*and every machine within tolerance"
  ARGS solve ${SCN}/uranesx-optimize.toml "--set" "mechanism.platform_radius=3/26 ± 0.001"
       "--set" "optimize.offsets=[0, 0.1]" --set task.accuracy=0.002
  CHECKS task==optimize robust==ON tolerances.0.key==mechanism.platform_radius termination==converged
         bracket.offset.0==0 "bracket.offset.1<0.01" "edge>0.517" "edge_upper>0.518556" "edge_upper<0.5199")
dexcube_cli_test(optimize_robust_certificate STATUS 2 NO_OUTPUT
  STDERR "mechanism[.]platform_radius: --certificate: a tolerance has no certificate yet for this task"
  ARGS solve ${SCN}/uranesx-optimize.toml "--set" "mechanism.platform_radius=3/26 ± 0.001"
       --certificate ${DEXCUBE_CLI_DIR}/optimize_robust.cert.json)

# optimize over a parameter that grows the workspace (the Orthoglide's leg
# length): the family searches that stall on the midpoint machine's
# witnesses are searched again with the longest leg's, and the bracket
# closes (it stayed at the workspace bounds' 1.66-2.1 before). The cube
# grows with L, so the best design is the longest leg: e*(1.2) = 1.2 x
# 0.643826... = 0.77259; a valid bound lies above the certified 0.7719.
dexcube_cli_test(optimize_leg_length_closes JSON TIMEOUT 900
  ARGS solve ${SCN}/orthoglide.toml --set task.kind=optimize --set optimize.parameter=mechanism.leg_length
       "--set" "optimize.values=[\"1.15\", \"1.2\"]" --set task.accuracy=0.01 --time-limit 600
  CHECKS termination==converged "edge>0.77" "edge_upper>0.7725" "edge_upper<0.782" "bracket.parameter.1>1.1999")

# task.kind = "optimize": the UraneSX's base radius R' = 7/13 + lambda over
# lambda in [0, 0.2], with its certified bracket (docs/method.md §8).
dexcube_cli_test(optimize_uranesx JSON
  STDOUT "optimum: λ in [[]0, 0[.]00[0-9]+[]].*certified square: edge 0[.]51[0-9]+.*converged"
  ARGS solve ${SCN}/uranesx-optimize.toml
  CHECKS task==optimize termination==converged parameter==mechanism.base_radius form==offsets
         bracket.offset.0==0 "bracket.offset.1<0.005" "edge>0.518" "edge_upper<0.5205" "gap<0.001"
         "bracket_edge>0.5" "range.offset.1==0.2" "scenario.optimize.range.1==48/65" "stats.pieces>4")
# Bad [optimize] tables: one line naming the key, exit 2, no result.
dexcube_cli_test(optimize_reversed STATUS 2 NO_OUTPUT
  STDERR "uranesx-optimize[.]toml: --set optimize[.]offsets: expected min < max, got [[]0[.]2, 0[]]"
  ARGS solve ${SCN}/uranesx-optimize.toml "--set" "optimize.offsets=[0.2, 0]")
dexcube_cli_test(optimize_one_end STATUS 2 NO_OUTPUT
  STDERR "optimize[.]offsets: expected [[]min, max[]], two numbers, got 1"
  ARGS solve ${SCN}/uranesx-optimize.toml "--set" "optimize.offsets=[0.1]")
dexcube_cli_test(optimize_values_and_offsets STATUS 2 NO_OUTPUT
  STDERR "give exactly one of optimize[.]values"
  ARGS solve ${SCN}/uranesx-optimize.toml "--set" "optimize.values=[0.5, 0.6]")
dexcube_cli_test(optimize_missing_table STATUS 2 NO_OUTPUT
  STDERR "uranesx[.]toml: optimize: missing; task kind \"optimize\" needs an [[]optimize[]] table"
  ARGS solve ${SCN}/uranesx.toml "--set" "task.kind=optimize")
dexcube_cli_test(optimize_parameter_of_other_preset STATUS 2 NO_OUTPUT
  STDERR "optimize[.]parameter: preset \"uranesx\" has no mechanism[.]arm_length"
  ARGS solve ${SCN}/uranesx-optimize.toml "--set" "optimize.parameter=mechanism.arm_length")
dexcube_cli_test(optimize_toleranced_parameter STATUS 2 NO_OUTPUT
  STDERR "mechanism[.]base_radius: an optimized parameter takes no tolerance"
  ARGS solve ${SCN}/uranesx-optimize.toml "--set" "mechanism.base_radius=7/13+-0.001")
dexcube_cli_test(optimize_zero_width STATUS 2 NO_OUTPUT
  STDERR "--set optimize[.]min_width: expected a number > 0, got 0"
  ARGS solve ${SCN}/uranesx-optimize.toml "--set" "optimize.min_width=0")
dexcube_cli_test(optimize_unknown_key STATUS 2 NO_OUTPUT
  STDERR "--set optimize[.]rang: unknown key; known keys here: parameter values offsets min_width max_pieces"
  ARGS solve ${SCN}/uranesx-optimize.toml "--set" "optimize.rang=1")
dexcube_cli_test(optimize_no_figure STATUS 2 NO_OUTPUT
  STDERR "--svg, --png, --vtk, --obj: optimize draws no figure yet"
  ARGS solve ${SCN}/uranesx-optimize.toml --svg ${DEXCUBE_CLI_DIR}/optimize.svg)
# Stopped before any piece was bounded: nothing claimed above the interval.
dexcube_cli_test(optimize_time_limit JSON STATUS 3
  ARGS solve ${SCN}/uranesx-optimize.toml --time-limit 0.01
  CHECKS termination==time_limit edge_upper==inf bracket.offset.0==0 "bracket.offset.1==0.2")

# ---- task.time_limit holds for the whole run ----------------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/time_limits.cmake)

# A huge psi_max behaves like a large one (issue 18).
include(${CMAKE_CURRENT_SOURCE_DIR}/huge_psi.cmake)

# Printed lines that say what was run (sweep headers, accuracies, ...).
include(${CMAKE_CURRENT_SOURCE_DIR}/printed_claims.cmake)

# Issue 10's follow-ups: common options, and printed claims (verify's witness, ...).
include(${CMAKE_CURRENT_SOURCE_DIR}/honest_cli.cmake)

# Issue 18's messages as a new user meets them: empty workspaces, options
# before the command, figure names, joint-limit margins, robust summaries.
include(${CMAKE_CURRENT_SOURCE_DIR}/plain_messages.cmake)

# ---- task.kind = "compare" (issue 24) ------------------------------------------------
# The paper's comparison end to end (compare_checks.py): brackets present,
# winners only where they separate, each machine's edge that of its solve
# alone, the CSV read by Python's csv module, the SVG well-formed.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME cli/compare_paper_checks
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_checks.py $<TARGET_FILE:dexcube>
          ${SCN}/paper-comparison.toml ${DEXCUBE_CLI_DIR}/compare_paper ${SCN}/orthoglide.toml ${SCN}/uranesx.toml)
set_tests_properties(cli/compare_paper_checks PROPERTIES LABELS cli TIMEOUT 300)
# Issue 23: the sweep's and the map's --csv in one layout, every value
# column a number, read by Python's csv module and numpy (csv_checks.py).
# Debian's /usr/bin/python3, whose numpy (python3-numpy) is installed, not
# another python3 earlier in PATH.
set(DEXCUBE_DEBIAN_PYTHON /usr/bin/python3)
add_test(NAME cli/csv_tables_read_by_python
  COMMAND ${DEXCUBE_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/csv_checks.py $<TARGET_FILE:dexcube>
          ${SCN}/uranesx-sweep.toml ${SCN}/uranesx-map.toml ${DEXCUBE_CLI_DIR}/csv_tables)
set_tests_properties(cli/csv_tables_read_by_python PROPERTIES LABELS cli TIMEOUT 300)
# Issue 23: --vtk FILE.vtu opened by VTK itself (python3-vtk9): cell counts,
# verdicts and the inner volume against the JSON, the legacy file's boxes.
add_test(NAME cli/vtu_read_by_vtk
  COMMAND ${DEXCUBE_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/vtu_checks.py $<TARGET_FILE:dexcube>
          ${SCN}/orthoglide-pave.toml ${SCN}/orthoglide.toml ${SCN}/uranesx.toml ${DEXCUBE_CLI_DIR}/vtu)
set_tests_properties(cli/vtu_read_by_vtk PROPERTIES LABELS cli TIMEOUT 300)
# Issue 23: --obj (OBJ, PLY) and --vtk FILE.vtp, the inner boxes' surface on
# the shipped Orthoglide paving: closed, oriented outwards face by face, no
# T-junctions, its volume exactly the inner boxes' (NumPy, python3-vtk9).
add_test(NAME cli/inner_surface_closed
  COMMAND ${DEXCUBE_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mesh_checks.py $<TARGET_FILE:dexcube>
          ${SCN}/orthoglide-pave.toml ${SCN}/orthoglide.toml ${SCN}/uranesx.toml ${DEXCUBE_CLI_DIR}/mesh)
set_tests_properties(cli/inner_surface_closed PROPERTIES LABELS cli TIMEOUT 600)
# Issue 23: --png, every kind of figure rendered in-process (librsvg), read
# back by matplotlib.
add_test(NAME cli/png_rendered_by_librsvg
  COMMAND ${DEXCUBE_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/png_checks.py $<TARGET_FILE:dexcube>
          ${SCN} ${DEXCUBE_CLI_DIR}/png)
set_tests_properties(cli/png_rendered_by_librsvg PROPERTIES LABELS cli TIMEOUT 300)
# Issue 23: the figure paving refined around the cube, and --view.
add_test(NAME cli/figure_refined_near_cube_and_view
  COMMAND ${DEXCUBE_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/figure_checks.py $<TARGET_FILE:dexcube>
          ${SCN} ${DEXCUBE_CLI_DIR}/figure-checks)
set_tests_properties(cli/figure_refined_near_cube_and_view PROPERTIES LABELS cli TIMEOUT 120)
# §4.4's claims as the run proves them: the Orthoglide's cube is larger at
# the same leg length, the volumes are not compared (a volume against an
# area), the UraneSX's strokes add the square's edge.
dexcube_cli_test(compare_paper JSON
  STDOUT "edge / L +[[]0[.]643[0-9]+, 0[.]64[0-9]+[]] +[[]0[.]519[0-9]+, 0[.]520[0-9]+[]] +orthoglide\n.*not comparable [(]a volume against an area[)]"
  ARGS solve ${SCN}/paper-comparison.toml
  CHECKS task==compare normalise==leg_length machines.0.name==orthoglide machines.0.preset==orthoglide
         machines.1.name==uranesx machines.1.dimension==2 "machines.0.edge>0.6438" "machines.0.edge_upper<0.6449"
         "machines.1.edge>0.5193" "machines.1.edge_upper<0.5204" rows.1.row==edge_over_L rows.1.winner==orthoglide
         rows.2.verdict=~^not\ comparable "machines.1.cube.z_stroke_added>0.5193" "machines.0.det_a_min.0>0.27"
         "machines.1.det_b_min.0>0.5" scenario.compare.machines.1.scenario==uranesx.toml termination==converged)
dexcube_cli_test(compare_inline JSON
  ARGS solve ${DATA}/compare-inline.toml
  CHECKS task==compare normalise==none machines.1.name==uranesx-wide machines.1.preset==uranesx
         "machines.0.edge>0.64" machines.0.normalised_by.0==1)
# The 3-UPU in a comparison: its determinant rows are left out (the model's
# rows are scaled), its cube and strokes compared.
dexcube_cli_test(compare_tsai JSON
  STDOUT "min [|]det A[|] / L.3 over the cube +- +- +not comparable.*min [|]det B[|]"
  ARGS solve ${DATA}/compare-tsai.toml
  CHECKS task==compare "machines.0.edge>0.0885" "machines.1.edge<0.0701" rows.1.winner==tsai_3upu)
# A machine's `set` and the comparing scenario's --set reach each machine.
dexcube_cli_test(compare_set_machine JSON
  ARGS solve ${SCN}/paper-comparison.toml "--set" "compare.machines[1].set={base_radius = '0.6'}"
  CHECKS "machines.1.edge<0.47" "machines.1.edge>0.46" scenario.compare.machines.1.set.0=~base_radius)
dexcube_cli_test(compare_check_echo
  STDOUT "task compare: ok\n.*compare[.]machines[[]1[]][.]scenario = uranesx[.]toml\n.*compare[.]pave_accuracy = 0[.]02"
  ARGS check ${SCN}/paper-comparison.toml)
dexcube_cli_test(error_compare_unknown_machine_key NO_OUTPUT STATUS 2
  STDERR "compare-unknown-key[.]toml: compare[.]machines[[]1[]][.]platfrom_radius: unknown key; did you mean 'compare[.]machines[[]1[]][.]platform_radius'[?]"
  ARGS solve ${DATA}/compare-unknown-key.toml)
dexcube_cli_test(error_compare_scenario_entry_key NO_OUTPUT STATUS 2
  STDERR "compare[.]machines[[]0[]][.]leg_length: a machine given by scenario = \"orthoglide[.]toml\" takes only `name` and `set`"
  ARGS solve ${SCN}/paper-comparison.toml "--set" "compare.machines[0].leg_length=2")
dexcube_cli_test(error_compare_set_outside_mechanism NO_OUTPUT STATUS 2
  STDERR "compare[.]machines[[]1[]][.]set[.]criteria[.]psi[)]?: a machine's set changes its [[]mechanism[]] only"
  ARGS solve ${SCN}/paper-comparison.toml "--set" "compare.machines[1].set={\"criteria.psi\" = [0.5, 1.5]}")
dexcube_cli_test(error_compare_missing_file NO_OUTPUT STATUS 2
  STDERR "compare[.]machines[[]1[]][.]scenario: .*nowhere[.]toml: cannot read the scenario: no such file"
  ARGS solve ${SCN}/paper-comparison.toml "--set" "compare.machines[1].scenario=nowhere.toml")
dexcube_cli_test(error_compare_bad_machine_value NO_OUTPUT STATUS 2
  STDERR "compare[.]machines[[]1[]][.]scenario[)]?: .*uranesx[.]toml: compare[.]machines[[]1[]][.]set[.]base_radius: expected a number > 0, got -1"
  ARGS solve ${SCN}/paper-comparison.toml "--set" "compare.machines[1].set={base_radius = -1}")
dexcube_cli_test(error_compare_one_machine NO_OUTPUT STATUS 2 STDERR "compare[.]machines: expected 2 to 8 machines, got 1"
  ARGS solve ${DATA}/compare-inline.toml "--set" "compare.machines=[{preset = 'orthoglide', leg_length = 1}]")
dexcube_cli_test(error_compare_normalise NO_OUTPUT STATUS 2 STDERR "compare[.]normalise: "
  ARGS solve ${SCN}/paper-comparison.toml "--set" "compare.normalise=volume")
dexcube_cli_test(error_compare_no_pave_accuracy NO_OUTPUT STATUS 2 STDERR "compare[.]pave_accuracy[)]?: missing"
  ARGS solve ${DATA}/compare-inline.toml "--set" "compare={machines = [{preset = 'orthoglide', leg_length = 1}, {preset = 'orthoglide', leg_length = 2}]}")
dexcube_cli_test(error_compare_mechanism_table NO_OUTPUT STATUS 2 STDERR "mechanism[)]?: a comparison takes its machines from"
  ARGS solve ${SCN}/paper-comparison.toml "--set" "mechanism.preset=orthoglide")
dexcube_cli_test(error_compare_table_without_kind NO_OUTPUT STATUS 2 STDERR "compare: only task[.]kind = \"compare\" reads"
  ARGS solve ${SCN}/orthoglide.toml "--set" "compare.normalise=none")
# --section AXIS=VALUE: refused without a figure, on a planar machine, and
# when it is not AXIS=VALUE (the chosen plane itself: figures_test.cpp).
dexcube_cli_test(error_section_without_figure NO_OUTPUT STATUS 2 STDERR "--section: no figure asked for"
  ARGS pave ${SCN}/orthoglide-pave.toml --section z=0.1)
dexcube_cli_test(error_section_planar NO_OUTPUT STATUS 2 STDERR "--section: a planar machine's figure is its whole x-y paving"
  ARGS pave ${SCN}/uranesx.toml --svg ${DEXCUBE_CLI_DIR}/section.svg --section z=0.1)
dexcube_cli_test(error_section_axis NO_OUTPUT STATUS 2 STDERR "--section: 'w=0.1' is not AXIS=VALUE"
  ARGS pave ${SCN}/orthoglide-pave.toml --svg ${DEXCUBE_CLI_DIR}/section.svg --section w=0.1)
dexcube_cli_test(error_section_twice NO_OUTPUT STATUS 2 STDERR "--section: two planes normal to z"
  ARGS pave ${SCN}/orthoglide-pave.toml --svg ${DEXCUBE_CLI_DIR}/section.svg --section z=0.1 --section z=0.2)
# --view workspace|region: refused when it is neither, without a figure,
# and on a figure that is no paving (what each view shows: figure_checks.py).
dexcube_cli_test(error_view_value NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: --view: unknown value 'regoin'; expected workspace or region [(]did you mean 'region'[?][)]"
  ARGS pave ${SCN}/uranesx.toml --svg ${DEXCUBE_CLI_DIR}/view.svg --view regoin)
dexcube_cli_test(error_view_without_figure NO_OUTPUT STATUS 2 STDERR "^dexcube: error: --view: no figure asked for"
  ARGS solve ${SCN}/orthoglide.toml --view region)
dexcube_cli_test(error_view_sweep NO_OUTPUT STATUS 2 STDERR "^dexcube: error: --view: only a paving's figure"
  ARGS solve ${SCN}/uranesx-sweep.toml --svg ${DEXCUBE_CLI_DIR}/view-sweep.svg --view workspace)
dexcube_cli_test(error_compare_vtk NO_OUTPUT STATUS 2 STDERR "--vtk: a comparison draws no 3D figure"
  ARGS solve ${SCN}/paper-comparison.toml --vtk ${DEXCUBE_CLI_DIR}/compare.vtk)
# A comparison over a parameter (issue 24): the paper's sweep of the
# UraneSX's R' = 7/13 + lambda beside the Orthoglide, one comparison per
# lambda; compare_sweep_checks.py runs it with --json, --csv and --svg and
# checks each point's machines against their solves alone.
add_test(NAME cli/compare_sweep_checks
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_sweep_checks.py $<TARGET_FILE:dexcube>
          ${SCN}/paper-comparison-sweep.toml ${DEXCUBE_CLI_DIR}/compare_sweep ${SCN}/orthoglide.toml ${SCN}/uranesx.toml)
set_tests_properties(cli/compare_sweep_checks PROPERTIES LABELS cli TIMEOUT 300)
dexcube_cli_test(compare_sweep_paper JSON
  STDOUT "dexcube compare over compare[.]machines[[]1[]][.]mechanism[.]base_radius [(]uranesx[)] [(]5 points[)].*\n  edge / L: orthoglide; orthoglide; orthoglide; orthoglide; orthoglide\n"
  ARGS solve ${SCN}/paper-comparison-sweep.toml
  CHECKS task==compare sweep.parameters.0==compare.machines[1].mechanism.base_radius sweep.points==5
         points.0.parameters.0.literal==7/13 points.4.parameters.0.literal==48/65 points.4.parameters.0.offset==0.2
         "points.0.machines.1.edge>0.51848" "points.0.machines.1.edge_upper<0.52050"
         "points.4.machines.1.edge>0.32306" "points.4.machines.1.edge_upper<0.32507"
         "points.4.machines.0.edge>0.6438" points.4.rows.1.winner==orthoglide termination==converged)
# A parameter of the comparing scenario is every machine's.
dexcube_cli_test(compare_sweep_shared_psi JSON
  ARGS solve ${SCN}/paper-comparison-sweep.toml --set task.accuracy=0.01 --set sweep.parameter=criteria.psi_max
       "--set" "sweep.offsets=[-0.5, 0]"
  CHECKS points.0.parameters.0.literal==1.5 "points.0.machines.0.edge>0.46" "points.0.machines.0.edge_upper<0.48"
         points.0.machines.1.edge==0 points.0.rows.0.winner==orthoglide "points.1.machines.0.edge>0.64"
         "points.1.machines.1.edge>0.518")
# A design map of comparisons: inline machines take the point's values too.
dexcube_cli_test(compare_map_inline JSON
  ARGS solve ${DATA}/compare-inline.toml --set task.accuracy=0.01
       "--set" "sweep.axes=[{parameter = 'compare.machines[0].mechanism.leg_length', values = [1, 1.2]}, {parameter = 'compare.machines[1].mechanism.base_radius', values = ['0.6', '0.65']}]"
  CHECKS sweep.points==4 points.3.parameters.0.literal==1.2 points.3.parameters.1.literal==0.65
         "points.2.machines.0.edge>0.77" "points.0.machines.0.edge<0.66" "points.0.machines.1.edge>0.46"
         "points.1.machines.1.edge_upper<0.43")
dexcube_cli_test(error_compare_sweep_ambiguous NO_OUTPUT STATUS 2
  STDERR "paper-comparison-sweep[.]toml: --set sweep[.]parameter: \"mechanism[.]base_radius\" is ambiguous in a comparison .*name the machine, compare[.]machines[[]I[]][.]mechanism[.]KEY: compare[.]machines[[]1[]][.]mechanism[.]base_radius"
  ARGS solve ${SCN}/paper-comparison-sweep.toml --set sweep.parameter=mechanism.base_radius)
dexcube_cli_test(error_compare_sweep_machine_index NO_OUTPUT STATUS 2
  STDERR "--set sweep[.]parameter: \"compare[.]machines[[]2[]][.]mechanism[.]base_radius\": expected compare[.]machines[[]I[]][.]mechanism[.]KEY with I from 0 to 1"
  ARGS solve ${SCN}/paper-comparison-sweep.toml "--set" "sweep.parameter=compare.machines[2].mechanism.base_radius")
dexcube_cli_test(error_compare_sweep_other_preset NO_OUTPUT STATUS 2
  STDERR "--set sweep[.]parameter: compare[.]machines[[]0[]] [(]orthoglide[)]: preset \"orthoglide\" has no mechanism[.]base_radius"
  ARGS solve ${SCN}/paper-comparison-sweep.toml "--set" "sweep.parameter=compare.machines[0].mechanism.base_radius")
dexcube_cli_test(error_compare_sweep_paper NO_OUTPUT STATUS 2
  STDERR "--set sweep[.]paper: a comparison's sweep takes no paper values"
  ARGS solve ${SCN}/paper-comparison-sweep.toml "--set" "sweep.paper=[0.51, 0.47, 0.42, 0.37, 0.32]")
# A point whose value the machine refuses names the point.
dexcube_cli_test(error_compare_sweep_bad_value NO_OUTPUT STATUS 2
  STDERR "--set sweep[.]offsets [(]sweep[.]offsets[[]1[]][)]: expected a number > 0, got -6/13"
  ARGS solve ${SCN}/paper-comparison-sweep.toml "--set" "sweep.offsets=[0, -1]")
# The Delta's rows (issue 24): strokes as theta_i's range over the cube
# in rad, and the velocity equation's determinants over their Hadamard
# bounds f^3 and (f a)^3. The bounds checked against an independent
# double-precision evaluation (5^3 points of the cube, theta = 2 atan t from
# dexcube eval, A's rows c_i - e_i, B_ii = (c_i - e_i) . de_i/dtheta):
# stroke 1 at least 1.7281454, min |det A| / f^3 at most 0.5537056,
# min |det B| / (f a)^3 at most 0.2056091.
dexcube_cli_test(compare_delta JSON
  ARGS solve ${DATA}/compare-delta.toml
  CHECKS machines.0.stroke_unit==rad "machines.0.det_normalised_by.det_b==(f a)^3"
         "machines.0.strokes.0.0>1.72814" "machines.0.strokes.0.0<1.7281455" "machines.0.strokes.0.1>1.7281454"
         "machines.0.strokes.0.1<1.72815" "machines.0.strokes.1.0>1.8769" "machines.0.strokes.1.1<1.877"
         "machines.0.det_a_min.0>0.5536" "machines.0.det_a_min.0<0.5537056" "machines.0.det_a_min.1<0.55371"
         "machines.0.det_b_min.0>0.2055" "machines.0.det_b_min.0<0.2056091" "machines.0.det_b_min.1<0.2058"
         rows.3.winner==delta rows.4.winner==delta rows.5.winner==delta-short-arm)
# The same overall size: S is 2L for the Orthoglide and
# L - 3d/2 + sqrt(L^2 - 3d^2/4) = 1.2958439 for the UraneSX (d = R - r);
# at the same S the UraneSX's square is the larger (its reach box is x-y only).
dexcube_cli_test(compare_overall_size JSON
  STDOUT "overall size S [[]2[.]000000, 2[.]000000[]].*overall size S [[]1[.]29584[0-9]*, 1[.]29584[0-9]*[]].*edge / S [(]overall size[)] +[[]0[.]32[0-9]+, 0[.]32[0-9]+[]] +[[]0[.]40[0-9]+, 0[.]40[0-9]+[]] +uranesx"
  ARGS solve ${DATA}/compare-size.toml
  CHECKS normalise==overall_size machines.0.overall_size.0==2 machines.0.overall_size.1==2
         "machines.1.overall_size.0>1.29584" "machines.1.overall_size.0<1.2958439" "machines.1.overall_size.1>1.2958439"
         "machines.1.overall_size.1<1.295845" "machines.1.reach_box.0.min.0<-0.576923076" "machines.1.reach_box.0.min.1>-0.577"
         "machines.1.edge_over_S.0>0.4006" rows.1.row==edge_over_S rows.1.winner==uranesx)
# A Delta against an Orthoglide at the same overall size: its strokes are
# angles and its psi a length per radian, so those rows are not compared.
dexcube_cli_test(compare_delta_orthoglide JSON
  ARGS solve ${DATA}/compare-delta-orthoglide.toml
  CHECKS "machines.0.overall_size.0>1.78" "machines.0.overall_size.1<1.81" rows.1.winner==delta
         "rows.3.verdict==not comparable (an angle against a length)"
         "rows.6.verdict==not comparable (psi in length per radian against a ratio)")
dexcube_cli_test(error_compare_delta_leg_length NO_OUTPUT STATUS 2
  STDERR "compare[.]normalise: \"leg_length\" needs one leg length per machine, and compare[.]machines[[]0[]] [(]delta[)] has arms and forearms; use compare[.]normalise = \"overall_size\" or \"none\""
  ARGS solve ${DATA}/compare-delta.toml --set compare.normalise=leg_length)
dexcube_cli_test(error_compare_map_svg NO_OUTPUT STATUS 2 STDERR "--svg: a comparison over a design map"
  ARGS solve ${DATA}/compare-inline.toml
       "--set" "sweep.axes=[{parameter = 'compare.machines[0].mechanism.leg_length', values = [1, 1.2]}, {parameter = 'criteria.psi_max', values = [1.8, 2]}]"
       --svg ${DEXCUBE_CLI_DIR}/compare-map.svg)
