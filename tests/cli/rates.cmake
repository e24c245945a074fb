# CLI tests of `roughcool rates`, included from tests/CMakeLists.txt (roughcool_cli_test is defined there).
# roughcool rates: the three methods run and print what they promise; bad input is one line and exit code 2.
roughcool_cli_test(rates_json 0 "\"dT_dtau\":.*\"dR_dtau\":.*\"dlnT_dtau\":.*\"reduced\":\\{\"a_T\":" rates --json)
roughcool_cli_test(rates_haff 0 "\"a_T\":-0\\.25,\"a_R\":0\\.0" rates --mu 0 --eps 0 --R 3 --json)
roughcool_cli_test(rates_csv 0 "^T,R,alpha,dT_dtau,dR_dtau,dlnT_dtau,a_T,a_R$" rates --R 0.4)
roughcool_cli_test(rates_quadrature 0 "\"method\":\"quadrature\".*\"error_estimate\"" rates --method quadrature --beta-min 0 --json)
roughcool_cli_test(rates_montecarlo 0 "\"seed\":7.*\"std_error\":\\{\"dT_dtau\":" rates --method montecarlo --samples 1000 --seed 7 --json)
# At the smallest T, 1e-200: sqrt(T) a_T = 1e-100 * (-0.199) and T^{3/2} a_T = 1e-300 * (-0.199), both normal doubles
roughcool_cli_test(rates_tiny_T 0 "\"dT_dtau\":-1\\.[0-9]+e-301.*\"dlnT_dtau\":-1\\.[0-9]+e-101" rates --T 1e-200 --json)
# One range for the state, the library's, whatever the value: T = 1e301 said "allowed (0, inf)", T = 1e300 "(0, 1e200]".
roughcool_cli_test(rates_T_zero 2 "T = 0 is out of range: allowed \\[1e-200, 1e200\\]" rates --T 0)
roughcool_cli_test(rates_T_1e301_same_range 2 "T = 1e\\+301 is out of range: allowed \\[1e-200, 1e200\\]" rates --T 1e301)
roughcool_cli_test(rates_T_negative 2 "T = -1 is out of range" rates --T -1)
roughcool_cli_test(rates_T_nan 2 "T = nan is out of range" rates --T nan)
roughcool_cli_test(rates_R_negative 2 "R = -0.5 is out of range: allowed \\[0, 1e200\\]" rates --R -0.5)
roughcool_cli_test(rates_quadrature_R_range 2 "R = -0.5 is out of range: allowed \\[0, 1e300\\] \\(quadrature" rates --R -0.5 --method quadrature)
roughcool_cli_test(rates_R_nan 2 "R = nan is out of range" rates --R nan)
roughcool_cli_test(rates_unknown_method 2 "method = simpson is out of range: allowed closed, quadrature or montecarlo" rates --method simpson)
roughcool_cli_test(rates_eps_range 2 "eps = 1.5 is out of range: allowed \\[0, 1\\]" rates --eps 1.5)
roughcool_cli_test(rates_kappa_needs_montecarlo 2 "kappa = 1 is out of range" rates --kappa 1)
# kappa's range said "[0, inf)" and its check stopped at 1e300: the library's check, inf refused.
roughcool_cli_test(rates_kappa_negative 2 "--kappa: kappa = -1 is out of range: allowed \\[0, inf\\)" rates --method montecarlo --kappa -1)
roughcool_cli_test(rates_kappa_inf 2 "--kappa: kappa = inf is out of range: allowed \\[0, inf\\)" rates --method montecarlo --kappa inf)
roughcool_cli_test(rates_samples_range 2 "samples = 1 is out of range" rates --method montecarlo --samples 1)
# The commands shown in docs/rates.md, exactly as written there.
roughcool_cli_test(docs_rates_closed 0 "\"method\":\"closed\"" rates --R 0.4 --method closed --json)
roughcool_cli_test(docs_rates_quadrature 0 "\"method\":\"quadrature\"" rates --R 0.4 --method quadrature --json)
roughcool_cli_test(docs_rates_montecarlo 0 "\"samples\":1000000,\"seed\":7" rates --R 0.4 --method montecarlo --samples 1000000 --seed 7 --json)
# An empty value was read as 0 (exit 0): it must be refused, naming the option.
roughcool_cli_test(rates_empty_eps_refused 2 "--eps: an empty value is not allowed" rates --eps <empty>)
roughcool_cli_test(rates_empty_mu_refused 2 "--mu: an empty value is not allowed" rates --mu <empty>)
roughcool_cli_test(rates_empty_beta0_refused 2 "--beta0: an empty value is not allowed" rates --beta0 <empty>)
roughcool_cli_test(rates_empty_seed_refused 2 "--seed: an empty value is not allowed" rates --method montecarlo --seed <empty>)
# --samples 1e12 ran for hours: refused above the documented limit.
roughcool_cli_test(rates_samples_above_limit_refused 2 "samples = 1e12 is out of range: allowed an integer in \\[2, 1000000000\\]" rates --method montecarlo --samples 1e12)
# A seed with a space said "seed =  3 is out of range": the value is quoted.
roughcool_cli_test(rates_seed_with_space_quoted 2 "--seed: ' 3' is not an integer in \\[0, 2\\^64 - 1\\]" rates --method montecarlo --seed " 3")
roughcool_cli_test(rates_T_1e300_range 2 "T = 1e\\+300 is out of range: allowed \\[1e-200, 1e200\\]" rates --T 1e300)
roughcool_cli_test(rates_montecarlo_T_1e300_range 2 "T = 1e\\+300 is out of range: allowed \\[1e-200, 1e200\\]"
                   rates --T 1e300 --method montecarlo --samples 1000)
