#!/usr/bin/env bash
# The controller's signals in timeseries.csv: appended after the existing columns, named
# omega_d_N, v_d_N, beta_dot_d_<i>, tracker.<name>, estimator<i>.<name>, one value per row.
# usage: signals_test.sh /path/to/ntrailer /path/to/source
source "$(dirname "$0")/../lib/cli_test.sh" "$@"

existing="t,beta_1,beta_2,beta_3,theta_N,x_N,y_N,theta_t,x_t,y_t,beta_t_1,beta_t_2,beta_t_3,e_theta,e_x,e_y,e_norm,omega_0,v_0,beta_d_1,beta_d_2,beta_d_3"
"$bin" run configs/paper/sim2.yaml --set horizon=0.5 --out "$tmp/sim2" > /dev/null || fail "sim2 run"
header=$(head -1 "$tmp/sim2/timeseries.csv")
want="$existing,omega_d_N,v_d_N,beta_dot_d_1,beta_dot_d_2,beta_dot_d_3,tracker.theta_a,tracker.e_a,estimator1.difference_quotient"
[ "$header" = "$want" ] || fail "sim2 header: $header"
# every row has as many fields as the header, and e_a = theta_a - theta_N (columns 29, 28, 5)
awk -F, 'NR == 1 { n = NF; next }
         NF != n { print "row " NR ": " NF " fields, header " n; bad = 1 }
         { d = $29 - ($28 - $5); if (d > 1e-12 || d < -1e-12) { print "row " NR ": e_a != theta_a - theta_N"; bad = 1 } }
         END { exit bad }' "$tmp/sim2/timeseries.csv" || fail "sim2 rows"

"$bin" run configs/paper/sim2.yaml --set horizon=0.1 --out "$tmp/est" \
  --set 'controller.estimators=[{plugin: analytic, params: {limit: 0.5}}, {plugin: levant}, {plugin: filtered, params: {order: 2}}]' \
  > /dev/null || fail "estimators run"
header=$(head -1 "$tmp/est/timeseries.csv")
want="$existing,omega_d_N,v_d_N,beta_dot_d_1,beta_dot_d_2,beta_dot_d_3,tracker.theta_a,tracker.e_a,estimator1.lie_derivative,estimator2.z0,estimator2.raw,estimator3.difference_quotient,estimator3.first_stage"
[ "$header" = "$want" ] || fail "estimators header: $header"

finish signals
