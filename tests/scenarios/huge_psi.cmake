# A huge psi_max (issue 18): psi_max^2 overflows double (1/psi_max^2 is
# enclosed in [0, 5.6e-309]), and the points beyond psi_max along the
# Orthoglide's parallel singularity form a wall thinner than anything a
# grid or a local solve sees. Before, no cube was certified within 5 s at
# psi_max >= 1e4, although the cube of psi = [0.5, 2] is inside; psi_max =
# 100 certifies 0.813636. The bound checked is reached by the first
# proposal (0.816099, certified within 0.5 s on two cores); the upper bound
# cannot converge beyond about 1e8 (no point near the singularity can be
# proven outside), so only its being above the certified cube is checked.
# A box budget, on one thread, rather than a time limit: the cases stop at
# the same point on any machine (0.04 s here for 1000 boxes), so they check
# the search, not the machine's speed.
dexcube_cli_test(huge_psi_1e300 JSON STATUS 3 TIMEOUT 120
  ARGS solve ${SCN}/orthoglide.toml "--set" "criteria.psi=[0.5,1e300]" --threads 1 --set task.max_boxes=1000 --quiet
  CHECKS termination==box_limit "edge>0.8136" "edge_upper>0.816099")
dexcube_cli_test(huge_psi_dbl_max JSON STATUS 3 TIMEOUT 120
  ARGS solve ${SCN}/orthoglide.toml "--set" "criteria.psi=[0.5,1.797e308]" --threads 1 --set task.max_boxes=1000 --quiet
  CHECKS termination==box_limit "edge>0.8136" "edge_upper>0.816099")
# At 1e4 the wall is thick enough for witnesses: the search converges
# (about 5 s on two cores; the limit is a safety net, not the check): a
# converged edge is within the accuracy of the optimum, above 0.816099.
dexcube_cli_test(huge_psi_1e4_converges JSON STATUS 0 TIMEOUT 180
  ARGS solve ${SCN}/orthoglide.toml "--set" "criteria.psi=[0.5,1e4]" --time-limit 120 --quiet
  CHECKS termination==converged "edge>0.815" "edge_upper>0.816099")
