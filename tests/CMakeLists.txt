include(GoogleTest)

# One test executable per module; all share expect_close.hpp.
# LABELS: ctest labels of all its tests (`threaded`: run under ThreadSanitizer by .ci/run).
function(ttsep_add_test name)
  cmake_parse_arguments(T "" "LABELS" "" ${ARGN})
  add_executable(${name} ${name}.cpp ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ttsep_inner Boost::boost GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set(labels "")
  if(T_LABELS)
    set(labels LABELS ${T_LABELS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ${labels})
endfunction()

ttsep_add_test(test_phase_integrals)
ttsep_add_test(test_single_train_solver)
ttsep_add_test(test_newton LABELS threaded)
ttsep_add_test(test_graded_track)
if(TTSEP_HAVE_IPOPT)  # the graded shapes against the IPOPT transcription too
  target_link_libraries(test_graded_track PRIVATE ttsep_reference)
  target_compile_definitions(test_graded_track PRIVATE TTSEP_GRADED_WITH_REFERENCE=1)
endif()

# --- app layer (app/): unit tests and tests of the real ttsep binary ---
ttsep_add_test(test_app)
target_link_libraries(test_app PRIVATE ttsep_app)
target_compile_definitions(test_app PRIVATE TTSEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `ttsep import ttobench`: reads the project's copy of the data, data/ttobench/.
ttsep_add_test(test_import)
target_link_libraries(test_import PRIVATE ttsep_app)
target_compile_definitions(test_import PRIVATE TTSEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_test(NAME cli_bad_input COMMAND ttsep solve /nonexistent.toml)
set_tests_properties(cli_bad_input PROPERTIES WILL_FAIL TRUE)

set(TTSEP_CLI_GOOD "name = \"cli\"\n[track]\nsignals = [0, 20000, 84000, 132000, 144000]\n")
string(APPEND TTSEP_CLI_GOOD "[leader]\npower = 3\nbrake = 0.3\nresistance = [6.75e-3, 0, 5e-5]\njourney_time = 7200\n")
string(APPEND TTSEP_CLI_GOOD "[follower]\npower = 3\nbrake = 0.3\nresistance = [6.75e-3, 0, 5e-5]\ndepart = 1200\njourney_time = 7200\n")
string(REPLACE "power = 3\nbrake" "power = -3\nbrake" TTSEP_CLI_BAD_POWER "${TTSEP_CLI_GOOD}")
string(REPLACE "[follower]\npower" "[follower]\npowr" TTSEP_CLI_BAD_KEY "${TTSEP_CLI_GOOD}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_power.toml "${TTSEP_CLI_BAD_POWER}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_key.toml "${TTSEP_CLI_BAD_KEY}")

add_test(NAME cli_bad_scenario_fails COMMAND ttsep solve ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_power.toml)
set_tests_properties(cli_bad_scenario_fails PROPERTIES WILL_FAIL TRUE)

function(ttsep_cli_test_exe name exe args rc)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DEXE=${exe} "-DARGS=${args}"
           "-DEXPECT_RC=${rc}" ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
endfunction()
function(ttsep_cli_test name args rc)
  ttsep_cli_test_exe(${name} $<TARGET_FILE:ttsep> "${args}" "${rc}" ${ARGN})
endfunction()
ttsep_cli_test(cli_missing_file_exit2 "solve|/nonexistent.toml" 2
               "-DSTDERR_REGEX=ttsep: error: .*/nonexistent\\.toml")
ttsep_cli_test(cli_bad_power_exit2 "solve|${CMAKE_CURRENT_BINARY_DIR}/cli_bad_power.toml" 2
               "-DSTDERR_REGEX=ttsep: error: .*leader\\.power = -3: must be finite and > 0")
ttsep_cli_test(cli_unknown_key_exit2 "solve|${CMAKE_CURRENT_BINARY_DIR}/cli_bad_key.toml" 2
               "-DSTDERR_REGEX=unknown key 'follower\\.powr'")
ttsep_cli_test(cli_bad_times_exit2 "solve|--times|0,1200,abc" 2
               "-DSTDERR_REGEX=--times item 3 'abc' is not a number")
ttsep_cli_test(cli_no_command_exit2 "" 2 "-DSTDERR_REGEX=ttsep: error:")
ttsep_cli_test(cli_unknown_option_exit2 "solve|--bogus" 2 "-DSTDERR_REGEX=ttsep: error:")
# --version is CMake's project(VERSION); help [COMMAND] prints that command's usage.
ttsep_cli_test(cli_version "--version" 0 "-DSTDOUT_REGEX=^ttsep ${PROJECT_VERSION}\n$")
ttsep_cli_test(cli_help "help" 0 "-DSTDOUT_REGEX=Subcommands:.*optimize.*campaign")
ttsep_cli_test(cli_help_command "help|optimize" 0 "-DSTDOUT_REGEX=--max-evals"
               "-DSTDOUT_NOT_REGEX=Subcommands:")
ttsep_cli_test(cli_help_unknown_exit2 "help|optimise" 2 "-DSTDERR_REGEX=unknown command 'optimise'")
# The hint after a usage error names the command that was run.
ttsep_cli_test(cli_usage_hint_names_command "campaign|--bogus" 2
               "-DSTDERR_REGEX=Run 'ttsep campaign --help'" "-DSTDERR_NOT_REGEX=optimize")
ttsep_cli_test(cli_usage_hint_no_command "--bogus" 2 "-DSTDERR_REGEX=Run 'ttsep --help'")
# The embedded default runs end to end (exit 1 only while a train is not solved).
ttsep_cli_test(cli_default_json "solve|--json" "0|1" "-DSTDOUT_REGEX=\"total_energy\"")
# `ttsep import ttobench` writes a scenario that `ttsep solve` reads; bad flags are exit 2, named.
# A line a train cannot drive: solve and optimize name the train and the reason (exit 1).
ttsep_cli_test(cli_solve_stall_line "solve|${CMAKE_CURRENT_SOURCE_DIR}/stall_line.toml" 1
               "-DSTDERR_REGEX=leader not solved \\(infeasible\\): the train stalls")
ttsep_cli_test(cli_optimize_stall_line "optimize|${CMAKE_CURRENT_SOURCE_DIR}/stall_line.toml|--no-lcm|--quiet" 1
               "-DSTDERR_REGEX=infeasible: leader: cannot drive the line: the train stalls")

set(TTSEP_DATA ${PROJECT_SOURCE_DIR}/data/ttobench)
ttsep_cli_test(cli_import_ttobench
               "import|ttobench|--track|${TTSEP_DATA}/tracks/CH_StGallen_Wil.json|--train|${TTSEP_DATA}/trains/CH_Stadler_KISS_SBB.json|--block-length|2000|--journey-time|1500|--out|${CMAKE_CURRENT_BINARY_DIR}/cli_import.toml" 0
               "-DSTDOUT_REGEX=wrote .*cli_import\\.toml: 'CH_StGallen_Wil-CH_Stadler_KISS_SBB', 29556\\.1 m, 15 sections, 153 gradient rows, 13 speed-limit rows")
ttsep_cli_test(cli_import_no_signals_exit2
               "import|ttobench|--track|${TTSEP_DATA}/tracks/CH_StGallen_Wil.json|--train|${TTSEP_DATA}/trains/CH_Stadler_KISS_SBB.json|--journey-time|1500|--out|${CMAKE_CURRENT_BINARY_DIR}/cli_import_bad.toml" 2
               "-DSTDERR_REGEX=ttsep: error: give the signals: --signals X1,X2,\\.\\.\\. \\(m from the leg start\\) or --block-length M")
ttsep_cli_test(cli_import_bad_stop_exit2
               "import|ttobench|--track|${TTSEP_DATA}/tracks/00_reference.json|--train|${TTSEP_DATA}/trains/NL_Intercity_VIRM6.json|--block-length|2000|--journey-factor|1.2|--from-stop|2|--to-stop|1|--out|${CMAKE_CURRENT_BINARY_DIR}/cli_import_bad.toml" 2
               "-DSTDERR_REGEX=--to-stop = 1: must be after --from-stop = 2")
ttsep_cli_test(cli_import_missing_out_exit2
               "import|ttobench|--track|${TTSEP_DATA}/tracks/00_reference.json|--train|${TTSEP_DATA}/trains/NL_Intercity_VIRM6.json" 2
               "-DSTDERR_REGEX=--out is required.*Run 'ttsep import --help'")

# --- outer search (outer/) ---
ttsep_add_test(test_outer_search LABELS threaded)
target_link_libraries(test_outer_search PRIVATE ttsep_outer ttsep_app)
target_compile_definitions(test_outer_search PRIVATE TTSEP_BENCH_SCENARIOS="${PROJECT_SOURCE_DIR}/bench/scenarios"
                                                     TTSEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ttsep_add_test(test_fleet LABELS threaded)
target_link_libraries(test_fleet PRIVATE ttsep_outer ttsep_app)

if(TTSEP_HAVE_LCM)
  ttsep_add_test(test_outer_lcm)
  target_link_libraries(test_outer_lcm PRIVATE ttsep_outer ttsep_app ttsep_lcmtypes)
endif()

# --- ttsep optimize (never the default LCM URL in tests: --no-lcm or memq://) ---
ttsep_cli_test(cli_optimize_json "optimize|--json|--lcm-url|memq://" 0
               "-DSTDOUT_REGEX=\"kkt_residual\": [0-9]")
ttsep_cli_test(cli_optimize_tables "optimize|--no-lcm|--strategy|sbplx" 0
               "-DSTDOUT_REGEX=vs the scenario's \\[times\\]")
ttsep_cli_test(cli_optimize_bad_strategy_exit2 "optimize|--no-lcm|--strategy|simplex" 2
               "-DSTDERR_REGEX=strategy 'simplex' is unknown")
# Option errors name the flag as typed, not the options struct's field.
ttsep_cli_test(cli_optimize_bad_threads_exit2 "optimize|--no-lcm|--threads|-1" 2
               "-DSTDERR_REGEX=error: --threads = -1: must be >= 0")
ttsep_cli_test(cli_optimize_bad_max_time_exit2 "optimize|--no-lcm|--max-time|-1" 2
               "-DSTDERR_REGEX=error: --max-time = -1: must be finite and > 0")
ttsep_cli_test(cli_optimize_bad_max_evals_exit2 "optimize|--no-lcm|--max-evals|0" 2
               "-DSTDERR_REGEX=error: --max-evals = 0: must be >= 1")
if(TTSEP_HAVE_LCM)
  # An --lcm-url that LCM cannot open is a bad option, not a warning.
  ttsep_cli_test(cli_optimize_bad_lcm_url_exit2 "optimize|--lcm-url|bogus://x" 2
                 "-DSTDERR_REGEX=error: --lcm-url = 'bogus://x': LCM cannot open it")
  ttsep_cli_test(cli_campaign_bad_lcm_url_exit2
                 "campaign|${CMAKE_CURRENT_SOURCE_DIR}/campaign_small.toml|--lcm-url|bogus://x|--out|${CMAKE_CURRENT_BINARY_DIR}/campaign_bad_url" 2
                 "-DSTDERR_REGEX=error: --lcm-url = 'bogus://x': LCM cannot open it")
endif()
# Progress on stderr once a run is long (--progress-after 0: every run), one line at a time
# when stderr is not a terminal; --quiet: none.
ttsep_cli_test(cli_optimize_progress_lines "optimize|--no-lcm|--progress-after|0" 0
               "-DSTDERR_REGEX=^ttsep optimize: 1 evaluations, .*\nttsep optimize: [0-9]+ evaluations, best J = [0-9.]+ J/kg \\(\\+[0-9.]+ J/kg, \\+[0-9.]+ % over the trains alone\\), [0-9.]+ s, done\n$")
ttsep_cli_test(cli_optimize_quiet "optimize|--no-lcm|--quiet|--progress-after|0" 0 "-DSTDERR_EMPTY=1")
ttsep_cli_test(cli_optimize_bad_progress_after_exit2 "optimize|--no-lcm|--progress-after|-1" 2
               "-DSTDERR_REGEX=error: --progress-after = -1: must be finite and >= 0")
ttsep_cli_test(cli_optimize_bad_scenario_exit2 "optimize|--no-lcm|${CMAKE_CURRENT_BINARY_DIR}/cli_bad_power.toml" 2
               "-DSTDERR_REGEX=leader\\.power = -3")

# --- the generated Java classes decode a real run (TCP hub on the loopback) ---
if(TTSEP_HAVE_LCM AND TTSEP_LCM_TYPES_JAR AND Java_JAVAC_EXECUTABLE AND Java_JAVA_EXECUTABLE)
  add_test(NAME lcm_java_decodes_a_run
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/java_decode.sh $<TARGET_FILE:ttsep>
                   ${TTSEP_LCM_JAR} ${TTSEP_LCM_TYPES_JAR} ${Java_JAVAC_EXECUTABLE}
                   ${Java_JAVA_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/java
                   ${CMAKE_CURRENT_BINARY_DIR}/java_decode)
  set_tests_properties(lcm_java_decodes_a_run PROPERTIES TIMEOUT 120)
  add_test(NAME lcm_java_decodes_a_fleet_run
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/java_decode.sh $<TARGET_FILE:ttsep>
                   ${TTSEP_LCM_JAR} ${TTSEP_LCM_TYPES_JAR} ${Java_JAVAC_EXECUTABLE}
                   ${Java_JAVA_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/java
                   ${CMAKE_CURRENT_BINARY_DIR}/java_decode_fleet
                   ${CMAKE_CURRENT_SOURCE_DIR}/reference_scenarios/fleet-3-mixed.toml fleet-3-mixed 3 2 8)
  set_tests_properties(lcm_java_decodes_a_fleet_run PROPERTIES TIMEOUT 120)
  # The spy launcher: the types it decodes, and --log's bad input (the window itself needs a display).
  set(spy ${PROJECT_BINARY_DIR}/lcmtypes/lcm-spy)
  add_test(NAME lcm_spy_lists_the_v2_types COMMAND sh -c "test \"$($0 --list-types | tr '\\n' ' ')\" = 'ttsep.campaign_t ttsep.progress_t ttsep.progress_v2_t ttsep.result_t ttsep.result_v2_t ttsep.train_result_t '" ${spy})
  set(exit2 "out=$(\"$0\" --log \"$1\" $2 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q \"$3\"")
  add_test(NAME lcm_spy_log_missing_exit2 COMMAND sh -c "${exit2}" ${spy} /nonexistent/run.lcmlog 1
           "no such log file")
  add_test(NAME lcm_spy_log_bad_speed_exit2 COMMAND sh -c "${exit2}" ${spy}
           ${CMAKE_CURRENT_SOURCE_DIR}/java/DecodeRun.java 0 "SPEED = '0': must be a number > 0")
  # lcm-spy's own viewer, off-screen: NaN energies (infeasible evaluations) are no points.
  find_file(TTSEP_JCHART2D_JAR jchart2d.jar PATHS /usr/share/java NO_DEFAULT_PATH)
  if(TTSEP_JCHART2D_JAR)
    set(spy_cp "${TTSEP_LCM_JAR}:${TTSEP_LCM_TYPES_JAR}:${TTSEP_JCHART2D_JAR}")
    add_test(NAME lcm_spy_plots_no_point_for_nan
             COMMAND bash -c "rm -rf \"$1\" && mkdir -p \"$1\" && \"$2\" -nowarn -cp \"$4\" -d \"$1\" \"$5\" && \"$3\" -Djava.awt.headless=true -cp \"$4:$1\" lcm.spy.SpyPlotsNoNaN"
                     bash ${CMAKE_CURRENT_BINARY_DIR}/spy_nan ${Java_JAVAC_EXECUTABLE} ${Java_JAVA_EXECUTABLE}
                     ${spy_cp} ${CMAKE_CURRENT_SOURCE_DIR}/java/SpyPlotsNoNaN.java)
    set_tests_properties(lcm_spy_plots_no_point_for_nan PROPERTIES TIMEOUT 60)
  endif()
endif()

# --- reference solver (reference/, only with IPOPT): unit tests, ttsep against it, the command ---
if(TTSEP_HAVE_IPOPT)
  ttsep_add_test(test_reference)
  target_link_libraries(test_reference PRIVATE ttsep_reference ttsep_outer ttsep_app)
  target_compile_definitions(test_reference PRIVATE
    TTSEP_REFERENCE_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/reference_scenarios"
    TTSEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  ttsep_cli_test(cli_reference_json "reference|--json|--points-per-km|2" 0
                 "-DSTDOUT_REGEX=\"status\": \"optimal\"")
  # A real line end to end: profiles, force limit, maximum speed and masses from the scenario.
  ttsep_cli_test(cli_reference_real_line_json
                 "reference|${CMAKE_CURRENT_SOURCE_DIR}/real_line_reference.toml|--json|--points-per-km|4" 0
                 "-DSTDOUT_REGEX=\"status\": \"optimal\".*\"total_energy_kwh\": 48\\.2[0-9]*")
  ttsep_cli_test(cli_reference_real_line_tables
                 "reference|${CMAKE_CURRENT_SOURCE_DIR}/real_line_reference.toml|--points-per-km|4" 0
                 "-DSTDOUT_REGEX=line: 6 gradient rows, 4 speed-limit rows.*total energy +1091\\.[0-9]+ J/kg = 48\\.20[0-9] kWh")
  ttsep_cli_test(cli_reference_tables "reference|--points-per-km|2" 0
                 "-DSTDOUT_REGEX=total energy +9[0-9][0-9][0-9]\\.[0-9]+ J/kg")
  ttsep_cli_test(cli_reference_bad_points_exit2 "reference|--points-per-km|0" 2
                 "-DSTDERR_REGEX=--points-per-km = 0: must be")
  ttsep_cli_test(cli_reference_bad_hessian_exit2 "reference|--hessian|newton" 2
                 "-DSTDERR_REGEX=--hessian = 'newton'")
  ttsep_cli_test(cli_reference_bad_scenario_exit2 "reference|${CMAKE_CURRENT_BINARY_DIR}/cli_bad_power.toml" 2
                 "-DSTDERR_REGEX=leader\\.power = -3")
  ttsep_cli_test(cli_reference_times_json "reference|--json|--points-per-km|2|--times|0,1200,3600,6000,7200,8400" 0
                 "-DSTDOUT_REGEX=\"times\": \\[[^a-z]*3600")
  ttsep_cli_test(cli_reference_bad_times_exit2 "reference|--times|0,1200,3600" 2
                 "-DSTDERR_REGEX=--times has 3 entries")
  set(fleet3 ${CMAKE_CURRENT_SOURCE_DIR}/reference_scenarios/fleet-3-mixed.toml)
  ttsep_cli_test(cli_reference_fleet_tables "reference|${fleet3}|--points-per-km|4" 0
                 "-DSTDOUT_REGEX=3 trains, .*freight -> express: [0-9.]+ s at x_[0-9].*  total +9[0-9][0-9]\\.[0-9]+ \\(discretised")
  ttsep_cli_test(cli_reference_fleet_times_exit2 "reference|${fleet3}|--times|0,1,2,3,4,5,6,7" 2
                 "-DSTDERR_REGEX=--times: the appointed times .* is a fleet of 3 trains")
  ttsep_cli_test(cli_reference_not_solved_exit1 "reference|--points-per-km|2|--max-iterations|1" 1
                 "-DSTDERR_REGEX=limit_reached \\(IPOPT: Maximum_Iterations_Exceeded\\)")
endif()
# --- campaigns (app/campaign_*): unit tests, and the real binary killed mid-way and resumed ---
ttsep_add_test(test_campaign LABELS threaded)
target_link_libraries(test_campaign PRIVATE ttsep_app)
if(TTSEP_HAVE_LCM)
  target_link_libraries(test_campaign PRIVATE ttsep_lcmtypes)
endif()
add_test(NAME cli_campaign_kill_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_kill_resume.sh $<TARGET_FILE:ttsep>
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign_kill_resume)
set_tests_properties(cli_campaign_kill_resume PROPERTIES TIMEOUT 180)
ttsep_cli_test(cli_campaign_missing_spec_exit2 "campaign|/nonexistent.toml|--no-lcm" 2
               "-DSTDERR_REGEX=ttsep: error: /nonexistent\\.toml: cannot read")
ttsep_cli_test(cli_campaign_bad_shard_exit2 "campaign|${CMAKE_CURRENT_SOURCE_DIR}/campaign_small.toml|--no-lcm|--shard|4/3" 2
               "-DSTDERR_REGEX=--shard = '4/3': I must be in 1\\.\\.N")
ttsep_cli_test(cli_merge_missing_exit2 "merge|${CMAKE_CURRENT_BINARY_DIR}/merge_out|/nonexistent_dir" 2
               "-DSTDERR_REGEX=merge: /nonexistent_dir/campaign\\.json")
ttsep_cli_test(cli_merge_out_missing_exit2 "merge|--out|${CMAKE_CURRENT_BINARY_DIR}/merge_out|/nonexistent_dir" 2
               "-DSTDERR_REGEX=merge: /nonexistent_dir/campaign\\.json")
ttsep_cli_test(cli_merge_no_dirs_exit2 "merge|${CMAKE_CURRENT_BINARY_DIR}/merge_out" 2
               "-DSTDERR_REGEX=merge: no shard folders given")
ttsep_cli_test(cli_campaign_shard_slurm_outside_slurm_exit2
               "campaign|${CMAKE_CURRENT_SOURCE_DIR}/campaign_small.toml|--no-lcm|--shard|slurm" 2
               "-DSTDERR_REGEX=--shard slurm: SLURM_ARRAY_TASK_ID is not set")
ttsep_cli_test(cli_campaign_bad_jobs_exit1
               "campaign|${CMAKE_CURRENT_SOURCE_DIR}/campaign_bad.toml|--no-lcm|--out|${CMAKE_CURRENT_BINARY_DIR}/campaign_bad" 1
               "-DSTDOUT_REGEX=campaign some_failed: 4 jobs, 4 run, 0 resumed, 3 failed")
# The output phases say what they do; --no-plots skips the plots.
ttsep_cli_test(cli_campaign_no_plots
               "campaign|${CMAKE_CURRENT_SOURCE_DIR}/campaign_bad.toml|--no-lcm|--no-plots|--out|${CMAKE_CURRENT_BINARY_DIR}/campaign_no_plots" 1
               "-DSTDOUT_REGEX=\nwriting runs\\.csv, summary\\.json and profiles/ \\.\\.\\.  \\(elapsed [0-9]+s\\)\ndone: 4/4 jobs"
               "-DSTDOUT_NOT_REGEX=drawing")
ttsep_cli_test(cli_campaign_bad_out_exit2 "campaign|${CMAKE_CURRENT_SOURCE_DIR}/campaign_bad.toml|--no-lcm|--out|/proc/ttsep_cannot_write" 2
               "-DSTDERR_REGEX=--out = '/proc/ttsep_cannot_write': cannot create the folder")

# --- set-up: every file the build used comes from a package scripts/install-deps.sh installs ---
# (a machine with a hand-installed package builds where a bare Debian 12 does not; this reads the
# build tree's link lines and dependency files, so it runs after the build, as ctest does)
find_package(Python3 3.11 COMPONENTS Interpreter REQUIRED)
add_test(NAME setup_install_closure
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/install_closure.py
                 ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}/scripts/install-deps.sh)
set_tests_properties(setup_install_closure PROPERTIES TIMEOUT 120
                     ENVIRONMENT "CXX=${CMAKE_CXX_COMPILER}")

# --- install: `cmake --install` to a prefix gives a ttsep, lcm-spy launcher and types jar that work ---
set(TTSEP_INSTALL_CHECK_JAVA "")
if(TTSEP_HAVE_LCM AND TTSEP_LCM_TYPES_JAR AND Java_JAVAC_EXECUTABLE AND Java_JAVA_EXECUTABLE)
  set(TTSEP_INSTALL_CHECK_JAVA ${TTSEP_LCM_JAR} ${Java_JAVAC_EXECUTABLE} ${Java_JAVA_EXECUTABLE}
      ${CMAKE_CURRENT_SOURCE_DIR}/java)
endif()
add_test(NAME install_prefix_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install_check ${TTSEP_INSTALL_CHECK_JAVA})
set_tests_properties(install_prefix_runs PROPERTIES TIMEOUT 120)

# --- Slurm: scripts/slurm on a real single-node cluster started by the test (root, slurm-wlm,
# munge); it fails, saying why, where the cluster cannot start ---
add_test(NAME slurm_cluster_campaign
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_cluster)
set_tests_properties(slurm_cluster_campaign PROPERTIES TIMEOUT 280)

# --- the documentation (python3 >= 3.11, from install-deps.sh): every README example runs, every
# cited path and theory section exists ---
add_test(NAME check_citations
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_citations.py ${PROJECT_SOURCE_DIR})
# Java and lcm.jar run LCM's TCP hub for the README's LCM example (tests never multicast).
add_test(NAME readme_examples
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.py
                 ${PROJECT_SOURCE_DIR}/README.md $<TARGET_FILE:ttsep> ${Java_JAVA_EXECUTABLE} ${TTSEP_LCM_JAR})
set_tests_properties(readme_examples PROPERTIES TIMEOUT 300)
# scripts/reference-long-lines.sh runs through its scenarios (the reference solver stubbed out):
# 3 lines x 3 meshes = 9 rows.
add_test(NAME reference_long_lines_script
         COMMAND bash -c "bash \"$0\" \"$1\" \"$2\" && test $(grep -cE '^[|] (reference-line16 [|] 16|line64-mixed [|] 64|reference-line256 [|] 256) [|]' \"$2\") -eq 9"
                 ${PROJECT_SOURCE_DIR}/scripts/reference-long-lines.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/reference_long_lines_stub.sh
                 ${CMAKE_CURRENT_BINARY_DIR}/reference-long-lines.md)
set_tests_properties(reference_long_lines_script PROPERTIES ENVIRONMENT "TTSEP_REAL=$<TARGET_FILE:ttsep>")
# scripts/import-acceptance.sh imports issue 14's acceptance matrix: 11 lines x 3 trains x 3
# journey factors, every file read back by `ttsep import` itself.
add_test(NAME import_acceptance_script
         COMMAND bash -c "bash \"$0\" \"$1\" \"$2\" && test $(ls \"$2\"/*.toml | wc -l) -eq 99"
                 ${PROJECT_SOURCE_DIR}/scripts/import-acceptance.sh $<TARGET_FILE:ttsep>
                 ${CMAKE_CURRENT_BINARY_DIR}/acceptance-scenarios)
# The two documentation checks catch what they are for (a new unclassified example, a stale path).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/docs_bad/README.md
     "see `docs/missing.md` and theory.md section 3\n```sh\nttsep-new-tool --flag\n```\n```\nsome new text block\n```\n")  # check_citations: not a citation
add_test(NAME readme_examples_rejects_unknown
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.py
                 ${CMAKE_CURRENT_BINARY_DIR}/docs_bad/README.md $<TARGET_FILE:ttsep>)
set_tests_properties(readme_examples_rejects_unknown PROPERTIES PASS_REGULAR_EXPRESSION
  "command 'ttsep-new-tool' is not classified.*untagged block not in TEXT_BLOCKS.*2 failures")
add_test(NAME check_citations_rejects_stale
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_citations.py ${CMAKE_CURRENT_BINARY_DIR}/docs_bad)
set_tests_properties(check_citations_rejects_stale PROPERTIES PASS_REGULAR_EXPRESSION
  "'docs/missing.md' does not exist.*'theory.md section 3': cite docs/theory.md.*2 unresolved")  # check_citations: not a citation

# --- hostile input and output faults (issue 11) ---
# A seeded fuzz run of solve, optimize and campaign (a few hundred files, under a minute).
add_test(NAME cli_fuzz_inputs
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_inputs.py $<TARGET_FILE:ttsep>
                 ${CMAKE_CURRENT_BINARY_DIR}/fuzz_inputs ${PROJECT_SOURCE_DIR}/bench/scenarios/seed.toml)
set_tests_properties(cli_fuzz_inputs PROPERTIES TIMEOUT 600)
# Two writers, read-only mounts, a 0555 folder, full disks (mounts need root; skipped without).
add_test(NAME cli_output_faults
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_faults.sh $<TARGET_FILE:ttsep>
                 ${CMAKE_CURRENT_BINARY_DIR}/output_faults ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cli_output_faults PROPERTIES TIMEOUT 300)
ttsep_cli_test(cli_directory_scenario_exit2 "solve|/tmp" 2 "-DSTDERR_REGEX=scenario file '/tmp' is a directory")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/campaign_dev_zero.toml "scenarios = [\"/dev/zero\"]\n")
ttsep_cli_test(cli_campaign_dev_zero_exit2 "campaign|${CMAKE_CURRENT_BINARY_DIR}/campaign_dev_zero.toml|--no-lcm" 2
               "-DSTDERR_REGEX=scenarios\\[0\\] = \"/dev/zero\": cannot read the scenario: '/dev/zero' is a device")
set_tests_properties(cli_campaign_dev_zero_exit2 PROPERTIES TIMEOUT 30)

# The threaded tests (multi-start pool, campaign pool): what .ci/run runs under ThreadSanitizer.
set_tests_properties(cli_campaign_kill_resume cli_output_faults PROPERTIES LABELS threaded)

# --- random campaign of window sets (issue 13, tools/random_windows.cpp) ---
# The tool's plumbing: a small seeded run that writes a summary and valid reproducers (exit 0:
# every set solved, 1: some not; 2 and 3 are its own errors).
ttsep_cli_test_exe(random_windows_tool_runs $<TARGET_FILE:ttsep_random_windows>
                   "--seed|3|--scenarios|4|--sets|10|--threads|1|--out-dir|${CMAKE_CURRENT_BINARY_DIR}/random_windows_out"
                   "0|1" "-DSTDOUT_REGEX=\"window_sets\": 40")
# The seeded sample of 2,000 window sets (4,000 solves): every solve optimal and passing the
# tool's checks, except failures of the one documented class (--allow-known: a follower
# not_converged whose earliest time within 1 ms of its latest-run bound stalls with the final
# block a peak; README "Known limitations" of the inner solver, with its rate). Any other
# failure, or an optimal answer failing a check, fails the test (the tool exits 1).
ttsep_cli_test_exe(random_windows_sample $<TARGET_FILE:ttsep_random_windows>
                   "--seed|2|--scenarios|40|--sets|50|--threads|1|--allow-known|--json|-|--out-dir|${CMAKE_CURRENT_BINARY_DIR}/random_windows_sample"
                   0 "-DSTDOUT_REGEX=\"window_sets\": 2000" "-DSTDOUT_NOT_REGEX=wrong_optimal|\"infeasible\"")
set_tests_properties(random_windows_sample PROPERTIES LABELS random_campaign TIMEOUT 900)
# The mechanism the documented class is recognised by: the failing follower's message names
# the chain its continuation stalled in, the final block after the new pin a peak.
ttsep_cli_test(random_windows_known_class_message
               "solve|${CMAKE_CURRENT_SOURCE_DIR}/random_windows/known-within-1ms-follower-top-speed.toml" 1
               "-DSTDERR_REGEX=could not impose the window at signal 7 \\(pin 7E, furthest 0\\.[0-9]+ of the move: [a-z_ 0-9EL]* 7E\\* peak, sigma after -[0-9]")
set_tests_properties(random_windows_known_class_message PROPERTIES LABELS random_campaign)
# Reproducers: fixed ones must stay solved; the known ones are disabled until their class is.
file(GLOB TTSEP_RANDOM_WINDOWS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/random_windows/*.toml)
foreach(file ${TTSEP_RANDOM_WINDOWS_FILES})
  get_filename_component(stem ${file} NAME_WE)
  if(stem MATCHES "^infeasible-")
    # Infeasible ones (each window alone met by the fastest run) must be refused by name.
    ttsep_cli_test(random_windows_${stem} "solve|${file}" 1 "-DSTDERR_REGEX=not solved \\(infeasible\\)")
  else()
    ttsep_cli_test(random_windows_${stem} "solve|${file}" 0)
  endif()
  if(stem MATCHES "^known-")
    set_tests_properties(random_windows_${stem} PROPERTIES LABELS random_campaign DISABLED TRUE)
  endif()
endforeach()
