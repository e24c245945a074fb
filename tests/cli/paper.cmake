# CLI tests of `roughcool paper`. Included from tests/CMakeLists.txt it registers the tests; run as
# cmake -DEXE=... -DWORK=... -DDOC=docs/paper.md -P paper.cmake it is the scripted test: `paper --quick` with its
# JSON checked (ten figures, verdicts from the allowed set, the pure-theory figures agree, the page and every image
# it names written), the run resumed from what it kept, and every command docs/paper.md shows run here.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  roughcool_cli_test(paper_no_out 2 "--out is required" paper --quick)
  # One range for --replicas in the help, the program's check and the library's: 0 or [2, 64].
  set(paper_replicas_range "allowed 0 \\(the mode's default: 2 quick, 8 full\\) or an integer in \\[2, 64\\]")
  roughcool_cli_test(paper_replicas_one 2 "replicas = 1 is out of range: ${paper_replicas_range}"
                     paper --quick --replicas 1 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_paper_one)
  roughcool_cli_test(paper_replicas_above 2 "replicas = 65 is out of range: ${paper_replicas_range}"
                     paper --replicas 65 --out x)
  roughcool_cli_test(paper_replicas_help 0 "`--replicas` \\| INT:0 \\(the mode's default: 2 quick, 8 full\\) or an integer in \\[2, 64\\]"
                     help-markdown)
  roughcool_cli_test(paper_density_unknown 2 "paper-density" paper --quick --paper-density volume --out x)
  # A directory that holds someone's files is refused (one line naming --force), and the files stay.
  add_test(NAME cli_paper_refuses_foreign_directory
    COMMAND bash -c "set -e; d=cli_paper_foreign; rm -rf $d; mkdir -p $d; echo mine > $d/notes.txt; \
      ! $<TARGET_FILE:roughcool> paper --quick --out $d 2> $d.err; grep -q -- '(--force, or another --out)' $d.err; \
      test $(wc -l < $d.err) -eq 1; grep -q mine $d/notes.txt; test ! -e $d/index.html"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  # report --scene fig10: t_c by the documented rule, an explicit --tc overrides it.
  roughcool_cli_test(report_fig10_tc_rule 0 "\"tc\":0\\.0001,"
                     report --scene fig10 --N 400 --dsmc-N 0 --tau-max 1 --replicas 1 --no-plots --json --force
                     -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_fig10)
  roughcool_cli_test(report_fig10_tc_given 0 "\"tc\":0\\.01,"
                     report --scene fig10 --tc 0.01 --N 400 --dsmc-N 0 --tau-max 1 --replicas 1 --no-plots --json --force
                     -o ${CMAKE_CURRENT_BINARY_DIR}/cli_report_fig10_tc)
  add_test(NAME cli_paper_quick
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_paper
            -DDOC=${PROJECT_SOURCE_DIR}/docs/paper.md -DREADME=${PROJECT_SOURCE_DIR}/README.md
            -P ${CMAKE_CURRENT_LIST_FILE})
  set_tests_properties(cli_paper_quick PROPERTIES TIMEOUT 400 FIXTURES_SETUP paper_page)
  # The page in headless Chromium: every image loads (skipped, saying so, when chromium is not installed).
  add_test(NAME cli_paper_page_in_chromium
    COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/paper_page.sh ${CMAKE_CURRENT_BINARY_DIR}/cli_paper/quick)
  set_tests_properties(cli_paper_page_in_chromium PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED paper_page SKIP_RETURN_CODE 77)
  # The full mode ran for minutes without saying so: its cost comes first (killed after 3 s: only that line matters).
  add_test(NAME cli_paper_full_announces_its_cost
    COMMAND bash -c "rm -rf paper_full_cost && timeout -s KILL 3 $<TARGET_FILE:roughcool> paper --out paper_full_cost 2>&1 >/dev/null | head -1"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_paper_full_announces_its_cost PROPERTIES PASS_REGULAR_EXPRESSION
    "^paper: full mode, 8 replicas: about 151 s of processor time as measured in docs/paper.md, on one core: some 3 min")
  return()
endif()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# The commands docs/paper.md shows (indented lines "    roughcool ..."): each must be one this test runs.
set(runs_here
  "roughcool paper --quick --out quick --json"
  "roughcool report --scene fig10 --replicas 2 --no-plots --json -o fig10"
  "roughcool sim --phi 0.101 --eps 0.3 --mu 0.2 --beta0 0.5 --beta-min -0.9 --tau-max 1e7 --out collapse"
  "roughcool sim --phi 0.101 --eps 0.3 --mu 0.2 --beta0 0.5 --beta-min -0.9 --tc 1e-4 --tau-max 1e7 --out tc")
file(STRINGS ${DOC} doc_lines REGEX "^    roughcool ")
foreach(line ${doc_lines})
  string(STRIP "${line}" cmd)
  list(FIND runs_here "${cmd}" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "docs/paper.md shows `${cmd}`, which no test runs")
  endif()
endforeach()
# The README's paper command, too.
file(STRINGS ${README} readme_lines REGEX "^    build/apps/roughcool paper ")
if(NOT readme_lines)
  message(FATAL_ERROR "the README shows no `roughcool paper` command")
endif()
foreach(line ${readme_lines})
  string(REGEX REPLACE "#.*" "" cmd "${line}")
  string(STRIP "${cmd}" cmd)
  string(REGEX REPLACE "^build/apps/" "" cmd "${cmd}")
  list(FIND runs_here "${cmd}" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "the README shows `${cmd}`, which no test runs")
  endif()
endforeach()

execute_process(COMMAND ${EXE} paper --quick --out quick --json WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "paper --quick failed (${rc}): ${err}")
endif()
if(NOT err MATCHES "roughcool paper: fig\\. 10: computing")
  message(FATAL_ERROR "no progress on stderr: ${err}")
endif()
string(JSON n LENGTH "${out}" figures)
if(NOT n EQUAL 10)
  message(FATAL_ERROR "paper --quick: ${n} figures, not 10")
endif()
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON fig GET "${out}" figures ${i} figure)
  string(JSON verdict GET "${out}" figures ${i} verdict)
  math(EXPR expected "${i} + 1")
  if(NOT fig EQUAL expected)
    message(FATAL_ERROR "figure ${expected} is numbered ${fig}")
  endif()
  if(NOT verdict MATCHES "^(agrees|differs|undetermined)$")
    message(FATAL_ERROR "figure ${fig}: verdict '${verdict}' is not agrees, differs or undetermined")
  endif()
  # The simulated figures rest on 2 replicas: a deviation differs only beyond Student's t critical value for one
  # degree of freedom (235.8 standard errors); above 3 and below it, it is undetermined, for too few replicas.
  # MD against DSMC is judged by the same rule.
  if(fig EQUAL 2 OR fig EQUAL 3 OR fig EQUAL 8 OR fig EQUAL 10)
    string(JSON sigma GET "${out}" figures ${i} sigma)
    string(JSON critical GET "${out}" figures ${i} critical)
    string(JSON dof GET "${out}" figures ${i} dof)
    string(JSON md_ds GET "${out}" figures ${i} md_vs_dsmc)
    if(NOT dof EQUAL 1 OR critical LESS 235.7 OR critical GREATER 235.9)
      message(FATAL_ERROR "figure ${fig}: critical value ${critical} at ${dof} dof, not 235.8 at 1")
    endif()
    if(NOT md_ds MATCHES "^(agrees|differs|undetermined)$")
      message(FATAL_ERROR "figure ${fig}: no MD vs DSMC verdict ('${md_ds}')")
    endif()
    if(sigma GREATER 3 AND sigma LESS_EQUAL critical AND NOT verdict STREQUAL "undetermined")
      message(FATAL_ERROR "figure ${fig}: ${sigma} sigma from 2 replicas is '${verdict}', not undetermined")
    endif()
    # MD against DSMC by the same caveat: with 2 MD replicas nothing short of the 1-dof critical value differs,
    # and a difference of MD from DSMC names a measured reason even where MD agrees with the theory.
    string(JSON md_ds_sigma GET "${out}" figures ${i} md_vs_dsmc_sigma)
    string(JSON md_ds_dof GET "${out}" figures ${i} md_vs_dsmc_dof)
    if(md_ds_dof GREATER 1)
      message(FATAL_ERROR "figure ${fig}: MD vs DSMC at ${md_ds_dof} dof from 2 MD replicas, more than 1")
    endif()
    if(md_ds STREQUAL "differs" AND md_ds_sigma LESS 235.7)
      message(FATAL_ERROR "figure ${fig}: MD vs DSMC differs at ${md_ds_sigma} sigma from 2 replicas")
    endif()
    if(md_ds STREQUAL "differs")
      string(JSON nr LENGTH "${out}" figures ${i} reasons)
      if(nr EQUAL 0)
        message(FATAL_ERROR "figure ${fig}: MD differs from DSMC without a reason")
      endif()
    endif()
    if(verdict STREQUAL "undetermined")
      string(JSON reasons GET "${out}" figures ${i} reasons)
      if(NOT reasons MATCHES "too few replicas")
        message(FATAL_ERROR "figure ${fig}: undetermined without the reason 'too few replicas' (${reasons})")
      endif()
      # Figs. 2, 3 and 8 are compared with the paper by their verdict: none when it is undetermined. (Fig. 10 is
      # compared by the order of the late R, which does not need the verdict.)
      string(JSON paper TYPE "${out}" figures ${i} as_in_paper)
      if(NOT fig EQUAL 10 AND NOT paper STREQUAL "NULL")
        message(FATAL_ERROR "figure ${fig}: undetermined, yet compared with the paper (${paper})")
      endif()
    endif()
  endif()
  # Figs. 1 and 4-6 are theory alone (checked against the collision rule, the late-time Eq. 18 and the
  # paper's printed transition values): they must agree. Fig. 7's caption prints mu2(0.97) as mu1 (the fold is
  # 2e-4 lower): it differs, put down to the paper's label (it was compared with the nearer of mu1 and mu2).
  if(fig EQUAL 1 OR (fig GREATER_EQUAL 4 AND fig LESS_EQUAL 6))
    if(NOT verdict STREQUAL "agrees")
      string(JSON why GET "${out}" figures ${i} why)
      message(FATAL_ERROR "figure ${fig} (theory alone) does not agree: ${why}")
    endif()
  endif()
  if(fig EQUAL 7)
    string(JSON reason GET "${out}" figures ${i} reasons 0)
    if(NOT verdict STREQUAL "differs" OR NOT reason STREQUAL "the paper's label")
      message(FATAL_ERROR "figure 7: expected a difference put down to the paper's label, got ${verdict} (${reason})")
    endif()
  endif()
  # A difference (or an undetermined comparison) always names a measured reason.
  if(NOT verdict STREQUAL "agrees")
    string(JSON nr LENGTH "${out}" figures ${i} reasons)
    if(nr EQUAL 0)
      message(FATAL_ERROR "figure ${fig} differs without a reason")
    endif()
  endif()
  string(JSON ni LENGTH "${out}" figures ${i} images)
  if(ni EQUAL 0)
    message(FATAL_ERROR "figure ${fig} has no image")
  endif()
  math(EXPR lasti "${ni} - 1")
  foreach(j RANGE ${lasti})
    string(JSON img GET "${out}" figures ${i} images ${j})
    if(NOT EXISTS ${WORK}/quick/${img})
      message(FATAL_ERROR "figure ${fig}: image ${img} is missing")
    endif()
  endforeach()
