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
