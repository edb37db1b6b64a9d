# task.time_limit holds for the whole run (solver/include/dexcube/deadline.hpp):
# on problems where one certificate, the psi ranges' proofs or a second
# search used to run seconds past it (the Delta under passive joint limits
# ran 3-5 s at --time-limit 1, a sweep row 11 s), the process's wall time,
# measured by run_cli.cmake, stays within the limit plus 3 s. The real
# overrun is a few hundredths of a second (docs/method.md §6, "Limits");
# the 3 s are for a loaded 2-core machine, so that these do not flake.
# Each result must still bracket the optimum: its edge below a bound proven
# by a longer run and its edge_upper above a cube certified by one.
set(DELTA_PASSIVE "--set" "limits.angle_units=deg" "--set")

# Stopped inside a certificate of 400k verifications.
dexcube_cli_test(time_limit_delta_passive35 JSON STATUS 3 MAX_SECONDS 5 TIMEOUT 60
  ARGS solve ${SCN}/delta.toml ${DELTA_PASSIVE} limits.passive=35 --time-limit 2 --quiet
  CHECKS termination==time_limit "stats.seconds<5" "edge<0.164704" "edge_upper>0.06769")
# One thread: the certificate's eight parts and the psi ranges run in turn.
dexcube_cli_test(time_limit_delta_passive30_one_thread JSON STATUS 3 MAX_SECONDS 4 TIMEOUT 60
  ARGS solve ${SCN}/delta.toml ${DELTA_PASSIVE} limits.passive=30 --time-limit 1 --threads 1 --quiet
  CHECKS termination==time_limit "edge<0.084828" "edge_upper>0.083867")
# The search on a wide criterion, which certifies many proposals.
dexcube_cli_test(time_limit_orthoglide_wide_psi JSON STATUS 3 MAX_SECONDS 5 TIMEOUT 60
  ARGS solve ${SCN}/orthoglide.toml "--set" "criteria.psi=[0.2,20]" --time-limit 2 --quiet
  CHECKS termination==time_limit "edge>0.5" "edge_upper>0.9586")
# A machine with tolerances: the nominal search, the bisection at its
# centre and the robust search share the limit (each used to get all of it).
dexcube_cli_test(time_limit_robust JSON STATUS 3 MAX_SECONDS 6 TIMEOUT 60
  ARGS solve ${SCN}/orthoglide.toml "--set" "mechanism.leg_length=1 ± 0.001" "--set" "task.accuracy=1e-6"
       --time-limit 3 --quiet
  CHECKS termination==time_limit "edge<0.644" "edge_upper>0.635")
# Each row of a sweep has the limit of its own: two rows, one at a time.
dexcube_cli_test(time_limit_sweep_rows JSON STATUS 3 MAX_SECONDS 5 TIMEOUT 60
  ARGS solve ${SCN}/delta.toml ${DELTA_PASSIVE} limits.passive=30 "--set" task.kind=sweep
       "--set" sweep.parameter=mechanism.arm_length "--set" "sweep.values=[0.35, 0.36]"
       --time-limit 1 --threads 1 --quiet
  CHECKS rows.0.termination==time_limit rows.1.termination==time_limit
         "rows.0.edge<0.084828" "rows.0.edge_upper>0.083867" "rows.1.edge_upper>0.084685")
# optimize: the point and family searches of each piece share the limit.
dexcube_cli_test(time_limit_optimize JSON STATUS 3 MAX_SECONDS 4 TIMEOUT 60
  ARGS solve ${SCN}/uranesx-optimize.toml --time-limit 1 --quiet
  CHECKS termination==time_limit "edge>0.5" "edge_upper>0.519130")