endforeach()
# Provenance: parameters, the packing fraction and its reading, seeds, method, version.
foreach(key version mode replicas seeds phi phi_reading simulation verdict_rule tc_rule)
  string(JSON v ERROR_VARIABLE e GET "${out}" meta ${key})
  if(e)
    message(FATAL_ERROR "paper --json: no meta.${key}")
  endif()
endforeach()
string(JSON mode GET "${out}" meta mode)
if(NOT mode STREQUAL "quick")
  message(FATAL_ERROR "meta.mode is ${mode}")
endif()
foreach(f index.html report.md paper.json)
  if(NOT EXISTS ${WORK}/quick/${f})
    message(FATAL_ERROR "paper --quick wrote no ${f}")
  endif()
endforeach()
file(READ ${WORK}/quick/report.md md)
if(NOT md MATCHES "## Verdicts")
  message(FATAL_ERROR "report.md has no verdict table")
endif()
# Two replicas: the sigma carry a caveat on the page, in report.md and in the JSON.
string(JSON sigma_reliable GET "${out}" meta sigma_reliable)
string(JSON sigma_replicas GET "${out}" meta sigma_replicas)
if(sigma_reliable OR NOT sigma_replicas EQUAL 2)
  message(FATAL_ERROR "meta: sigma_reliable ${sigma_reliable}, sigma_replicas ${sigma_replicas} in quick mode")
