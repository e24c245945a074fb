# A regression input of the checkpoint target, resumed with `roughcool sim`: the command must refuse it with one
# line on stderr and exit 2, and leave the files of the run (checkpoint, time series) as they were.
# Run as: cmake -DEXE=<roughcool> -DINPUT=<regressions/checkpoint/NAME> -DWORK=<scratch dir> -P resume_refused.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
# The input is the target's: one byte choosing the run (checkpoint_runs.hpp), then the checkpoint file.
execute_process(COMMAND bash -c "tail -c +2 \"$0\" > \"$1\"" ${INPUT} ${WORK}/checkpoint.bin RESULT_VARIABLE rc)
file(READ ${INPUT} first HEX LIMIT 1)
set(tc 0)
if(first STREQUAL "01")
  set(tc 1e-3)
endif()
file(WRITE ${WORK}/timeseries.csv "# the rows written before\n")
file(SHA256 ${WORK}/checkpoint.bin checkpoint_before)
execute_process(
  COMMAND ${EXE} sim --N 8 --phi 0.01 --eps 0.9 --mu 0.5 --beta0 0.5 --beta-min -1 --q 0.4 --tc ${tc}
          --equilibration 10 --epoch 1 --seed 7 --tau-max 8 --points-per-decade 2 --tau-first 0.1 --out ${WORK}
          --resume
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
string(REGEX MATCHALL "\n" newlines "${err}")
list(LENGTH newlines lines)
if(NOT rc EQUAL 2 OR NOT out STREQUAL "" OR NOT lines EQUAL 1)
  message(FATAL_ERROR "expected one line on stderr and exit 2, got exit ${rc}, stdout '${out}', stderr '${err}'")
endif()
file(SHA256 ${WORK}/checkpoint.bin checkpoint_after)
file(READ ${WORK}/timeseries.csv series)
if(NOT checkpoint_after STREQUAL checkpoint_before OR NOT series STREQUAL "# the rows written before\n")
  message(FATAL_ERROR "the refused resume changed the run's files")
endif()
message(STATUS "refused: ${err}")
