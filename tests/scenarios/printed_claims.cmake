# What the dexcube command prints says what was run (issue 10: printed
# claims that are true). Included from CMakeLists.txt, which defines
# dexcube_cli_test, SCN and DATA.

# A sweep's table names the parameter and what each column is: for values
# the parameter as written and the decimal nearest it (not "value  value"),
# for offsets the offset and the parameter it gives.
dexcube_cli_test(sweep_values_header
  ARGS solve ${DATA}/custom-sweep.toml
  STDOUT "\n +leg_length +≈ decimal +center +edge +edge_upper"
  NOT_STDOUT "value +value")
dexcube_cli_test(sweep_offsets_header
  ARGS solve ${SCN}/uranesx-sweep.toml
  STDOUT "\n +offset +base_radius +center +edge +edge_upper[^\n]*\n +0 +0[.]538462 ")

# A solve with tolerances: the robust search runs at a widened accuracy,
# and its own line says so; the nominal search's line gives task.accuracy.
dexcube_cli_test(tolerance_lines_state_their_accuracy
  ARGS solve ${SCN}/uranesx.toml "--set" "mechanism.base_radius=7/13 ± 0.001"
       "--set" "mechanism.platform_radius=3/26 ± 0.001" "--set" "mechanism.leg_length=1 ± 0.001"
  STDOUT "accuracy widened to 0[.][0-9]+[)]:\n[^\n]*\n[^\n]*accuracy 0[.][0-9]+, widened from 0[.]001[)]\n.*nominal [(]every tolerance 0[)]:\n[^\n]*\n[^\n]*[(]gap [0-9.e-]+, accuracy 0[.]001[)]\n"
  NOT_STDOUT "accuracy widened to[^\n]*:\n[^\n]*\n[^\n]*accuracy 0[.]001[)]")
# The robust search has a box budget of its own: a box_limit there says so
# (a search that converges prints no box_limit line at all).
dexcube_cli_test(tolerance_box_limit_names_its_budget
  ARGS solve ${SCN}/uranesx.toml "--set" "mechanism.base_radius=7/13 ± 0.001"
       "--set" "mechanism.platform_radius=3/26 ± 0.001" "--set" "mechanism.leg_length=1 ± 0.001"
  NOT_STDOUT "box_limit: [^\n]* s on [0-9]+ threads?\n")

# eval prints no negative zero: at a point just inside the unit sphere the
# Orthoglide's rho_i are about -1e-7, printed 0.000000 (not -0.000000).
dexcube_cli_test(eval_no_negative_zero
  ARGS eval ${SCN}/orthoglide.toml --at 0.48,0.6,0.6399999
  STDOUT "actuators: ρ = [(]0[.]000000, 0[.]000000, 0[.]000000[)]"
  NOT_STDOUT "-0[.]0+[^0-9]")
# A revolute machine's psi is a length per radian, and the header says so.
dexcube_cli_test(eval_delta_psi_unit
  ARGS eval ${SCN}/delta.toml --at 0,0,-0.7
  STDOUT "^dexcube eval: delta [(]3D, units: m, psi in m/rad[)], psi in [[]0[.]15, 0[.]6[]]")

# A design map calls its best design the grid's optimum only when that is
# proven (no other design's edge_upper exceeds its edge): two designs 0.001
# apart solved to 0.05 overlap, so it is not said; 0.2 apart at 0.001 it is.
dexcube_cli_test(map_optimum_not_claimed JSON
  ARGS solve ${SCN}/uranesx-map.toml "--set" "sweep.axes[0].offsets=[0, 0.001]" "--set" "sweep.axes[1].values=[1]"
       "--set" "task.accuracy=0.05"
  NOT_STDOUT "optimum"
  CHECKS best.proven_optimum==OFF "best.edge<0.52")
dexcube_cli_test(map_optimum_claimed JSON
  ARGS solve ${SCN}/uranesx-map.toml "--set" "sweep.axes[0].offsets=[0, 0.2]" "--set" "sweep.axes[1].values=[1]"
  STDOUT "no design of the grid has a square above [0-9.]+ [(]proven[)]; this design is the grid's optimum [(]proven: no other design's bound exceeds its edge[)]"
  CHECKS best.proven_optimum==ON best.point==0)