endif()
file(READ ${WORK}/quick/index.html html)
foreach(text "${md}" "${html}")
  if(NOT text MATCHES "Caveat:" OR NOT text MATCHES "from the spread over 2 event-driven replicas")
    message(FATAL_ERROR "the page or report.md has no caveat on the sigma of two replicas")
  endif()
  if(NOT text MATCHES "Packing fraction of the event-driven runs: phi = 0\\.012625, the paper's rho = 0\\.101 read with a the diameter")
    message(FATAL_ERROR "the page or report.md does not state the packing fraction and its reading")
  endif()
  if(NOT text MATCHES "mu1: the paper prints")
    message(FATAL_ERROR "the page or report.md does not show the paper's printed values beside the computed ones")
  endif()
  if(NOT text MATCHES "MD vs DSMC")
    message(FATAL_ERROR "the verdict table of the page or report.md has no MD vs DSMC column")
  endif()
  # The analyze diagnostics of the runs' snapshots, Figs. 2, 3 and 8, with the packing fraction and reading.
  if(NOT text MATCHES "The event-driven snapshots" OR NOT text MATCHES "flow_energy_fraction: median \\(spread\\)"
     OR NOT text MATCHES "log-normal KS verdict")
    message(FATAL_ERROR "the page or report.md has no table of the snapshots' diagnostics")
  endif()
  if(text MATCHES "no figure is drawn")
    message(FATAL_ERROR "the page says no figure is drawn, but they are")
  endif()
