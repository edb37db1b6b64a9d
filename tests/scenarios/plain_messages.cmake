# Issue 18, as a new user would try it: every line printed for an empty
# workspace, a region outside it, a figure name, a missing option, a joint
# limit's margin and a robust search says what is true, plainly.

# ---- an empty workspace: the leg cylinders do not meet ------------------------
set(NO_CYLINDERS "--set" "mechanism.leg_length=0.3")
dexcube_cli_test(pave_empty_workspace JSON
  STDOUT "  region: none. the workspace is empty: the three leg cylinders do not intersect [(]the box that holds their intersection is empty in x[)][^\n]*\n  inner area      0  [(]enclosure [[]0, 0[]][)]\n  boundary area   0  [(]enclosure [[]0, 0[]][)]\n  boxes: 0 inner, 0 boundary [(]no wider than 0[.]001[)], 0 outer\n  empty: nothing paved"
  NOT_STDOUT "inf|converged"
  ARGS pave ${SCN}/uranesx.toml ${NO_CYLINDERS}
  CHECKS termination==empty boundary_area==0 boundary_area_enclosure.1==0 inner_volume==0
         region.0.0==inf region.0.1==-inf region_unreachable.workspace_empty==ON
         "region_unreachable.why=~leg cylinders do not intersect")
dexcube_cli_test(solve_empty_workspace JSON
  STDOUT "  no certified square: the workspace is empty: the three leg cylinders do not intersect"
  NOT_STDOUT "inf"
  ARGS solve ${SCN}/uranesx.toml ${NO_CYLINDERS} --quiet
  CHECKS termination==empty edge==0 edge_upper==0 region_unreachable.workspace_empty==ON)

# ---- a task.region outside the workspace bounds --------------------------------
set(FAR_REGION "--set" "task.region=[[5,6],[5,6],[5,6]]")
dexcube_cli_test(solve_region_outside_workspace JSON
  STDOUT "  no certified cube: task[.]region [[]5, 6[]] x [[]5, 6[]] x [[]5, 6[]] does not meet the workspace bounds [[]-1, 1[]] x [[]-1, 1[]] x [[]-1, 1[]] [(]the box that holds every point inside all three leg cylinders. they are apart in x[)], so no point of the region is reachable"
  ARGS solve ${SCN}/orthoglide.toml ${FAR_REGION} --quiet
  CHECKS termination==empty region_unreachable.workspace_empty==OFF)
dexcube_cli_test(pave_region_outside_workspace JSON
  STDOUT "  region [[]5, 6[]] x [[]5, 6[]] x [[]5, 6[]]\n  note: task[.]region [^\n]* does not meet the workspace bounds"
  ARGS pave ${SCN}/orthoglide.toml ${FAR_REGION} --quiet
  CHECKS termination==empty region_unreachable.workspace_empty==OFF)
# A region that meets the bounds gets no note.
dexcube_cli_test(pave_region_inside_workspace_no_note NOT_STDOUT "note:|does not meet"
  ARGS pave ${SCN}/orthoglide.toml "--set" "task.region=[[0,0.5],[0,0.5],[0,0.5]]" "--set" task.accuracy=0.05 --quiet)

# ---- verify says which option it needs -----------------------------------------
dexcube_cli_test(verify_needs_edge NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: [^\n]*orthoglide[.]toml: task[.]edge: missing. verify needs the cube's edge length: give --edge E, or task[.]edge in the scenario\n$"
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0)
dexcube_cli_test(verify_needs_center NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: [^\n]*orthoglide[.]toml: task[.]center: missing. verify needs the cube's centre: give --center X,Y,Z"
  ARGS verify ${SCN}/orthoglide.toml --edge 0.1)

# ---- options before the command --------------------------------------------------
dexcube_cli_test(global_options_before_solve JSON
  ARGS --quiet "--set" task.accuracy=0.01 solve ${SCN}/uranesx.toml
  CHECKS termination==converged "edge>0.5" scenario.overrides.0==task.accuracy=0.01)
dexcube_cli_test(global_json_before_eval STDOUT_JSON
  ARGS --json - --quiet eval ${SCN}/orthoglide.toml --at 0,0,0
  CHECKS verdict==inside)
