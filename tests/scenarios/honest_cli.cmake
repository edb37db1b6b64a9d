# Issue 10's follow-ups: every printed claim true, and the options people
# expect accepted on every command where they mean something (and refused,
# saying why, where they do not).

# ---- --quiet on every command; --threads and --time-limit where they apply ---
dexcube_cli_test(quiet_verify JSON
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 0.1 --quiet
  CHECKS verdict==inside)
dexcube_cli_test(quiet_eval JSON
  ARGS eval ${SCN}/orthoglide.toml --at 0,0,0 --quiet
  CHECKS verdict==inside)
# check validates and echoes the shorthands as the overrides they are.
dexcube_cli_test(check_threads_time_limit_quiet JSON
  STDOUT "task[.]threads = 2\n  task[.]time_limit = 3"
  ARGS check ${SCN}/orthoglide.toml --threads 2 --time-limit 3 --quiet
  CHECKS scenario.task.threads==2)
dexcube_cli_test(check_threads_validated NO_OUTPUT STATUS 2
  STDERR "orthoglide[.]toml: --threads: expected 0 [(]all cores[)] to [0-9]+, got -2"
  ARGS check ${SCN}/orthoglide.toml --threads -2)
dexcube_cli_test(verify_threads_says_why NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: --threads: verify bisects the cube on one thread.*see 'dexcube help verify'"
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 0.1 --threads 2)
foreach(option --threads --time-limit)
  dexcube_cli_test(eval${option}_says_why NO_OUTPUT STATUS 2
    STDERR "^dexcube: error: ${option}: eval evaluates one point at once.*see 'dexcube help eval'"
    ARGS eval ${SCN}/orthoglide.toml --at 0,0,0 ${option} 2)
endforeach()
dexcube_cli_test(verify_figure_says_why NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: --svg: verify draws no figure; pave and solve do"
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 0.1 --svg ${DEXCUBE_CLI_DIR}/verify.svg)
dexcube_cli_test(verify_figure_accuracy_says_why NO_OUTPUT STATUS 2
  STDERR "^dexcube: error: --figure-accuracy: verify draws no figure"
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 0.1 --figure-accuracy 0.1)
# The help lists what each command takes and says what it refuses.
dexcube_cli_test(cli_help_verify_common_options
  STDOUT "\n  --quiet [^\n]*\n.*\n  --time-limit S [^\n]*\n.*takes no --threads"
  ARGS help verify)
dexcube_cli_test(cli_help_eval_common_options STDOUT "\n  --quiet [^\n]*\n.*takes no --threads or --time-limit"
  ARGS help eval)
dexcube_cli_test(cli_help_check_common_options STDOUT "\n  --quiet [^\n]*\n  --threads N [^\n]*\n  --time-limit S "
  ARGS help check)

# ---- verify's witness says which criterion fails there, to 6 decimals --------
# A joint limit, the psi all within range (it used to say "not all in").
dexcube_cli_test(verify_witness_rho_limit JSON
  STDOUT "witness [(]-0[.]213727, -0[.]193727, -0[.]193727[)]: ρ1 = -1[.]175465 outside its limits [[]-1[.]1, -0[.]45[]] [(]ψ = 0[.]822487, 0[.]831720, 1[.]717883, all in [[]0[.]5, 2[.]0[]]"
  NOT_STDOUT "not all in"
  ARGS verify ${DATA}/orthoglide-limits.toml --center 0.086273,0.086273,0.086273 --edge 0.64
  CHECKS verdict==not_inside witness.constraint==rho_limit "witness.psi.2<2")
# An arm angle a hair beyond its limit: rounded to nearest it would print
# the limit itself (-0.350000), so it is rounded away from the range.
dexcube_cli_test(verify_witness_theta_limit JSON
  STDOUT "witness [(]-0[.]150000, -0[.]150000, -0[.]629637[)]: θ3 = -0[.]350001 rad outside its limits [[]-0[.]35, 1[.]05[]]"
  ARGS verify ${SCN}/delta.toml --center 0,0,-0.7 --edge 0.3 "--set" "limits.theta=[-0.35,1.05]"
  CHECKS witness.constraint==theta_limit)
dexcube_cli_test(verify_witness_psi_max JSON
  STDOUT "witness [(]-0[.]235821, -0[.]235821, -0[.]235821[)]: ψ₃ = 2[.]001138 > ψmax = 2[.]0 [(]ψ = "
  ARGS verify ${SCN}/orthoglide.toml --center 0.086,0.086,0.086 --edge 0.6438
  CHECKS witness.constraint==psi_max "witness.point.0==-0.23582141113281252")
dexcube_cli_test(verify_witness_cylinder JSON
  STDOUT "witness [(]-1[.]125000, -1[.]125000, -0[.]750000[)]: it is outside leg 3's cylinder [(]no ψ[)]"
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 3
  CHECKS witness.constraint==reach witness.in_cylinders==OFF)

# A count of one takes the singular in verify's summary too.
dexcube_cli_test(verify_one_piece_singular STDOUT "2 verifications in [^\n]* [(]bisecting: center dextrous, 1 piece inside, 0 outside[)]"
  ARGS verify ${SCN}/orthoglide.toml --center 0,0,0 --edge 0.1)

# ---- with tolerances, "limited by" says for which machine ---------------------
# The robust search's witness is proven outside W for every machine within
# tolerance; the nominal search's only for the nominal machine.
set(URANESX_TOLERANCED "--set" "mechanism.base_radius=7/13 ± 0.0001" "--set" "mechanism.platform_radius=3/26+-0.0001"
    "--set" "mechanism.leg_length=1+-0.0001")
dexcube_cli_test(robust_limited_by_says_machine
  STDOUT "robust [^\n]*\n([^\n]*\n)*  limited by: ψ₁ = [0-9.]+ < ψmin = 0[.]5 [(]the nominal machine's, in double precision[)] at [(][-0-9., ]+[)], the nearest point proven outside W for every machine within tolerance: [^\n]*\n([^\n]*\n)*nominal [(]every tolerance 0[)]:\n([^\n]*\n)*  limited by: ψ₁ = [0-9.]+ < ψmin = 0[.]5 at [(][-0-9., ]+[)], the nearest point proven outside the nominal machine's W: "
  ARGS solve ${SCN}/uranesx.toml ${URANESX_TOLERANCED} --quiet)

# ---- verify stopped by its budget: exit status 3, like pave and solve ---------
dexcube_cli_test(verify_box_limit_status JSON STATUS 3 STDOUT "the budget task[.]max_boxes = 3 is spent"
  ARGS verify ${SCN}/orthoglide.toml --center 0.086,0.086,0.086 --edge 0.64 "--set" task.max_boxes=3
  CHECKS termination==box_limit verdict==unknown)