endforeach()
# Fig. 8: one statistic in the verdict, its reasons, the table and the JSON. R is tail-dominated there: the table's
# R MD/theory at tau_max is the check's md_text, and no reason shows a linear ± of R.
file(READ ${WORK}/quick/fig08.json fig8)
string(JSON r_stat GET "${fig8}" details checks 1 statistic)
string(JSON r_text GET "${fig8}" details checks 1 md_text)
string(JSON why8 GET "${fig8}" why)
string(JSON nrows LENGTH "${fig8}" tables 0 rows)
math(EXPR lastrow "${nrows} - 1")
string(JSON table_r GET "${fig8}" tables 0 rows ${lastrow} 5)
string(JSON table_tau GET "${fig8}" tables 0 rows ${lastrow} 0)
if(NOT table_tau STREQUAL "100000" OR NOT table_r STREQUAL r_text)
  message(FATAL_ERROR "Fig. 8: the table's R MD/theory at tau = ${table_tau} is '${table_r}', the verdict's '${r_text}'")
endif()
if(r_stat MATCHES "geometric")
  if(NOT r_text MATCHES "×/÷" OR why8 MATCHES "R DSMC/theory = [-+0-9.e]+ ±")
    message(FATAL_ERROR "Fig. 8: R by its geometric median, but shown with a linear spread: '${r_text}' / '${why8}'")
  endif()
endif()
# Its image: one title, and the ratio and R/T panels on log axes (R/T spans decades).
file(READ ${WORK}/quick/fig08.gp gp8)
if(gp8 MATCHES "Fig\\. 8: Fig\\.")
  message(FATAL_ERROR "fig08.gp: the title repeats 'Fig. 8'")
