# CLI tests of `roughcool derive`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
roughcool_cli_test(derive_fig2 0 "steps agree within their tolerance" derive --samples 100000)
roughcool_cli_test(derive_bad_ratio 2 "ratio = -1 is out of range" derive --ratio -1)
# Counts and seeds are checked on their text: "-1" must not wrap around to 2^64 - 1 (derive --samples -1 hung).
roughcool_cli_test(derive_samples_negative 2 "samples = -1 is out of range" derive --samples -1)
# Smooth spheres: every rotational quantity is exactly 0 - no 0/0 may turn a step into NaN and "NO".
roughcool_cli_test(derive_smooth 0 "steps agree within their tolerance" derive --mu 0 --samples 100000)
roughcool_cli_test(derive_elastic_smooth 0 "steps agree within their tolerance" derive --mu 0 --eps 1 --samples 100000)
roughcool_cli_test(derive_provenance 0 "^samples: 100000$" derive --samples 100000)
# An empty value was read as 0 (exit 0): it must be refused, naming the option.
roughcool_cli_test(derive_empty_eps_refused 2 "--eps: an empty value is not allowed" derive --eps <empty>)
roughcool_cli_test(derive_empty_mu_refused 2 "--mu: an empty value is not allowed" derive --mu <empty>)
roughcool_cli_test(derive_empty_beta0_refused 2 "--beta0: an empty value is not allowed" derive --beta0 <empty>)
# --json -o FILE printed the JSON and never wrote FILE.
roughcool_cli_file_test(derive_json_out_writes_file ${CMAKE_CURRENT_BINARY_DIR}/cli_derive.json "^\\{\"meta\":.*\"steps\":"
                        derive --samples 100000 --json -o ${CMAKE_CURRENT_BINARY_DIR}/cli_derive.json)
roughcool_cli_test(derive_samples_one_range 2 "samples = 10 is out of range: allowed an integer in \\[1000, 10000000000\\]" derive --samples 10)