roughcool_cli_test(rates_quadrature_T_1e300_range 2 "T = 1e\\+300 is out of range: allowed \\[1e-200, 1e200\\]"
                   rates --T 1e300 --method quadrature)
# Extreme ratios: the quadrature at alpha = 2.5e300 and Monte Carlo at alpha = 2.5e40 against the closed form
# (a_R ~ -5.8987e149 and -5.8987e19: -2 alpha A with A ~ alpha^{-1/2} in the sliding range).
roughcool_cli_test(rates_quadrature_R_1e300 0 "\"a_T\":0\\.178125[0-9]*,\"a_R\":-5\\.89866178[0-9]*e\\+149"
                   rates --R 1e300 --method quadrature --json)
roughcool_cli_test(rates_montecarlo_R_1e40 0 "\"a_R\":-5\\.9[0-9]*e\\+19" rates --R 1e40 --method montecarlo --samples 100000 --json)
# Below T = 1e-200, T^{3/2} underflows: Monte Carlo printed dT/dtau = 0 +- 0 at T = 1e-300.
roughcool_cli_test(rates_montecarlo_T_1e-300_refused 2 "--T: T = 1e-300 is out of range: allowed \\[1e-200, 1e200\\]"
                   rates --method montecarlo --T 1e-300)
# --N 1e3 was read as 1000 but --seed 1e3 was refused: a seed a double holds exactly is read the same way.
roughcool_cli_test(rates_seed_power_of_ten_form 0 "\"seed\":1000," rates --method montecarlo --seed 1e3 --samples 10000 --json)
roughcool_cli_test(rates_seed_fraction_refused 2 "--seed: '1.5' is not an integer in \\[0, 2\\^64 - 1\\]" rates --method montecarlo --seed 1.5)
# 1e9 pairs ran for minutes without a word: the cost is said first (killed after 3 s: only the first line matters).
add_test(NAME cli_rates_announces_long_montecarlo
  COMMAND bash -c "timeout -s KILL 3 $<TARGET_FILE:roughcool> rates --method montecarlo --samples 1e9 2>&1 >/dev/null | head -1")
set_tests_properties(cli_rates_announces_long_montecarlo PROPERTIES PASS_REGULAR_EXPRESSION
  "^rates: 1e\\+09 Monte Carlo pairs at about 5e\\+06 per second on one core: some 3 min")
