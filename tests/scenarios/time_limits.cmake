# task.time_limit holds for the whole run (solver/include/dexcube/deadline.hpp):
# on problems where one certificate, the psi ranges' proofs or a second
# search used to run seconds past it (the Delta under passive joint limits
# ran 3-5 s at --time-limit 1, a sweep row 11 s), the process's wall time,
# measured by run_cli.cmake, stays within the limit plus 3 s. The real
# overrun is a few hundredths of a second (docs/method.md §6, "Limits");
# the 3 s are for a loaded 2-core machine, so that these do not flake.
# Each result must still bracket the optimum: its edge below a bound proven
# by a longer run and its edge_upper above a cube certified by one. The
# accuracies keep every case from converging before its limit on a fast
# machine: the Delta's, 1e-10, is not reached in 10 s on the project's
# 2-core machine (1e-5 converged in 1.7 s there once the search got
# faster, and the 2 s case then ended converged).
set(DELTA_PASSIVE "--set" "task.accuracy=1e-10" "--set" "limits.angle_units=deg" "--set")

# Stopped inside a certificate of 300k verifications (35°: the cube
# 0.135492 certified, none above 0.136462, by the solve at accuracy 1e-3).
dexcube_cli_test(time_limit_delta_passive35 JSON STATUS 3 MAX_SECONDS 5 TIMEOUT 60
  ARGS solve ${SCN}/delta.toml ${DELTA_PASSIVE} limits.passive=35 --time-limit 2 --quiet
  CHECKS termination==time_limit "stats.seconds<5" "edge<0.136463" "edge_upper>0.135491")
# One thread: the certificate's eight parts and the psi ranges run in turn.
dexcube_cli_test(time_limit_delta_passive30_one_thread JSON STATUS 3 MAX_SECONDS 4 TIMEOUT 60
  ARGS solve ${SCN}/delta.toml ${DELTA_PASSIVE} limits.passive=30 --time-limit 1 --threads 1 --quiet
  CHECKS termination==time_limit "edge<0.084828" "edge_upper>0.083867")
# The search on a wide criterion, which certifies many proposals (20 s:
# the cube 0.961522 certified, none above 0.961643).
dexcube_cli_test(time_limit_orthoglide_wide_psi JSON STATUS 3 MAX_SECONDS 5 TIMEOUT 60
  ARGS solve ${SCN}/orthoglide.toml "--set" "criteria.psi=[0.2,20]" "--set" "task.accuracy=1e-5" --time-limit 2 --quiet
  CHECKS termination==time_limit "edge<0.961644" "edge_upper>0.961522")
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
# optimize: the point and family searches of each piece share the limit
# (20 s at this accuracy: the square 0.519406 certified for one machine,
# none above 0.519566 for any). How far 1 s gets depends on the machine, so
# only the bracket is checked (a check "edge>0.5" failed in CI at 0.498).
dexcube_cli_test(time_limit_optimize JSON STATUS 3 MAX_SECONDS 4 TIMEOUT 60
  ARGS solve ${SCN}/uranesx-optimize.toml "--set" "task.accuracy=1e-5" --time-limit 1 --quiet
  CHECKS termination==time_limit "edge<0.519567" "edge_upper>0.519406")


# verify's bisection stops at the limit too, with the verdict it proved by
# then. Under a tolerance the pieces along the band where only some
# machines are dextrous are never decided (neither inside for all nor
# outside for all), so this bisection would run for hours within its
# budget of 10^9 verifications.
set(VERIFY_UNDECIDED verify ${SCN}/orthoglide.toml --center 0.086273015,0.086273015,0.086273015 --edge 0.6439
    "--set" "mechanism.leg_length=1+-0.001" "--set" "task.max_boxes=1000000000")
dexcube_cli_test(time_limit_verify JSON STATUS 3 MAX_SECONDS 4 TIMEOUT 60
  STDOUT "verdict: unknown .*stopped by task[.]time_limit = 1 s"
  ARGS ${VERIFY_UNDECIDED} --time-limit 1
  CHECKS termination==time_limit verdict==unknown "stats.seconds<4")
# The same through solve (task.kind = verify) and task.time_limit.
dexcube_cli_test(time_limit_verify_by_kind JSON STATUS 3 MAX_SECONDS 4 TIMEOUT 60
  ARGS solve ${SCN}/orthoglide.toml "--set" task.kind=verify "--set" "task.center=[0.086273015,0.086273015,0.086273015]"
       "--set" task.edge=0.6439 "--set" "mechanism.leg_length=1+-0.001" "--set" "task.max_boxes=1000000000"
       "--set" task.time_limit=1
  CHECKS task==verify termination==time_limit verdict==unknown)
# The Delta under a 35° passive limit converges (it found no cube within
# 10 s before the certificate's budget was pooled and the passive cosines'
# mean-value form made lazy; docs/method.md §6). The limit is a safety net.
dexcube_cli_test(delta_passive35_converges JSON TIMEOUT 120
  ARGS solve ${SCN}/delta.toml "--set" "limits.angle_units=deg" "--set" "limits.passive=35" --time-limit 60 --quiet
  CHECKS termination==converged "edge>0.1354" "edge_upper<0.1365" "gap<0.001")