endif()
foreach(panel "simulation / theory" "R/T")
  string(FIND "${gp8}" "set title \"${panel}\" noenhanced" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "fig08.gp has no panel '${panel}'")
  endif()
  string(SUBSTRING "${gp8}" ${at} 400 panel_text)
  if(NOT panel_text MATCHES "set logscale y")
    message(FATAL_ERROR "fig08.gp: the panel '${panel}' has a linear y axis: ${panel_text}")
  endif()
endforeach()

# Fig. 10: DSMC beside MD for every beta_min, in the table and in the plot (its data block and curves).
file(READ ${WORK}/quick/fig10.json fig10)
string(JSON h7 GET "${fig10}" tables 0 header 7)
string(JSON rows10 LENGTH "${fig10}" tables 0 rows)
if(NOT h7 STREQUAL "R DSMC/theory" OR NOT rows10 EQUAL 4)
  message(FATAL_ERROR "Fig. 10's table has no DSMC column or not four beta_min: '${h7}', ${rows10} rows")
endif()
math(EXPR last10 "${rows10} - 1")
foreach(j RANGE ${last10})
  string(JSON ds GET "${fig10}" tables 0 rows ${j} 7)
  if(NOT ds MATCHES "^[0-9.e+-]+ (±|×/÷) [0-9.e+-]+$")
    message(FATAL_ERROR "Fig. 10, row ${j}: R DSMC/theory is '${ds}'")
  endif()
endforeach()
file(READ ${WORK}/quick/fig10.gp gp10)
string(REGEX MATCHALL "using 1:11 with points" ds_curves "${gp10}")
list(LENGTH ds_curves n_ds_curves)
if(NOT n_ds_curves EQUAL 4)
  message(FATAL_ERROR "fig10.gp draws ${n_ds_curves} DSMC curves of R, not one per beta_min")
endif()

# Run again into the same directory: every figure is taken from what the first run kept.
execute_process(COMMAND ${EXE} paper --quick --out quick --json WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE again ERROR_VARIABLE err)
string(JSON resumed GET "${again}" resumed_figures)
if(NOT rc EQUAL 0 OR NOT resumed EQUAL 10)
  message(FATAL_ERROR "the second run did not resume (${rc}, ${resumed} figures kept): ${err}")
endif()
# Another run's parameters into that directory: refused without --force.
execute_process(COMMAND ${EXE} paper --quick --seed 2 --out quick WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "other parameters \\(seeds? = [^)]*1[^)]* there, [^)]*2[^)]* here\\)")
  message(FATAL_ERROR "a run with other parameters was not refused (${rc}): ${err}")
endif()

# docs/paper.md: report --scene fig10 with the t_c rule.
execute_process(COMMAND ${EXE} report --scene fig10 --replicas 2 --no-plots --json -o fig10 WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "report --scene fig10 failed (${rc}): ${err}")
endif()
string(JSON tc GET "${out}" meta tc)
if(NOT tc EQUAL 0.0001)
  message(FATAL_ERROR "report --scene fig10 used t_c = ${tc}, not the rule's 1e-4")
endif()
# docs/paper.md, "Fig. 10 and t_c": the measurement behind the rule. Without t_c this run collapses (exit 1, the
# rows before the collapse kept); with the rule's t_c it reaches tau = 1e7.
set(sim_args --phi 0.101 --eps 0.3 --mu 0.2 --beta0 0.5 --beta-min -0.9 --tau-max 1e7)
execute_process(COMMAND ${EXE} sim ${sim_args} --out collapse WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "inelastic collapse")
  message(FATAL_ERROR "the Fig. 10 run without t_c did not collapse (${rc}): ${err}")
endif()
execute_process(COMMAND ${EXE} sim ${sim_args} --tc 1e-4 --out tc WORKING_DIRECTORY ${WORK}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
file(READ ${WORK}/tc/timeseries.csv series)
if(NOT rc EQUAL 0 OR NOT series MATCHES "# stopped_by: tau_max" OR NOT series MATCHES "\n10000000,")
  message(FATAL_ERROR "the Fig. 10 run with t_c = 1e-4 did not reach tau = 1e7 (${rc}): ${err}")
endif()
message(STATUS "paper --quick: 10 figures, resumed, report --scene fig10 with t_c = ${tc}")