dexcube_cli_test(help_says_options_may_come_first STDOUT "usage: dexcube [[]--quiet[]] [^\n]* COMMAND SCENARIO [[]OPTIONS[]]\n.*may come before the command"
  ARGS help)

# ---- a figure's name says its format ---------------------------------------------
dexcube_cli_test(figure_svg_named_png NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: --svg [^\n]*/out[.]png: writes SVG, so the file name must end in [.]svg, not [.]png"
  ARGS pave ${SCN}/uranesx.toml --svg ${DEXCUBE_CLI_DIR}/out.png)
# Any case of the extension, and a name without one, are taken.
dexcube_cli_test(figure_svg_upper_case_extension
  ARGS pave ${SCN}/uranesx.toml "--set" task.accuracy=0.05 --svg ${DEXCUBE_CLI_DIR}/upper.SVG --obj ${DEXCUBE_CLI_DIR}/noextension --quiet)

# ---- eval's joint-limit margins, each in its unit ---------------------------------
dexcube_cli_test(eval_limit_margins_in_units JSON
  STDOUT "    actuator limits: margin 0[.]224679 [(]the smallest of ρᵢ − ρmin and ρmax − ρᵢ, at ρ3. >= 0: within its limits[)]\n    passive joint angles: [(]21[.]1343, 18[.]4349, 12[.]9210[)] deg\n    passive joint limit: margin 8[.]865708° [(]the limit 30° − the largest angle, leg 1's. >= 0: within its limits[)]\n    joint limits: every joint within its limits\n"
  NOT_STDOUT "margin 0[.]1[0-9]+ [(]>= 0"
  ARGS eval ${SCN}/orthoglide.toml --at 0.1,0.2,0.3 "--set" limits.passive=30 "--set" limits.angle_units=deg
       "--set" "limits.rho=[-1.1,-0.45]"
  CHECKS "margin_passive_limit>8.8657" "margin_passive_limit<8.8658" "margin_actuator_limits>0.22467"
         "margin_actuator_limits<0.22468")
dexcube_cli_test(eval_theta_margin_in_degrees JSON
  STDOUT "    actuator limits: margin 31[.]523075° [(]the smallest of θᵢ − θmin and θmax − θᵢ, at θ1. >= 0: within its limits[)]\n[^\n]*\n    passive joint limit: margin -37[.]537849° [(]the limit 0[.]5° − the largest angle, leg 1's. < 0: beyond its limits[)]\n    joint limits: a joint beyond its limits: not dextrous"
  ARGS eval ${SCN}/delta.toml --at 0,0,-0.7 "--set" "limits.theta=[-20,60]" "--set" limits.angle_units=deg
       "--set" limits.passive=0.5
  CHECKS "margin_actuator_limits>31.5" "margin_passive_limit<-37.5" "margin_joint_limits<0")

# ---- a robust search: converged to what, and what the limiting point bounds --------
dexcube_cli_test(robust_summary_says_what_converged
  STDOUT "robust [^\n]*\n  certified square[^\n]*\n  proven by this search: [^\n]* has an edge above [0-9.]+ for every machine [(]gap [0-9.]+: the interval model's own bound, loose[)]. the machines within tolerance prove the tighter bound 0[.]519[0-9]+ [(]gap [0-9.e-]+, accuracy 0[.]00[0-9]+, widened from 0[.]001[)]\n([^\n]*\n)*  limited by: [^\n]*, the nearest point proven outside W for every machine within tolerance: 0[.][0-9]+ from the centre [(]max norm[)], so no square about this centre with an edge of 0[.][0-9]+ or more is inside W for any of them\n([^\n]*\n)*  converged [(]its edge is within its accuracy of the machines' bound 0[.]519[0-9]+, not of its own[)]: [^\n]*\nnominal [(]every tolerance 0[)]:\n([^\n]*\n)*  robust square: [^\n]*. gap [0-9.e-]+, within task[.]accuracy = 0[.]001[)]"
  ARGS solve ${SCN}/uranesx.toml "--set" "mechanism.leg_length=1 ± 0.001" --quiet)
