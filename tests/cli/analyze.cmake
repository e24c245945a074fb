# CLI tests of `roughcool analyze`. Included from tests/CMakeLists.txt it registers the tests; run as
# cmake -DEXE=... -DWORK=... -DDOC=docs/snapshots.md [-DPYTHON=...] -P analyze.cmake it is the scripted test: a short
# sim and dsmc run analysed end to end, truncated, foreign and mismatched snapshots (one line, exit 2), and the
# h5py example of docs/snapshots.md on a real snapshot and a snapshot changed by h5py (when a Python with h5py is
# installed).
if(NOT CMAKE_SCRIPT_MODE_FILE)
  roughcool_cli_test(analyze_grid_not_an_integer 2 "--grid: grid = x is not an integer: allowed an integer in \\[2, 100\\]"
                     analyze --grid x none.h5)
  roughcool_cli_test(analyze_grid_fraction 2 "--grid: grid = 2.5 is not an integer: allowed an integer in \\[2, 100\\]"
                     analyze --grid 2.5 none.h5)
  roughcool_cli_test(analyze_grid_below_range 2 "--grid: grid = 1 is out of range: allowed an integer in \\[2, 100\\]"
                     analyze --grid 1 missing.h5)
  # CLI11 said "snapshots is required".
  roughcool_cli_test(analyze_no_file 2 "analyze: no snapshots given: snapshot files \\(HDF5, or the binary format of earlier versions\\) expected" analyze)
  roughcool_cli_test(plot_analyze_not_png 2 "--plot: 'x.svg' is not a file name ending in .png" analyze no-such-snapshot.h5 --plot x.svg)
  # A device has no end (/dev/zero grew memory by 100 MB/s) and a FIFO blocked the open.
  roughcool_cli_test(analyze_dev_zero_not_a_regular_file 2 "cannot read snapshot '/dev/zero': it is not a regular file" analyze /dev/zero)
  add_test(NAME cli_analyze_fifo_not_a_regular_file
    COMMAND bash -c "rm -f analyze_fifo && mkfifo analyze_fifo && timeout 20 $<TARGET_FILE:roughcool> analyze analyze_fifo 2>&1; echo \" exit=$?\""
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(cli_analyze_fifo_not_a_regular_file PROPERTIES PASS_REGULAR_EXPRESSION
    "cannot read snapshot 'analyze_fifo': it is not a regular file.* exit=2")
  roughcool_cli_test(analyze_missing_file 2 "cannot read snapshot 'no-such-snapshot.h5'" analyze no-such-snapshot.h5)
  # A Python that has h5py: the one on PATH, or the system's (Debian's python3-h5py).
  set(python_with_h5py "")
  find_program(ROUGHCOOL_PYTHON3 python3)
  foreach(candidate ${ROUGHCOOL_PYTHON3} /usr/bin/python3)
    if(python_with_h5py STREQUAL "" AND EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import h5py" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(python_with_h5py ${candidate})
      endif()
    endif()
  endforeach()
  add_test(NAME cli_analyze
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:roughcool> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_analyze
            -DDOC=${PROJECT_SOURCE_DIR}/docs/snapshots.md -DPYTHON=${python_with_h5py}
            -P ${CMAKE_CURRENT_LIST_DIR}/analyze.cmake)
  set_tests_properties(cli_analyze PROPERTIES TIMEOUT 120)
  # analyze --plot: the ln|omega| histogram of a DSMC snapshot of the Fig. 8 scene, 60 bins, and the two points of
  # the fast-spinner threshold line.
  add_test(NAME cli_plot_analyze
    COMMAND bash -c "set -e; $<TARGET_FILE:roughcool> dsmc --N 2000 --eps 0.87 --mu 0.25 --beta0 0.43 --tau-max 100 --snapshot-tau 100 --out plot_analyze_run --force >/dev/null; bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_test.sh plot_analyze.png 60,2 -- $<TARGET_FILE:roughcool> analyze plot_analyze_run/snapshot_000_tau_100.h5 --plot plot_analyze.png"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  return()
endif()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(command analyze)
include(${CMAKE_CURRENT_LIST_DIR}/run_helpers.cmake)

function(must_run)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "roughcool ${ARGN} failed (${rc}): ${err}")
  endif()
endfunction()
# `roughcool analyze ARGS...` must exit 0 and print text matching every pattern after PATTERNS.
function(analyze_matches)
  cmake_parse_arguments(arg "" "" "ARGS;PATTERNS" ${ARGN})
  execute_process(COMMAND ${EXE} analyze ${arg_ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "roughcool analyze ${arg_ARGS} failed (${rc}): ${err}")
  endif()
  foreach(p ${arg_PATTERNS})
    if(NOT out MATCHES "${p}")
      message(FATAL_ERROR "roughcool analyze ${arg_ARGS}: no '${p}' in:\n${out}")
    endif()
  endforeach()
endfunction()

# End to end: a short event-driven run and a DSMC run, analysed.
must_run(sim --paper-density radius --N 500 --tau-max 4 --snapshot-tau 2,4 --seed 3 --out ${WORK}/run)
must_run(dsmc --N 500 --tau-max 2 --snapshot-tau 2 --seed 3 --out ${WORK}/dsmc)
set(s2 ${WORK}/run/snapshot_000_tau_2.h5)
set(s4 ${WORK}/run/snapshot_001_tau_4.h5)
set(d2 ${WORK}/dsmc/snapshot_000_tau_2.h5)
analyze_matches(ARGS ${s2} ${s4} --json
  PATTERNS "^{\"meta\":{\"program\":\"roughcool\"" "\"flow_energy_fraction\":[-0-9.e]+,\"flow_energy_fraction_se\":"
           "\"homogeneous\":true" "\"pairs\":1," "\"lognormal_verdict\":\"(consistent|rejected|mixed)"
           "\"a11\":[-0-9.e]+,\"a11_se\":")
# The metadata say what the analysed snapshots were run with: their material, seed and stream.
analyze_matches(ARGS ${s2} ${s4} --json
  PATTERNS "\"source_command\":\"sim\",\"eps\":0\.9,\"mu\":0\.5,\"beta0\":0\.5,\"beta_min\":-1\.0?,"
           "\"seed\":3,\"stream\":0,")
analyze_matches(ARGS ${s4} --grid 5
  PATTERNS "spatial.grid = 5\n" "spatial.homogeneous = (true|false)\n" "spin.fast_spinner_count = [0-9]+\n"
           "persistence = not applicable")
analyze_matches(ARGS ${d2} --json PATTERNS "\"spatial\":\"not applicable: the snapshots hold no positions")

# Truncated, foreign and mismatched snapshots: one line, exit 2.
execute_process(COMMAND head -c 3000 ${s4} OUTPUT_FILE ${WORK}/truncated.h5)
run_bad("truncated snapshot" ${WORK}/truncated.h5)
run_bad("foreign file (a time series)" ${WORK}/run/timeseries.csv)
run_bad("event-driven and DSMC snapshots together" ${s4} ${d2})
must_run(sim --paper-density radius --N 500 --eps 0.5 --tau-max 2 --snapshot-tau 2 --seed 3 --out ${WORK}/other)
run_bad("snapshots of different eps" ${s2} ${WORK}/other/snapshot_000_tau_2.h5)
execute_process(COMMAND ${EXE} analyze ${s2} ${WORK}/other/snapshot_000_tau_2.h5 ERROR_VARIABLE err)
if(NOT err MATCHES "does not match .*: eps = 0.5 against 0.9")
  message(FATAL_ERROR "the mismatch is not named: '${err}'")
endif()

# The commands of docs/analyze.md ("What the paper's scenes show"), as printed there, and the claims made of them.
must_run(sim --paper-density radius --tau-max 1e4 --snapshot-tau 10,100,1000,1e4 --replicas 4 --threads 1 --out ${WORK}/fig2)
file(GLOB fig2 ${WORK}/fig2/replica_*/snapshot_003_tau_10000.h5)
analyze_matches(ARGS ${fig2} PATTERNS "spatial.homogeneous = false\n" "spatial.homogeneous_snapshots = 0\n"
                                      "spin.fast_spinner_count = 0 ")
file(GLOB fig2_early ${WORK}/fig2/replica_*/snapshot_001_tau_100.h5)
analyze_matches(ARGS ${fig2_early} PATTERNS "spatial.homogeneous = true\n")
must_run(sim --phi 0.0126 --tau-max 1e4 --snapshot-tau 1e3,1e4 --replicas 4 --threads 1 --out ${WORK}/fig2_dilute)
file(GLOB dilute ${WORK}/fig2_dilute/replica_*/snapshot_001_tau_10000.h5)
analyze_matches(ARGS ${dilute} PATTERNS "spatial.homogeneous = true\n" "spatial.homogeneous_snapshots = 4\n")
must_run(sim --paper-density radius --eps 0.87 --mu 0.25 --beta0 0.43 --tau-max 1e6 --snapshot-tau 1e4,1e5,1e6 --out ${WORK}/fig8)
file(GLOB fig8 ${WORK}/fig8/snapshot_*.h5)
analyze_matches(ARGS ${fig8} PATTERNS "persistence.top_spinner_persistence = 1 " "spin.lognormal_verdict = rejected\n")
analyze_matches(ARGS ${WORK}/fig8/snapshot_002_tau_1e+06.h5
                PATTERNS "spin.fast_spinner_count = 5\n" "spin.fast_spinner_share = 0.998")

# The h5py example of docs/snapshots.md, as printed there, on the snapshot above.
if(PYTHON STREQUAL "")
  message(STATUS "no Python with h5py: the documented h5py example is not run")
  return()
endif()
file(READ ${DOC} doc)
string(REGEX MATCH "<!-- h5py example -->\n```python\n([^`]*)```" found "${doc}")
if(NOT found)
  message(FATAL_ERROR "docs/snapshots.md has no h5py example block")
endif()
file(WRITE ${WORK}/show_snapshot.py "${CMAKE_MATCH_1}")
execute_process(COMMAND ${PYTHON} ${WORK}/show_snapshot.py ${s4} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "N = 500, tau = 4, phi = 0.101" OR NOT out MATCHES "eps = 0.9"
   OR NOT out MATCHES "T_tr from the velocities = [0-9.]+ \\(attribute [0-9.]+\\)")
  message(FATAL_ERROR "the h5py example failed (${rc}): ${out} ${err}")
endif()

# A snapshot changed in place by h5py (mode "r+": a value of an array rewritten) no longer matches its checksum.
execute_process(COMMAND ${PYTHON} -c
  "import h5py, shutil, sys\nshutil.copy(sys.argv[1], sys.argv[2])\nwith h5py.File(sys.argv[2], 'r+') as f:\n    f['velocity'][0, 0] = 0.0"
  ${s4} ${WORK}/changed_by_h5py.h5 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "h5py could not change the snapshot (${rc}): ${err}")
endif()
run_bad("a snapshot changed by h5py r+" ${WORK}/changed_by_h5py.h5)
execute_process(COMMAND ${EXE} analyze ${WORK}/changed_by_h5py.h5 ERROR_VARIABLE err)
if(NOT err MATCHES "changed_by_h5py.h5' is corrupt \\(checksum mismatch\\)")
  message(FATAL_ERROR "the snapshot changed by h5py is not refused for its checksum: '${err}'")
endif()

# roughcool sim writes T about the local flow at each snapshot (local_temperature.csv); numpy recomputes it from the
# snapshot's positions and velocities (cells of the 4^3 grid, the degrees of freedom of the cell means removed).
file(WRITE ${WORK}/local_temperature.py [=[
import csv, sys
import h5py
import numpy as np

rows = [r for r in csv.reader(l for l in open(sys.argv[1]) if not l.startswith("#"))]
assert rows[0] == ["replica", "tau", "T", "T_local", "flow_energy_fraction", "homogeneous"], rows[0]
assert [float(r[1]) for r in rows[1:]] == [2.0, 4.0], rows
with h5py.File(sys.argv[2], "r") as f:
    r, v, L, T = f["position"][:], f["velocity"][:], f.attrs["box_length"], f.attrs["T_tr"]
c = v - v.mean(axis=0)
cell = np.clip(np.floor(r / L * 4).astype(int), 0, 3)
key = cell[:, 0] + 4 * cell[:, 1] + 16 * cell[:, 2]
total = (c ** 2).sum()
between, occupied = 0.0, 0
for k in np.unique(key):
    s = c[key == k].sum(axis=0)
    between += (s ** 2).sum() / (key == k).sum()
    occupied += 1
N = len(c)
T_local = T * ((total - between) / (N - occupied)) / (total / (N - 1))
got = float(rows[2][3])
assert abs(got / T_local - 1) < 1e-9, (got, T_local)
assert float(rows[2][2]) == T, (rows[2][2], T)
print(f"T_local = {got:.6g} (numpy {T_local:.6g}), T = {T:.6g}")
]=])
execute_process(COMMAND ${PYTHON} ${WORK}/local_temperature.py ${WORK}/run/local_temperature.csv ${s4}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "local_temperature.csv does not match T about the local flow of the snapshot (${rc}): ${out} ${err}")
endif()

# Snapshots whose checksum is intact but whose contents no run writes: one line naming the field, exit 2. A binary
# snapshot (the format of earlier versions, docs/snapshots.md) with a NaN velocity, and HDF5 snapshots rewritten by
# h5py with a position outside the box or an id given twice, their checksums made to match again. And an
# event-driven binary snapshot (no positions) has the packing fraction its provenance records, not "not applicable".
file(WRITE ${WORK}/bad_contents.py [=[
import shutil, struct, sys, zlib
import h5py
what, src, dst = sys.argv[1:4]
if what in ("nan", "binary_ok"):
    N, prov = 4, b"program: roughcool\ncommand: sim\nN: 4\nphi: 0.101\n"
    pad = (len(prov) + 7) // 8 * 8
    H = 96 + pad
    v = [0.5 * i - 1.0 for i in range(3 * N)]
    w = [0.25 * i + 0.1 for i in range(3 * N)]
    if what == "nan":
        v[3] = float("nan")
    head = b"RCSNAP01" + struct.pack("<IIQdddddQQQII", 2, H, N, 1.0, 1.0, 0.5, 0.1, 0.4, 1, 0, 10, 0, len(prov))
    b = bytearray(head + prov + b"\0" * (pad - len(prov)) + struct.pack(f"<{6 * N}d", *(v + w)))
    b[88:92] = struct.pack("<I", zlib.crc32(bytes(b)))
    open(dst, "wb").write(b)
    sys.exit(0)
shutil.copy(src, dst)
with h5py.File(dst, "r+") as f:
    if what == "outside":
        f["position"][2, 0] = f.attrs["box_length"] + 1.0
    elif what == "duplicate":
        ids = f["id"][:]
        f["id"][1] = ids[0]
b = bytearray(open(dst, "rb").read())
b[16:24] = struct.pack("<Q", len(b))
b[12:16] = struct.pack("<I", zlib.crc32(bytes(b[24:])))
open(dst, "wb").write(b)
]=])
foreach(case "nan;velocity of row 1 \\(component 0\\) is nan" "outside;position of row 2 \\(component 0\\) is [0-9.]+, outside the box"
             "duplicate;id [0-9]+ is given to more than one row")
  list(GET case 0 what)
  list(GET case 1 pattern)
  execute_process(COMMAND ${PYTHON} ${WORK}/bad_contents.py ${what} ${s4} ${WORK}/bad_${what}.snap
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "could not write the ${what} snapshot (${rc}): ${err}")
  endif()
  run_bad("a snapshot with ${what} contents" ${WORK}/bad_${what}.snap)
  execute_process(COMMAND ${EXE} analyze ${WORK}/bad_${what}.snap ERROR_VARIABLE err)
  if(NOT err MATCHES "bad_${what}.snap': ${pattern}")
    message(FATAL_ERROR "the ${what} snapshot is not refused for its field: '${err}'")
  endif()
endforeach()
execute_process(COMMAND ${PYTHON} ${WORK}/bad_contents.py binary_ok ${s4} ${WORK}/old_binary.snap RESULT_VARIABLE rc)
analyze_matches(ARGS ${WORK}/old_binary.snap --json
  PATTERNS "\"phi\":0\\.101,\"phi_source\":\"recorded in the snapshot's provenance"
           "\"spatial\":\"not applicable: the snapshots hold no positions")
