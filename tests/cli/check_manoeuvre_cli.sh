#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# hqkit manoeuvre on bad settings and on a run that diverges (README "Exit codes", issue 10).
# Every bad setting is a usage error (exit 1) whose message names the option; a run that stops
# early is not met (exit 9), prints its reason, and its --output history is complete up to the
# stop: every row has the header's fields, the last row is the stop's time, and hqkit's own
# time-history reader (hqkit logdec) reads every sample of it.
# usage: check_manoeuvre_cli.sh HQKIT TMPDIR   (run from the repository root)
hq="$1"; tmp="$2"; mkdir -p "$tmp"
pass=0; fail=0
expect() { # expect CODE PATTERN -- command...
  code="$1"; pat="$2"; shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"; rc=$?
  if [ "$rc" -eq "$code" ] && { [ -z "$pat" ] || grep -q -- "$pat" "$tmp/out" "$tmp/err"; }; then pass=$((pass+1))
  else fail=$((fail+1)); echo "FAIL (exit $rc, want $code, pattern '$pat'): $*"; cat "$tmp/err"; fi
}
ok() { # ok WHAT -- test...
  what="$1"; shift 2
  if "$@"; then pass=$((pass+1)); else fail=$((fail+1)); echo "FAIL: $what"; fi
}
F16=models/f16/f16.yaml
M="$hq manoeuvre $F16 bank-to-bank --tas 502ft/s"

# ---- bad settings: exit 1, the option named ----
expect 1 "no manoeuvre 'barrel-roll'" -- $hq manoeuvre $F16 barrel-roll --tas 502ft/s
expect 1 "a model file and a manoeuvre name are needed" -- $hq manoeuvre $F16
expect 1 "authority nosuch: model 'f16' has no effector or surface input 'nosuch'" -- $M --authority nosuch
expect 1 "(effectors: elevator, aileron, rudder)" -- $M --authority nosuch
expect 1 "\-\-tol must be in (0, 1).*got -0.01" -- $M --authority aileron --tol -0.01
expect 1 "\-\-tol must be in (0, 1).*got 0" -- $M --authority aileron --tol 0
expect 1 "\-\-tol nan: NaN and Inf are not allowed" -- $M --authority aileron --tol nan
expect 1 "\-\-k-max must be at least 1" -- $M --authority aileron --k-max 0.5
# a gain without its unit: the method's 5000 is deg per rad, a bare 5000 would be rad per rad
expect 1 "\-\-kp-bank 5000: missing unit; --kp-bank takes a gain with its unit, e.g. --kp-bank 5000deg/rad" -- $M --kp-bank 5000
expect 1 "\-\-kp-sideslip 40: missing unit" -- $M --kp-sideslip 40
expect 1 "\-\-kd-bank 1000: missing unit" -- $M --kd-bank 1000
expect 1 "\-\-kd-sideslip 10: missing unit" -- $M --kd-sideslip 10
expect 1 "\-\-kp-bank 5000deg: expected a dimensionless number" -- $M --kp-bank 5000deg
expect 1 "\-\-kd-bank 1000deg/rad: expected a time" -- $M --kd-bank 1000deg/rad
expect 1 "\-\-kp-bank -5000deg/rad: a gain must not be negative" -- $M --kp-bank -5000deg/rad
expect 1 "\-\-kp-pitch 6: missing unit: expected a frequency" -- $M --kp-pitch 6
expect 1 "\-\-ki-pitch -4 1/s^2: a gain must not be negative" -- $M --ki-pitch "-4 1/s^2"
expect 1 "\-\-kd-bank needs a gain with its unit" -- $M --kd-bank
# the engine that fails: from 1 to the model's count
expect 1 "\-\-engine 2: model 'f16' has 1 engine" -- $M --engine 2
expect 1 "\-\-engine 0: takes an engine number from 1" -- $M --engine 0
expect 1 "\-\-engine 1.5: takes an engine number from 1" -- $M --engine 1.5
expect 1 "\-\-engine -1: takes an engine number from 1" -- $M --engine -1
# non-finite and non-positive numbers
expect 1 "\-\-kp-bank nan: NaN and Inf are not allowed" -- $M --kp-bank nan
expect 1 "\-\-kp-bank infdeg/rad: NaN and Inf are not allowed" -- $M --kp-bank infdeg/rad
expect 1 "\-\-dt inf: NaN and Inf are not allowed" -- $M --dt inf
expect 1 "\-\-settle 1e999s: number '1e999' is out of range" -- $M --settle 1e999s
expect 1 "\-\-dt must be positive" -- $M --dt 0s
expect 1 "\-\-settle must be positive" -- $M --settle -60s
expect 1 "\-\-heading-gain nan: NaN and Inf are not allowed" -- $M --heading-gain nan
expect 1 "\-\-heading-gain must not be negative" -- $M --heading-gain -2deg/deg
# the gains with their units fly (a ratio of angles in any unit: 40 deg/deg is 40 rad/rad)
expect 0 "bank-to-bank: MET" -- $M --kp-bank 5000deg/rad --kd-bank 1000deg*s/rad --kp-sideslip 40rad/rad --kd-sideslip 10s

# ---- a run that diverges: RK4 at 0.25 s is unstable for the F-16's 0.05 s actuators; the aircraft
# departs nose down past the model's alpha range. Not met (9), the reason printed, the history whole.
csv="$tmp/diverged.csv"
rm -f "$csv"
expect 9 "the run stopped at t = 15.75 s: alpha -62.0 deg beyond the 60 deg limit" -- $M --kp-sideslip 40deg/deg --kd-sideslip 10s --dt 0.25s --output "$csv"
expect 9 "first failed: " -- $M --kp-sideslip 40deg/deg --kd-sideslip 10s --dt 0.25s --output "$csv"
expect 9 "run completed .*not met" -- $M --kp-sideslip 40deg/deg --kd-sideslip 10s --dt 0.25s --output "$csv"
expect 9 '"reason": "stopped at t = 15.75 s' -- $M --kp-sideslip 40deg/deg --kd-sideslip 10s --dt 0.25s --json
ok "the history was written" -- test -s "$csv"
# every data row has the header's number of fields; rows 0, 0.25, ..., 15.75 s: 64 of them
fields=$(sed -n 2p "$csv" | awk -F, '{print NF}')
ok "every row of diverged.csv whole ($fields fields)" -- awk -F, -v n="$fields" 'NR > 2 && !/^#/ && NF != n { bad = 1 } END { exit bad }' "$csv"
ok "diverged.csv: 64 rows to t = 15.75 s" -- test "$(grep -vc '^#' "$csv")" -eq 65
ok "diverged.csv: the last row at the stop" -- test "$(grep -v '^#' "$csv" | tail -n 1 | cut -d, -f1)" = "15.75"
ok "diverged.csv ends with the stop's reason" -- sh -c "tail -n 1 '$csv' | grep -q '^# stopped at t = 15.75 s: alpha -62.0 deg beyond the 60 deg limit'"
# hqkit's reader takes every sample (a malformed file would be exit 2); phi is not oscillating (3)
expect 3 "window 0.000 s to 15.750 s (64 samples)" -- $hq logdec "$csv" --signal phi --from 0s

echo "check_manoeuvre_cli: $pass passed, $fail failed"
[ $((pass + fail)) -gt 0 ] || { echo "check_manoeuvre_cli: no check ran"; exit 1; }
[ "$fail" -eq 0 ]
