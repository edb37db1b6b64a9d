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
